#pragma once
/// @file
/// @brief Eq. (11) of the paper: the period and the ideal average speed of a peristaltic gait.

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/gait.hpp>

namespace lumbricus {

/// @brief Period of the retrograde wave, the time it takes to travel the whole body:
/// @f[ T = \frac{N}{n_R}\,\Delta t @f]
/// (6 s for N = 6, nR = 1, dt = 1 s). When nR does not divide N the schedule itself repeats
/// after `GaitSchedule::actuations_per_cycle()` actuations, a whole number of periods.
/// @param gait the gait
/// @param dt duration of one actuation [s], > 0
/// @return T [s]
/// @throws invalid_parameter naming "dt"
/// @note Denominator of Eq. (11) of the paper.
template <class Scalar = double>
[[nodiscard]] Scalar gait_period(const GaitParameters& gait, Scalar dt) {
  detail::require_positive(dt, "dt");
  return static_cast<Scalar>(gait.segments()) / static_cast<Scalar>(gait.relaxing_segments()) * dt;
}

/// @brief Ideal (no-slip) progress of the body in one actuation,
/// @f[ \Delta X = \frac{n_R\,[N - k(n_A + n_R)]}{N}\,\Delta l = \bar V\,\Delta t . @f]
/// With no slip the mean of the segment midpoints advances exactly this much in every
/// actuation (not only on average over a period).
/// @param gait the gait
/// @param dl the stroke: how much one segment shortens (or lengthens) per actuation [m], > 0
/// @return the displacement per actuation [m] (0 for the standing gait N = k (nA + nR))
/// @throws invalid_parameter naming "dl"
/// @note Eq. (11) of the paper, times dt.
template <class Scalar = double>
[[nodiscard]] Scalar displacement_per_actuation(const GaitParameters& gait, Scalar dl) {
  detail::require_positive(dl, "dl");
  return static_cast<Scalar>(gait.relaxing_segments()) * static_cast<Scalar>(gait.free_segments()) /
         static_cast<Scalar>(gait.segments()) * dl;
}

/// @brief Ideal average speed of the gait,
/// @f[ \bar V = \frac{N - k(n_A + n_R)}{N / n_R}\,\frac{\Delta l}{\Delta t} @f]
/// (1.849 cm/s for N = 6, (k, nA, nR) = (1, 1, 1), dl = 2.773 cm, dt = 1 s).
/// @param gait the gait
/// @param dl the stroke: how much one segment shortens (or lengthens) per actuation [m], > 0
/// @param dt duration of one actuation [s], > 0
/// @return the average speed [m/s], forward positive
/// @throws invalid_parameter naming "dl" or "dt"
/// @note Eq. (11) of the paper (the paper's coefficient mu cancels).
template <class Scalar = double>
[[nodiscard]] Scalar ideal_average_speed(const GaitParameters& gait, Scalar dl, Scalar dt) {
  detail::require_positive(dt, "dt");
  return displacement_per_actuation(gait, dl) / dt;
}

}  // namespace lumbricus
