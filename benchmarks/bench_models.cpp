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
template <class Model>
void BM_dopri5(benchmark::State& state) {
  const Model m(vehicle());
  auto sys = make_system(m, forces());
  const auto x0 = busy_state<Model>();
  auto x = x0;
  auto ctrl = steppers::make_controlled<steppers::dopri5<Model>>(1e-8, 1e-8);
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

template <class Baseline, class Model>
void BM_baseline_derivative(benchmark::State& state) {
  const auto p = lumbricus_baseline::from_vehicle(vehicle());
  const double f[4] = {forces()(0), forces()(1), forces()(2), forces()(3)};
  const Baseline b{&p, f};
  const auto xs = busy_state<Model>();
  double x[Baseline::n], dx[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = xs(i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    b(x, dx);
    benchmark::DoNotOptimize(dx);
  }
  set_step_counters(state, double(state.iterations()), 0.0);
}

template <class Baseline, class Model>
void BM_baseline_rk4(benchmark::State& state) {
  const auto p = lumbricus_baseline::from_vehicle(vehicle());
  const double f[4] = {forces()(0), forces()(1), forces()(2), forces()(3)};
  const Baseline b{&p, f};
  const auto xs = busy_state<Model>();
  double x0[Baseline::n], x[Baseline::n];
  for (int i = 0; i < Baseline::n; ++i) x[i] = x0[i] = xs(i);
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

#define LUMBRICUS_MODEL_BENCHMARKS(M, NAME)              \
  BENCHMARK(BM_derivative<M>)->Name("derivative/" NAME); \
  BENCHMARK(BM_rk4<M>)->Name("rk4/" NAME);               \
  BENCHMARK(BM_dopri5<M>)->Name("dopri5_controlled/" NAME)

LUMBRICUS_MODEL_BENCHMARKS(Surge<>, "Surge");
LUMBRICUS_MODEL_BENCHMARKS(Heave<>, "Heave");
LUMBRICUS_MODEL_BENCHMARKS(SurgeYaw<>, "SurgeYaw");
LUMBRICUS_MODEL_BENCHMARKS(Planar<>, "Planar");
LUMBRICUS_MODEL_BENCHMARKS(Vertical<>, "Vertical");
LUMBRICUS_MODEL_BENCHMARKS(SixDof<>, "SixDofEuler");
LUMBRICUS_MODEL_BENCHMARKS(SixDofQ, "SixDofQuaternion");

#define LUMBRICUS_BASELINE_BENCHMARKS(B, M, NAME)                                                 \
  BENCHMARK(BM_baseline_derivative<lumbricus_baseline::B, M>)->Name("derivative_baseline/" NAME); \
  BENCHMARK(BM_baseline_rk4<lumbricus_baseline::B, M>)->Name("rk4_baseline/" NAME)

LUMBRICUS_BASELINE_BENCHMARKS(Surge, Surge<>, "Surge");
LUMBRICUS_BASELINE_BENCHMARKS(Heave, Heave<>, "Heave");
LUMBRICUS_BASELINE_BENCHMARKS(SurgeYaw, SurgeYaw<>, "SurgeYaw");
LUMBRICUS_BASELINE_BENCHMARKS(Planar, Planar<>, "Planar");
LUMBRICUS_BASELINE_BENCHMARKS(Vertical, Vertical<>, "Vertical");
LUMBRICUS_BASELINE_BENCHMARKS(SixDofEuler, SixDof<>, "SixDofEuler");
LUMBRICUS_BASELINE_BENCHMARKS(SixDofQuaternion, SixDofQ, "SixDofQuaternion");

}  // namespace
}  // namespace lumbricus_bench
