#pragma once
/// @file
/// @brief The horizontal turning circle of a steady body velocity: its category (rest,
/// straight, spinning, circle), direction, tangential speed and diameter (the paper's Fig. 13).

#include <cmath>
#include <limits>
#include <string_view>

#include <lumbricus/core/types.hpp>

namespace lumbricus::analysis {

/// @brief What the horizontal-plane motion of a steady state is.
enum class TurnCategory {
  not_applicable,  ///< the model has no yaw DOF (Surge, Heave, Vertical)
  at_rest,         ///< speed and yaw rate both zero
  straight,        ///< yaw rate zero, speed > 0: diameter infinite (log10 = +inf)
  spinning,        ///< speed zero, yaw rate != 0: turning on the spot, diameter 0 (log10 = -inf)
  circle,          ///< a circle of finite, non-zero diameter
};

/// @brief Turning direction seen from above (z down): r > 0 turns right (starboard, clockwise).
enum class TurnDirection { none, left, right };

/// @brief The horizontal turning circle of a steady body velocity.
///
/// @f[ V = \sqrt{u^2 + v^2}, \qquad D = \frac{2V}{|r|} @f]
/// (speed V [m/s] tangential to the circle traced by the centre of mass, yaw rate r [rad/s],
/// diameter D [m]). Infinite and zero diameters are categories, never NaN: `straight` has
/// diameter = +inf and log10_diameter = +inf; `spinning` has 0 and -inf.
struct TurningState {
  TurnCategory category = TurnCategory::not_applicable;  ///< what the motion is
  TurnDirection direction = TurnDirection::none;         ///< sign of r
  double speed = 0;           ///< tangential speed V = sqrt(u^2 + v^2) [m/s]
  double yaw_rate = 0;        ///< r [rad/s] (body frame; = psi_dot at zero roll and pitch)
  double diameter = 0;        ///< D = 2 V / |r| [m] (+inf straight, 0 spinning)
  double log10_diameter = 0;  ///< LD = log10(D / 1 m), the paper's Fig. 13(c) [-]
};

/// @brief The turning circle of a full body velocity nu = [u v w p q r] (m/s, rad/s).
/// @param nu body velocity [m/s, rad/s]
/// @param zero_speed speeds V <= zero_speed count as zero [m/s]
/// @param zero_rate yaw rates |r| <= zero_rate count as zero [rad/s]
/// @note Fig. 13(b)/(c) of the paper; the circle of Fig. 12(a)/(b).
[[nodiscard]] inline TurningState turning_state(const Vector6<double>& nu, double zero_speed = 1e-9,
                                                double zero_rate = 1e-9) {
  TurningState t;
  t.speed = std::hypot(nu(0), nu(1));
  t.yaw_rate = nu(5);
  const bool moving = t.speed > zero_speed, turning = std::abs(t.yaw_rate) > zero_rate;
  t.direction = !turning ? TurnDirection::none
                         : (t.yaw_rate > 0 ? TurnDirection::right : TurnDirection::left);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!moving && !turning) {
    t.category = TurnCategory::at_rest;
    t.diameter = 0;
    t.log10_diameter = -inf;
  } else if (!turning) {
    t.category = TurnCategory::straight;
    t.diameter = inf;
    t.log10_diameter = inf;
  } else if (!moving) {
    t.category = TurnCategory::spinning;
    t.diameter = 0;
    t.log10_diameter = -inf;
  } else {
    t.category = TurnCategory::circle;
    t.diameter = 2.0 * t.speed / std::abs(t.yaw_rate);
    t.log10_diameter = std::log10(t.diameter);
  }
  return t;
}

/// @brief Name of a turning category, spelled like the enumerator ("not_applicable", "at_rest",
/// "straight", "spinning", "circle"; "invalid" for a value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(TurnCategory c) noexcept {
  switch (c) {
    case TurnCategory::not_applicable: return "not_applicable";
    case TurnCategory::at_rest: return "at_rest";
    case TurnCategory::straight: return "straight";
    case TurnCategory::spinning: return "spinning";
    case TurnCategory::circle: return "circle";
  }
  return "invalid";
}
/// @brief Name of a turning direction, spelled like the enumerator ("none", "left", "right";
/// "invalid" for a value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(TurnDirection d) noexcept {
  switch (d) {
    case TurnDirection::none: return "none";
    case TurnDirection::left: return "left";
    case TurnDirection::right: return "right";
  }
  return "invalid";
}

}  // namespace lumbricus::analysis
