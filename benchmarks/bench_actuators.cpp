// Actuators: the actuated six-DOF rk4 step against the ideal one (same run, so the ratios are
// comparable), the thrust-allocation call, and a real-time tick with propeller dynamics.
#include "common.hpp"

namespace lumbricus_bench {
namespace {

using Ideal6 = ActuatedModel<SixDof<>, IdealThrusters<double, 4>>;
using Lag6 = ActuatedModel<SixDof<>, LaggedThrusters<double, 4>>;
using Prop6 = ActuatedModel<SixDof<>, PropellerThrusters<double, 4>>;

template <class Model>
Model make_model() {
  if constexpr (std::is_same_v<Model, SixDof<>>) {
    return SixDof<>(vehicle());
  } else if constexpr (std::is_same_v<Model, Ideal6>) {
    return Ideal6(SixDof<>(vehicle()), IdealThrusters<double, 4>{});
  } else if constexpr (std::is_same_v<Model, Lag6>) {
    return Lag6(SixDof<>(vehicle()), presets::fang2021_lagged_thrusters());
  } else {
    return Prop6(SixDof<>(vehicle()), presets::fang2021_propeller_thrusters());
  }
}

// Commands: thrust [N] for ideal / lag, rotor speeds [rev/s] from the static curve for the
// propellers, and actuator states already at them (a busy, settled state).
template <class Model>
typename Model::state_type actuated_state() {
  auto x = busy_state<Model>();
  if constexpr (Model::state_size > SixDof<>::state_size) {
    if constexpr (std::is_same_v<Model, Prop6>)
      x.template tail<4>() = presets::fang2021_propeller_thrusters().commands_for(forces());
    else
      x.template tail<4>() = forces();
  }
  return x;
}
template <class Model>
Vector4<double> command() {
  if constexpr (std::is_same_v<Model, Prop6>)
    return presets::fang2021_propeller_thrusters().commands_for(forces());
  else
    return forces();
}

template <class Model>
void BM_actuated_rk4(benchmark::State& state) {
  const Model m = make_model<Model>();
  rk4_steps(state, m, command<Model>(), actuated_state<Model>());
}
BENCHMARK(BM_actuated_rk4<SixDof<>>)->Name("actuated_rk4/SixDofEuler/none");
BENCHMARK(BM_actuated_rk4<Ideal6>)->Name("actuated_rk4/SixDofEuler/ideal");
BENCHMARK(BM_actuated_rk4<Lag6>)->Name("actuated_rk4/SixDofEuler/lag");
BENCHMARK(BM_actuated_rk4<Prop6>)->Name("actuated_rk4/SixDofEuler/propeller");

// The allocation call for the paper's four propellers (X, Z, M, N): a feasible load (the exact
// inverse) and a saturating one (the direction-preserving scale-down).
template <bool Saturated>
void BM_allocation(benchmark::State& state) {
  const control::ThrustAllocator<double, 4> alloc(presets::fang2021_propellers().at(1.0),
                                                  Vector4<double>::Constant(-8.0),
                                                  Vector4<double>::Constant(13.5));
  Vector6<double> tau;
  if (Saturated)
    tau << 30.0, 0, 5.0, 0, 0.8, 1.5;
  else
    tau << 5.0, 0, 1.5, 0, 0.1, 0.5;
  control::AllocationResult<double, 4> out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tau);
    alloc.allocate(tau, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["scale"] = out.scale;
}
BENCHMARK(BM_allocation<false>)->Name("allocation/fang2021/feasible");
BENCHMARK(BM_allocation<true>)->Name("allocation/fang2021/saturated");

// One real-time run of 10000 ticks with the propeller six-DOF model; p99 must stay < 1 us.
void BM_realtime_propeller(benchmark::State& state) {
  const Prop6 m = make_model<Prop6>();
  RealtimeLoop<Prop6> loop(m, actuated_state<Prop6>());
  const Vector4<double> n = command<Prop6>();
  auto ctrl = [&n](double, const Prop6::state_type& x) {
    const double k = 1e-3 * x(11);
    return Vector4<double>(n(0) - k, n(1) + k, n(2), n(3));
  };
  constexpr std::uint64_t ticks = 10000;
  RealtimeReport rep;
  std::uint64_t total = 0;
  for (auto _ : state) {
    loop.reset(actuated_state<Prop6>(), 0.0);
    rep = loop.run(ticks, ctrl);
    total += ticks;
    benchmark::DoNotOptimize(loop.state());
  }
  set_tick_counters(state, total, rep);
}
BENCHMARK(BM_realtime_propeller)->Name("realtime_loop/SixDofEuler/propeller")->UseRealTime();

}  // namespace
}  // namespace lumbricus_bench
