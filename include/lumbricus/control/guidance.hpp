#pragma once
/// @file
/// @brief Waypoint guidance in the horizontal plane: line-of-sight (LOS) with a lookahead
/// distance and integral LOS (ILOS, drift from a current compensated), waypoint switching by
/// an acceptance radius, a depth set-point per waypoint, cross-track and along-track errors.

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <lumbricus/control/autopilot.hpp>
#include <lumbricus/control/sensors.hpp>
#include <lumbricus/control/signal.hpp>
#include <lumbricus/core/error.hpp>

namespace lumbricus::control {

/// @brief A waypoint: global NED position [m] (z: the depth set-point of the leg to it).
struct Waypoint {
  double x = 0.0;  ///< north [m]
  double y = 0.0;  ///< east [m]
  double z = 0.0;  ///< depth [m]
};

/// @brief LOS or integral LOS.
enum class GuidanceLaw { los, ilos };

/// @brief Name of a guidance law, spelled like the enumerator ("los", "ilos"; "invalid" for a
/// value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(GuidanceLaw law) noexcept {
  switch (law) {
    case GuidanceLaw::los: return "los";
    case GuidanceLaw::ilos: return "ilos";
  }
  return "invalid";
}

/// @brief Settings of LineOfSight.
struct GuidanceSettings {
  GuidanceLaw law = GuidanceLaw::los;  ///< LOS or ILOS
  double lookahead = 2.0;              ///< lookahead distance Delta [m] (> 0)
  double acceptance = 1.0;             ///< acceptance radius R [m] (> 0)
  double integral_gain = 0.2;          ///< ILOS gain sigma [-] (> 0; 0 < sigma is required)
};

/// @brief Line-of-sight guidance through a list of waypoints, as a guidance policy of
/// AutopilotLoop (it writes the heading and depth set-points each sample).
///
/// The legs are p_0 -> p_1 -> ... with p_0 the start (the first measured position, or the one
/// given to start()) and p_1.. the waypoints. On the leg from p_k to p_{k+1} with path angle
/// pi_p = atan2(y_{k+1} - y_k, x_{k+1} - x_k):
/// @f[ s = (x - x_k)\cos\pi_p + (y - y_k)\sin\pi_p, \qquad
///     e = -(x - x_k)\sin\pi_p + (y - y_k)\cos\pi_p @f]
/// (along-track and cross-track errors [m], e > 0 to the right of the leg), and the heading
/// set-point
/// @f[ \psi_d = \pi_p - \arctan\frac{e + \sigma e_i}{\Delta}, \qquad
///     \dot e_i = \frac{\Delta\, e}{\Delta^2 + (e + \sigma e_i)^2} @f]
/// with e_i = 0 for plain LOS. Plain LOS steers the heading at the lookahead point: in a
/// current with a cross component the robot drifts and settles with a steady cross-track error
/// (the crab angle must come from e). ILOS (Børhaug, Pavlov and Pettersen, 2008) integrates
/// it away: e_i converges to what supplies the crab angle, and e -> 0. e_i is integrated
/// with the sample period and reset at every waypoint switch.
///
/// The active waypoint switches when the measured horizontal distance to it is below the
/// acceptance radius; the depth set-point is the active waypoint's z. After the last
/// waypoint the guidance holds its heading and depth (finished() is true).
/// Allocates only in the constructor.
class LineOfSight {
 public:
  /// @throws invalid_parameter naming "waypoints" (empty, or non-finite), "lookahead",
  /// "acceptance" or "integral_gain"
  LineOfSight(std::vector<Waypoint> waypoints, const GuidanceSettings& settings = {})
      : wp_(std::move(waypoints)), s_(settings) {
    if (wp_.empty()) throw invalid_parameter("waypoints", "needs at least one waypoint");
    for (const Waypoint& w : wp_) {
      detail::require_finite(w.x, "waypoints");
      detail::require_finite(w.y, "waypoints");
      detail::require_finite(w.z, "waypoints");
    }
    detail::require_positive(settings.lookahead, "lookahead");
    detail::require_positive(settings.acceptance, "acceptance");
    if (settings.law == GuidanceLaw::ilos)
      detail::require_positive(settings.integral_gain, "integral_gain");
  }

  /// @brief Restarts at waypoint 0 from a start position (x, y) [m].
  void start(double x, double y) {
    x0_ = x;
    y0_ = y;
    active_ = 0;
    ei_ = 0.0;
    started_ = true;
    finished_ = false;
    set_leg();
  }

  /// @brief One sample: switches waypoints and writes the heading and depth set-points.
  void operator()(const Measurement& m, Setpoint& sp, double dt) {
    const double x = m.eta(0), y = m.eta(1);
    if (!started_) start(x, y);
    while (!finished_ && std::hypot(wp_[active_].x - x, wp_[active_].y - y) < s_.acceptance) {
      if (active_ + 1 >= wp_.size()) {
        finished_ = true;
      } else {
        x0_ = wp_[active_].x;
        y0_ = wp_[active_].y;
        ++active_;
        ei_ = 0.0;
        set_leg();
      }
    }
    const double dx = x - x0_, dy = y - y0_;
    along_ = dx * c_ + dy * s_p_;
    cross_ = -dx * s_p_ + dy * c_;
    const double D = s_.lookahead;
    if (s_.law == GuidanceLaw::ilos && !finished_) {
      const double ee = cross_ + s_.integral_gain * ei_;
      ei_ += dt * D * cross_ / (D * D + ee * ee);
    }
    const double ee = cross_ + (s_.law == GuidanceLaw::ilos ? s_.integral_gain * ei_ : 0.0);
    heading_ = ssa(path_angle_ - std::atan(ee / D));
    sp.heading = heading_;
    sp.depth = wp_[active_].z;
  }

  /// @brief Index of the active (target) waypoint.
  [[nodiscard]] std::size_t active() const { return active_; }
  /// @brief True once the last waypoint was reached.
  [[nodiscard]] bool finished() const { return finished_; }
  /// @brief Cross-track error e of the last sample [m] (right of the leg positive).
  [[nodiscard]] double cross_track() const { return cross_; }
  /// @brief Along-track distance s from the leg's start of the last sample [m].
  [[nodiscard]] double along_track() const { return along_; }
  /// @brief Path angle pi_p of the active leg [rad].
  [[nodiscard]] double path_angle() const { return path_angle_; }
  /// @brief The ILOS integral state e_i [m].
  [[nodiscard]] double integral() const { return ei_; }
  /// @brief The heading set-point of the last sample [rad].
  [[nodiscard]] double heading() const { return heading_; }
  /// @brief The waypoints.
  [[nodiscard]] const std::vector<Waypoint>& waypoints() const { return wp_; }
  /// @brief The settings.
  [[nodiscard]] const GuidanceSettings& settings() const { return s_; }

 private:
  void set_leg() {
    path_angle_ = std::atan2(wp_[active_].y - y0_, wp_[active_].x - x0_);
    c_ = std::cos(path_angle_);
    s_p_ = std::sin(path_angle_);
  }

  std::vector<Waypoint> wp_;
  GuidanceSettings s_;
  std::size_t active_ = 0;
  double x0_ = 0, y0_ = 0, path_angle_ = 0, c_ = 1, s_p_ = 0;
  double along_ = 0, cross_ = 0, ei_ = 0, heading_ = 0;
  bool started_ = false, finished_ = false;
};

}  // namespace lumbricus::control
