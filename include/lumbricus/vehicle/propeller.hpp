#pragma once
/// @file
/// @brief A propeller's open-water curves K_T(J), K_Q(J) and its motor: thrust and shaft torque
/// from the rotor speed and the axial inflow, and the rotor-speed dynamics.

#include <string>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/lag.hpp>

namespace lumbricus {

/// @brief A quadratic open-water coefficient c(J) = c0 + c1 J + c2 J^2 (K_T or K_Q) [-].
template <class Scalar>
struct PropellerCurve {
  Scalar c0{0};  ///< coefficient of 1 [-]
  Scalar c1{0};  ///< coefficient of J [-]
  Scalar c2{0};  ///< coefficient of J^2 [-]
  /// @brief c(J) at the advance ratio J [-].
  [[nodiscard]] Scalar operator()(const Scalar& J) const { return c0 + (c1 + c2 * J) * J; }
  /// @brief The same curve in another scalar type.
  template <class Other>
  [[nodiscard]] PropellerCurve<Other> cast() const {
    return {Other(c0), Other(c1), Other(c2)};
  }
};

/// @brief A fixed-pitch propeller in open water.
///
/// @f[ T = \rho D^4 K_T(J)\, n|n|, \qquad Q = \rho D^5 K_Q(J)\, n|n|,
///     \qquad J = \frac{u_a}{|n| D} @f]
/// with n the rotor speed [rev/s] (positive: the rotation that pushes along the thruster's
/// direction d), u_a the axial inflow: the velocity of the propeller **relative to the
/// water** along d, u_a = d . (v_r + omega x r) (the model computes it from nu_r), and D the
/// diameter. T > 0 pushes the body along d.
///
/// - Reverse rotation (n < 0) has its own curves (`K_T_reverse`, `K_Q_reverse`, same J), so
///   that the weaker astern thrust of a propeller designed for ahead is represented.
/// - **Bounded J as n -> 0 (clamped form).** J is clamped to [-J_max, J_max]: where
///   |u_a| >= J_max |n| D (the rotor nearly stopped in a stream, including n = 0) J = +-J_max,
///   so no division by zero happens and T, Q -> 0 continuously as n -> 0 (they carry n|n|).
///   Beyond J_max (windmilling and crash-back quadrants) the curves are held at their J_max
///   value: a documented approximation of the four-quadrant data the curves do not hold.
/// - Torque. Q is the shaft torque the motor delivers to the propeller; the body feels the
///   reaction -h Q d about the thrust axis (h = +1 for a right-handed propeller, whose
///   positive n is a right-handed rotation about d; -1 for a left-handed one). Q has the sign
///   of n, so the reaction moment is signed by the rotation direction.
template <class Scalar>
struct OpenWaterPropeller {
  Scalar diameter{0};                  ///< D [m], > 0
  Scalar density{1000.0};              ///< rho of the water [kg/m^3], > 0
  PropellerCurve<Scalar> K_T;          ///< thrust coefficient for n >= 0 [-]
  PropellerCurve<Scalar> K_Q;          ///< torque coefficient for n >= 0 [-]
  PropellerCurve<Scalar> K_T_reverse;  ///< thrust coefficient magnitude for n < 0 [-]
  PropellerCurve<Scalar> K_Q_reverse;  ///< torque coefficient magnitude for n < 0 [-]
  Scalar J_max{1.0};                   ///< clamp of |J| [-], > 0
  int handedness = 1;                  ///< h: +1 right-handed, -1 left-handed

  /// @brief Throws invalid_parameter naming `<name>.diameter`, ... when a rule is broken:
  /// D, rho, J_max positive; K_T(0) > 0 and K_T_reverse(0) > 0 (the static curve must be
  /// invertible); h = +-1.
  void validate(const std::string& name = "propeller") const {
    detail::require_positive(diameter, name + ".diameter");
    detail::require_positive(density, name + ".density");
    detail::require_positive(J_max, name + ".J_max");
    detail::require_positive(K_T.c0, name + ".K_T.c0");
    detail::require_positive(K_T_reverse.c0, name + ".K_T_reverse.c0");
    for (const Scalar* c : {&K_T.c1, &K_T.c2, &K_Q.c0, &K_Q.c1, &K_Q.c2, &K_T_reverse.c1,
                            &K_T_reverse.c2, &K_Q_reverse.c0, &K_Q_reverse.c1, &K_Q_reverse.c2})
      detail::require_finite(*c, name + ".curves");
    if (handedness != 1 && handedness != -1)
      throw invalid_parameter(name + ".handedness", "must be +1 or -1");
  }

  /// @brief The advance ratio J = u_a / (|n| D), clamped to [-J_max, J_max] (no division when
  /// |u_a| >= J_max |n| D, which includes n = 0). @param n [rev/s] @param u_a [m/s]
  [[nodiscard]] Scalar advance_ratio(const Scalar& n, const Scalar& u_a) const {
    using std::abs;
    const Scalar edge = J_max * abs(n) * diameter;
    if (detail::value_of(u_a) >= detail::value_of(edge)) return J_max;
    if (detail::value_of(u_a) <= -detail::value_of(edge)) return Scalar(-J_max);
    return Scalar(u_a / (abs(n) * diameter));
  }
  /// @brief Thrust T along d [N]. @param n rotor speed [rev/s] @param u_a axial inflow [m/s]
  [[nodiscard]] Scalar thrust(const Scalar& n, const Scalar& u_a) const {
    using std::abs;
    const Scalar J = advance_ratio(n, u_a);
    const Scalar kt = detail::value_of(n) >= 0.0 ? K_T(J) : K_T_reverse(J);
    const Scalar D2 = diameter * diameter;
    return Scalar(density * D2 * D2 * kt * n * abs(n));
  }
  /// @brief Shaft torque Q [N m] (sign of n). @param n [rev/s] @param u_a [m/s]
  [[nodiscard]] Scalar torque(const Scalar& n, const Scalar& u_a) const {
    using std::abs;
    const Scalar J = advance_ratio(n, u_a);
    const Scalar kq = detail::value_of(n) >= 0.0 ? K_Q(J) : K_Q_reverse(J);
    const Scalar D2 = diameter * diameter;
    return Scalar(density * D2 * D2 * diameter * kq * n * abs(n));
  }
  /// @brief The rotor speed [rev/s] that gives thrust T [N] at zero inflow (the static
  /// curve): n = sign(T) sqrt(|T| / (rho D^4 K_T(0))), with the reverse curve for T < 0.
  [[nodiscard]] Scalar rate_for_thrust(const Scalar& T) const {
    using std::abs;
    using std::sqrt;
    const Scalar kt = detail::value_of(T) >= 0.0 ? K_T.c0 : K_T_reverse.c0;
    const Scalar D2 = diameter * diameter;
    const Scalar n = sqrt(Scalar(abs(T) / (density * D2 * D2 * kt)));
    return detail::value_of(T) >= 0.0 ? n : Scalar(-n);
  }
  /// @brief The same propeller in another scalar type.
  template <class Other>
  [[nodiscard]] OpenWaterPropeller<Other> cast() const {
    return {Other(diameter),
            Other(density),
            K_T.template cast<Other>(),
            K_Q.template cast<Other>(),
            K_T_reverse.template cast<Other>(),
            K_Q_reverse.template cast<Other>(),
            Other(J_max),
            handedness};
  }
};

/// @brief The motor of a propeller: first-order rotor-speed dynamics
/// @f[ \dot n = (n_c' - n) / T_n, \qquad n_c' = \mathrm{clamp}(\mathrm{db}(n_c), -n_{max}, n_{max})
/// @f] where db zeroes commands with |n_c| < dead_band (the ESC's dead band), and an optional rate
/// limit (acceleration / torque limit of the motor).
template <class Scalar>
struct Motor {
  /// T_n, n_max (`limit`) [rev/s], rate limit [rev/s^2] of the rotor speed
  FirstOrderLag<Scalar> lag;
  Scalar dead_band{0};  ///< commands |n_c| below this give 0 [rev/s], >= 0

  /// @brief Throws invalid_parameter naming `<name>.lag.*` or `<name>.dead_band`.
  void validate(const std::string& name = "motor") const {
    lag.validate(name + ".lag");
    detail::require_non_negative(dead_band, name + ".dead_band");
  }
  /// @brief n_dot [rev/s^2] for the rotor speed n and the command n_c [rev/s].
  [[nodiscard]] Scalar rate(const Scalar& n, const Scalar& n_c) const {
    using std::abs;
    const Scalar c = detail::value_of(abs(n_c)) < detail::value_of(dead_band) ? Scalar(0) : n_c;
    return lag.rate(n, c);
  }
  /// @brief The same motor in another scalar type.
  template <class Other>
  [[nodiscard]] Motor<Other> cast() const {
    return {lag.template cast<Other>(), Other(dead_band)};
  }
};

}  // namespace lumbricus
