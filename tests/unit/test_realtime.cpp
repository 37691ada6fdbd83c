// The real-time loop: tick count, time, held forces, agreement with simulate(), pacing,
// statistics; and the proof that the hot path never allocates (global operator new counted).
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <vector>

#include <lumbricus/integration/realtime.hpp>
#include <lumbricus/lumbricus.hpp>

// Counts every global operator new (program-wide, valid under ASan too).
#include "../support/allocation_counter.hpp"
#include "../support/type_names.hpp"

#include "../../benchmarks/baseline.hpp"

using namespace lumbricus;

namespace {
using lumbricus::test::allocations;

// A state with every velocity and angle of the model non-zero (small pitch).
template <class Model>
typename Model::state_type busy_state() {
  Vector6<double> eta, nu;
  eta << 0.1, -0.2, 0.3, 0.1, 0.2, 0.3;
  nu << 0.5, 0.1, 0.05, 0.1, 0.05, 0.2;
  return Model::make_state(eta, nu);
}
const Vector4<double> kForces(10.0, -5.0, 1.0, 0.5);

// A cheap feedback controller: yaw-rate and depth-rate proportional terms on top of a bias.
struct Controller {
  template <class State>
  Vector4<double> operator()(double t, const State& x) const {
    const double k = 1e-3 * x(x.size() - 1);
    return Vector4<double>(10.0 - k, -5.0 + k, 1.0 + 1e-3 * t, 0.5);
  }
};
}  // namespace

TEST_CASE("TickStatistics: bins are contiguous and percentiles within the stated accuracy") {
  using H = TickStatistics<>;
  // Contiguity: every value maps to a bin whose [lower, lower + width) contains it.
  for (std::uint64_t v :
       {0ull, 1ull, 63ull, 64ull, 65ull, 127ull, 128ull, 1000ull, 123456ull, (1ull << 37) - 1}) {
    const int b = H::bin_of(v);
    CHECK(double(v) >= H::bin_lower(b));
    CHECK(double(v) < H::bin_lower(b) + H::bin_width(b));
  }
  for (int b = 0; b + 1 < H::bin_count - 1; ++b)
    CHECK(H::bin_lower(b) + H::bin_width(b) == H::bin_lower(b + 1));
  CHECK(H::bin_of(1ull << 40) == H::bin_count - 1);
  H h;
  CHECK(h.count() == 0);
  CHECK(h.quantile(0.5) == 0.0);
  // 1 .. 100000 ns uniformly: true p50 = 50000 ns, p99 = 99000 ns.
  for (std::uint64_t v = 1; v <= 100000; ++v) h.record(v);
  const TickSummary s = h.summary();
  CHECK(s.count == 100000);
  CHECK(s.min == doctest::Approx(1e-9));
  CHECK(s.max == doctest::Approx(1e-4));
  CHECK(s.mean == doctest::Approx(50000.5e-9));
  CHECK(std::abs(s.p50 - 50000e-9) <= H::relative_accuracy * 50000e-9 * 1.0001);
  CHECK(std::abs(s.p99 - 99000e-9) <= H::relative_accuracy * 99000e-9 * 1.0001);
  h.clear();
  h.record(7);
  CHECK(h.quantile(0.99) == doctest::Approx(7e-9));  // exact below 64 ns
}

TEST_CASE("RealtimeLoop: ticks, time, one controller call per tick, forces held") {
  SurgeYaw<> m(presets::fang2021());
  RealtimeOptions opt;
  opt.tick = 2e-3;
  const double t0 = 1.5;
  RealtimeLoop<SurgeYaw<>> loop(m, SurgeYaw<>::make_state(), t0, opt);
  CHECK(loop.ticks() == 0);
  CHECK(loop.time() == t0);

  int calls = 0;
  std::vector<double> call_times;
  std::vector<Vector4<double>> returned;
  call_times.reserve(200);
  returned.reserve(200);
  auto controller = [&](double t, const SurgeYaw<>::state_type&) {
    ++calls;
    call_times.push_back(t);
    returned.emplace_back(double(calls), -0.5 * double(calls), 0.0, 0.0);
    return returned.back();
  };
  int observed = 0;
  bool held_ok = true, time_ok = true;
  auto observer = [&](const SurgeYaw<>::state_type&, double t, const Vector4<double>& f) {
    ++observed;
    held_ok = held_ok && f == returned.back() && f == loop.forces();
    time_ok = time_ok && t == t0 + observed * opt.tick;
  };
  const RealtimeReport rep = loop.run(100, controller, observer);
  CHECK(rep.ticks == 100);
  CHECK(calls == 100);
  CHECK(observed == 100);
  CHECK(held_ok);
  CHECK(time_ok);
  CHECK(loop.ticks() == 100);
  CHECK(loop.time() == doctest::Approx(t0 + 0.2).epsilon(1e-15));
  CHECK(rep.simulated_time == doctest::Approx(0.2).epsilon(1e-12));
  for (int k = 0; k < 100; ++k) CHECK(call_times[std::size_t(k)] == t0 + k * opt.tick);
  // The controller saw the state at the start of its tick: F_L > 0 sped the robot up.
  CHECK(loop.state()(3) > 0.0);
  // A second run continues where the first stopped; an observer of (x, t) works too.
  int two_arg = 0;
  loop.run(10, controller, [&](const SurgeYaw<>::state_type&, double) { ++two_arg; });
  CHECK(two_arg == 10);
  CHECK(loop.ticks() == 110);
  CHECK(loop.time() == t0 + 110 * opt.tick);
  loop.reset(SurgeYaw<>::make_state(), 0.0);
  CHECK(loop.ticks() == 0);
  CHECK(loop.time() == 0.0);
}

TEST_CASE_TEMPLATE("RealtimeLoop reproduces simulate() with rk4 at the same step", Model,
                   SurgeYaw<>, Planar<>, Vertical<>, SixDof<>, SixDof<double, QuaternionAttitude>) {
  Model m(presets::fang2021());
  const auto x0 = busy_state<Model>();
  const double h = 1e-3;
  const int n = 2000;
  // Constant forces: bit-for-bit the same as simulate().
  auto sys = make_system(m, kForces);
  auto res = simulate(steppers::rk4<Model>{}, sys, x0, 0.0, n * h, h, NullObserver{});
  RealtimeOptions opt;
  opt.tick = h;
  RealtimeLoop<Model> loop(m, x0, 0.0, opt);
  loop.run(n, [](double, const typename Model::state_type&) { return kForces; });
  CHECK(loop.time() == res.time);
  for (int i = 0; i < Model::state_size; ++i) CHECK(loop.state()(i) == res.state(i));
  // Feedback: the same as odeint stepping by hand with the forces held per tick.
  typename Model::state_type x = x0;
  steppers::rk4<Model> rk4;
  Controller c;
  double t = 0.0;
  for (int k = 1; k <= n; ++k) {
    auto fsys = make_system(m, c(t, x));
    const double tn = k * h;
    rk4.do_step(std::ref(fsys), x, t, tn - t);
    t = tn;
    Model::normalize(x);
  }
  loop.reset(x0, 0.0);
  loop.run(n, Controller{});
  for (int i = 0; i < Model::state_size; ++i) CHECK(loop.state()(i) == doctest::Approx(x(i)));
  if constexpr (Model::is_quaternion)
    CHECK(loop.state().template segment<4>(3).norm() == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("RealtimeLoop accepts euler and a plain dopri5, rejects a bad tick") {
  SixDof<> m(presets::fang2021());
  RealtimeLoop<SixDof<>, steppers::euler<SixDof<>>> le(m, busy_state<SixDof<>>());
  RealtimeLoop<SixDof<>, steppers::dopri5<SixDof<>>> ld(m, busy_state<SixDof<>>());
  RealtimeLoop<SixDof<>> lr(m, busy_state<SixDof<>>());
  le.run(100, Controller{});
  ld.run(100, Controller{});
  lr.run(100, Controller{});
  // dopri5 (order 5) and rk4 agree far better than euler does.
  const double d_dp = (ld.state() - lr.state()).norm(), d_eu = (le.state() - lr.state()).norm();
  CHECK(d_dp < 1e-3 * d_eu);
  RealtimeOptions bad;
  bad.tick = 0.0;
  CHECK_THROWS_AS(RealtimeLoop<SixDof<>>(m, SixDof<>::make_state(), 0.0, bad), invalid_parameter);
  bad.tick = std::nan("");
  CHECK_THROWS_AS(RealtimeLoop<SixDof<>>(m, SixDof<>::make_state(), 0.0, bad), invalid_parameter);
  // Paced, the tick becomes steady_clock deadlines: one beyond max_paced_tick is refused by
  // name (it overflowed the conversion); unpaced it is only simulated time.
  bad.tick = 1e300;
  bad.paced = true;
  CHECK_THROWS_WITH_AS(RealtimeLoop<SixDof<>>(m, SixDof<>::make_state(), 0.0, bad),
                       doctest::Contains("tick: must be at most"), invalid_parameter);
  bad.tick = RealtimeLoop<SixDof<>>::max_paced_tick;
  CHECK_NOTHROW(RealtimeLoop<SixDof<>>(m, SixDof<>::make_state(), 0.0, bad));
  bad.paced = false;
  bad.tick = 1e300;
  CHECK_NOTHROW(RealtimeLoop<SixDof<>>(m, SixDof<>::make_state(), 0.0, bad));
}

TEST_CASE("RealtimeLoop: a bad start state is a bad argument, invalid_parameter naming x0") {
  SurgeYaw<> m(presets::fang2021());
  SurgeYaw<>::state_type bad = SurgeYaw<>::make_state();
  bad(1) = std::nan("");
  try {
    RealtimeLoop<SurgeYaw<>> loop(m, bad);
    FAIL("a non-finite start state was accepted");
  } catch (const invalid_parameter& e) {
    CHECK(e.parameter() == "x0");
    CHECK(std::string(e.what()).find("non-finite state") != std::string::npos);
  }
  // The model is held by reference: a variable is taken, a temporary (it would dangle) refused.
  static_assert(std::is_constructible_v<RealtimeLoop<SurgeYaw<>>, const SurgeYaw<>&>);
  static_assert(std::is_constructible_v<RealtimeLoop<SurgeYaw<>>, SurgeYaw<>&>);
  static_assert(!std::is_constructible_v<RealtimeLoop<SurgeYaw<>>, SurgeYaw<>&&>);
  static_assert(!std::is_constructible_v<RealtimeLoop<SurgeYaw<>>, const SurgeYaw<>&&,
                                         const SurgeYaw<>::state_type&>);
  RealtimeLoop<SurgeYaw<>> loop(m);
  CHECK(&loop.model() == &m);
  loop.run(3, [](double, const SurgeYaw<>::state_type&) { return Vector4<double>(1, 1, 0, 0); });
  const SurgeYaw<>::state_type before = loop.state();
  CHECK_THROWS_AS(loop.reset(bad, 0.0), invalid_parameter);
  CHECK(loop.state() == before);  // refused before anything changed
  CHECK(loop.ticks() == 3);
}

TEST_CASE("RealtimeLoop: a failing state check throws simulation_error") {
  SurgeYaw<> m(presets::fang2021());
  RealtimeLoop<SurgeYaw<>> loop(m);
  auto nan_controller = [](double t, const SurgeYaw<>::state_type&) {
    return Vector4<double>(t > 0.0045 ? std::nan("") : 1.0, 0.0, 0.0, 0.0);
  };
  CHECK_THROWS_AS(loop.run(10, nan_controller), simulation_error);
  CHECK(loop.ticks() == 6);
}

TEST_CASE("RealtimeLoop paced: the run takes at least its simulated time; stats are sane") {
  SixDof<> m(presets::fang2021());
  RealtimeOptions opt;
  opt.tick = 2e-3;
  opt.paced = true;
  RealtimeLoop<SixDof<>> loop(m, busy_state<SixDof<>>(), 0.0, opt);
  const auto w0 = std::chrono::steady_clock::now();
  const RealtimeReport rep = loop.run(50, Controller{});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  // No timing assertion beyond the lower bound that sleep_until guarantees.
  CHECK(wall >= 50 * opt.tick);
  CHECK(rep.wall_time >= 50 * opt.tick);
  CHECK(rep.overruns <= rep.ticks);
  MESSAGE("paced 50 ticks of 2 ms: wall " << rep.wall_time << " s, overruns " << rep.overruns
                                          << ", tick p50 " << rep.compute.p50 * 1e9 << " ns, p99 "
                                          << rep.compute.p99 * 1e9 << " ns, max "
                                          << rep.compute.max * 1e9 << " ns");
  const TickSummary& s = rep.compute;
  CHECK(s.count == 50);
  CHECK(s.min > 0.0);
  CHECK(s.min <= s.p50);
  CHECK(s.p50 <= s.p99);
  CHECK(s.p99 <= s.max);
  CHECK(s.mean >= s.min);
  CHECK(s.mean <= s.max);
  CHECK(loop.statistics().count() == 50);
  // Unpaced, the same loop runs faster than real time (not asserted: benchmarks are not tests).
  RealtimeOptions fast = opt;
  fast.paced = false;
  RealtimeLoop<SixDof<>> free_loop(m, busy_state<SixDof<>>(), 0.0, fast);
  const RealtimeReport r2 = free_loop.run(1000, Controller{});
  CHECK(r2.overruns == 0);
  CHECK(r2.compute.count == 1000);
  MESSAGE("unpaced SixDof: real-time factor " << r2.real_time_factor << ", p99 "
                                              << r2.compute.p99 * 1e9 << " ns");
  // measure = false: no statistics.
  fast.measure = false;
  RealtimeLoop<SixDof<>> untimed(m, busy_state<SixDof<>>(), 0.0, fast);
  CHECK(untimed.run(10, Controller{}).compute.count == 0);
}

namespace {
// N rk4 steps and N controlled-dopri5 try_steps of a model, after one warm-up step each; returns
// the number of allocations during the counted part.
template <class Model>
std::size_t allocations_of_steppers(int n) {
  Model m(presets::fang2021());
  auto sys = make_system(m, kForces);
  auto x = busy_state<Model>();
  const auto x0 = x;
  double t = 0.0;
  steppers::rk4<Model> rk4;
  auto ctrl = steppers::make_controlled<steppers::dopri5<Model>>(1e-8, 1e-8);
  typename Model::state_type dxdt;
  rk4.do_step(std::ref(sys), x, t, 1e-3);  // warm-up (initially_resizer)
  double h = 1e-3;
  ctrl.try_step(std::ref(sys), x, t, h);
  x = x0;
  t = 0.0;
  h = 1e-3;
  const std::size_t before = allocations();
  for (int k = 0; k < n; ++k) {
    m.derivative(x, kForces, dxdt);
    rk4.do_step(std::ref(sys), x, t, 1e-3);
    t += 1e-3;
    Model::normalize(x);
    Model::check(x, t);
  }
  for (int k = 0; k < n; ++k) {
    if (ctrl.try_step(std::ref(sys), x, t, h) == boost::numeric::odeint::success) {
      Model::normalize(x);
      Model::check(x, t);
    }
  }
  const std::size_t after = allocations();
  CHECK(t > 0.0);
  return after - before;
}

template <class Model>
std::size_t allocations_of_loop(int n) {
  Model m(presets::fang2021());
  RealtimeLoop<Model> loop(m, busy_state<Model>());
  loop.run(1, Controller{});  // warm-up
  const std::size_t before = allocations();
  const RealtimeReport rep = loop.run(std::uint64_t(n), Controller{});
  loop.step(Controller{});
  const std::size_t after = allocations();
  CHECK(rep.ticks == std::uint64_t(n));
  return after - before;
}
}  // namespace

TEST_CASE("no heap allocation on the hot path: models, rk4, controlled dopri5, the loop") {
  // The counter works: a vector allocates.
  {
    const std::size_t before = allocations();
    std::vector<double> v(16);
    v[3] = 1.0;
    CHECK(allocations() > before);
  }
  const int n = 1000;
  CHECK(allocations_of_steppers<Surge<>>(n) == 0);
  CHECK(allocations_of_steppers<Heave<>>(n) == 0);
  CHECK(allocations_of_steppers<SurgeYaw<>>(n) == 0);
  CHECK(allocations_of_steppers<Planar<>>(n) == 0);
  CHECK(allocations_of_steppers<Vertical<>>(n) == 0);
  CHECK(allocations_of_steppers<SixDof<>>(n) == 0);
  CHECK(allocations_of_steppers<SixDof<double, QuaternionAttitude>>(n) == 0);
  CHECK(allocations_of_loop<SurgeYaw<>>(n) == 0);
  CHECK(allocations_of_loop<SixDof<>>(n) == 0);
  CHECK(allocations_of_loop<SixDof<double, QuaternionAttitude>>(n) == 0);
  // Paced too (sleep_until does not allocate).
  SurgeYaw<> m(presets::fang2021());
  RealtimeOptions opt;
  opt.tick = 1e-4;
  opt.paced = true;
  RealtimeLoop<SurgeYaw<>> paced(m, SurgeYaw<>::make_state(), 0.0, opt);
  paced.run(1, Controller{});
  const std::size_t before = allocations();
  paced.run(20, Controller{});
  CHECK(allocations() - before == 0);
  // The first step of a fresh stepper does not allocate either (fixed-size Eigen states).
  auto sys = make_system(m, kForces);
  auto x = busy_state<SurgeYaw<>>();
  const std::size_t b2 = allocations();
  steppers::rk4<SurgeYaw<>> fresh;
  fresh.do_step(std::ref(sys), x, 0.0, 1e-3);
  auto fresh_ctrl = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(1e-8, 1e-8);
  double t = 0.0, h = 1e-3;
  fresh_ctrl.try_step(std::ref(sys), x, t, h);
  CHECK(allocations() - b2 == 0);
}

// ---- The hand-written baseline of the benchmarks computes the same numbers. ------------------

TEST_CASE(
    "benchmark baseline agrees with the library (SurgeYaw and SixDof Euler, 1000 rk4 steps)") {
  const auto v = presets::fang2021();
  const lumbricus_baseline::Params p = lumbricus_baseline::from_vehicle(v);
  const double f[4] = {kForces(0), kForces(1), kForces(2), kForces(3)};
  const double h = 1e-3;
  auto compare = [&](auto model_tag, auto baseline) {
    using Model = decltype(model_tag);
    Model m(v);
    auto sys = make_system(m, kForces);
    auto x = busy_state<Model>();
    double xb[Model::state_size];
    for (int i = 0; i < Model::state_size; ++i) xb[i] = x(i);
    // One derivative first.
    typename Model::state_type d;
    double db[Model::state_size];
    m.derivative(x, kForces, d);
    baseline(xb, db);
    for (int i = 0; i < Model::state_size; ++i)
      CHECK(db[i] == doctest::Approx(d(i)).epsilon(1e-14).scale(1.0));
    steppers::rk4<Model> rk4;
    double t = 0.0;
    for (int k = 0; k < 1000; ++k) {
      rk4.do_step(std::ref(sys), x, t, h);
      t += h;
      lumbricus_baseline::rk4_step(baseline, xb, h);
    }
    double scale = 0.0, diff = 0.0;
    for (int i = 0; i < Model::state_size; ++i) {
      scale = std::max(scale, std::abs(x(i)));
      diff = std::max(diff, std::abs(x(i) - xb[i]));
    }
    CHECK(diff <= 1e-12 * scale);
    for (int i = 0; i < Model::state_size; ++i)
      CHECK(xb[i] == doctest::Approx(x(i)).epsilon(1e-12).scale(1e-3));
  };
  compare(SurgeYaw<>(v), lumbricus_baseline::SurgeYaw{&p, f});
  compare(SixDof<>(v), lumbricus_baseline::SixDofEuler{&p, f});
  // The baseline refuses a vehicle it does not model.
  auto d = v.damping();
  d.X_u = 1.0;
  CHECK_THROWS_AS(lumbricus_baseline::from_vehicle(v.with_damping(d)), std::invalid_argument);
}

TEST_CASE("the peers' SurgeYaw equations are the library's (v = 0: Coriolis vanishes in u, r)") {
  const auto v = presets::fang2021();
  SurgeYaw<> m(v);
  const double m11 = v.mass_matrix()(0, 0), m66 = v.mass_matrix()(5, 5);
  const double X_uu = v.damping().X_uu, N_rr = v.damping().N_r_absr;
  CHECK(m11 == doctest::Approx(5.542 + 0.0780535).epsilon(1e-6));
  CHECK(m66 == doctest::Approx(0.685918 + 0.460178).epsilon(1e-6));
  for (double psi : {0.0, 1.0, -2.5})
    for (double u : {0.0, 0.7, -0.3})
      for (double r : {0.0, 1.2, -0.4})
        for (auto [FL, FR] : {std::pair{10.0, -5.0}, std::pair{0.3, 0.3}}) {
          SurgeYaw<>::state_type x, d;
          x << 0.3, -0.1, psi, u, r;
          m.derivative(x, Vector4<double>(FL, FR, 7.0, -3.0), d);
          CHECK(d(0) == doctest::Approx(u * std::cos(psi)).scale(1.0).epsilon(1e-15));
          CHECK(d(1) == doctest::Approx(u * std::sin(psi)).scale(1.0).epsilon(1e-15));
          CHECK(d(2) == r);
          CHECK(
              d(3) ==
              doctest::Approx((-X_uu * u * std::abs(u) + FL + FR) / m11).scale(1.0).epsilon(1e-14));
          CHECK(d(4) == doctest::Approx((-N_rr * r * std::abs(r) + 0.0725 * (FL - FR)) / m66)
                            .scale(1.0)
                            .epsilon(1e-14));
        }
}
