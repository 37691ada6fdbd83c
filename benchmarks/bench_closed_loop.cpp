// The closed-loop tick of the six-DOF quaternion robot: integral-LOS guidance, the four
// autopilots, thrust allocation and one rk4 step, every tick (the controller at the tick rate,
// the worst case), in RealtimeLoop, with exact sensors (target: p99 under 1 us) and with sensor
// noise (12 Gaussian deviates per tick); and the same tick open loop for reference.
#include "common.hpp"

namespace lumbricus_bench {
namespace {
namespace ctl = lumbricus::control;

void BM_closed_loop_tick(benchmark::State& state) {
  const SixDofQ still(vehicle());
  const SixDofQ m(vehicle(), Current<double>{Vector3<double>(0.05, 0.05, 0.0)});
  const ctl::ThrustAllocator<double, 4> alloc(
      m.vehicle().thrusters(), Vector4<double>::Constant(-10), Vector4<double>::Constant(10));
  const auto tr = analysis::trim(still, Vector4<double>(0.3, 0.3, 0, 0));
  ctl::AutopilotConfig cfg;
  cfg.channels = {true, true, true, true};
  const ctl::Autopilot ap(cfg, ctl::autopilot_plants(still, tr.jacobian), m.vehicle().damping(),
                          alloc);
  ctl::GuidanceSettings gs;
  gs.law = ctl::GuidanceLaw::ilos;
  const ctl::LineOfSight los({{20, 0, 1}, {20, 20, 2}, {0, 20, 2}, {0, 0, 1}}, gs);
  RealtimeOptions o;
  o.tick = 0.01;
  constexpr std::uint64_t ticks = 10000;  // 100 s of the square mission per run
  RealtimeReport rep;
  std::uint64_t total = 0;
  const bool noise = state.range(0) == 1, open_loop = state.range(0) == 2;
  for (auto _ : state) {
    ctl::AutopilotLoop<SixDofQ, ctl::LineOfSight> loop(
        ap, alloc, noise ? ctl::Sensors(ctl::SensorSpec::typical(), 7) : ctl::Sensors{}, o.tick,
        ctl::Setpoint{0.3, 0, 0, 0}, los);
    RealtimeLoop<SixDofQ> rt(m, SixDofQ::make_state(), 0.0, o);
    if (open_loop) {
      rep = rt.run(ticks, [](double, const SixDofQ::state_type&) {
        return Vector4<double>(0.15, 0.15, 0.0, 0.0);
      });
    } else {
      rep = rt.run(ticks, loop);
    }
    total += ticks;
    benchmark::DoNotOptimize(rt.state());
  }
  set_tick_counters(state, total, rep);
}
// Arg 0: exact sensors; 1: sensor noise; 2: the same loop open (constant forces), the reference.
BENCHMARK(BM_closed_loop_tick)->Name("closed_loop_tick/SixDofQuaternion")->Arg(0)->UseRealTime();
BENCHMARK(BM_closed_loop_tick)
    ->Name("closed_loop_tick/SixDofQuaternion+noise")
    ->Arg(1)
    ->UseRealTime();
BENCHMARK(BM_closed_loop_tick)->Name("open_loop_tick/SixDofQuaternion")->Arg(2)->UseRealTime();

}  // namespace
}  // namespace lumbricus_bench
