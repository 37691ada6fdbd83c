#pragma once
/// @file
/// @brief Servo motion profiles: how a segment's length goes from its start to its end value
/// within one actuation. A profile is a policy type with
/// `template <class Scalar> static Scalar value(Scalar tau)`, tau = (t - n dt) / dt in [0, 1],
/// value(0) = 0, value(1) = 1, non-decreasing.
///
/// The paper gives no servo trajectory (its figure 6 is sampled once per actuation); the
/// default `CosineRamp` is the usual model of a position-controlled hobby servo: it starts and
/// stops at rest, so segment lengths and node velocities are continuous across actuations.

#include <cmath>
#include <concepts>

namespace lumbricus {

/// @brief Cosine ramp @f[ s(\tau) = \tfrac12 (1 - \cos \pi \tau) @f]: zero velocity at both
/// ends, peak rate pi/2 per actuation at mid-stroke. The library's default.
struct CosineRamp {
  /// @brief Fraction of the stroke done at normalised time tau in [0, 1] (clamped).
  template <class Scalar>
  [[nodiscard]] static Scalar value(Scalar tau) {
    using std::cos;
    if (!(tau > Scalar(0))) return Scalar(0);
    if (!(tau < Scalar(1))) return Scalar(1);
    return Scalar(0.5) * (Scalar(1) - cos(Scalar(3.14159265358979323846) * tau));
  }
};

/// @brief Cubic smoothstep @f[ s(\tau) = 3\tau^2 - 2\tau^3 @f]: zero velocity at both ends,
/// peak rate 3/2 per actuation at mid-stroke, no transcendental function.
struct Smoothstep {
  /// @brief Fraction of the stroke done at normalised time tau in [0, 1] (clamped).
  template <class Scalar>
  [[nodiscard]] static Scalar value(Scalar tau) {
    if (!(tau > Scalar(0))) return Scalar(0);
    if (!(tau < Scalar(1))) return Scalar(1);
    return tau * tau * (Scalar(3) - Scalar(2) * tau);
  }
};

/// @brief Constant-rate stroke @f[ s(\tau) = \tau @f] (velocity jumps at every actuation).
struct LinearRamp {
  /// @brief Fraction of the stroke done at normalised time tau in [0, 1] (clamped).
  template <class Scalar>
  [[nodiscard]] static Scalar value(Scalar tau) {
    if (!(tau > Scalar(0))) return Scalar(0);
    if (!(tau < Scalar(1))) return Scalar(1);
    return tau;
  }
};

/// @brief A servo profile policy usable with Scalar.
template <class P, class Scalar>
concept ServoProfile = requires(Scalar tau) {
  { P::template value<Scalar>(tau) } -> std::convertible_to<Scalar>;
};

}  // namespace lumbricus
