#pragma once
/// @file
/// @brief Hydrodynamic added mass M_A (paper's positive notation) and Lamb's prolate spheroid.

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/coriolis.hpp>
#include <lumbricus/vehicle/rigid_body.hpp>

namespace lumbricus {

/// @brief Lamb's added-mass coefficients of a prolate spheroid (semi-axes a >= b, body x along a).
template <class Scalar>
struct SpheroidCoefficients {
  Scalar e;        ///< eccentricity sqrt(1 - (b/a)^2) [-]
  Scalar alpha0;   ///< axial shape integral [-]
  Scalar beta0;    ///< transverse shape integral [-]; alpha0 + 2 beta0 = 2
  Scalar k1;       ///< axial (surge) coefficient: lambda11 = k1 * fluid mass [-]
  Scalar k2;       ///< transverse coefficient: lambda22 = lambda33 = k2 * fluid mass [-]
  Scalar k_prime;  ///< rotational coefficient: lambda55 = lambda66 = k' I_fluid [-]
};

/// @brief Lamb's coefficients k1, k2, k' of a prolate spheroid with semi-axes a >= b > 0 [m].
///
/// @f[ \alpha_0 = \frac{2(1-e^2)}{e^3}(\operatorname{atanh} e - e),\quad
///     \beta_0 = \frac{1}{e^2} - \frac{1-e^2}{e^3}\operatorname{atanh} e, @f]
/// k1 = alpha0/(2 - alpha0), k2 = beta0/(2 - beta0),
/// k' = e^4 (beta0 - alpha0) / ((2 - e^2)(2 e^2 - (2 - e^2)(beta0 - alpha0))).
/// Accurate from the sphere (a = b: k1 = k2 = 1/2, k' = 0) to very slender bodies: below
/// e = 0.5 the cancelling closed forms are replaced by their power series in e^2 (every term
/// positive, no cancellation), and 1 - e^2 is evaluated as (b/a)^2.
/// @throws invalid_parameter if a or b is not positive and finite, or a < b.
/// @note Assumption 2 of the paper: the robot is regarded as a spheroid.
template <class Scalar>
SpheroidCoefficients<Scalar> lamb_coefficients(const Scalar& a, const Scalar& b) {
  using std::atanh;
  using std::sqrt;
  detail::require_positive(a, "a");
  detail::require_positive(b, "b");
  if (detail::value_of(a) < detail::value_of(b))
    throw invalid_parameter("a", "semi-major axis must satisfy a >= b (prolate spheroid, got a = " +
                                     detail::to_string_value(a) +
                                     " < b = " + detail::to_string_value(b) + ")");
  const Scalar one(1), two(2);
  const Scalar ratio = b / a;
  const Scalar one_minus_e2 = ratio * ratio;
  const Scalar e2 = one - one_minus_e2;
  const Scalar e = sqrt(e2 > Scalar(0) ? e2 : Scalar(0));
  SpheroidCoefficients<Scalar> c{};
  c.e = e;
  // D1 = (beta0 - alpha0) / e^2, finite at the sphere.
  Scalar D1;
  if (detail::value_of(e) < 0.5) {
    // alpha0 = 2/3 - 4 sum_{n>=1} e^{2n}/((2n+1)(2n+3)),
    // beta0 = 2/3 + 2 sum_{n>=1} e^{2n}/((2n+1)(2n+3)),
    // beta0 - alpha0 = 6 sum_{n>=1} e^{2n}/((2n+1)(2n+3)).
    Scalar s(0), pw(1);  // s = sum_{n>=1} e^{2(n-1)}/((2n+1)(2n+3))
    for (int n = 1; n <= 60; ++n) {
      s += pw / Scalar((2 * n + 1) * (2 * n + 3));
      pw *= e2;
    }
    c.alpha0 = two / Scalar(3) - Scalar(4) * e2 * s;
    c.beta0 = two / Scalar(3) + two * e2 * s;
    D1 = Scalar(6) * s;
  } else {
    const Scalar e3 = e2 * e;
    Scalar at;
    if constexpr (std::is_arithmetic_v<Scalar>) {
      at = atanh(e);
    } else {  // autodiff scalars have log but no atanh
      using std::log;
      at = Scalar(0.5) * log((one + e) / (one - e));
    }
    c.alpha0 = two * one_minus_e2 / e3 * (at - e);
    c.beta0 = one / e2 - one_minus_e2 / e3 * at;
    D1 = (c.beta0 - c.alpha0) / e2;
  }
  c.k1 = c.alpha0 / (two - c.alpha0);
  c.k2 = c.beta0 / (two - c.beta0);
  // k' = e^4 D / ((2-e^2)(2e^2 - (2-e^2) D)) with D = e^2 D1: e^4 D1 / ((2-e^2)(2-(2-e^2) D1)).
  c.k_prime = e2 * e2 * D1 / ((two - e2) * (two - (two - e2) * D1));
  return c;
}

/// @brief Symmetric 6x6 added-mass matrix in the paper's positive notation:
/// lambda_ij = -(hydrodynamic derivative), e.g. lambda11 = -X_udot, lambda26 = -Y_rdot.
///
/// The load on the body is -M_A nu_r_dot - C_A(nu_r) nu_r (nu_r: velocity relative to the water).
/// Class invariant: M_A symmetric positive semi-definite, finite (checked at construction);
/// lambda44 = 0 is allowed (a spheroid has no roll added inertia).
template <class Scalar>
class AddedMass {
 public:
  /// @brief No added mass (vacuum).
  AddedMass() { M_.setZero(); }
  /// @param M_A the full symmetric added-mass matrix [kg, kg m, kg m^2]
  explicit AddedMass(const Matrix6<Scalar>& M_A) : M_(M_A) {
    detail::require_spd<Scalar, 6>(M_, "added_mass", /*allow_semidefinite=*/true);
  }
  /// @brief Diagonal added mass lambda11 .. lambda66.
  static AddedMass diagonal(const Vector6<Scalar>& lambdas) {
    for (int i = 0; i < 6; ++i) detail::require_non_negative(lambdas(i), "lambda_ii");
    return AddedMass(lambdas.asDiagonal().toDenseMatrix());
  }
  /// @brief Lamb's prolate spheroid with semi-axes a >= b [m] and displaced fluid mass
  /// rho V [kg]: lambda11 = k1 rho V, lambda22 = lambda33 = k2 rho V, lambda44 = 0,
  /// lambda55 = lambda66 = k' rho V (a^2 + b^2) / 5 (the fluid's inertia about a transverse axis).
  static AddedMass prolate_spheroid(const Scalar& a, const Scalar& b, const Scalar& fluid_mass) {
    detail::require_positive(fluid_mass, "fluid_mass");
    const auto c = lamb_coefficients(a, b);
    const Scalar I = fluid_mass * (a * a + b * b) / Scalar(5);
    Vector6<Scalar> l;
    l << c.k1 * fluid_mass, c.k2 * fluid_mass, c.k2 * fluid_mass, Scalar(0), c.k_prime * I,
        c.k_prime * I;
    return diagonal(l);
  }
  /// @brief lambda_ij in the paper's notation, COUNTING FROM 1: i, j in 1..6 (1..3 surge, sway,
  /// heave; 4..6 roll, pitch, yaw), so lambda(1, 1) is lambda11 = -X_udot and lambda(2, 6) is
  /// lambda26 = -Y_rdot [kg, kg m, kg m^2].
  /// @warning 1-based, unlike matrix(), which is an Eigen matrix counted from 0:
  /// lambda(i, j) == matrix()(i - 1, j - 1).
  /// @throws invalid_parameter("lambda index") for an index outside 1..6 (0 included)
  [[nodiscard]] const Scalar& lambda(int i, int j) const {
    if (i < 1 || i > 6 || j < 1 || j > 6)
      throw invalid_parameter("lambda index",
                              "must be in 1..6 (the paper's lambda11..lambda66 count from 1; "
                              "matrix() counts from 0)");
    return M_(i - 1, j - 1);
  }
  /// @brief M_A [kg, kg m, kg m^2], an Eigen matrix indexed from 0: matrix()(0, 0) is
  /// lambda11 (see lambda()).
  [[nodiscard]] const Matrix6<Scalar>& matrix() const { return M_; }
  /// @brief Added-mass Coriolis-centripetal matrix C_A(nu_r).
  [[nodiscard]] Matrix6<Scalar> coriolis(const Vector6<Scalar>& nu_r) const {
    return coriolis_matrix<Scalar>(M_, nu_r);
  }
  /// @brief The same added mass in another scalar type.
  template <class Other>
  [[nodiscard]] AddedMass<Other> cast() const {
    return AddedMass<Other>(M_.template cast<Other>());
  }

 private:
  Matrix6<Scalar> M_;
};

}  // namespace lumbricus
