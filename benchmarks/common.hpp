#pragma once
// Shared pieces of the benchmark suite: the models, their busy states, the inputs, counters.
#include <benchmark/benchmark.h>

#include <cstdint>

#include <lumbricus/integration/realtime.hpp>
#include <lumbricus/lumbricus.hpp>

#include "baseline.hpp"

namespace lumbricus_bench {
using namespace lumbricus;

using SixDofQ = SixDof<double, QuaternionAttitude>;

// The step of every fixed-step benchmark and the tick of the real-time loop [s].
inline constexpr double kStep = 1e-3;
// Fixed-step benchmarks restart from the initial state every kRestart steps, so that angles stay
// bounded (sin/cos of large arguments is slower) and every variant runs the same states.
inline constexpr int kRestart = 1000;

inline const Vehicle<double, 4>& vehicle() {
  static const Vehicle<double, 4> v = presets::fang2021();
  return v;
}
inline const Vector4<double>& forces() {
  static const Vector4<double> f(10.0, -5.0, 1.0, 0.5);
  return f;
}

// A state with every velocity and angle of the model non-zero (small pitch).
template <class Model>
typename Model::state_type busy_state() {
  Vector6<double> eta, nu;
  eta << 0.1, -0.2, 0.3, 0.1, 0.2, 0.3;
  nu << 0.5, 0.1, 0.05, 0.1, 0.05, 0.2;
  return Model::make_state(eta, nu);
}

// A cheap feedback controller for the loop: a bias plus a yaw-rate term.
struct Controller {
  template <class State>
  Vector4<double> operator()(double t, const State& x) const {
    const double k = 1e-3 * x(x.size() - 1);
    return Vector4<double>(10.0 - k, -5.0 + k, 1.0 + 1e-6 * t, 0.5);
  }
};

// Counters: steps per second, nanoseconds per step, and the real-time factor (simulated seconds
// per CPU second) of `steps` steps of `dt` seconds each.
inline void set_step_counters(benchmark::State& state, double steps, double dt) {
  using benchmark::Counter;
  state.counters["steps/s"] = Counter(steps, Counter::kIsRate);
  state.counters["ns/step"] = Counter(steps * 1e-9, Counter::kIsRate | Counter::kInvert);
  if (dt > 0.0) state.counters["RTF"] = Counter(steps * dt, Counter::kIsRate);
}

// Fixed rk4 steps of kStep of `model` under the constant `command` from x0 (restarted every
// kRestart steps), one step per benchmark iteration.
/// Counters of a real-time loop benchmark: mean wall time per tick over `ticks` ticks, and the
/// compute-time statistics (p50, p99, max) of the last run's report [ns].
inline void set_tick_counters(benchmark::State& state, std::uint64_t ticks,
                              const RealtimeReport& rep) {
  using benchmark::Counter;
  state.counters["ns/tick"] = Counter(double(ticks) * 1e-9, Counter::kIsRate | Counter::kInvert);
  state.counters["p50_ns"] = rep.compute.p50 * 1e9;
  state.counters["p99_ns"] = rep.compute.p99 * 1e9;
  state.counters["max_ns"] = rep.compute.max * 1e9;
}

template <class Model, class Command>
void rk4_steps(benchmark::State& state, const Model& model, const Command& command,
               const typename Model::state_type& x0) {
  auto sys = make_system(model, command);
  auto x = x0;
  steppers::rk4<Model> rk4;
  rk4.do_step(std::ref(sys), x, 0.0, kStep);  // warm-up
  x = x0;
  int k = 0;
  for (auto _ : state) {
    rk4.do_step(std::ref(sys), x, 0.0, kStep);
    benchmark::DoNotOptimize(x);
    if (++k == kRestart) {
      k = 0;
      x = x0;
    }
  }
  set_step_counters(state, double(state.iterations()), kStep);
}

template <class Model>
constexpr const char* model_name() {
  if constexpr (std::is_same_v<Model, Surge<>>)
    return "Surge";
  else if constexpr (std::is_same_v<Model, Heave<>>)
    return "Heave";
  else if constexpr (std::is_same_v<Model, SurgeYaw<>>)
    return "SurgeYaw";
  else if constexpr (std::is_same_v<Model, Planar<>>)
    return "Planar";
  else if constexpr (std::is_same_v<Model, Vertical<>>)
    return "Vertical";
  else if constexpr (std::is_same_v<Model, SixDof<>>)
    return "SixDofEuler";
  else
    return "SixDofQuaternion";
}

// The circle manoeuvre of the paper (Fig. 12a/b): SurgeYaw from rest, F_L = 10 N, F_R = -5 N,
// 60 s, with a controlled dopri5 at the given tolerances; observed only at the end.
struct CircleResult {
  SurgeYaw<>::state_type state;
  std::size_t steps = 0, rejected = 0;
};
inline CircleResult circle(const SurgeYaw<>& model, double rtol, double atol) {
  const Vector4<double> f(presets::Fang2021Data::circle_F_L, presets::Fang2021Data::circle_F_R, 0.0,
                          0.0);
  auto sys = make_system(model, f);
  auto stepper = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(atol, rtol);
  auto res = simulate(stepper, sys, SurgeYaw<>::make_state(), 0.0, 60.0, 60.0, NullObserver{});
  return {res.state, res.steps, res.rejected};
}
}  // namespace lumbricus_bench
