#pragma once
/// @file
/// @brief Gravity and buoyancy: Fossen's restoring vector g(eta).

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief Weight W, buoyancy B and their points of action, body frame (z down).
///
/// The restoring load enters the equation of motion as +g(eta) on the left-hand side, i.e.
/// the load on the body is -g(eta). With W = B and r_g = r_b (the paper's assumption 1) g = 0.
template <class Scalar>
struct Restoring {
  Scalar weight{0};                               ///< W = m g [N]
  Scalar buoyancy{0};                             ///< B = rho g V [N]
  Vector3<Scalar> r_g = Vector3<Scalar>::Zero();  ///< centre of gravity, body frame [m]
  Vector3<Scalar> r_b = Vector3<Scalar>::Zero();  ///< centre of buoyancy, body frame [m]

  /// @brief Throws invalid_parameter for negative or non-finite values.
  void validate() const {
    detail::require_non_negative(weight, "weight");
    detail::require_non_negative(buoyancy, "buoyancy");
    for (int i = 0; i < 3; ++i) {
      detail::require_finite(r_g(i), "r_g");
      detail::require_finite(r_b(i), "r_b");
    }
  }

  /// @brief g(eta) from the rotation matrix R (body -> global): with f_g = R^T [0 0 W] and
  /// f_b = -R^T [0 0 B], g = -[f_g + f_b ; r_g x f_g + r_b x f_b] [N, N m].
  [[nodiscard]] Vector6<Scalar> vector(const Matrix3<Scalar>& R) const {
    const Vector3<Scalar> down = R.transpose().col(2);  // R^T e_z
    const Vector3<Scalar> fg = weight * down, fb = -buoyancy * down;
    Vector6<Scalar> g;
    g.template head<3>() = -(fg + fb);
    g.template tail<3>() = -(r_g.cross(fg) + r_b.cross(fb));
    return g;
  }

  /// @brief g(eta) in Fossen's Euler-angle form (Fossen 2011, Eq. 4.6) [N, N m].
  [[nodiscard]] Vector6<Scalar> vector_euler(const Scalar& phi, const Scalar& theta) const {
    using std::cos;
    using std::sin;
    const Scalar W = weight, B = buoyancy;
    const Scalar sf = sin(phi), cf = cos(phi), st = sin(theta), ct = cos(theta);
    const Scalar xg = r_g(0), yg = r_g(1), zg = r_g(2), xb = r_b(0), yb = r_b(1), zb = r_b(2);
    Vector6<Scalar> g;
    g << (W - B) * st, -(W - B) * ct * sf, -(W - B) * ct * cf,
        -(yg * W - yb * B) * ct * cf + (zg * W - zb * B) * ct * sf,
        (zg * W - zb * B) * st + (xg * W - xb * B) * ct * cf,
        -(xg * W - xb * B) * ct * sf - (yg * W - yb * B) * st;
    return g;
  }

  /// @brief The same values in another scalar type.
  template <class Other>
  [[nodiscard]] Restoring<Other> cast() const {
    return {Other(weight), Other(buoyancy), r_g.template cast<Other>(), r_b.template cast<Other>()};
  }
};

}  // namespace lumbricus
