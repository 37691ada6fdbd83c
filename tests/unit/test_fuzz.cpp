// Seeded API fuzz test: random and extreme values into every public constructor and entry
// point. For each call the outcome must be a documented exception that names the parameter
// (invalid_parameter with a non-empty parameter(), simulation_error naming the time, io_error
// naming the file) or a finite result: never a crash, a hang (every run is bounded) or a
// silent NaN. The seed is fixed: the same values every run.
#include <doctest/doctest.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <lumbricus/analysis.hpp>
#include <lumbricus/lumbricus.hpp>
#include <lumbricus/multimode.hpp>

#include "../support/allocation_counter.hpp"

using namespace lumbricus;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Hostile doubles: specials, extremes, and log-uniform values of either sign.
struct Hostile {
  std::mt19937_64 rng{20261214u};
  double operator()() {
    static const double specials[] = {0.0,
                                      -0.0,
                                      1.0,
                                      -1.0,
                                      0.5,
                                      kNan,
                                      kInf,
                                      -kInf,
                                      1e300,
                                      -1e300,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::epsilon()};
    std::uniform_int_distribution<int> pick(0, 2);
    if (pick(rng) == 0) {
      std::uniform_int_distribution<std::size_t> i(0, std::size(specials) - 1);
      return specials[i(rng)];
    }
    std::uniform_real_distribution<double> e(-8.0, 8.0);
    std::bernoulli_distribution neg(0.3);
    return (neg(rng) ? -1.0 : 1.0) * std::pow(10.0, e(rng));
  }
  // A sane-ish positive value, sometimes hostile.
  double mild() {
    std::bernoulli_distribution h(0.25);
    if (h(rng)) return (*this)();
    std::uniform_real_distribution<double> u(0.05, 5.0);
    return u(rng);
  }
  int integer() {
    static const int specials[] = {INT_MIN, -1, 0, 1, 2, 3, 6, 7, 100, INT_MAX, INT_MAX - 1};
    std::uniform_int_distribution<std::size_t> i(0, std::size(specials) - 1);
    return specials[i(rng)];
  }
};

struct Outcomes {
  int ok = 0, refused = 0, failed = 0;
};

// Runs one call: a documented exception naming what it is about, or the call's own checks.
template <class F>
void probe(Outcomes& o, const char* what, F&& call) {
  INFO(what);
  try {
    call();
    ++o.ok;
  } catch (const invalid_parameter& e) {
    CHECK_MESSAGE(!e.parameter().empty(), what);
    CHECK(std::string(e.what()).rfind(e.parameter() + ": ", 0) == 0);
    ++o.refused;
  } catch (const simulation_error& e) {
    CHECK_MESSAGE(std::string(e.what()).find("t = ") != std::string::npos, e.what());
    ++o.failed;
  } catch (const std::exception& e) {
    FAIL_CHECK(what << ": undocumented exception: " << e.what());
  }
}

template <class V>
bool finite(const V& v) {
  return v.allFinite();
}

Vector3<double> vec3(Hostile& h) {
  return Vector3<double>(h(), h(), h());
}

}  // namespace

TEST_CASE("fuzz: vehicle parts refuse bad values by name or build finite matrices") {
  Hostile h;
  Outcomes o;
  const auto preset = presets::fang2021();
  for (int i = 0; i < 300; ++i) {
    probe(o, "RigidBody", [&] {
      Matrix3<double> I = Matrix3<double>::Identity() * h.mild();
      I(0, 1) = I(1, 0) = h.mild() * 0.01;
      const RigidBody<double> rb(h.mild(), I, vec3(h) * 1e-3);
      CHECK(finite(rb.mass_matrix()));
    });
    probe(o, "AddedMass", [&] {
      Matrix6<double> M = Matrix6<double>::Zero();
      for (int k = 0; k < 6; ++k) M(k, k) = h.mild();
      const AddedMass<double> a(M);
      CHECK(finite(a.matrix()));
    });
    probe(o, "Damping::set", [&] {
      Damping<double> d = preset.damping();
      d.set("X_uu", h());
      d.validate();
      CHECK(std::isfinite(d.X_uu));
    });
    probe(o, "Restoring", [&] {
      Restoring<double> g;
      g.weight = h();
      g.buoyancy = h();
      g.validate();
      CHECK(std::isfinite(g.weight));
    });
    probe(o, "Current", [&] {
      const Current<double> c{vec3(h)};
      c.validate();
      CHECK(finite(c.velocity));
    });
    probe(o, "ThrusterArray", [&] {
      std::array<Thruster<double>, 4> t{};
      for (auto& x : t) {
        x.position = vec3(h);
        x.direction = vec3(h);
      }
      const ThrusterArray<double, 4> a(t);
      CHECK(finite(a.matrix()));
    });
    probe(o, "Vehicle::with_damping", [&] {
      Damping<double> d = preset.damping();
      d.N_r_absr = h();
      const auto v = preset.with_damping(d);
      CHECK(std::isfinite(v.damping().N_r_absr));
    });
  }
  CHECK(o.ok > 0);
  CHECK(o.refused > 0);
}

TEST_CASE(
    "fuzz: models, inputs, steppers and simulate: refused by name, failed with the time, "
    "or finite") {
  Hostile h;
  Outcomes o;
  const auto preset = presets::fang2021();
  for (int i = 0; i < 150; ++i) {
    probe(o, "model with a current, simulated", [&] {
      const SurgeYaw<> m(preset, Current<double>{vec3(h)});
      auto sys = make_system(m, Vector4<double>(1, 1, 0, 0));
      const auto r = simulate(steppers::rk4<SurgeYaw<>>{}, sys, SurgeYaw<>::make_state(), 0.0, 1.0,
                              0.01, NullObserver{});
      CHECK(finite(r.state));  // or a simulation_error naming the time
    });
    probe(o, "make_system with a run-time sized force vector", [&] {
      std::uniform_int_distribution<int> n(0, 7);
      Eigen::VectorXd f = Eigen::VectorXd::Constant(n(h.rng), 1.0);
      const SurgeYaw<> m(preset);
      auto sys = make_system(m, f);
      SurgeYaw<>::state_type dx;
      sys(SurgeYaw<>::make_state(), dx, 0.0);
      CHECK(f.size() == 4);  // any other size must have been refused
      CHECK(finite(dx));
    });
    probe(o, "make_controlled / make_dense tolerances", [&] {
      const double a = h(), r = h();
      auto c = steppers::make_controlled<steppers::cash_karp54<Surge<>>>(a, r);
      auto d = steppers::make_dense<steppers::dopri5<Surge<>>>(a, r);
      (void)c;
      (void)d;
      CHECK((a > 0 && std::isfinite(a) && r >= 10 * std::numeric_limits<double>::epsilon() &&
             std::isfinite(r)));
    });
    probe(o, "simulate rk4 with hostile times and forces", [&] {
      const Surge<> m(preset);
      auto sys = make_system(m, Vector4<double>(h(), 1.0, 0, 0));
      SimulationOptions opt;
      opt.max_steps = 20000;
      const double t0 = h() * 1e-3, t1 = t0 + h(), dt = h();
      const auto r = simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), t0, t1, dt,
                              NullObserver{}, opt);
      CHECK(finite(r.state));
      CHECK(r.steps <= opt.max_steps);
      CHECK(std::isfinite(r.time));
    });
    probe(o, "simulate dopri5 (dense) with hostile tolerances and interval", [&] {
      const SurgeYaw<> m(preset);
      auto sys = make_system(m, Vector4<double>(10, -5, 0, 0));
      SimulationOptions opt;
      opt.max_steps = 5000;
      auto s = steppers::make_dense<steppers::dopri5<SurgeYaw<>>>(h(), h());
      const auto r =
          simulate(s, sys, SurgeYaw<>::make_state(), 0.0, std::abs(h()), h(), NullObserver{}, opt);
      CHECK(finite(r.state));
      CHECK(r.steps <= opt.max_steps);
    });
    probe(o, "simulate controlled with hostile initial step", [&] {
      const SurgeYaw<> m(preset);
      auto sys = make_system(m, Vector4<double>(10, -5, 0, 0));
      SimulationOptions opt;
      opt.max_steps = 5000;
      opt.initial_step = h();
      opt.min_relative_step = std::abs(h()) * 1e-12;
      auto s = steppers::make_controlled<steppers::cash_karp54<SurgeYaw<>>>(1e-9, 1e-6);
      const auto r =
          simulate(s, sys, SurgeYaw<>::make_state(), 0.0, 10.0, 1.0, NullObserver{}, opt);
      CHECK(finite(r.state));
    });
  }
  CHECK(o.ok > 0);
  CHECK(o.refused > 0);
  CHECK(o.failed > 0);
}

TEST_CASE("fuzz: simulate refuses what it cannot do, naming the parameter") {
  const Surge<> m(presets::fang2021());
  auto sys = make_system(m, Vector4<double>(1, 1, 0, 0));
  const auto x0 = Surge<>::make_state();
  auto param = [&](double t0, double t1, double dt) -> std::string {
    try {
      (void)simulate(steppers::rk4<Surge<>>{}, sys, x0, t0, t1, dt, NullObserver{});
    } catch (const invalid_parameter& e) {
      return e.parameter();
    }
    return "";
  };
  CHECK(param(0, kInf, 1e-3) == "t1");
  CHECK(param(0, kNan, 1e-3) == "t1");
  CHECK(param(-kInf, 1, 1e-3) == "t0");
  CHECK(param(0, 1e6, 1e-9) == "max_steps");  // (t1 - t0) / dt = 1e15 intervals
  CHECK(param(0, 1e30, 1e-3) == "dt");        // t + dt == t at t = 1e30
  CHECK(param(1e30, 1e30 + 1e14, 1e-3) == "dt");
  CHECK(param(0, 1, 0) == "dt");
  CHECK(param(0, 1, std::numeric_limits<double>::denorm_min()) == "dt");
  // An unreachable tolerance given to odeint directly (no make_controlled check) is still
  // bounded: the step falls below min_relative_step * |t|, or the rejections run out.
  const SurgeYaw<> sy(presets::fang2021());
  auto sys2 = make_system(sy, Vector4<double>(10, -5, 0, 0));
  auto raw =
      boost::numeric::odeint::make_dense_output(1e-300, 1e-300, steppers::dopri5<SurgeYaw<>>{});
  CHECK_THROWS_AS(simulate(raw, sys2, SurgeYaw<>::make_state(), 0.0, 10.0, 1.0, NullObserver{}),
                  simulation_error);
  auto raw_c =
      boost::numeric::odeint::make_controlled(1e-300, 1e-300, steppers::cash_karp54<SurgeYaw<>>{});
  CHECK_THROWS_AS(simulate(raw_c, sys2, SurgeYaw<>::make_state(), 0.0, 10.0, 1.0, NullObserver{}),
                  simulation_error);
}

TEST_CASE(
    "fuzz: trim, maps and identification: a status or a finite result, never NaN as "
    "converged") {
  using namespace lumbricus::analysis;
  Hostile h;
  Outcomes o;
  const auto preset = presets::fang2021();
  for (int i = 0; i < 60; ++i) {
    probe(o, "trim with hostile forces and current", [&] {
      const Planar<> m(preset, Current<double>{Vector3<double>(h(), 0, 0)});
      const auto r = trim(m, Vector4<double>(h(), h(), 0, 0));
      if (r.converged()) {
        CHECK(finite(r.velocity));
        CHECK(finite(r.eigenvalues));
        CHECK(r.stability != Stability::unknown);
      } else {
        CHECK(!r.message.empty());
        if (r.status != TrimStatus::not_stationary) CHECK(r.stability == Stability::unknown);
      }
    });
    probe(o, "turning_map on a hostile grid", [&] {
      std::uniform_int_distribution<unsigned> th(0, 4);
      const auto map = turning_map(SurgeYaw<>(preset), {h(), 1.0}, {h()}, {th(h.rng), {}});
      for (const auto& c : map.cells)
        if (c.status == TrimStatus::converged) CHECK(std::isfinite(c.u));
    });
    probe(o, "coupled_force_speeds", [&] {
      const auto pts = coupled_force_speeds(Surge<>(preset), Heave<>(preset), {h(), h()});
      for (const auto& p : pts)
        if (p.horizontal_status == TrimStatus::converged) CHECK(std::isfinite(p.horizontal_speed));
    });
    probe(o, "linspace", [&] {
      std::uniform_int_distribution<std::size_t> n(0, 5);
      const auto v = linspace(h(), h(), n(h.rng));
      for (double x : v) CHECK(std::isfinite(x));
    });
    probe(o, "identify_damping with hostile trials", [&] {
      const SixDof<> prior(preset);
      const std::vector<SteadyTrial> trials{forward_trial(h(), h()), sinking_trial(h(), h())};
      const auto r = identify_damping(prior, trials, {"X_uu", "Z_w|w|"});
      if (r.ok()) CHECK(finite(r.values));
    });
    probe(o, "closed forms", [&] {
      const auto v = surge_steady_speed(preset.damping(), h());
      if (v) CHECK(std::isfinite(*v));
    });
  }
  CHECK(o.ok > 0);
  CHECK(o.refused > 0);
}

TEST_CASE("fuzz: gait, pipe crawler, transition and real-time loop") {
  Hostile h;
  Outcomes o;
  for (int i = 0; i < 300; ++i) {
    probe(o, "GaitParameters with extreme counts", [&] {
      const GaitParameters g(h.integer(), h.integer(), h.integer(), h.integer());
      CHECK(g.free_segments() >= 0);
      CHECK(g.block_size() >= 2);
    });
    probe(o, "GaitKinematics::sample at hostile times", [&] {
      // Drawn in one order for every compiler (arguments are evaluated in an unspecified order;
      // GCC's right to left gave these draws).
      const double efficiency = h(), dt = h(), dl = h();
      const GaitKinematics<double> k(GaitParameters(6, 1, 1, 1), dl, dt, efficiency);
      const auto s = k.sample(h());
      CHECK(std::isfinite(s.head));
      CHECK(std::isfinite(s.mean));
    });
    probe(o, "GaitSchedule::state", [&] {
      const GaitSchedule s(GaitParameters(6, 1, 1, 1));
      (void)s.state(h.integer(), static_cast<std::int64_t>(h.integer()));
    });
    probe(o, "SegmentGeometry and PipeCrawler", [&] {
      const SegmentGeometry<double> geo(h.mild(), h.mild(), h.mild());
      const PipeCrawler<double> c(GaitParameters(6, 1, 1, 1), geo, h.mild() * 0.01, h.mild(),
                                  h.mild());
      CHECK(std::isfinite(c.average_speed()));
    });
  }
  GaitKinematics<double> far(GaitParameters(6, 1, 1, 1), 0.02, 1.0);
  CHECK_THROWS_WITH_AS((void)far.sample(1e30), doctest::Contains("t: must be at most"),
                       invalid_parameter);
  CHECK(std::isfinite(far.sample(1e12).head));
  CHECK_THROWS_WITH_AS(GaitParameters(6, 1, INT_MAX, 1), doctest::Contains("N: segments must"),
                       invalid_parameter);

  for (int i = 0; i < 8; ++i) {
    probe(o, "Transition with a hostile swim", [&] {
      const auto t = fang2021_transition::transition<SurgeYaw<>>(std::abs(h()) * 1e-5, 0.05);
      const auto tr = t.run(fang2021_transition::forward_forces());
      CHECK(std::isfinite(tr.end_time));
      CHECK(tr.end_time >= t.expanded_time());
    });
  }
  CHECK_THROWS_WITH_AS((void)fang2021_transition::transition<SurgeYaw<>>(1e300),
                       doctest::Contains("swim_duration"), invalid_parameter);

  for (int i = 0; i < 60; ++i) {
    probe(o, "RealtimeLoop with a hostile tick and start", [&] {
      const SurgeYaw<> m(presets::fang2021());
      RealtimeOptions opt;
      opt.tick = h();
      opt.measure = false;
      SurgeYaw<>::state_type x0 = SurgeYaw<>::make_state();
      x0(3) = h();
      RealtimeLoop<SurgeYaw<>> loop(m, x0, 0.0, opt);
      (void)loop.run(
          20, [](double, const SurgeYaw<>::state_type&) { return Vector4<double>(10, -5, 0, 0); });
      CHECK(finite(loop.state()));
    });
  }
  CHECK(o.ok > 0);
  CHECK(o.refused > 0);
}

TEST_CASE("fuzz: CSV writers report a full disk and never leave a partial row") {
  bool reported = false;
  try {
    CsvObserver<Surge<>> csv("/dev/full");
    for (int i = 0; i < 100000; ++i) csv(Surge<>::make_state(), 0.001 * i);
    csv.close();
  } catch (const io_error& e) {
    reported = std::string(e.what()).find("/dev/full") != std::string::npos;
  }
  CHECK(reported);
  CHECK_THROWS_AS(CsvFile("", "h"), invalid_parameter);
  CHECK_THROWS_AS(CsvFile("/nonexistent-dir/x.csv", "h"), invalid_parameter);
  CsvFile f("/dev/full", {}, "path");
  f.row("1,2");
  CHECK_THROWS_AS(f.flush(), io_error);
  CHECK_THROWS_AS(f.row("a\nb"), invalid_parameter);
}

TEST_CASE("csv: one number format (10 digits, no negative zero, inf / nan spelled) and rows") {
  auto num = [](double x) {
    char buf[csv_number_size + 1];
    return std::string(buf, static_cast<std::size_t>(csv_number(buf, x)));
  };
  CHECK(num(1.0797123456789) == "1.079712346");  // rounded to 10 significant digits
  CHECK(num(0.1) == "0.1");
  CHECK(num(-0.0) == "0");
  CHECK(num(3.0) == "3");
  CHECK(num(1e-300) == "1e-300");
  CHECK(num(-1.7976931348623157e308) == "-1.797693135e+308");
  CHECK(num(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(num(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(num(-std::numeric_limits<double>::quiet_NaN()) == "nan");
  // 10 significant digits: read back, a number is within half a unit of its 10th digit.
  const double x = 2.0 / 3.0;
  CHECK(std::abs(std::strtod(num(x).c_str(), nullptr) - x) <= 5e-10 * x);

  CsvRow row;
  row.number(1.5).text("swimming").number(-0.0);
  CHECK(row.view() == "1.5,swimming,0");
  row.clear();
  CHECK(row.view().empty());
  const std::size_t before = lumbricus::test::allocations();
  for (int i = 0; i < 80; ++i) row.number(-1.234567891e-100);  // 80 x 17 characters
  CHECK(lumbricus::test::allocations() == before);             // built in place
  CHECK_THROWS_AS(
      [&] {
        for (int i = 0; i < 400; ++i) row.number(1.0);
      }(),
      invalid_parameter);  // past CsvRow::capacity: refused, never truncated
}

TEST_CASE(
    "the guards cost no allocation: rk4 and dopri5 runs allocate nothing, bulirsch-stoer "
    "does (as the README says)") {
  const SurgeYaw<> m(presets::fang2021());
  auto sys = make_system(m, Vector4<double>(10, -5, 0, 0));
  const auto x0 = SurgeYaw<>::make_state();
  steppers::rk4<SurgeYaw<>> rk4;
  auto dopri = steppers::make_dense<steppers::dopri5<SurgeYaw<>>>(1e-9, 1e-6);
  auto ck = steppers::make_controlled<steppers::cash_karp54<SurgeYaw<>>>(1e-9, 1e-6);
  steppers::bulirsch_stoer<SurgeYaw<>> bs(1e-9, 1e-6);
  auto count = [&](auto& stepper) {
    const std::size_t before = lumbricus::test::allocations();
    const auto r = simulate(stepper, sys, x0, 0.0, 60.0, 0.01, NullObserver{});
    CHECK(finite(r.state));
    return lumbricus::test::allocations() - before;
  };
  CHECK(count(rk4) == 0);
  CHECK(count(dopri) == 0);
  CHECK(count(ck) == 0);
  const std::size_t bs_allocations = count(bs);
  MESSAGE("bulirsch-stoer, 60 s circle at dt = 0.01: " << bs_allocations << " allocations");
  CHECK(bs_allocations > 1000);  // its extrapolation tables are std::vectors of states
}
