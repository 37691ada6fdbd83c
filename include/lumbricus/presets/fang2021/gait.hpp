#pragma once
/// @file
/// @brief The paper's in-pipe numbers (Fang, He, Xu: sections 3.3 and 4.4, Table 1, Fig. 6 and
/// Fig. 14) and the library's predictions for them, for the examples and the showcase.
///
/// SI units throughout (the paper prints cm and cm/s). Only the crawling numbers live here; the
/// swimming preset is `presets/fang2021/vehicle.hpp`. Namespace `lumbricus::presets::fang2021_gait`
/// (also reachable as `lumbricus::fang2021_gait`, its 0.1 name).

#include <lumbricus/gait/gait.hpp>
#include <lumbricus/gait/kinematics.hpp>
#include <lumbricus/gait/pipe_crawler.hpp>
#include <lumbricus/gait/segment_geometry.hpp>
#include <lumbricus/gait/speed.hpp>

#include <array>

namespace lumbricus::presets::fang2021_gait {

/// @brief N, the robot's segments (six servo-driven segments).
inline constexpr int segments = 6;
/// @brief The stroke dl: how much one segment shortens per actuation [m] (2.773 cm, Eq. (11)
/// data).
inline constexpr double stroke = 0.02773;
/// @brief dt, duration of one actuation [s] ("per second to change the state").
inline constexpr double actuation_time = 1.0;
/// @brief Servo actuation angle of the experiment [rad] (145 deg).
inline constexpr double servo_angle = 145.0 * 3.14159265358979323846 / 180.0;
/// @brief Cord drum radius r_drum = dl / angle [m] (about 10.96 mm): a reconstruction that makes
/// 145 deg pull exactly 27.73 mm.
inline constexpr double drum_radius = stroke / servo_angle;
/// @brief Inner diameter of the experiment's pipe [m] (129 mm; the pipe is 1.8 m long).
inline constexpr double pipe_inner_diameter = 0.129;
/// @brief Outer diameter of the relaxed body [m] (105 mm).
inline constexpr double relaxed_body_diameter = 0.105;
/// @brief Length of each spring-steel belt [m] (80 mm; docs/theory.md section 7).
inline constexpr double belt_length = 0.080;
/// @brief Measured displacement of gait (1, 1, 1) in 10 periods [m] (Fig. 6(a): 0.428 m).
inline constexpr double measured_displacement = 0.428;
/// @brief Duration of that measurement [s] (10 periods of 6 s, from 7 s to 67 s).
inline constexpr double measured_duration = 60.0;
/// @brief Measured speed of gait (1, 1, 1) as the paper prints it [m/s] (7.13 mm/s).
inline constexpr double measured_speed = 0.00713;

/// @brief The experiment's gait (k, nA, nR) = (1, 1, 1) on six segments.
using ExperimentGait = Gait<segments, 1, 1, 1>;

/// @brief Stroke efficiency fitted to the experiment, eta = X_measured / (V_ideal * 60 s)
/// = 0.428 / (0.0184867 * 60) = 0.385864: with it gait (1, 1, 1) crawls exactly 0.428 m in
/// 60 s, i.e. 7.133 mm/s (the paper's rounded 7.13 / 18.49 gives 0.3856).
inline constexpr double stroke_efficiency =
    measured_displacement /
    (measured_duration * (segments - 2.0) / segments * stroke / actuation_time);

/// @brief The six gaits of Table 1, as (N, k, nA, nR) with N = 6.
inline constexpr std::array<GaitParameters, 6> table1_gaits{
    GaitParameters(segments, 1, 1, 1), GaitParameters(segments, 1, 2, 1),
    GaitParameters(segments, 1, 3, 1), GaitParameters(segments, 1, 4, 1),
    GaitParameters(segments, 1, 1, 2), GaitParameters(segments, 1, 2, 2)};

/// @brief The average speeds of the Table 1 gaits as the paper prints them in Fig. 14 [m/s]
/// (1.849, 1.386, 0.924, 0.462, 2.773, 1.849 cm/s).
inline constexpr std::array<double, 6> table1_paper_speeds{0.01849, 0.01386, 0.00924,
                                                           0.00462, 0.02773, 0.01849};

/// @brief The library's Eq. (11) average speeds of the Table 1 gaits [m/s].
/// @note Eq. (11) of the paper.
template <class Scalar = double>
[[nodiscard]] std::array<Scalar, 6> table1_speeds() {
  std::array<Scalar, 6> speeds{};
  for (std::size_t i = 0; i < speeds.size(); ++i)
    speeds[i] = ideal_average_speed(table1_gaits[i], Scalar(stroke), Scalar(actuation_time));
  return speeds;
}

/// @brief The fitted stroke efficiency (`stroke_efficiency`) as Scalar.
template <class Scalar = double>
[[nodiscard]] Scalar fitted_stroke_efficiency() {
  return Scalar(stroke_efficiency);
}

/// @brief The experiment's segment geometry: 80 mm belts, 105 mm relaxed, 10.96 mm drum.
template <class Scalar = double>
[[nodiscard]] SegmentGeometry<Scalar> segment_geometry() {
  return SegmentGeometry<Scalar>(Scalar(belt_length), Scalar(relaxed_body_diameter),
                                 Scalar(drum_radius));
}

/// @brief The experiment: gait (1, 1, 1) in the 129 mm pipe with the fitted efficiency.
template <class Scalar = double, class Profile = CosineRamp>
[[nodiscard]] PipeCrawler<Scalar, Profile> experiment_crawler() {
  return PipeCrawler<Scalar, Profile>(ExperimentGait{}, segment_geometry<Scalar>(), Scalar(stroke),
                                      Scalar(actuation_time), Scalar(pipe_inner_diameter),
                                      Scalar(stroke_efficiency));
}

/// @brief The library's displacement of the body (mean of the segment midpoints) after the
/// experiment's 10 periods (60 s) [m]; 0.428 m by the fit.
template <class Scalar = double>
[[nodiscard]] Scalar displacement_in_10_periods() {
  return experiment_crawler<Scalar>().sample(Scalar(measured_duration)).mean;
}

}  // namespace lumbricus::presets::fang2021_gait

namespace lumbricus {
/// @brief The 0.1 name of presets::fang2021_gait.
namespace fang2021_gait = presets::fang2021_gait;
}  // namespace lumbricus
