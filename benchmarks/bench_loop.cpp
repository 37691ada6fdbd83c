// The real-time loop (unpaced) and the circle manoeuvre end to end.
#include "common.hpp"

namespace lumbricus_bench {
namespace {

// One iteration = one run of 10000 ticks (10 s of model time at 1 kHz) under a feedback
// controller, timed per tick by the loop itself; counters from the last run.
template <class Model>
void BM_realtime_loop(benchmark::State& state) {
  const Model m(vehicle());
  RealtimeLoop<Model> loop(m, busy_state<Model>());
  constexpr std::uint64_t ticks = 10000;
  RealtimeReport rep;
  std::uint64_t total = 0;
  for (auto _ : state) {
    loop.reset(busy_state<Model>(), 0.0);
    rep = loop.run(ticks, Controller{});
    total += ticks;
    benchmark::DoNotOptimize(loop.state());
  }
  using benchmark::Counter;
  state.counters["ticks/s"] = Counter(double(total), Counter::kIsRate);
  state.counters["RTF"] = Counter(double(total) * kStep, Counter::kIsRate);
  set_tick_counters(state, total, rep);
}
BENCHMARK(BM_realtime_loop<SurgeYaw<>>)->Name("realtime_loop/SurgeYaw")->UseRealTime();
BENCHMARK(BM_realtime_loop<SixDof<>>)->Name("realtime_loop/SixDofEuler")->UseRealTime();
BENCHMARK(BM_realtime_loop<SixDofQ>)->Name("realtime_loop/SixDofQuaternion")->UseRealTime();

// The circle manoeuvre (60 s) end to end: model construction excluded, everything else
// (system, stepper, integration with rejections) included. Tight: rtol 1e-10 / atol 1e-12,
// else ode45's defaults rtol 1e-3 / atol 1e-6.
template <bool Tight>
void BM_circle(benchmark::State& state) {
  const SurgeYaw<> m(vehicle());
  const double rtol = Tight ? 1e-10 : 1e-3;
  const double atol = Tight ? 1e-12 : 1e-6;
  CircleResult r;
  for (auto _ : state) {
    r = circle(m, rtol, atol);
    benchmark::DoNotOptimize(r.state);
  }
  state.counters["steps"] = double(r.steps);
  state.counters["rejected"] = double(r.rejected);
  state.counters["RTF"] =
      benchmark::Counter(60.0 * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["x"] = r.state(0);
  state.counters["y"] = r.state(1);
  state.counters["psi"] = r.state(2);
  state.counters["u"] = r.state(3);
  state.counters["r"] = r.state(4);
}
BENCHMARK(BM_circle<false>)->Name("circle_dopri5/rtol1e-3")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_circle<true>)->Name("circle_dopri5/rtol1e-10")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lumbricus_bench
