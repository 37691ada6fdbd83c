// Closed loop: sampled-data control in simulate() and RealtimeLoop.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include <lumbricus/lumbricus.hpp>

// Counts every global operator new (program-wide, valid under ASan too).
#include "../support/allocation_counter.hpp"
#include "../support/type_names.hpp"

using namespace lumbricus;

namespace {
const Vehicle<double, 4> kVehicle = presets::fang2021<double>();

// A surge-speed PI loop with its integrator inside: u_ref = 0.3 m/s, thrust split on F_L, F_R.
struct SurgePI {
  double integral = 0.0, period = 0.1;
  std::vector<double> times;
  template <class State>
  Vector4<double> operator()(double t, const State& x) {
    times.push_back(t);
    const double e = 0.3 - x(1);
    integral += e * period;
    const double F = 4.0 * e + 2.0 * integral;
    return Vector4<double>(F / 2, F / 2, 0, 0);
  }
};
}  // namespace

// Runs the surge PI loop sampled at 10 Hz for 10 s under a stepper.
template <class Stepper>
void check_sampled_once_per_period(Stepper stepper, double step) {
  const Surge<> m(kVehicle);
  SurgePI pi;
  std::size_t observed = 0;
  SampledOptions opt;
  opt.step = step;
  const auto res = simulate_sampled(
      m, pi, stepper, Surge<>::make_state(), 0.0, 10.0, 0.1,
      [&](const auto&, double, const Vector4<double>&) { ++observed; }, opt);
  REQUIRE(pi.times.size() == 100);
  CHECK(res.samples == 100);
  CHECK(observed == 101);
  for (std::size_t k = 0; k < pi.times.size(); ++k)
    CHECK(pi.times[k] == doctest::Approx(0.1 * double(k)).epsilon(1e-12));
  CHECK(res.time == 10.0);
  CHECK(res.steps >= 100);  // at least one step per period: adaptive steps stop at the samples
  CHECK(std::abs(get<Surge<>, Dof::u>(res.state) - 0.3) <
        0.01);  // the PI loop is near its set-point
}

TEST_CASE("a sampled controller is called once per period under every stepper category") {
  using S = steppers::dopri5<Surge<>>;
  // 0.03 s does not divide the period: the integration step is independent of the rate.
  SUBCASE("plain rk4") {
    check_sampled_once_per_period(steppers::rk4<Surge<>>{}, 0.03);
  }
  SUBCASE("plain dopri5") {
    check_sampled_once_per_period(S{}, 0.03);
  }
  SUBCASE("controlled dopri5") {
    check_sampled_once_per_period(steppers::make_controlled<S>(1e-10, 1e-10), 0.0);
  }
  SUBCASE("dense-output dopri5") {
    check_sampled_once_per_period(steppers::make_dense<S>(1e-10, 1e-10), 0.0);
  }
  SUBCASE("bulirsch-stoer") {
    check_sampled_once_per_period(steppers::bulirsch_stoer<Surge<>>(1e-10, 1e-10), 0.0);
  }
}

TEST_CASE("a PI loop with a state gives the same trajectory under rk4 and dopri5") {
  const Surge<> m(kVehicle);
  SurgePI a, b;
  std::vector<double> ua, ub;
  SampledOptions fine;
  fine.step = 0.005;
  const auto ra = simulate_sampled(
      m, a, steppers::rk4<Surge<>>{}, Surge<>::make_state(), 0.0, 20.0, 0.1,
      [&](const auto& x, double, const Vector4<double>&) { ua.push_back(x(1)); }, fine);
  const auto rb = simulate_sampled(
      m, b, steppers::make_dense<steppers::dopri5<Surge<>>>(1e-12, 1e-12), Surge<>::make_state(),
      0.0, 20.0, 0.1, [&](const auto& x, double, const Vector4<double>&) { ub.push_back(x(1)); });
  REQUIRE(ua.size() == ub.size());
  double worst = 0;
  for (std::size_t k = 0; k < ua.size(); ++k) worst = std::max(worst, std::abs(ua[k] - ub[k]));
  CHECK(worst < 1e-9);
  CHECK(a.integral == doctest::Approx(b.integral).epsilon(1e-9));
  CHECK(ra.state(0) == doctest::Approx(rb.state(0)).epsilon(1e-9));
  // The same law as a continuous feedback input is evaluated at every rk4 stage: its
  // integrator runs four times too fast, and the trajectory is a different one.
  SurgePI c;
  auto sys = make_system(m, [&](double t, const Surge<>::state_type& x) { return c(t, x); });
  const auto rc = simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), 0.0, 20.0, 0.1,
                           NullObserver{});
  CHECK(c.times.size() == 800);
  CHECK(std::abs(rc.state(0) - ra.state(0)) > 1e-3);
}

TEST_CASE("RealtimeLoop: a controller at its own rate is called once per sample period") {
  const Surge<> m(kVehicle);
  for (const double tick : {0.01, 0.008}) {  // 0.008 s splits every other tick
    RealtimeOptions o;
    o.tick = tick;
    o.sample_period = 0.1;
    o.measure = false;
    RealtimeLoop<Surge<>> loop(m, Surge<>::make_state(), 0.0, o);
    SurgePI pi;
    const auto n = static_cast<std::uint64_t>(std::llround(10.0 / tick));
    loop.run(n, pi);
    REQUIRE(pi.times.size() == 100);
    CHECK(loop.samples() == 100);
    for (std::size_t k = 0; k < pi.times.size(); ++k)
      CHECK(pi.times[k] == doctest::Approx(0.1 * double(k)).epsilon(1e-12));
    // Same zero-order hold as simulate_sampled with the same step: the same trajectory.
    SurgePI ref;
    SampledOptions so;
    so.step = tick;
    const auto r = simulate_sampled(m, ref, steppers::rk4<Surge<>>{}, Surge<>::make_state(), 0.0,
                                    10.0, 0.1, NullObserver{}, so);
    CHECK(loop.state()(1) == doctest::Approx(r.state(1)).epsilon(1e-8));
    CHECK(loop.state()(0) == doctest::Approx(r.state(0)).epsilon(1e-8));
  }
}

// ---------------------------------------------------------------------------------------------
// Control kit: angles, PID, pole placement, reference models, sensors.

TEST_CASE("ssa is the smallest signed angle and saturate clamps") {
  using control::ssa;
  const double pi = std::numbers::pi;
  CHECK(ssa(0.0) == 0.0);
  CHECK(ssa(1.5 * pi) == doctest::Approx(-0.5 * pi));
  CHECK(ssa(-1.5 * pi) == doctest::Approx(0.5 * pi));
  CHECK(ssa(pi) == doctest::Approx(-pi));  // [-pi, pi)
  CHECK(ssa(7 * pi + 0.1) == doctest::Approx(-pi + 0.1));
  // The short way round: from 350 deg to 10 deg is +20 deg.
  CHECK(ssa((10.0 - 350.0) * pi / 180) == doctest::Approx(20.0 * pi / 180));
  CHECK(control::saturate(3.0, -1.0, 2.0) == 2.0);
  CHECK(control::saturate(-3.0, 1.5) == -1.5);
  CHECK(control::saturate(0.5, 1.5) == 0.5);
}

TEST_CASE("PID anti-windup bounds the integrator under saturation and leaves it at once") {
  // A large error held for 100 s against an output limit of 1: the integral never exceeds
  // the limit, and the output leaves saturation in the first sample after the error reverses.
  for (const double tt : {0.0, 2.0}) {  // conditional integration, back-calculation
    control::PidSettings<double> s;
    s.lower = -1.0;
    s.upper = 1.0;
    s.tracking_time = tt;
    control::Pid<double> pid(control::PidGains<double>{0.5, 0.5, 0.0}, s);
    control::Pid<double> naive(control::PidGains<double>{0.5, 0.5, 0.0});  // no limits
    double naive_integral = 0;
    for (int k = 0; k < 1000; ++k) {
      const double u = pid.update_with_rate(10.0, 0.0, 0.0, 0.1);
      CHECK(u == 1.0);
      CHECK(std::abs(pid.integral()) <= 1.0);
      naive.update_with_rate(10.0, 0.0, 0.0, 0.1);
      naive_integral = naive.integral();
    }
    CHECK(naive_integral == doctest::Approx(500.0));  // without limits it winds up to 500
    const double u = pid.update_with_rate(-1.0, 0.0, 0.0, 0.1);  // error reverses
    CHECK(u < 1.0);
  }
  // Derivative on the measurement: a set-point step gives no kick, a measured rate does.
  control::Pid<double> pd(control::PidGains<double>{1.0, 0.0, 2.0});
  CHECK(pd.update(0.0, 0.0, 0.1) == 0.0);
  CHECK(pd.update(5.0, 0.0, 0.1) == doctest::Approx(5.0));  // kp e only
  CHECK(pd.update(5.0, 0.5, 0.1) == doctest::Approx(4.5 - 2.0 * 5.0));
  // The derivative filter: a first-order low-pass of time constant T_f on the rate.
  control::PidSettings<double> fs;
  fs.derivative_filter = 1.0;
  control::Pid<double> f(control::PidGains<double>{0.0, 0.0, 1.0}, fs);
  f.update_with_rate(0.0, 0.0, 0.0, 0.01);
  for (int k = 0; k < 100; ++k) f.update_with_rate(0.0, 0.0, 1.0, 0.01);  // unit rate step for 1 s
  CHECK(f.filtered_rate() == doctest::Approx(1.0 - std::exp(-1.0)).epsilon(0.01));
  CHECK_THROWS_AS(control::Pid<double>(control::PidGains<double>{-1.0, 0.0, 0.0}),
                  invalid_parameter);
}

TEST_CASE("pole placement: the closed loop of the design plant has the placed poles") {
  const control::DofPlant plant{1.146, 0.3};
  const control::PoleSpec poles{0.8, 0.7, 0.1};
  const auto g = control::place_pid(plant, poles);
  // m s^3 + (d + kd) s^2 + kp s + ki = m (s + a)(s^2 + 2 zeta omega s + omega^2).
  const double a = 0.08, w = 0.8, z = 0.7, m = 1.146;
  CHECK((plant.damping + g.kd) / m == doctest::Approx(2 * z * w + a));
  CHECK(g.kp / m == doctest::Approx(w * w + 2 * z * w * a));
  CHECK(g.ki / m == doctest::Approx(a * w * w));
  const auto pi = control::place_pi(control::DofPlant{5.62, 2.4}, control::PoleSpec{0.5, 1.0, 0});
  CHECK((2.4 + pi.kp) / 5.62 == doctest::Approx(1.0));
  CHECK(pi.ki / 5.62 == doctest::Approx(0.25));
  CHECK_THROWS_AS((void)control::place_pid(control::DofPlant{1.0, 50.0}, poles), invalid_parameter);
}

TEST_CASE("reference models: closed form, limits, final value") {
  using control::ReferenceModel;
  using control::ReferenceSettings;
  // Order 2, critically damped, no limits: x_d = r (1 - (1 + w t) e^{-w t}).
  ReferenceModel<2> r2(ReferenceSettings<double>{0.5, 1.0});
  const double dt = 1e-3;
  for (int k = 0; k < 4000; ++k) r2.update(1.0, dt);
  CHECK(r2.state().position == doctest::Approx(1.0 - 3.0 * std::exp(-2.0)).epsilon(2e-3));
  // Order 3 is the order-2 model behind a low-pass at omega: its step response is slower.
  ReferenceModel<3> r3(ReferenceSettings<double>{0.5, 1.0});
  for (int k = 0; k < 4000; ++k) r3.update(1.0, dt);
  CHECK(r3.state().position < r2.state().position);
  for (int k = 0; k < 60000; ++k) r3.update(1.0, dt);
  CHECK(r3.state().position == doctest::Approx(1.0).epsilon(1e-6));
  // Limits: a 10 m step with 0.1 m/s and 0.05 m/s^2 becomes a ramp at 0.1 m/s.
  {
    ReferenceModel<3> lim(ReferenceSettings<double>{0.5, 1.0, 0.1, 0.05});
    double vmax = 0, amax = 0;
    for (int k = 0; k < 200000; ++k) {
      const auto& s = lim.update(10.0, dt);
      vmax = std::max(vmax, std::abs(s.velocity));
      amax = std::max(amax, std::abs(s.acceleration));
      if (k == 60000) CHECK(s.velocity == doctest::Approx(0.1));  // cruising on the limit
    }
    CHECK(vmax <= 0.1 + 1e-12);
    CHECK(amax <= 0.05 + 1e-12);
    CHECK(lim.state().position == doctest::Approx(10.0).epsilon(1e-4));
  }
  // An angle goes the short way: from 170 deg to -170 deg through 180.
  ReferenceModel<3> ang(ReferenceSettings<double>{1.0, 1.0, 1.0, 1.0, true},
                        control::Reference<double>{170.0 * std::numbers::pi / 180});
  for (int k = 0; k < 20000; ++k) ang.update(-170.0 * std::numbers::pi / 180, dt);
  CHECK(ang.state().position == doctest::Approx(-170.0 * std::numbers::pi / 180).epsilon(1e-6));
  CHECK_THROWS_AS(ReferenceModel<2>(ReferenceSettings<double>{0.0, 1.0}), invalid_parameter);
}

TEST_CASE("sensors: the generator's reference vectors, one seed one sequence, noise statistics") {
  // xoshiro256** reference outputs for the state {1, 2, 3, 4} (Blackman and Vigna's
  // reference implementation), and SplitMix64's first output for seed 0.
  auto g = control::Xoshiro256::from_state({1, 2, 3, 4});
  const std::uint64_t expected[] = {
      11520u, 0u, 1509978240u, 1215971899390074240u, 1216172134540287360u, 607988272756665600u};
  for (const std::uint64_t e : expected) CHECK(g.next() == e);
  // Seeding: the state is four SplitMix64 outputs (the first for seed 0 is 0xe220a8397b1dcdaf);
  // the outputs of seed 42 (computed independently from the published algorithms).
  control::Xoshiro256 s42(42);
  CHECK(s42.next() == 0x15780b2e0c2ec716ull);
  CHECK(s42.next() == 0x6104d9866d113a7eull);
  CHECK(s42.next() == 0xae17533239e499a1ull);
  // Normal deviates: mean 0, variance 1, reproducible, different seeds differ.
  control::Xoshiro256 a(7), b(7), c(8);
  double sum = 0, sq = 0;
  bool same = true, differ = false;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = a.normal();
    same = same && z == b.normal();
    differ = differ || z != c.normal();
    sum += z;
    sq += z * z;
  }
  CHECK(same);
  CHECK(differ);
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(sq / n == doctest::Approx(1.0).epsilon(0.01));
  // The sensor model: truth + bias + sigma N(0,1); angles wrapped.
  control::SensorSpec spec;
  spec.eta_bias(5) = 0.2;
  spec.nu_sigma(0) = 0.05;
  control::Sensors s1(spec, 3), s2(spec, 3);
  Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
  eta(5) = std::numbers::pi - 0.1;
  nu(0) = 0.3;
  double mean_u = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto m1 = s1.measure(eta, nu);
    const auto m2 = s2.measure(eta, nu);
    CHECK(m1.nu(0) == m2.nu(0));
    CHECK(m1.eta(5) == doctest::Approx(-std::numbers::pi + 0.1));  // pi + 0.1 wrapped
    CHECK(m1.eta(0) == 0.0);                                       // sigma 0: exact
    mean_u += m1.nu(0) / 10000;
  }
  CHECK(mean_u == doctest::Approx(0.3).epsilon(0.01));
  CHECK_THROWS_AS(control::Sensors(control::SensorSpec{-Vector6<double>::Ones()}),
                  invalid_parameter);
}

// ---------------------------------------------------------------------------------------------
// Autopilots: placed poles of the linearised closed loop, stabilisation, guidance.

namespace {
using control::Channel;

template <class Model>
control::ThrustAllocator<double, 4> allocator_of(const Model& m) {
  return control::ThrustAllocator<double, 4>(
      m.vehicle().thrusters(), Vector4<double>::Constant(-10), Vector4<double>::Constant(10));
}

template <class Model>
control::Autopilot autopilot_at(const Model& m, const Vector4<double>& trim_thrust,
                                const control::AutopilotChannels& ch) {
  const auto tr = analysis::trim(m, trim_thrust);
  REQUIRE(tr.converged());
  control::AutopilotConfig cfg;
  cfg.channels = ch;
  // Distinct poles (zeta < 1): a double root at zeta = 1 moves by sqrt(perturbation), which
  // would measure the conditioning of the eigenvalue problem, not the placement.
  for (auto* p : {&cfg.speed_poles, &cfg.heading_poles, &cfg.depth_poles, &cfg.pitch_poles})
    p->zeta = 0.8;
  return control::Autopilot(cfg, control::autopilot_plants(m, tr.jacobian), m.vehicle().damping(),
                            allocator_of(m));
}

// The Jacobian of the closed loop z = [x, I] -> [f(x, law(x, I)), integral_rates(x)] by
// autodiff, and its value at z (the equilibrium residual).
template <class Model>
Eigen::MatrixXd closed_loop_jacobian(const Model& m, const control::Autopilot& ap,
                                     const control::Setpoint& sp,
                                     const typename Model::state_type& x0,
                                     double* residual = nullptr) {
  constexpr int n = Model::state_size, N = n + 4;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
  using ModelAD = SwimmingModel<AD, typename Model::dofs, typename Model::attitude>;
  const ModelAD mad(m.vehicle().template cast<AD>());
  typename ModelAD::state_type x;
  Vector4<AD> I;
  for (int i = 0; i < N; ++i) {
    const AD v(i < n ? x0(i) : 0.0, N, i);
    if (i < n)
      x(i) = v;
    else
      I(i - n) = v;
  }
  const Vector6<AD> eta = ModelAD::pose(x), nu = ModelAD::velocity(x);
  typename ModelAD::state_type dx;
  mad.derivative_tau(x, ap.law(eta, nu, I, sp), dx);
  const Vector4<AD> dI = ap.integral_rates(eta, nu, sp);
  Eigen::MatrixXd J(N, N);
  double res = 0;
  for (int i = 0; i < N; ++i) {
    const AD& d = i < n ? dx(i) : dI(i - n);
    J.row(i) = d.derivatives().transpose();
    // Equilibrium of the velocities and integrals (the pose moves along the straight line).
    if (i >= Model::pose_size) res = std::max(res, std::abs(d.value()));
  }
  if (residual) *residual = res;
  return J;
}

// Distance from each placed pole of a channel to the nearest eigenvalue of J.
double worst_pole_miss(const Eigen::MatrixXd& J, const control::Autopilot& ap, Channel ch) {
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(J).eigenvalues();
  int count = 0;
  const auto placed = ap.poles(ch, count);
  double worst = 0;
  for (int k = 0; k < count; ++k) {
    double best = 1e300;
    for (int i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev(i) - placed(k)));
    worst = std::max(worst, best);
  }
  return worst;
}

double max_real(const Eigen::MatrixXd& J) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(J).eigenvalues().real().maxCoeff();
}
}  // namespace

TEST_CASE_TEMPLATE("each autopilot's linearised closed loop has the placed poles (six DOF)", Model,
                   SixDof<double, EulerAttitude>, SixDof<double, QuaternionAttitude>) {
  const Model m(kVehicle);
  double res = 0;
  SUBCASE("surge speed at 0.374 m/s: d = 2 X_uu U from the trim Jacobian") {
    const auto ap = autopilot_at(m, Vector4<double>(0.3, 0.3, 0, 0), {true, false, false, false});
    CHECK(ap.plants().surge.damping ==
          doctest::Approx(2 * kVehicle.damping().X_uu * 0.374).epsilon(1e-6));
    Vector6<double> nu = Vector6<double>::Zero();
    nu(0) = 0.374;
    const auto J = closed_loop_jacobian(m, ap, control::Setpoint{0.374, 0, 0, 0},
                                        Model::make_state(Vector6<double>::Zero(), nu), &res);
    CHECK(res < 1e-12);  // the operating point is an equilibrium of the closed loop
    CHECK(worst_pole_miss(J, ap, Channel::speed) < 1e-8);
  }
  SUBCASE("heading, depth and pitch, alone and together, hovering") {
    const control::AutopilotChannels alone[] = {{false, true, false, false},
                                                {false, false, true, false},
                                                {false, false, false, true},
                                                {true, true, true, true}};
    const Channel which[] = {Channel::heading, Channel::depth, Channel::pitch};
    for (int c = 0; c < 4; ++c) {
      const auto ap = autopilot_at(m, Vector4<double>::Zero(), alone[c]);
      Vector6<double> eta = Vector6<double>::Zero();
      eta(2) = 2.0;
      eta(5) = 0.7;
      const auto J = closed_loop_jacobian(m, ap, control::Setpoint{0.0, 0.7, 2.0, 0.0},
                                          Model::make_state(eta), &res);
      CHECK(res < 1e-12);
      for (int k = 0; k < 3; ++k)
        if (c == 3 || c == k) CHECK(worst_pole_miss(J, ap, which[k]) < 1e-6);
      if (c == 3) CHECK(worst_pole_miss(J, ap, Channel::speed) < 1e-6);
    }
  }
  SUBCASE("all four at cruise stabilise the straight line, unstable open loop") {
    const auto tr = analysis::trim(m, Vector4<double>(0.3, 0.3, 0, 0));
    CHECK(tr.stability == analysis::Stability::unstable);  // the Munk moment
    const auto ap = autopilot_at(m, Vector4<double>(0.3, 0.3, 0, 0), {true, true, true, true});
    Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
    eta(2) = 1.0;
    nu(0) = 0.374;
    const auto J = closed_loop_jacobian(m, ap, control::Setpoint{0.374, 0.0, 1.0, 0.0},
                                        Model::make_state(eta, nu), &res);
    CHECK(res < 1e-12);
    // Every mode stable or neutral (x, y, roll angle, the undamped-linearly sway/heave drift).
    CHECK(max_real(J) < 1e-7);
    // The surge loop is decoupled at any straight speed: its poles are exact.
    CHECK(worst_pole_miss(J, ap, Channel::speed) < 1e-8);
  }
}

TEST_CASE("ILOS removes the steady cross-track error in a current where LOS leaves one") {
  // A 300 m leg north at 0.3 m/s in a 0.05 m/s current from the west (pushing east): the
  // robot must crab by asin(0.05 / 0.3) = 9.6 deg. Plain LOS gets that angle only from a
  // cross-track error, e = Delta tan(crab) ~ 0.34 m; ILOS integrates it away.
  const Planar<> still(kVehicle);
  const Planar<> m = still.with_current(Current<double>{Vector3<double>(0.0, 0.05, 0.0)});
  const auto ap = autopilot_at(still, Vector4<double>(0.3, 0.3, 0, 0), {true, true, false, false});
  double e_end[2] = {0, 0};
  for (int law = 0; law < 2; ++law) {
    control::GuidanceSettings gs;
    gs.law = law == 0 ? control::GuidanceLaw::los : control::GuidanceLaw::ilos;
    gs.lookahead = 2.0;
    control::LineOfSight los({control::Waypoint{300.0, 0.0, 0.0}}, gs);
    control::AutopilotLoop<Planar<>, control::LineOfSight> loop(
        ap, allocator_of(m), control::Sensors{}, 0.1, control::Setpoint{0.3, 0, 0, 0}, los);
    double worst_late = 0;
    simulate_sampled(m, loop, steppers::rk4<Planar<>>{}, Planar<>::make_state(), 0.0, 600.0, 0.1,
                     [&](const Planar<>::state_type&, double t, const Vector4<double>&) {
                       if (t > 500)
                         worst_late = std::max(worst_late, std::abs(loop.guidance().cross_track()));
                     });
    CHECK(!loop.guidance().finished());
    e_end[law] = loop.guidance().cross_track();
    if (law == 1) CHECK(worst_late < 0.01);
  }
  CHECK(e_end[0] == doctest::Approx(2.0 * std::tan(std::asin(0.05 / 0.3))).epsilon(0.1));
  CHECK(std::abs(e_end[1]) < 0.01);
}

TEST_CASE("make_autopilot: every controllable channel, placed on the trim at the cruise speed") {
  // The channels follow the DOFs: speed always, heading with r, depth with w, pitch with q.
  constexpr auto ch_six = control::autopilot_channels<SixDof<>>();
  static_assert(ch_six.speed && ch_six.heading && ch_six.depth && ch_six.pitch);
  constexpr auto ch_vertical = control::autopilot_channels<Vertical<>>();
  static_assert(ch_vertical.speed && !ch_vertical.heading && ch_vertical.depth &&
                ch_vertical.pitch);
  const Planar<> still(kVehicle);
  control::AutopilotConfig design;
  design.heading_reference.omega = 1.0;  // kept (the mission tool's faster heading reference)
  design.channels = {false, false, true, true};  // replaced by the model's channels
  const auto [alloc, ap] = control::make_autopilot(still, 0.3, Vector4<double>::Constant(-6.0),
                                                   Vector4<double>::Constant(8.0), design);
  const auto& cfg = ap.config();
  CHECK((cfg.channels.speed && cfg.channels.heading && !cfg.channels.depth && !cfg.channels.pitch));
  CHECK(cfg.max_thrust == 6.0);  // the symmetric limit: min(min upper, -max lower)
  CHECK(cfg.heading_reference.omega == 1.0);
  CHECK(alloc.lower() == Vector4<double>::Constant(-6.0));
  CHECK(alloc.upper() == Vector4<double>::Constant(8.0));
  // Placed at the trim of 0.3 m/s: the surge plant's damping is d = 2 X_uu U there.
  CHECK(ap.plants().surge.damping ==
        doctest::Approx(2 * kVehicle.damping().X_uu * 0.3).epsilon(1e-6));
  // At the operating point (on speed, on heading) the autopilots command the drag there and
  // nothing else: the speed feed-forward X_d(0.3) balances the damping.
  control::Autopilot a = ap;
  control::Measurement meas;
  meas.nu(0) = 0.3;
  a.reset(meas);
  const Vector6<double> tau = a.update(meas, control::Setpoint{0.3, 0.0, 0.0, 0.0}, 0.1);
  CHECK(tau(0) == doctest::Approx(kVehicle.damping().term(meas.nu)(0)).epsilon(1e-12));
  CHECK(std::abs(tau(5)) < 1e-12);
  // The allocator delivers that load exactly (within the limits).
  const auto r = alloc.allocate(tau);
  CHECK(!r.saturated);
  CHECK((r.achieved - tau).norm() < 1e-12);
  // Bad input names the parameter.
  try {
    (void)control::make_autopilot(still, std::nan(""), Vector4<double>::Constant(-6.0),
                                  Vector4<double>::Constant(6.0));
    FAIL("a non-finite speed was accepted");
  } catch (const invalid_parameter& e) {
    CHECK(e.parameter() == "speed");
  }
  CHECK_THROWS_AS((void)control::make_autopilot(still, 0.3, Vector4<double>::Constant(1.0),
                                                Vector4<double>::Constant(6.0)),
                  invalid_parameter);  // lower > 0
}

TEST_CASE("the closed-loop six-DOF quaternion tick never allocates") {
  using Model = SixDof<double, QuaternionAttitude>;
  const Model m(kVehicle, Current<double>{Vector3<double>(0.05, 0.05, 0.0)});
  const Model still(kVehicle);
  const auto ap = autopilot_at(still, Vector4<double>(0.3, 0.3, 0, 0), {true, true, true, true});
  control::LineOfSight los({{20, 0, 1}, {20, 20, 1}, {0, 20, 2}, {0, 0, 1}});
  control::AutopilotLoop<Model, control::LineOfSight> loop(
      ap, allocator_of(m), control::Sensors(control::SensorSpec::typical(), 11), 0.05,
      control::Setpoint{0.3, 0, 0, 0}, los);
  RealtimeOptions o;
  o.tick = 0.01;
  o.sample_period = 0.05;
  o.measure = false;
  RealtimeLoop<Model> rt(m, Model::make_state(), 0.0, o);
  rt.step(loop);  // the first tick starts the guidance and the reference models
  const std::size_t before = lumbricus::test::allocations();
  for (int k = 0; k < 2000; ++k) rt.step(loop);
  CHECK(lumbricus::test::allocations() == before);
  CHECK(rt.samples() == 401);
  CHECK(loop.guidance().active() >= 0);
}
