#pragma once
/// @file
/// @brief A gait crawling in a pipe: the kinematics of `GaitKinematics` gated by the wall-contact
/// check of `wall_contact.hpp`.

#include <lumbricus/gait/gait.hpp>
#include <lumbricus/gait/kinematics.hpp>
#include <lumbricus/gait/segment_geometry.hpp>
#include <lumbricus/gait/servo_profile.hpp>
#include <lumbricus/gait/wall_contact.hpp>

namespace lumbricus {

/// @brief A gait with given segments crawling in a pipe of given inner diameter.
///
/// If the contracted segments reach the wall the crawler moves as `GaitKinematics` with the
/// stroke efficiency; if they do not, `anchors()` is false, `average_speed()` is 0 and the
/// kinematics are `GaitKinematics::unanchored` (the body changes shape in place).
/// @tparam Scalar floating-point type
/// @tparam Profile servo profile policy
template <class Scalar = double, class Profile = CosineRamp>
class PipeCrawler {
 public:
  /// @param gait the gait (`GaitParameters` or any `Gait<N, k, nA, nR>`)
  /// @param geometry the segments
  /// @param dl the stroke: how much a segment shortens per actuation [m], in (0, belt length)
  /// @param dt duration of one actuation [s], > 0
  /// @param pipe_diameter inner diameter of the pipe [m], >= the relaxed body diameter
  /// @param efficiency stroke efficiency in (0, 1] when anchored
  /// @throws invalid_parameter naming "dl", "dt", "pipe_diameter" or "efficiency"
  PipeCrawler(const GaitParameters& gait, const SegmentGeometry<Scalar>& geometry, Scalar dl,
              Scalar dt, Scalar pipe_diameter, Scalar efficiency = Scalar(1))
      : geometry_(geometry),
        contact_(check(geometry, dl, pipe_diameter)),
        kinematics_(contact_.anchors ? GaitKinematics<Scalar, Profile>(gait, dl, dt, efficiency)
                                     : GaitKinematics<Scalar, Profile>::unanchored(gait, dl, dt)) {
    detail::require_efficiency(efficiency, "efficiency");  // also when it goes unused
  }

  /// @brief Whether the gait anchors: the contracted segments reach the pipe wall (otherwise: no
  /// progress).
  [[nodiscard]] bool anchors() const noexcept { return contact_.anchors; }
  /// @brief The wall-contact check (diameters, interference).
  [[nodiscard]] const WallContact<Scalar>& wall_contact() const noexcept { return contact_; }
  /// @brief Deprecated name of wall_contact().
  [[deprecated(
      "PipeCrawler::anchoring() is now wall_contact()")]] [[nodiscard]] const WallContact<Scalar>&
  anchoring() const noexcept {
    return contact_;
  }
  /// @brief The segments.
  [[nodiscard]] const SegmentGeometry<Scalar>& geometry() const noexcept { return geometry_; }
  /// @brief The kinematics (anchoring, or `GaitKinematics::unanchored` when the wall is out of
  /// reach).
  [[nodiscard]] const GaitKinematics<Scalar, Profile>& kinematics() const noexcept {
    return kinematics_;
  }
  /// @brief Average speed [m/s]: eta times Eq. (11) when the gait anchors, 0 otherwise.
  /// @note Eq. (11) of the paper.
  [[nodiscard]] Scalar average_speed() const noexcept { return kinematics_.average_speed(); }
  /// @brief Head, tail and mean displacement at time t >= 0 [s] -> [m].
  [[nodiscard]] CrawlSample<Scalar> sample(Scalar t) const { return kinematics_.sample(t); }

 private:
  static WallContact<Scalar> check(const SegmentGeometry<Scalar>& geometry, Scalar dl,
                                   Scalar pipe_diameter) {
    detail::require_positive(dl, "dl");
    if (!(dl < geometry.belt_length()))
      throw invalid_parameter("dl", "must be below the belt length " +
                                        detail::to_string_value(geometry.belt_length()) +
                                        " m (got " + detail::to_string_value(dl) + ")");
    return lumbricus::wall_contact(geometry, dl, pipe_diameter);
  }

  SegmentGeometry<Scalar> geometry_;
  WallContact<Scalar> contact_;
  GaitKinematics<Scalar, Profile> kinematics_;
};

}  // namespace lumbricus
