#pragma once
/// @file
/// @brief Irrotational ocean current, constant in the global frame.

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief A current of velocity v_c, constant in the global (NED) frame [m/s].
///
/// In the body frame it is nu_c = [R^T v_c ; 0]; because the body rotates, the body-frame
/// current changes even though the water does not: nu_c_dot = [-omega x R^T v_c ; 0]. The
/// hydrodynamic loads (added mass, damping) act on nu_r = nu - nu_c.
template <class Scalar>
struct Current {
  Vector3<Scalar> velocity = Vector3<Scalar>::Zero();  ///< v_c, global frame [m/s]

  /// @brief Throws invalid_parameter for a non-finite component.
  void validate() const {
    for (int i = 0; i < 3; ++i) detail::require_finite(velocity(i), "current");
  }
  /// @brief nu_c = [R^T v_c ; 0] for the rotation R (body -> global).
  [[nodiscard]] Vector6<Scalar> body(const Matrix3<Scalar>& R) const {
    Vector6<Scalar> nc;
    nc.template head<3>() = R.transpose() * velocity;
    nc.template tail<3>().setZero();
    return nc;
  }
  /// @brief nu_c_dot = [-omega x R^T v_c ; 0] seen by a body rotating at omega [rad/s].
  [[nodiscard]] Vector6<Scalar> body_rate(const Matrix3<Scalar>& R,
                                          const Vector3<Scalar>& omega) const {
    Vector6<Scalar> d;
    d.template head<3>() = -omega.cross(R.transpose() * velocity);
    d.template tail<3>().setZero();
    return d;
  }
  /// @brief True when the current is exactly zero (lets the models skip the current terms).
  [[nodiscard]] bool is_zero() const { return detail::value_of(velocity.cwiseAbs().sum()) == 0.0; }
};

}  // namespace lumbricus
