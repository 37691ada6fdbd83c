#pragma once
// The Fig. 10 summary that fig10_transition, the showcase and the tests print and check: runs
// the paper's scenario (lumbricus/presets/fang2021/transition.hpp) and picks its numbers. A
// figure runner, so it lives with the examples, not in the library.
#include <lumbricus/models/swimming_model.hpp>
#include <lumbricus/multimode/transition.hpp>
#include <lumbricus/presets/fang2021/transition.hpp>

namespace paper {
namespace f10 = lumbricus::presets::fang2021_transition;

/// @brief The numbers of the Fig. 10 scenario, for the example's and the showcase's table.
struct Fig10Summary {
  double exit_time;      ///< t_exit: the propeller module passes the mouth [s] (end of C)
  double expanded_time;  ///< t_exit + T_e: propellers expanded (moment D) [s]
  double end_time;       ///< end of the swim (moment E) [s]
  double exit_x;         ///< body origin's global x at the exit [m]
  double crawl_speed;    ///< average crawl speed eta V [m/s] (paper: 7.13 mm/s)
  double switch_speed;   ///< surge speed when swimming starts (the crawl's) [m/s]
  double swim_seconds;   ///< time swum [s]
  double speed_after;    ///< surge speed after swim_seconds [m/s]
  double distance_swum;  ///< distance along x swum in swim_seconds [m]
  double end_x;          ///< body origin's global x at the end [m]
  double steady_speed;   ///< the paper's ODE45 steady speed at 0.6 N [m/s] (0.374)
};

/// @brief Runs the Fig. 10 scenario (rk4 at the sample interval) and summarises it.
/// @param swim_seconds time swum after the expansion [s], >= 0
/// @param h sample interval and swimming step [s], > 0
/// @tparam Model the swimming model (SurgeYaw, the paper's Eq. 4, by default)
template <class Model = lumbricus::SurgeYaw<double>>
[[nodiscard]] Fig10Summary fig10_summary(double swim_seconds = f10::swim_duration,
                                         double h = f10::sample_interval) {
  using Scalar = typename Model::scalar_type;
  const lumbricus::Transition<Model> mission =
      f10::transition<Model>(Scalar(swim_seconds), Scalar(h));
  const auto trajectory = mission.run(f10::forward_forces<Scalar>());
  const auto& exit = trajectory.at_exit();
  const auto& expanded = trajectory.at_expanded();
  const auto& end = trajectory.samples.back();
  return Fig10Summary{static_cast<double>(trajectory.exit_time),
                      static_cast<double>(trajectory.expanded_time),
                      static_cast<double>(end.t),
                      static_cast<double>(exit.position(0)),
                      static_cast<double>(mission.crawl().average_speed()),
                      static_cast<double>(expanded.u),
                      swim_seconds,
                      static_cast<double>(end.u),
                      static_cast<double>(end.position(0) - expanded.position(0)),
                      static_cast<double>(end.position(0)),
                      lumbricus::presets::Fang2021Data::forward_speed};
}

}  // namespace paper
