#pragma once
/// @file
/// @brief Internals of the belt-arc geometry: the function g(theta) = 1 - sin(theta)/theta,
/// its derivative, their series near theta = 0, and the series inverse of g.

#include <cmath>

namespace lumbricus::detail {

// Below this half-angle g and g' are summed as series: the closed forms cancel there.
// At theta = 0.25 the first omitted terms are 1e-15 (relative) and below.
inline constexpr double belt_series_threshold = 0.25;

/// g(theta) = 1 - sin(theta)/theta = (s - c)/s, accurate for every theta in [0, pi].
template <class Scalar>
[[nodiscard]] Scalar belt_stroke_ratio(Scalar theta) {
  using std::sin;
  if (theta < Scalar(belt_series_threshold)) {
    const Scalar u = theta * theta;
    return u * (Scalar(1) / Scalar(6) -
                u * (Scalar(1) / Scalar(120) -
                     u * (Scalar(1) / Scalar(5040) -
                          u * (Scalar(1) / Scalar(362880) - u / Scalar(39916800)))));
  }
  return Scalar(1) - sin(theta) / theta;
}

/// g'(theta) = (sin(theta) - theta cos(theta)) / theta^2.
template <class Scalar>
[[nodiscard]] Scalar belt_stroke_ratio_derivative(Scalar theta) {
  using std::cos;
  using std::sin;
  if (theta < Scalar(belt_series_threshold)) {
    const Scalar u = theta * theta;
    return theta * (Scalar(1) / Scalar(3) -
                    u * (Scalar(1) / Scalar(30) -
                         u * (Scalar(1) / Scalar(840) -
                              u * (Scalar(1) / Scalar(45360) - u / Scalar(3991680)))));
  }
  return (sin(theta) - theta * cos(theta)) / (theta * theta);
}

/// Series inverse of g near 0: theta^2 = 6 e + (9/5) e^2 + (144/175) e^3 + O(e^4).
template <class Scalar>
[[nodiscard]] Scalar belt_half_angle_series(Scalar e) {
  using std::sqrt;
  return sqrt(e * (Scalar(6) + e * (Scalar(9) / Scalar(5) + e * (Scalar(144) / Scalar(175)))));
}

}  // namespace lumbricus::detail
