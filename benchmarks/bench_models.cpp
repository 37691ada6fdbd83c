// Derivative evaluations and single steps of every model; the hand-written baseline.
#include "common.hpp"

namespace lumbricus_bench {
namespace {

// The loops are common.hpp's (lumbricus_icount counts the instructions of the same code).
template <class Model>
void BM_derivative(benchmark::State& state) {
  const Model m(vehicle());
  derivative_loop(state, m);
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
  const auto r = dopri5_loop<benchmark::State, Model, ErrorStepper>(state, m);
  set_step_counters(state, double(r.steps), 0.0);
}

template <class Baseline, class Model>
void BM_baseline_derivative(benchmark::State& state) {
  baseline_derivative_loop<Baseline, Model>(state);
  set_step_counters(state, double(state.iterations()), 0.0);
}

template <class Baseline, class Model>
void BM_baseline_rk4(benchmark::State& state) {
  baseline_rk4_loop<Baseline, Model>(state);
  set_step_counters(state, double(state.iterations()), kStep);
}

// The hand-written controlled dopri5 of the same run as BM_dopri5 (same tolerances, restarts).
template <class Baseline, class Model>
void BM_baseline_dopri5(benchmark::State& state) {
  const auto r = baseline_dopri5_loop<Baseline, Model>(state);
  set_step_counters(state, double(r.steps), 0.0);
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
