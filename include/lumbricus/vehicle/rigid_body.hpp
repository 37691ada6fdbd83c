#pragma once
/// @file
/// @brief Rigid-body mass properties: mass, inertia about the centre of gravity, CG offset.

#include <cmath>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/coriolis.hpp>

namespace lumbricus {

namespace detail {
/// Smallest eigenvalue of a symmetric N x N matrix (N <= 6 here) by cyclic Jacobi rotations on
/// a copy scaled to unit size: plain loops, accurate to round-off, and far cheaper to compile
/// than Eigen's SelfAdjointEigenSolver (which cost ~5 s in every translation unit).
template <int N>
double smallest_symmetric_eigenvalue(Eigen::Matrix<double, N, N> A) {
  double scale = 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) scale = std::fmax(scale, std::fabs(A(i, j)));
  if (scale == 0.0) return 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) /= scale;
  for (int sweep = 0; sweep < 64; ++sweep) {  // converges quadratically: ~6 sweeps for N = 6
    double off = 0.0;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) off += A(p, q) * A(p, q);
    if (off < 1e-34) break;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) {
        if (A(p, q) == 0.0) continue;
        const double theta = (A(q, q) - A(p, p)) / (2.0 * A(p, q));
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::hypot(theta, 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < N; ++k) {  // A <- A J
          const double akp = A(k, p), akq = A(k, q);
          A(k, p) = c * akp - s * akq;
          A(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < N; ++k) {  // A <- J^T A
          const double apk = A(p, k), aqk = A(q, k);
          A(p, k) = c * apk - s * aqk;
          A(q, k) = s * apk + c * aqk;
        }
      }
  }
  double lmin = A(0, 0);
  for (int i = 1; i < N; ++i) lmin = std::fmin(lmin, A(i, i));
  return lmin * scale;
}

/// Throws unless M is symmetric (relative tolerance 1e-9) and positive definite.
template <class Scalar, int N>
void require_spd(const Eigen::Matrix<Scalar, N, N>& M, std::string_view parameter,
                 bool allow_semidefinite = false) {
  Eigen::Matrix<double, N, N> Md;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      Md(i, j) = value_of(M(i, j));
      require_finite(Md(i, j), parameter);
    }
  const double scale = Md.cwiseAbs().maxCoeff();
  if ((Md - Md.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (scale > 0 ? scale : 1.0))
    throw invalid_parameter(parameter, "must be symmetric");
  const Eigen::Matrix<double, N, N> sym = 0.5 * (Md + Md.transpose());
  const double lmin = smallest_symmetric_eigenvalue<N>(sym);
  if (allow_semidefinite ? (lmin < -1e-12 * (scale > 0 ? scale : 1.0)) : !(lmin > 0.0))
    throw invalid_parameter(parameter, std::string("must be symmetric positive ") +
                                           (allow_semidefinite ? "semi-definite" : "definite") +
                                           " (smallest eigenvalue " + to_string_value(lmin) + ")");
}
}  // namespace detail

/// @brief Mass properties of the rigid body, body frame G-xyz (x forward, y starboard, z down).
///
/// Class invariant: mass > 0, inertia_cg symmetric positive definite and satisfying the
/// triangle inequality of principal moments, every value finite (checked at construction).
template <class Scalar>
class RigidBody {
 public:
  /// @param mass m [kg]
  /// @param inertia_cg inertia tensor about the centre of gravity, body axes [kg m^2]
  /// @param r_g centre of gravity relative to the body-frame origin [m] (0 in the paper)
  RigidBody(const Scalar& mass, const Matrix3<Scalar>& inertia_cg,
            const Vector3<Scalar>& r_g = Vector3<Scalar>::Zero())
      : m_(mass), Ig_(inertia_cg), rg_(r_g) {
    detail::require_positive(m_, "mass");
    for (int i = 0; i < 3; ++i) detail::require_finite(rg_(i), "r_g");
    detail::require_spd<Scalar, 3>(Ig_, "inertia");
    const double Ix = detail::value_of(Ig_(0, 0)), Iy = detail::value_of(Ig_(1, 1)),
                 Iz = detail::value_of(Ig_(2, 2));
    const double tol = 1e-12 * (Ix + Iy + Iz);
    if (Ix + Iy < Iz - tol || Iy + Iz < Ix - tol || Iz + Ix < Iy - tol)
      throw invalid_parameter("inertia",
                              "diagonal moments must satisfy the triangle inequality "
                              "Ix + Iy >= Iz (and cyclic)");
    const Matrix3<Scalar> S = skew<Scalar>(rg_);
    M_.setZero();
    M_.template topLeftCorner<3, 3>() = m_ * Matrix3<Scalar>::Identity();
    M_.template topRightCorner<3, 3>() = -m_ * S;
    M_.template bottomLeftCorner<3, 3>() = m_ * S;
    M_.template bottomRightCorner<3, 3>() = Ig_ - m_ * S * S;
    for (int i = 0; i < 36; ++i)  // finite inputs whose products overflow the scalar
      detail::require_finite(M_(i / 6, i % 6), "mass");
  }

  /// @brief Principal-axes body: diagonal inertia (Ix, Iy, Iz) about the CG [kg m^2].
  static RigidBody principal(const Scalar& mass, const Scalar& Ix, const Scalar& Iy,
                             const Scalar& Iz,
                             const Vector3<Scalar>& r_g = Vector3<Scalar>::Zero()) {
    for (auto [v, n] : {std::pair{Ix, "Ix"}, std::pair{Iy, "Iy"}, std::pair{Iz, "Iz"}})
      detail::require_positive(v, n);
    return RigidBody(mass, Vector3<Scalar>(Ix, Iy, Iz).asDiagonal().toDenseMatrix(), r_g);
  }

  /// @brief A rigid body from its inertia tensor about the body-frame origin I_o [kg m^2]
  /// (what a CAD tool reports about the vehicle's reference point), converted to the CG by the
  /// parallel-axis theorem: I_cg = I_o + m S(r_g)^2 (S = skew, S(r)^2 = r r^T - |r|^2 I), i.e.
  /// I_o = I_cg - m S(r_g)^2 = I_cg + m (|r_g|^2 I - r_g r_g^T).
  /// @param mass m [kg]; @param inertia_origin I_o, body axes [kg m^2]; @param r_g CG [m]
  static RigidBody from_origin_inertia(const Scalar& mass, const Matrix3<Scalar>& inertia_origin,
                                       const Vector3<Scalar>& r_g) {
    detail::require_positive(mass, "mass");
    for (int i = 0; i < 3; ++i) detail::require_finite(r_g(i), "r_g");
    const Matrix3<Scalar> S = skew<Scalar>(r_g);
    return RigidBody(mass, Matrix3<Scalar>(inertia_origin + mass * S * S), r_g);
  }
  /// @brief Inertia tensor about the body-frame origin, I_o = I_cg - m S(r_g)^2 [kg m^2].
  [[nodiscard]] Matrix3<Scalar> inertia_origin() const {
    const Matrix3<Scalar> S = skew<Scalar>(rg_);
    return Ig_ - m_ * S * S;
  }
  /// @brief Mass m [kg].
  [[nodiscard]] const Scalar& mass() const { return m_; }
  /// @brief Inertia tensor about the CG, body axes [kg m^2].
  [[nodiscard]] const Matrix3<Scalar>& inertia_cg() const { return Ig_; }
  /// @brief Centre of gravity in the body frame [m].
  [[nodiscard]] const Vector3<Scalar>& r_g() const { return rg_; }
  /// @brief Rigid-body mass matrix M_RB about the body origin (Fossen 2011, Eq. 3.44).
  [[nodiscard]] const Matrix6<Scalar>& mass_matrix() const { return M_; }
  /// @brief Rigid-body Coriolis-centripetal matrix C_RB(nu) (Kirchhoff form of M_RB).
  [[nodiscard]] Matrix6<Scalar> coriolis(const Vector6<Scalar>& nu) const {
    return coriolis_matrix<Scalar>(M_, nu);
  }
  /// @brief The same rigid body in another scalar type (e.g. an autodiff scalar).
  template <class Other>
  [[nodiscard]] RigidBody<Other> cast() const {
    return RigidBody<Other>(Other(m_), Ig_.template cast<Other>(), rg_.template cast<Other>());
  }

 private:
  Scalar m_;
  Matrix3<Scalar> Ig_;
  Vector3<Scalar> rg_;
  Matrix6<Scalar> M_;
};

}  // namespace lumbricus
