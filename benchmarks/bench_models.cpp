// Derivative evaluations and single steps of every model; the hand-written baseline.
#include "common.hpp"

namespace lumbricus_bench {
namespace {

template <class Model>
void BM_derivative(benchmark::State& state) {
  const Model m(vehicle());
  auto x = busy_state<Model>();
  typename Model::state_type dxdt;
  const Vector4<double> f = forces();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    m.derivative(x, f, dxdt);
    benchmark::DoNotOptimize(dxdt);
  }
  set_step_counters(state, double(state.iterations()), 0.0);
}

template <class Model>
void BM_rk4(benchmark::State& state) {
  const Model m(vehicle());
  rk4_steps(state, m, forces(), busy_state<Model>());
}

// One accepted step of a controlled dopri5 (rtol = atol = 1e-8); rejected trials are included
// in the time of the accepted step that follows them.
template <class Model, class ErrorStepper = steppers::dopri5<Model>>
void BM_dopri5(benchmark::State& state) {
  const Model m(vehicle());
  auto sys = make_system(m, forces());
  const auto x0 = busy_state<Model>();
  auto x = x0;
  auto ctrl = steppers::make_controlled<ErrorStepper>(1e-8, 1e-8);
  double t = 0.0, h = kStep;
  std::int64_t accepted = 0;
  for (auto _ : state) {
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
  set_step_counters(state, double(accepted), 0.0);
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

template <class Baseline, class Model>
void BM_baseline_derivative(benchmark::State& state) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  double x[Baseline::n], dx[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = s.x0[i];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    b(x, dx);
    benchmark::DoNotOptimize(dx);
  }
  set_step_counters(state, double(state.iterations()), 0.0);
}

template <class Baseline, class Model>
void BM_baseline_rk4(benchmark::State& state) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  const double* x0 = s.x0;
  double x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
  int k = 0;
  for (auto _ : state) {
    lumbricus_baseline::rk4_step(b, x, kStep);
    benchmark::DoNotOptimize(x);
    if (++k == kRestart) {
      k = 0;
      for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
    }
  }
  set_step_counters(state, double(state.iterations()), kStep);
}

// The hand-written controlled dopri5 of the same run as BM_dopri5 (same tolerances, restarts).
template <class Baseline, class Model>
void BM_baseline_dopri5(benchmark::State& state) {
  const BaselineSetup<Baseline, Model> s;
  const Baseline& b = s.b;
  const double* x0 = s.x0;
  double x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i];
  lumbricus_baseline::Dopri5<Baseline> ctrl{1e-8, 1e-8};
  double t = 0.0, h = kStep;
  std::int64_t accepted = 0;
  for (auto _ : state) {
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
  set_step_counters(state, double(accepted), 0.0);
}

#define LUMBRICUS_MODEL_BENCHMARKS(M, NAME)                 \
  BENCHMARK(BM_derivative<M>)->Name("derivative/" NAME);    \
  BENCHMARK(BM_rk4<M>)->Name("rk4/" NAME);                  \
  BENCHMARK(BM_dopri5<M>)->Name("dopri5_controlled/" NAME); \
  BENCHMARK(BM_dopri5<M, steppers::odeint_dopri5<M>>)->Name("dopri5_controlled_odeint/" NAME)

LUMBRICUS_MODEL_BENCHMARKS(Surge<>, "Surge");
LUMBRICUS_MODEL_BENCHMARKS(Heave<>, "Heave");
LUMBRICUS_MODEL_BENCHMARKS(SurgeYaw<>, "SurgeYaw");
LUMBRICUS_MODEL_BENCHMARKS(Planar<>, "Planar");
LUMBRICUS_MODEL_BENCHMARKS(Vertical<>, "Vertical");
LUMBRICUS_MODEL_BENCHMARKS(SixDof<>, "SixDofEuler");
LUMBRICUS_MODEL_BENCHMARKS(SixDofQ, "SixDofQuaternion");

#define LUMBRICUS_BASELINE_BENCHMARKS(B, M, NAME)                                                 \
  BENCHMARK(BM_baseline_derivative<lumbricus_baseline::B, M>)->Name("derivative_baseline/" NAME); \
  BENCHMARK(BM_baseline_rk4<lumbricus_baseline::B, M>)->Name("rk4_baseline/" NAME);               \
  BENCHMARK(BM_baseline_dopri5<lumbricus_baseline::B, M>)->Name("dopri5_controlled_baseline/" NAME)

LUMBRICUS_BASELINE_BENCHMARKS(Surge, Surge<>, "Surge");
LUMBRICUS_BASELINE_BENCHMARKS(Heave, Heave<>, "Heave");
LUMBRICUS_BASELINE_BENCHMARKS(SurgeYaw, SurgeYaw<>, "SurgeYaw");
LUMBRICUS_BASELINE_BENCHMARKS(Planar, Planar<>, "Planar");
LUMBRICUS_BASELINE_BENCHMARKS(Vertical, Vertical<>, "Vertical");
LUMBRICUS_BASELINE_BENCHMARKS(SixDofEuler, SixDof<>, "SixDofEuler");
LUMBRICUS_BASELINE_BENCHMARKS(SixDofQuaternion, SixDofQ, "SixDofQuaternion");

}  // namespace
}  // namespace lumbricus_bench
