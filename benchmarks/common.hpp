#pragma once
// Shared pieces of the benchmark suite: the models, their busy states, the inputs, counters.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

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
// command() is the same law for the hand-written tick: forces f[4] [N] at time t [s] from the
// state's last component `last`.
struct Controller {
  static void command(double t, double last, double* f) {
    const double k = 1e-3 * last;
    f[0] = 10.0 - k;
    f[1] = -5.0 + k;
    f[2] = 1.0 + 1e-6 * t;
    f[3] = 0.5;
  }
  template <class State>
  Vector4<double> operator()(double t, const State& x) const {
    Vector4<double> f;
    command(t, x(x.size() - 1), f.data());
    return f;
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

// The measured loops, one piece of code for the benchmarks (Range = benchmark::State, timed)
// and lumbricus_icount (Range = icount's Counted: a fixed number of iterations bracketed by
// callgrind client requests). Each loop is exactly the `for (auto _ : range)` the measurement
// brackets; set-up and warm-up come before it, and it returns what the chain produced.

// Chained fixed rk4 steps of kStep of `model` under the constant `command` from x0 (restarted
// every kRestart steps), one step per iteration; returns the last state.
template <class Range, class Model, class Command>
typename Model::state_type rk4_loop(Range& range, const Model& model, const Command& command,
                                    const typename Model::state_type& x0) {
  auto sys = make_system(model, command);
  auto x = x0;
  steppers::rk4<Model> rk4;
  rk4.do_step(std::ref(sys), x, 0.0, kStep);  // warm-up
  x = x0;
  int k = 0;
  for (auto _ : range) {
    rk4.do_step(std::ref(sys), x, 0.0, kStep);
    benchmark::DoNotOptimize(x);
    if (++k == kRestart) {
      k = 0;
      x = x0;
    }
  }
  return x;
}

// rk4_loop as a benchmark, with the step counters.
template <class Model, class Command>
void rk4_steps(benchmark::State& state, const Model& model, const Command& command,
               const typename Model::state_type& x0) {
  rk4_loop(state, model, command, x0);
  set_step_counters(state, double(state.iterations()), kStep);
}

// The derivative at the busy state under forces(), one evaluation per iteration (the state is
// laundered through DoNotOptimize so no evaluation can be hoisted); returns the derivative.
template <class Range, class Model>
typename Model::state_type derivative_loop(Range& range, const Model& m) {
  auto x = busy_state<Model>();
  typename Model::state_type dxdt = x;
  const Vector4<double> f = forces();
  for (auto _ : range) {
    benchmark::DoNotOptimize(x);
    m.derivative(x, f, dxdt);
    benchmark::DoNotOptimize(dxdt);
  }
  return dxdt;
}

// The state and the number of accepted steps of a chain of controlled steps.
template <class State>
struct Accepted {
  State x;
  std::int64_t steps = 0;
};

// The tolerances (rtol = atol) of the controlled dopri5 benchmarks.
inline constexpr double kDopri5Tol = 1e-8;

// One accepted step of a controlled dopri5 (rtol = atol = kDopri5Tol) per iteration, chained
// from the busy state and restarted every simulated second; rejected trials are included in
// the accepted step that follows them.
template <class Range, class Model, class ErrorStepper = steppers::dopri5<Model>>
Accepted<typename Model::state_type> dopri5_loop(Range& range, const Model& m) {
  auto sys = make_system(m, forces());
  const auto x0 = busy_state<Model>();
  auto x = x0;
  auto ctrl = steppers::make_controlled<ErrorStepper>(kDopri5Tol, kDopri5Tol);
  double t = 0.0, h = kStep;
  std::int64_t accepted = 0;
  for (auto _ : range) {
    while (ctrl.try_step(std::ref(sys), x, t, h) != boost::numeric::odeint::success) {
    }
    ++accepted;
    benchmark::DoNotOptimize(x);
    if (t > 1.0) {  // restart every simulated second
      x = x0;
      t = 0.0;
      h = kStep;
      ctrl.reset();
    }
  }
  return {x, accepted};
}

// The hand-written baseline of `Model` with the benchmarks' vehicle and forces, and the busy
// start state (held in place: b points into p and f).
template <class Baseline, class Model>
struct BaselineSetup {
  const lumbricus_baseline::Params p = lumbricus_baseline::from_vehicle(vehicle());
  const double f[4] = {forces()(0), forces()(1), forces()(2), forces()(3)};
  const Baseline b{&p, f};
  double x0[Baseline::n] = {};
  BaselineSetup() {
    const auto xs = busy_state<Model>();
    for (int i = 0; i < Baseline::n; ++i) x0[i] = xs(i);
  }
  BaselineSetup(const BaselineSetup&) = delete;
  BaselineSetup& operator=(const BaselineSetup&) = delete;
};

// A hand-written state.
template <class Baseline>
using BaselineState = std::array<double, Baseline::n>;

// The baseline's derivative_loop.
template <class Baseline, class Model, class Range>
BaselineState<Baseline> baseline_derivative_loop(Range& range) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  double x[Baseline::n], dx[Baseline::n] = {};
  for (int i = 0; i < Baseline::n; ++i) x[i] = s.x0[i];
  for (auto _ : range) {
    benchmark::DoNotOptimize(x);
    b(x, dx);
    benchmark::DoNotOptimize(dx);
  }
  BaselineState<Baseline> out;
  for (int i = 0; i < Baseline::n; ++i) out[std::size_t(i)] = dx[i];
  return out;
}

// The baseline's rk4_loop (the same steps and restarts).
template <class Baseline, class Model, class Range>
BaselineState<Baseline> baseline_rk4_loop(Range& range) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  const double* x0 = s.x0;
  double x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
  int k = 0;
  for (auto _ : range) {
    lumbricus_baseline::rk4_step(b, x, kStep);
    benchmark::DoNotOptimize(x);
    if (++k == kRestart) {
      k = 0;
      for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
    }
  }
  BaselineState<Baseline> out;
  for (int i = 0; i < Baseline::n; ++i) out[std::size_t(i)] = x[i];
  return out;
}

// The baseline's dopri5_loop: the hand-written controlled dopri5 of the same run (same
// tolerances, restarts).
template <class Baseline, class Model, class Range>
Accepted<BaselineState<Baseline>> baseline_dopri5_loop(Range& range) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  const double* x0 = s.x0;
  double x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
  lumbricus_baseline::Dopri5<Baseline> ctrl{kDopri5Tol, kDopri5Tol};
  double t = 0.0, h = kStep;
  std::int64_t accepted = 0;
  for (auto _ : range) {
    while (!ctrl.try_step(b, x, t, h)) {
    }
    ++accepted;
    benchmark::DoNotOptimize(x);
    if (t > 1.0) {
      for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
      t = 0.0;
      h = kStep;
      ctrl.reset();
    }
  }
  Accepted<BaselineState<Baseline>> out;
  for (int i = 0; i < Baseline::n; ++i) out.x[std::size_t(i)] = x[i];
  out.steps = accepted;
  return out;
}

// One tick of a RealtimeLoop per iteration (step(): untimed, unpaced; the controller, the rk4
// step, normalisation and the state check) under Controller from the busy state; returns the
// last state.
template <class Range, class Model>
typename Model::state_type tick_loop(Range& range, const Model& m) {
  RealtimeLoop<Model> loop(m, busy_state<Model>());
  Controller c;
  loop.step(c);  // warm-up
  loop.reset(busy_state<Model>(), 0.0);
  for (auto _ : range) {
    loop.step(c);
    benchmark::DoNotOptimize(loop.state());
  }
  return loop.state();
}

// The hand-written tick of tick_loop: Controller::command at the tick's start, one rk4 step.
template <class Baseline, class Model, class Range>
BaselineState<Baseline> baseline_tick_loop(Range& range) {
  const BaselineSetup<Baseline, Model> s;
  double f[4] = {};
  const Baseline b{&s.p, f};
  double x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = s.x0[i];
  std::int64_t tick = 0;
  for (auto _ : range) {
    Controller::command(double(tick) * kStep, x[Baseline::n - 1], f);
    ++tick;
    lumbricus_baseline::rk4_step(b, x, kStep);
    benchmark::DoNotOptimize(x);
  }
  BaselineState<Baseline> out;
  for (int i = 0; i < Baseline::n; ++i) out[std::size_t(i)] = x[i];
  return out;
}

// Aborts (exit 2, "... disagrees ...") unless the library and the baseline agree to 1e-12
// (relative, max norm) after 1000 rk4 steps from the busy state, and to 1e-6 after 200
// controlled dopri5 steps. `program` names the caller in the message.
template <class Model, class Baseline>
void check_baseline(const char* name, const char* program) {
  const Model m(vehicle());
  auto sys = make_system(m, forces());
  const auto p = lumbricus_baseline::from_vehicle(vehicle());
  const double f[4] = {forces()(0), forces()(1), forces()(2), forces()(3)};
  const Baseline b{&p, f};
  auto x = busy_state<Model>();
  double xb[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) xb[i] = x(i);
  steppers::rk4<Model> rk4;
  for (int k = 0; k < 1000; ++k) {
    rk4.do_step(std::ref(sys), x, 0.0, kStep);
    lumbricus_baseline::rk4_step(b, xb, kStep);
  }
  double scale = 0.0, diff = 0.0;
  for (int i = 0; i < Baseline::n; ++i) {
    scale = std::max(scale, std::abs(x(i)));
    diff = std::max(diff, std::abs(x(i) - xb[i]));
  }
  // The controlled dopri5s: 200 accepted steps at rtol = atol = 1e-8 from the busy state. The
  // derivatives differ in the last bits (the rk4 check above), so the step sizes drift apart by
  // round-off: the same steps to 1e-6 of the time, the same states to 1e-6.
  auto xc = busy_state<Model>();
  double xcb[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) xcb[i] = xc(i);
  auto ctrl = steppers::make_controlled<steppers::dopri5<Model>>(kDopri5Tol, kDopri5Tol);
  lumbricus_baseline::Dopri5<Baseline> cb{kDopri5Tol, kDopri5Tol};
  double t = 0.0, h = kStep, tb = 0.0, hb = kStep;
  for (int k = 0; k < 200; ++k) {
    while (ctrl.try_step(std::ref(sys), xc, t, h) != boost::numeric::odeint::success) {
    }
    while (!cb.try_step(b, xcb, tb, hb)) {
    }
  }
  double cscale = 0.0, cdiff = std::abs(t - tb) / t;
  for (int i = 0; i < Baseline::n; ++i) cscale = std::max(cscale, std::abs(xc(i)));
  for (int i = 0; i < Baseline::n; ++i) cdiff = std::max(cdiff, std::abs(xc(i) - xcb[i]) / cscale);
  std::printf(
      "baseline check %-12s: max |library - baseline| / max |x| = %.2e after 1000 rk4 steps "
      "(limit 1e-12), %.2e after 200 controlled dopri5 steps (limit 1e-6)\n",
      name, diff / scale, cdiff);
  if (!(diff <= 1e-12 * scale) || !(cdiff <= 1e-6)) {
    std::fprintf(stderr,
                 "%s: the baseline of %s disagrees with the library; "
                 "the comparison would be meaningless\n",
                 program, name);
    std::exit(2);
  }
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
// The hand-written circle(): the baseline SurgeYaw with the circle's forces, from rest,
// integrate_dopri5 to 60 s (parameters extracted beforehand, as the model is built beforehand).
struct BaselineCircleResult {
  std::array<double, 5> state{};
  std::size_t steps = 0, rejected = 0;
};
inline BaselineCircleResult baseline_circle(const lumbricus_baseline::Params& p, double rtol,
                                            double atol) {
  const double f[4] = {presets::Fang2021Data::circle_F_L, presets::Fang2021Data::circle_F_R, 0.0,
                       0.0};
  const lumbricus_baseline::SurgeYaw b{&p, f};
  BaselineCircleResult r;
  const auto run = lumbricus_baseline::integrate_dopri5(b, r.state.data(), 60.0, atol, rtol);
  r.steps = run.steps;
  r.rejected = run.rejected;
  return r;
}
}  // namespace lumbricus_bench
