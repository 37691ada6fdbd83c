#pragma once
/// @file
/// @brief Segment geometry (a reconstruction, docs/theory.md section 7): servo angle -> cord pull
/// -> the stroke dl (how much the segment shortens) -> radial bulge of the spring-steel belts.
///
/// Each belt of length s (80 mm) is modelled as an inextensible circular arc over the segment's
/// chord c (the axial distance between the segment's two plates). With theta the arc's half
/// angle (radius R = s / (2 theta)):
/// @f[ \frac{\sin\theta}{\theta} = \frac{c}{s}, \qquad
///     h = R (1 - \cos\theta) = \frac{s\,(1 - \cos\theta)}{2\theta} . @f]
/// The paper gives neither the plates' radius nor the belts' rest shape. Choice made here: a
/// spring-steel belt is straight when unloaded, so the **relaxed (elongated) segment has a flat
/// belt, c = s = 80 mm, h = 0**, and the relaxed body diameter (105 mm) is the diameter the flat
/// belts lie on. Pulling the cord by dl shortens the chord to c = s - dl and the segment's
/// outer diameter becomes D = D_relaxed + 2 h(s - dl). For the paper's stroke
/// (145 deg -> dl = 27.73 mm, theta = 1.529 rad, just short of a half circle) this is
/// 155.1 mm, enough to press on the 129 mm pipe.
///
/// Note that h is not monotonic in dl: it peaks at h = 0.3623 s where theta = tan(theta / 2),
/// theta = 2.3311 rad (dl = 0.689 s), and falls back to s / pi as the belt folds into a circle.

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/detail/belt_arc.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace lumbricus {

/// @brief Half angle theta of the belt arc for a stroke ratio e = dl / s = (s - c) / s, the root
/// in [0, pi) of 1 - sin(theta)/theta = e.
///
/// Safeguarded Newton iteration (bracket [0, pi], bisection when a step leaves it) from the
/// series guess theta^2 = 6 e + 9/5 e^2 + 144/175 e^3; the residual is summed as a series for
/// theta < 0.25, so the result keeps full relative precision down to e -> 0 (e = 0 gives 0).
/// @param stroke_ratio e = dl / s, in [0, 1) (1 would fold the belt into a circle)
/// @return theta [rad]
/// @throws invalid_parameter naming "stroke_ratio"
template <class Scalar = double>
[[nodiscard]] Scalar belt_half_angle(Scalar stroke_ratio) {
  using std::abs;
  const Scalar e = stroke_ratio;
  detail::require_non_negative(e, "stroke_ratio");
  if (!(e < Scalar(1)))
    throw invalid_parameter("stroke_ratio", "must be below 1: the chord must stay positive (got " +
                                                detail::to_string_value(e) + ")");
  if (e == Scalar(0)) return Scalar(0);
  const Scalar pi(3.14159265358979323846);
  Scalar lo(0);
  Scalar hi = pi;
  Scalar theta = detail::belt_half_angle_series(e);
  if (!(theta < hi)) theta = Scalar(0.5) * (lo + hi);
  const Scalar tolerance = Scalar(4) * std::numeric_limits<Scalar>::epsilon();
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Scalar residual = detail::belt_stroke_ratio(theta) - e;
    if (residual == Scalar(0)) return theta;
    if (residual > Scalar(0))
      hi = theta;
    else
      lo = theta;
    const Scalar step = residual / detail::belt_stroke_ratio_derivative(theta);
    const Scalar next = theta - step;
    if (abs(step) <= tolerance * theta) return (next >= lo && next <= hi) ? next : theta;
    theta = (next > lo && next < hi) ? next : Scalar(0.5) * (lo + hi);
  }
  return theta;
}

/// @brief Radial bulge of a belt of length s for the stroke dl (chord s - dl), computed from
/// the stroke directly so that a tiny dl keeps full precision.
/// @param belt_length s [m], > 0
/// @param dl the stroke [m], in [0, s)
/// @return h [m]
/// @throws invalid_parameter naming "belt_length" or "dl"
template <class Scalar = double>
[[nodiscard]] Scalar belt_bulge_from_stroke(Scalar belt_length, Scalar dl) {
  detail::require_positive(belt_length, "belt_length");
  detail::require_non_negative(dl, "dl");
  if (!(dl < belt_length))
    throw invalid_parameter("dl", "must be below the belt length " +
                                      detail::to_string_value(belt_length) + " m (got " +
                                      detail::to_string_value(dl) + ")");
  using std::sin;
  const Scalar theta = belt_half_angle(dl / belt_length);
  if (theta == Scalar(0)) return Scalar(0);
  const Scalar half = sin(Scalar(0.5) * theta);
  return belt_length * half * half / theta;
}

/// @brief Deprecated name of belt_bulge_from_stroke() (the stroke dl was called "shortening").
template <class Scalar = double>
[[deprecated("use belt_bulge_from_stroke(belt_length, dl)")]] [[nodiscard]] Scalar
belt_bulge_from_shortening(Scalar belt_length, Scalar dl) {
  return belt_bulge_from_stroke(belt_length, dl);
}

/// @brief Radial bulge h of an inextensible belt of length s over a chord c,
/// @f[ h = \frac{s(1-\cos\theta)}{2\theta} = \frac{s \sin^2(\theta/2)}{\theta},
///     \quad \frac{\sin\theta}{\theta} = \frac{c}{s} @f]
/// (flat belt c = s gives h = 0).
/// @param belt_length s [m], > 0
/// @param chord c [m], in (0, s]
/// @return h [m]
/// @throws invalid_parameter naming "belt_length" or "chord" (c > s would stretch the belt)
template <class Scalar = double>
[[nodiscard]] Scalar belt_bulge(Scalar belt_length, Scalar chord) {
  detail::require_positive(belt_length, "belt_length");
  detail::require_positive(chord, "chord");
  if (!(chord <= belt_length))
    throw invalid_parameter(
        "chord", "must not exceed the belt length " + detail::to_string_value(belt_length) +
                     " m: the belt is inextensible (got " + detail::to_string_value(chord) + ")");
  return belt_bulge_from_stroke(belt_length, belt_length - chord);
}

/// @brief Cord pulled in by the servo drum, which is the stroke dl = r_drum * angle (145 deg on
/// the paper's 10.96 mm drum gives 27.73 mm).
/// @param drum_radius r_drum [m], > 0
/// @param servo_angle actuation angle [rad], >= 0
/// @return dl [m]
/// @throws invalid_parameter naming "drum_radius" or "servo_angle"
template <class Scalar = double>
[[nodiscard]] Scalar cord_pull(Scalar drum_radius, Scalar servo_angle) {
  detail::require_positive(drum_radius, "drum_radius");
  detail::require_non_negative(servo_angle, "servo_angle");
  return drum_radius * servo_angle;
}

/// @brief Geometry of one body segment: belt length, relaxed diameter and servo drum.
/// Immutable. Class invariant: all three are finite and positive.
template <class Scalar = double>
class SegmentGeometry {
 public:
  /// @param belt_length s, length of each spring-steel belt [m] (paper: 0.080)
  /// @param relaxed_diameter outer diameter of the relaxed (elongated) segment [m] (0.105)
  /// @param drum_radius radius of the servo's cord drum [m] (0.02773 m / 145 deg = 0.01096)
  /// @throws invalid_parameter naming the parameter
  SegmentGeometry(Scalar belt_length, Scalar relaxed_diameter, Scalar drum_radius)
      : belt_length_(belt_length), relaxed_diameter_(relaxed_diameter), drum_radius_(drum_radius) {
    detail::require_positive(belt_length, "belt_length");
    detail::require_positive(relaxed_diameter, "relaxed_diameter");
    detail::require_positive(drum_radius, "drum_radius");
  }

  /// @brief Belt length s [m].
  [[nodiscard]] Scalar belt_length() const noexcept { return belt_length_; }
  /// @brief Outer diameter of the relaxed segment [m].
  [[nodiscard]] Scalar relaxed_diameter() const noexcept { return relaxed_diameter_; }
  /// @brief Radius of the cord drum [m].
  [[nodiscard]] Scalar drum_radius() const noexcept { return drum_radius_; }
  /// @brief Chord of the relaxed segment [m]: the belt length (flat belt, the documented
  /// reconstruction choice).
  [[nodiscard]] Scalar relaxed_chord() const noexcept { return belt_length_; }

  /// @brief The stroke dl for a servo angle [rad] -> [m], dl = r_drum * angle.
  /// @throws invalid_parameter naming "servo_angle"
  [[nodiscard]] Scalar stroke(Scalar servo_angle) const {
    return cord_pull(drum_radius_, servo_angle);
  }
  /// @brief Deprecated name of stroke().
  [[deprecated(
      "SegmentGeometry::shortening(servo_angle) is now stroke(servo_angle)")]] [[nodiscard]] Scalar
  shortening(Scalar servo_angle) const {
    return stroke(servo_angle);
  }
  /// @brief Chord of a segment contracted by the stroke dl [m], c = s - dl.
  /// @throws invalid_parameter naming "dl" unless 0 <= dl < s
  [[nodiscard]] Scalar chord(Scalar dl) const {
    check_stroke(dl);
    return belt_length_ - dl;
  }
  /// @brief Radial bulge h(s - dl) - h(s) = h(s - dl) of a segment contracted by the stroke dl
  /// [m]. @throws invalid_parameter naming "dl" unless 0 <= dl < s
  [[nodiscard]] Scalar bulge(Scalar dl) const {
    check_stroke(dl);
    return belt_bulge_from_stroke(belt_length_, dl);
  }
  /// @brief Outer diameter of a segment contracted by the stroke dl [m], D_relaxed + 2 h.
  /// @throws invalid_parameter naming "dl" unless 0 <= dl < s
  [[nodiscard]] Scalar diameter(Scalar dl) const {
    return relaxed_diameter_ + Scalar(2) * bulge(dl);
  }

 private:
  void check_stroke(Scalar dl) const {
    detail::require_non_negative(dl, "dl");
    if (!(dl < belt_length_))
      throw invalid_parameter("dl", "must be below the belt length " +
                                        detail::to_string_value(belt_length_) + " m (got " +
                                        detail::to_string_value(dl) + ")");
  }

  Scalar belt_length_;
  Scalar relaxed_diameter_;
  Scalar drum_radius_;
};

}  // namespace lumbricus
