#pragma once
/// @file
/// @brief The wall-contact check: whether a contracted segment reaches the wall of a pipe, i.e.
/// whether the gait anchors there (docs/theory.md section 7; the names: docs/crawling.md).
///
/// Rule: every contracted segment bulges by the same h(s - dl) (dl: the stroke); the anchoring
/// segments hold the wall only if the contracted outer diameter D_relaxed + 2 h reaches the
/// pipe's inner diameter. An arc that would bulge past the wall is stopped by it, and the excess
/// (the radial interference) is what presses the belt on the wall. When the diameter falls short
/// nothing holds: the gait makes no progress (`PipeCrawler` then reports `anchors() == false`
/// and an average speed of 0).

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/segment_geometry.hpp>

namespace lumbricus {

/// @brief Result of the wall-contact check of a contracted segment in a pipe.
template <class Scalar>
struct WallContact {
  bool anchors;                ///< whether a contracted segment reaches the wall (the gait anchors)
  Scalar contracted_diameter;  ///< free outer diameter of a contracted segment [m]
  Scalar pipe_diameter;        ///< inner diameter of the pipe [m]
  /// @brief Radial interference (D_contracted - D_pipe) / 2 [m]: > 0 pressed on the wall,
  /// < 0 the gap that is left.
  [[nodiscard]] Scalar radial_interference() const noexcept {
    return Scalar(0.5) * (contracted_diameter - pipe_diameter);
  }
};

/// @brief Checks whether a segment of `geometry` contracted by the stroke dl reaches the wall
/// of a pipe (whether the gait anchors in it).
/// @param geometry the segment
/// @param dl the stroke [m], in [0, s)
/// @param pipe_diameter inner diameter of the pipe [m], at least the relaxed body diameter
/// @throws invalid_parameter naming "dl" or "pipe_diameter" (a pipe narrower than the relaxed
///         body does not admit the robot)
template <class Scalar>
[[nodiscard]] WallContact<Scalar> wall_contact(const SegmentGeometry<Scalar>& geometry, Scalar dl,
                                               Scalar pipe_diameter) {
  detail::require_positive(pipe_diameter, "pipe_diameter");
  if (pipe_diameter < geometry.relaxed_diameter())
    throw invalid_parameter("pipe_diameter",
                            "must be at least the relaxed body diameter " +
                                detail::to_string_value(geometry.relaxed_diameter()) +
                                " m, or the robot does not fit (got " +
                                detail::to_string_value(pipe_diameter) + ")");
  const Scalar diameter = geometry.diameter(dl);
  return WallContact<Scalar>{!(diameter < pipe_diameter), diameter, pipe_diameter};
}

/// @brief Deprecated name of WallContact ("anchoring" names the segments that hold the wall).
template <class Scalar>
using Anchoring [[deprecated("Anchoring is now WallContact (wall_contact.hpp)")]] =
    WallContact<Scalar>;

/// @brief Deprecated name of wall_contact().
template <class Scalar>
[[deprecated("use wall_contact(geometry, dl, pipe_diameter)")]] [[nodiscard]] WallContact<Scalar>
anchoring(const SegmentGeometry<Scalar>& geometry, Scalar dl, Scalar pipe_diameter) {
  return wall_contact(geometry, dl, pipe_diameter);
}

}  // namespace lumbricus
