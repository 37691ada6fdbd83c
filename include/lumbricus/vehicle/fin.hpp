#pragma once
/// @file
/// @brief A fin (control surface): lift and drag from the effective angle of attack of the
/// local inflow relative to the water, with stall, and its servo.

#include <cmath>
#include <string>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/lag.hpp>

namespace lumbricus {

/// @brief A fin at r (body frame) turning about its stock axis e_s by the angle delta.
///
/// Geometry: the chord at delta = 0 is e_c (perpendicular to e_s); at delta it is
/// c = cos(delta) e_c + sin(delta) (e_s x e_c), with normal n = e_s x c.
/// Kinematics: the fin moves through the water with v = v_r + omega_r x r (nu_r, the velocity
/// relative to the water); only the part in the fin's plane, v_p = v - (v . e_s) e_s, makes
/// lift, U = |v_p|, and the flow it meets is w = -v_p. The angle of attack is
/// @f[ \alpha = \operatorname{atan2}(w \cdot n, -w \cdot c) \in (-\pi, \pi] @f]
/// (moving forward along the chord with the fin turned by delta: alpha = delta).
/// Loads: @f[ F = \tfrac12 \rho A U^2 \left(C_L(\alpha)\, \hat w \times e_s + C_D(\alpha)\,
///   \hat w\right), \qquad \tau = [F;\ r \times F] @f]
/// (lift perpendicular to the flow, drag along it; the fin is passive: F . v = -D U <= 0).
/// Coefficients: below stall the thin-aerofoil line C_L = C_La alpha with drag
/// C_D0 + k C_L^2; above stall the flat plate, C_L = 2 sin(alpha) cos(alpha), C_D = C_D0 +
/// 2 sin^2(alpha); blended by sigma(alpha) = the logistic pair of Beard & McLain (Small
/// Unmanned Aircraft, 2012, Eq. 4.10) with transition rate M around +-alpha_stall, so the
/// right-hand side stays smooth for the adaptive steppers. At |alpha| ~ pi (flow from behind)
/// the flat-plate branch applies.
template <class Scalar>
struct Fin {
  Vector3<Scalar> position = Vector3<Scalar>::Zero();  ///< r, centre of pressure [m], body
  Vector3<Scalar> stock = Vector3<Scalar>::UnitZ();    ///< e_s, rotation axis, unit, body
  Vector3<Scalar> chord = Vector3<Scalar>::UnitX();    ///< e_c at delta = 0, unit, body
  Scalar area{0};                                      ///< planform A [m^2], > 0
  Scalar density{1000.0};                              ///< rho [kg/m^3], > 0
  Scalar lift_slope{3.0};    ///< C_La [1/rad] (low aspect ratio fins: about 2.5-3.5)
  Scalar stall_angle{0.35};  ///< alpha_stall [rad], in (0, pi/2)
  Scalar stall_rate{50.0};   ///< M, the sharpness of the stall transition [1/rad], > 0
  Scalar drag_zero{0.01};    ///< C_D0 [-], >= 0
  Scalar induced_drag{0.1};  ///< k in C_D0 + k C_L^2 [-], >= 0
  /// The servo: time constant [s], angle limit delta_max [rad], rate limit [rad/s]
  FirstOrderLag<Scalar> servo;

  /// @brief Throws invalid_parameter naming `<name>.area`, `<name>.stock`, ... on a broken
  /// rule (unit, perpendicular stock and chord; positive area, density, slope, rates).
  void validate(const std::string& name = "fin") const {
    for (int k = 0; k < 3; ++k) detail::require_finite(position(k), name + ".position");
    if (std::abs(detail::value_of(stock.norm()) - 1.0) > 1e-9)
      throw invalid_parameter(name + ".stock", "must be a unit vector");
    if (std::abs(detail::value_of(chord.norm()) - 1.0) > 1e-9)
      throw invalid_parameter(name + ".chord", "must be a unit vector");
    if (std::abs(detail::value_of(stock.dot(chord))) > 1e-9)
      throw invalid_parameter(name + ".chord", "must be perpendicular to the stock axis");
    detail::require_positive(area, name + ".area");
    detail::require_positive(density, name + ".density");
    detail::require_positive(lift_slope, name + ".lift_slope");
    detail::require_positive(stall_rate, name + ".stall_rate");
    detail::require_non_negative(drag_zero, name + ".drag_zero");
    detail::require_non_negative(induced_drag, name + ".induced_drag");
    if (!(detail::value_of(stall_angle) > 0.0 && detail::value_of(stall_angle) < 1.5707963))
      throw invalid_parameter(name + ".stall_angle", "must be in (0, pi/2) rad");
    servo.validate(name + ".servo");
  }

  /// @brief Stall blend sigma(alpha) in [0, 1] (0 attached, 1 stalled).
  [[nodiscard]] Scalar stall_blend(const Scalar& alpha) const {
    using std::abs;
    using std::exp;
    // sigma is even in alpha; written with |alpha| and exp(-M(|alpha| + alpha_stall)) so that
    // no exponential overflows (float included).
    const Scalar x = abs(alpha);
    const Scalar a = exp(Scalar(-stall_rate * (x - stall_angle)));
    const Scalar ib = exp(Scalar(-stall_rate * (x + stall_angle)));
    return Scalar(((Scalar(1) + a) * ib + Scalar(1)) / ((Scalar(1) + a) * (Scalar(1) + ib)));
  }
  /// @brief Lift coefficient C_L(alpha) [-], alpha [rad] in (-pi, pi].
  [[nodiscard]] Scalar lift_coefficient(const Scalar& alpha) const {
    using std::cos;
    using std::sin;
    const Scalar s = stall_blend(alpha);
    return Scalar((Scalar(1) - s) * lift_slope * alpha + s * Scalar(2) * sin(alpha) * cos(alpha));
  }
  /// @brief Drag coefficient C_D(alpha) [-] (>= C_D0).
  [[nodiscard]] Scalar drag_coefficient(const Scalar& alpha) const {
    using std::sin;
    const Scalar s = stall_blend(alpha);
    const Scalar cl = lift_slope * alpha;
    return Scalar(drag_zero + (Scalar(1) - s) * induced_drag * cl * cl +
                  s * Scalar(2) * sin(alpha) * sin(alpha));
  }
  /// @brief Angle of attack alpha [rad] at fin angle delta [rad] for the body velocity relative
  /// to the water nu_r = [u v w p q r] (0 when the fin does not move through the water).
  [[nodiscard]] Scalar angle_of_attack(const Scalar& delta, const Vector6<Scalar>& nu_r) const {
    Vector3<Scalar> c, n;
    axes(delta, c, n);
    const Vector3<Scalar> w = -in_plane(nu_r);
    using std::atan2;
    if (!(detail::value_of(w.squaredNorm()) > 0.0)) return Scalar(0);
    return Scalar(atan2(Scalar(w.dot(n)), Scalar(-w.dot(c))));
  }
  /// @brief The fin's load on the body tau = [F; r x F] [N, N m], body frame, at angle delta
  /// [rad] for nu_r: a load in the library's sense (it enters M nu_dot = sum of loads with a
  /// plus sign; docs/theory.md section 1).
  [[nodiscard]] Vector6<Scalar> load(const Scalar& delta, const Vector6<Scalar>& nu_r) const {
    using std::atan2;
    using std::sqrt;
    Vector6<Scalar> tau = Vector6<Scalar>::Zero();
    Vector3<Scalar> c, n;
    axes(delta, c, n);
    const Vector3<Scalar> w = -in_plane(nu_r);
    const Scalar U2 = w.squaredNorm();
    if (!(detail::value_of(U2) > 0.0)) return tau;
    const Scalar U = sqrt(U2);
    const Scalar alpha = atan2(Scalar(w.dot(n)), Scalar(-w.dot(c)));
    const Vector3<Scalar> w_hat = w / U;
    const Scalar q = Scalar(0.5) * density * area * U2;
    const Vector3<Scalar> F =
        q * (lift_coefficient(alpha) * w_hat.cross(stock) + drag_coefficient(alpha) * w_hat);
    tau.template head<3>() = F;
    tau.template tail<3>() = position.cross(F);
    return tau;
  }
  /// @brief The same fin in another scalar type.
  template <class Other>
  [[nodiscard]] Fin<Other> cast() const {
    return {position.template cast<Other>(),
            stock.template cast<Other>(),
            chord.template cast<Other>(),
            Other(area),
            Other(density),
            Other(lift_slope),
            Other(stall_angle),
            Other(stall_rate),
            Other(drag_zero),
            Other(induced_drag),
            servo.template cast<Other>()};
  }

 private:
  void axes(const Scalar& delta, Vector3<Scalar>& c, Vector3<Scalar>& n) const {
    using std::cos;
    using std::sin;
    c = cos(delta) * chord + sin(delta) * stock.cross(chord);
    n = stock.cross(c);
  }
  Vector3<Scalar> in_plane(const Vector6<Scalar>& nu_r) const {
    const Vector3<Scalar> v =
        nu_r.template head<3>() + Vector3<Scalar>(nu_r.template tail<3>()).cross(position);
    return v - v.dot(stock) * stock;
  }
};

}  // namespace lumbricus
