#pragma once
/// @file
/// @brief The paper's Fig. 10 scenario with its numbers: gait (1, 1, 1) with the fitted stroke
/// efficiency crawling out of the 1.8 m pipe, expanding, then swimming forward with
/// F_L = F_R = 0.3 N (the forward test of Fig. 12c). Namespace
/// `lumbricus::presets::fang2021_transition` (also `lumbricus::fang2021_transition`, its 0.1 name);
/// the Fig. 10 summary the example and the showcase print is examples/support/paper_transition.hpp.
///
/// Where every number comes from:
/// - crawl: gait (1, 1, 1), N = 6, dl = 27.73 mm, dt = 1 s, eta = 0.3859 (`fang2021_gait`;
///   sections 3.3 and 4.4, Fig. 6);
/// - pipe: 1.8 m long, 129 mm inner diameter (section 3.3); body length 1.34 m (section 2.3);
/// - station of the propeller module: 0.67 m behind the head. Assumption: "the intermediate
///   part is the horizontal swimming module part" (section 2.1), i.e. mid-length, with the
///   swimming modules and the segments alternating along the body;
/// - body-frame origin: 0.67 m behind the head, the centre of the swimming model's spheroid
///   (`presets::fang2021`, a = 0.67 m); with the station there too, the module's x is the
///   body's x;
/// - start: tail at the pipe entrance (x = 0), head at x = 1.34 m, mouth at x = 1.8 m.
///   Assumption: the robot starts wholly inside the pipe (moments A-C of Fig. 10 are in it);
/// - expansion time T_e = 1 s. Assumption: the paper gives none; one servo state change, like
///   the crawl's dt ("per second to change the state");
/// - swimming thrust F_L = F_R = 0.3 N: the forward test of Fig. 12c (0.6 N, 0.374 m/s).
///
/// With these numbers the module has 1.13 m to crawl: about 158 s at 7.133 mm/s.

#include <lumbricus/core/types.hpp>
#include <lumbricus/models/swimming_model.hpp>
#include <lumbricus/multimode/transition.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>
#include <lumbricus/presets/fang2021/vehicle.hpp>

namespace lumbricus::presets::fang2021_transition {

/// @brief Length of the experiment's pipe [m] (section 3.3).
inline constexpr double pipe_length = 1.8;
/// @brief Length of the robot [m] (section 2.3).
inline constexpr double body_length = presets::Fang2021Data::length;
/// @brief Station of the horizontal propeller module behind the head [m]: mid-length
/// (assumption, see the file's table).
inline constexpr double station = 0.67;
/// @brief Body-frame origin of the swimming model behind the head [m]: the spheroid's centre.
inline constexpr double origin = 0.67;
/// @brief Global x of the head at t = 0 [m]: tail at the pipe entrance x = 0.
inline constexpr double head_start = body_length;
/// @brief Global x of the pipe mouth [m].
inline constexpr double pipe_mouth = pipe_length;
/// @brief Expansion time of the left/right propellers [s] (assumption: one servo state change).
inline constexpr double expansion_time = 1.0;
/// @brief Thrust of each horizontal propeller in the forward swim [N] (Fig. 12c: 0.6 N total).
inline constexpr double forward_thrust = presets::Fang2021Data::forward_force / 2;
/// @brief Default time swum after the expansion [s] (to moment E; several time constants of
/// the surge dynamics, about 3.5 s).
inline constexpr double swim_duration = 10.0;
/// @brief Default sample interval and swimming step [s].
inline constexpr double sample_interval = 0.01;

/// @brief The scenario's setup (stations, pipe, phase durations).
/// @param swim time swum after the expansion [s] @param h sample interval [s]
template <class Scalar = double>
[[nodiscard]] TransitionSetup<Scalar> setup(Scalar swim = Scalar(swim_duration),
                                            Scalar h = Scalar(sample_interval)) {
  TransitionSetup<Scalar> s;
  s.body_length = Scalar(body_length);
  s.station = Scalar(station);
  s.origin = Scalar(origin);
  s.head_start = Scalar(head_start);
  s.pipe_mouth = Scalar(pipe_mouth);
  s.expansion_time = Scalar(expansion_time);
  s.swim_duration = swim;
  s.sample_interval = h;
  return s;
}

/// @brief The forward-swim forces (F_L, F_R, F_F, F_B) = (0.3, 0.3, 0, 0) [N].
template <class Scalar = double>
[[nodiscard]] Vector4<Scalar> forward_forces() {
  return Vector4<Scalar>(Scalar(forward_thrust), Scalar(forward_thrust), Scalar(0), Scalar(0));
}

/// @brief The Fig. 10 transition: the experiment's crawler (gait (1, 1, 1) in the 129 mm pipe,
/// fitted efficiency), the paper's robot and propellers, swimming with `Model`.
/// @param swim time swum after the expansion [s] @param h sample interval [s]
template <class Model = SurgeYaw<double>>
[[nodiscard]] Transition<Model> transition(
    typename Model::scalar_type swim = typename Model::scalar_type(swim_duration),
    typename Model::scalar_type h = typename Model::scalar_type(sample_interval)) {
  using Scalar = typename Model::scalar_type;
  return Transition<Model>(fang2021_gait::experiment_crawler<Scalar>(), setup<Scalar>(swim, h),
                           presets::fang2021<Scalar>(), presets::fang2021_propellers<Scalar>());
}

}  // namespace lumbricus::presets::fang2021_transition

namespace lumbricus {
/// @brief The 0.1 name of presets::fang2021_transition.
namespace fang2021_transition = presets::fang2021_transition;
}  // namespace lumbricus
