// Actuators inside the state: ideal actuators reduce to the swimming model, the thrust lag's
// step response, saturation, propeller thrust vs inflow and its reaction torque, bounded J,
// fins (lift sign, stall, passivity), external loads, the expansion, autodiff, real time.
#include <doctest/doctest.h>

#include <lumbricus/lumbricus.hpp>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "../support/allocation_counter.hpp"
#include "../support/models.hpp"

using namespace lumbricus;
using namespace lumbricus::test;
using doctest::Approx;

namespace {
template <class Model>
using Ideal = ActuatedModel<Model, IdealThrusters<double, 4>>;
template <class Model>
using Lagged = ActuatedModel<Model, LaggedThrusters<double, 4>>;
template <class Model>
using Propelled = ActuatedModel<Model, PropellerThrusters<double, 4>>;

// A stern rudder (stock down, chord forward) of 0.01 m^2, 0.5 m behind the centre of mass.
Fin<double> rudder() {
  Fin<double> f;
  f.position = Vector3<double>(-0.5, 0, 0);
  f.area = 0.01;
  f.servo.time_constant = 0.05;
  f.servo.limit = 0.5;
  f.servo.rate_limit = 4.0;
  return f;
}
}  // namespace

TEST_CASE("Ideal actuators reduce exactly to the swimming model") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> d(-1, 1);
  const SixDof<double, QuaternionAttitude> six(kVehicle,
                                               Current<double>{Vector3<double>(0.1, 0.2, 0)});
  const Ideal<SixDof<double, QuaternionAttitude>> act(six, IdealThrusters<double, 4>{});
  for (int k = 0; k < 20; ++k) {
    Vector6<double> eta, nu;
    for (int i = 0; i < 6; ++i) eta(i) = d(gen), nu(i) = d(gen);
    const auto x = decltype(six)::make_state(eta, nu);
    const Vector4<double> f(5 * d(gen), 5 * d(gen), d(gen), d(gen));
    decltype(six)::state_type a, b;
    six.derivative(x, f, a);
    act.derivative(x, f, b);
    CHECK(a == b);  // bit for bit
  }
  // Whole runs: the paper's circle, state for state.
  const SurgeYaw<> sy(kVehicle);
  const Ideal<SurgeYaw<>> isy(sy, IdealThrusters<double, 4>{});
  const Vector4<double> f(10, -5, 0, 0);
  CHECK(run_rk4(sy, f, SurgeYaw<>::make_state(), 20.0, 0.01) ==
        run_rk4(isy, f, Ideal<SurgeYaw<>>::make_state(), 20.0, 0.01));
}

TEST_CASE("Thrust lag: step response against its closed form, limits") {
  const Surge<> surge(kVehicle);
  const double T = 0.2;
  const Lagged<Surge<>> m(surge, presets::fang2021_lagged_thrusters(T, 100.0));
  const Vector4<double> fc(1.5, -0.5, 0, 0);
  for (double t : {0.05, 0.2, 0.7}) {
    const auto x = run_rk4(m, fc, Lagged<Surge<>>::make_state(), t, 1e-3);
    CAPTURE(t);
    CHECK(x(2) == Approx(1.5 * (1 - std::exp(-t / T))).epsilon(1e-10));
    CHECK(x(3) == Approx(-0.5 * (1 - std::exp(-t / T))).epsilon(1e-10));
    CHECK(m.thrust(x, fc)(0) == x(2));
  }
  // Magnitude and rate limits: a 10 N command with |F| <= 2 N and 4 N/s rises as a ramp
  // F = 4 t (while the lag's rate exceeds the limit) and settles at 2 N.
  FirstOrderLag<double> l{0.05, 2.0, 4.0};
  const Lagged<Surge<>> lim(surge, LaggedThrusters<double, 4>::uniform(l));
  const auto x1 =
      run_rk4(lim, Vector4<double>(10, 0, 0, 0), Lagged<Surge<>>::make_state(), 0.25, 1e-3);
  CHECK(x1(2) == Approx(1.0).epsilon(1e-9));
  const auto x2 =
      run_rk4(lim, Vector4<double>(10, 0, 0, 0), Lagged<Surge<>>::make_state(), 3.0, 1e-3);
  CHECK(x2(2) == Approx(2.0).epsilon(1e-9));
  // The lag is in the ODE: rk4 keeps it stable beyond dt = 2T, where a hand-written explicit
  // Euler update F += dt (F_c - F) / T diverges (|1 - dt/T| > 1).
  const auto x3 = run_rk4(m, fc, Lagged<Surge<>>::make_state(), 45.0, 0.45);
  CHECK(x3(2) == Approx(1.5).epsilon(1e-9));
  const auto bad = [] {
    LaggedThrusters<double, 4>::uniform(FirstOrderLag<double>{0.0}).validate();
  };
  CHECK_THROWS_WITH_AS(bad(), doctest::Contains("lag[0].time_constant"), invalid_parameter);
}

TEST_CASE("Saturation: a 2 N lag with 10,-5 settles on the ideal 2,-2 circle") {
  const SurgeYaw<> sy(kVehicle);
  const Lagged<SurgeYaw<>> sat(sy, presets::fang2021_lagged_thrusters(0.1, 2.0));
  const auto xs =
      run_rk4(sat, Vector4<double>(10, -5, 0, 0), Lagged<SurgeYaw<>>::make_state(), 120.0, 0.01);
  const auto xi = run_rk4(sy, Vector4<double>(2, -2, 0, 0), SurgeYaw<>::make_state(), 120.0, 0.01);
  CHECK((Lagged<SurgeYaw<>>::velocity(xs) - SurgeYaw<>::velocity(xi)).norm() < 1e-9);
  CHECK(xs(5) == Approx(2.0));
  CHECK(xs(6) == Approx(-2.0));
}

TEST_CASE("Propeller: thrust falls with the axial inflow relative to the water; bounded J") {
  const OpenWaterPropeller<double> p = presets::fang2021_propeller();
  const double n = 20.0, D = p.diameter, rho = p.density;
  // K_T(J) slope: dT/du_a = rho D^3 n K_T'(J), K_T'(0) = -0.27.
  const double h = 1e-6;
  CHECK((p.thrust(n, h) - p.thrust(n, -h)) / (2 * h) == Approx(rho * D * D * D * n * -0.27));
  double prev = p.thrust(n, 0.0);
  CHECK(prev == Approx(rho * std::pow(D, 4) * 0.46 * n * n));
  for (double u = 0.1; u <= 1.2; u += 0.1) {
    const double T = p.thrust(n, u);
    CHECK(T < prev);
    prev = T;
  }
  // n -> 0 in a stream: J is clamped, T and Q go to 0 continuously, no NaN.
  CHECK(p.thrust(0.0, 1.0) == 0.0);
  CHECK(p.torque(0.0, -1.0) == 0.0);
  CHECK(std::abs(p.thrust(1e-9, 1.0)) < 1e-15);
  CHECK(p.advance_ratio(0.0, 0.0) == p.J_max);
  // Reverse rotation: its own (weaker) curve; the static inverse finds the command.
  CHECK(p.thrust(-n, 0.0) == Approx(-rho * std::pow(D, 4) * 0.28 * n * n));
  CHECK(p.thrust(p.rate_for_thrust(-5.0), 0.0) == Approx(-5.0));
  CHECK(presets::fang2021_max_thrust() >= 10.0);

  // In the model: the same rotor speed gives less thrust swimming forward, and more when the
  // body is held in a head current (the inflow is relative to the water, not over ground).
  using M = Propelled<Surge<>>;
  const M still(Surge<>(kVehicle), presets::fang2021_propeller_thrusters());
  const M current(Surge<>(kVehicle, Current<double>{Vector3<double>(-0.3, 0, 0)}),
                  presets::fang2021_propeller_thrusters());
  M::state_type x = M::make_state();
  x.tail<4>() << n, n, 0, 0;
  const M::command_type c = M::command_type::Zero();
  const double T0 = still.thrust(x, c)(0);
  CHECK(T0 == Approx(p.thrust(n, 0.0)));
  // Held at rest over ground in water moving at -0.3 m/s: the swimming state holds the
  // velocity relative to the water, u_r = +0.3, which is the inflow.
  M::state_type held = x;
  held.head<2>() = Surge<>(kVehicle, Current<double>{Vector3<double>(-0.3, 0, 0)})
                       .state_from_ground(Vector6<double>::Zero(), Vector6<double>::Zero());
  CHECK(current.thrust(held, c)(0) == Approx(p.thrust(n, 0.3)));        // u_a = +0.3
  CHECK(current.velocity(held, 0.0)(0) == Approx(0.0).epsilon(1e-15));  // at rest over ground
  x(1) = 0.3;  // swimming at 0.3 m/s in still water: the same inflow
  CHECK(still.thrust(x, c)(0) == Approx(p.thrust(n, 0.3)));
  CHECK(still.thrust(x, c)(0) < T0);
}

TEST_CASE("Propeller reaction torque: roll moment signed by the rotation direction") {
  using M = Propelled<SixDof<>>;
  const M m(SixDof<>(kVehicle), presets::fang2021_propeller_thrusters());
  const OpenWaterPropeller<double> p = presets::fang2021_propeller();
  M::state_type x = M::make_state();
  const M::command_type c = M::command_type::Zero();
  x.tail<4>() << 20, 0, 0, 0;  // left propeller (right-handed) ahead
  Vector6<double> tau = m.actuator_load(x, c);
  CHECK(tau(0) == Approx(p.thrust(20, 0)));
  CHECK(tau(3) == Approx(-p.torque(20, 0)));  // K = -h Q about +x
  CHECK(tau(3) < 0);
  CHECK(tau(5) == Approx(0.0725 * p.thrust(20, 0)));  // N = F_L L_L
  x.tail<4>() << -20, 0, 0, 0;                        // reversed: the moment changes sign
  CHECK(m.actuator_load(x, c)(3) > 0);
  x.tail<4>() << 20, 20, 0, 0;  // counter-rotating pair: the reaction torques cancel
  CHECK(std::abs(m.actuator_load(x, c)(3)) < 1e-15);
  x.tail<4>() << 0, 0, 15, 0;  // front (vertical) propeller: its torque is about z (yaw)
  tau = m.actuator_load(x, c);
  CHECK(tau(5) == Approx(-p.torque(15, 0)));
  // Motor dynamics: first order towards the clamped command, dead band, n_max.
  M::state_type dx;
  M::command_type cmd;
  cmd << 100, 0.3, -10, 0;
  x.tail<4>() << 0, 0, 0, 0;
  m.derivative(x, cmd, dx);
  CHECK(dx(12) == Approx(35.0 / 0.1));  // clamped to n_max = 35 rev/s
  CHECK(dx(13) == 0.0);                 // inside the dead band
  CHECK(dx(14) == Approx(-10.0 / 0.1));
  // --thrust turned into rotor speeds by the static curve.
  const Vector4<double> n = m.thrusters().commands_for(Vector4<double>(10, -5, 0, 2));
  CHECK(p.thrust(n(0), 0) == Approx(10.0));
  CHECK(p.thrust(n(1), 0) == Approx(-5.0));
}

TEST_CASE("Fin: lift sign, stall, drag opposes the motion") {
  const Fin<double> f = rudder();
  Vector6<double> nu = Vector6<double>::Zero();
  nu(0) = 1.0;  // forward at 1 m/s
  CHECK(f.angle_of_attack(0.1, nu) == Approx(0.1));
  const Vector6<double> tau = f.load(0.1, nu);
  CHECK(tau(1) > 0);                       // lift to starboard for positive delta
  CHECK(tau(0) < 0);                       // drag
  CHECK(tau(5) == Approx(-0.5 * tau(1)));  // at the stern: N = x Y < 0
  CHECK(tau(1) == Approx(0.5 * 1000 * 0.01 * f.lift_coefficient(0.1)).epsilon(1e-12));
  const Vector6<double> neg = f.load(-0.1, nu);
  CHECK(neg(1) == Approx(-tau(1)));
  CHECK(neg(0) == Approx(tau(0)));
  // Lift coefficient: linear below stall, drops past it.
  CHECK(f.lift_coefficient(0.05) == Approx(3.0 * 0.05).epsilon(1e-6));
  CHECK(f.lift_coefficient(0.45) < f.lift_coefficient(0.33));  // past alpha_stall = 0.35
  CHECK(f.lift_coefficient(0.45) < 0.7 * 3.0 * 0.45);
  CHECK(f.lift_coefficient(-0.4) == Approx(-f.lift_coefficient(0.4)));
  CHECK(f.drag_coefficient(0.8) > f.drag_coefficient(0.1));
  // Local inflow includes omega x r: yawing at r = 1 rad/s the stern moves to port, the water
  // meets the rudder from starboard and its lift damps the yaw (N < 0).
  Vector6<double> yaw = Vector6<double>::Zero();
  yaw(0) = 1.0;
  yaw(5) = 1.0;
  CHECK(f.angle_of_attack(0.0, yaw) == Approx(std::atan2(0.5, 1.0)));
  CHECK(f.load(0.0, yaw)(5) < 0);
  // Passive: F . v <= 0 for any motion and angle.
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int k = 0; k < 200; ++k) {
    Vector6<double> v;
    for (int i = 0; i < 6; ++i) v(i) = d(gen);
    const Vector6<double> t = f.load(0.3 * d(gen), v);
    CHECK(t.dot(v) <= 1e-12);  // power of the fin load on the body
  }
  Fin<double> bad = rudder();
  bad.chord = Vector3<double>(0, 0, 1);
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("fin.chord"), invalid_parameter);
}

TEST_CASE("Passivity: with commands off the actuated model only loses energy") {
  using M = ActuatedModel<SixDof<>, PropellerThrusters<double, 4>, FinSet<double, 1>>;
  FinSet<double, 1> fins;
  fins.fins[0] = rudder();
  const M m(SixDof<>(kVehicle), presets::fang2021_propeller_thrusters(), fins);
  Vector6<double> nu;
  nu << 0.6, 0.2, -0.1, 0.5, 0.3, -0.4;
  M::state_type x = M::make_state(Vector6<double>::Zero(), nu);
  x(M::state_size - 1) = 0.3;  // the fin starts deflected: its servo returns it to 0
  auto sys = make_system(m, M::command_type::Zero().eval());
  steppers::rk4<M> rk;
  double prev = kinetic_energy(m, x);
  const double E0 = prev;
  for (int k = 0; k < 2000; ++k) {
    rk.do_step(std::ref(sys), x, 0.005 * k, 0.005);
    const double E = kinetic_energy(m, x);
    CHECK(E <= prev * (1 + 1e-12));
    prev = E;
  }
  CHECK(prev < 0.5 * E0);
  CHECK(x.segment<4>(12).norm() == 0.0);  // rotors stay at rest
}

TEST_CASE("External load through make_system, the actuated model and RealtimeLoop") {
  // A steady 0.6 N tow in surge gives the paper's forward speed, as 0.6 N of thrust does.
  const Surge<> surge(kVehicle);
  Vector6<double> tow = Vector6<double>::Zero();
  tow(0) = 0.6;
  auto sys = make_system(surge, Vector4<double>::Zero(), tow);
  const auto x = simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), 0.0, 60.0, 0.01,
                          NullObserver{})
                     .state;
  CHECK(x(1) == Approx(0.374).epsilon(1e-4));
  // State-dependent: a tether -k x - c u pulls the lagged robot back.
  const Lagged<Surge<>> lag(surge, presets::fang2021_lagged_thrusters());
  auto tether = [](double, const Lagged<Surge<>>::state_type& s) {
    Vector6<double> t = Vector6<double>::Zero();
    t(0) = -2.0 * s(0) - 3.0 * s(1);
    return t;
  };
  auto sys2 = make_system(lag, Vector4<double>(0.5, 0.5, 0, 0), tether);
  const auto x2 = simulate(steppers::rk4<Lagged<Surge<>>>{}, sys2, Lagged<Surge<>>::make_state(),
                           0.0, 200.0, 0.01, NullObserver{})
                      .state;
  CHECK(x2(0) == Approx(0.5).epsilon(1e-6));  // 1 N of thrust against 2 N/m
  // The real-time loop with the same load reproduces simulate(), and never allocates a tick.
  using Loop = RealtimeLoop<Lagged<Surge<>>, steppers::rk4<Lagged<Surge<>>>, decltype(tether)>;
  RealtimeOptions o;
  o.tick = 0.01;
  Loop loop(lag, Lagged<Surge<>>::make_state(), 0.0, o, {}, tether);
  auto ctrl = [](double, const Lagged<Surge<>>::state_type&) {
    return Vector4<double>(0.5, 0.5, 0, 0);
  };
  loop.run(10, ctrl);
  const std::size_t before = lumbricus::test::allocations();
  loop.run(19990, ctrl);
  CHECK(lumbricus::test::allocations() == before);
  CHECK((loop.state() - x2).norm() < 1e-12);
}

TEST_CASE("Expansion: the left/right propellers deliver s F while the arms unfold") {
  const auto base = presets::fang2021_actuated<SurgeYaw<>>(IdealThrusters<double, 4>{});
  const auto m = base.with_expansion(presets::fang2021_propellers(), 1.0, 2.0);
  const auto x = decltype(m)::make_state();
  const Vector4<double> c(4, 2, 0, 0);
  CHECK(m.actuator_load(x, c, 0.5)(0) == 0.0);  // folded
  CHECK(m.deployment(2.0) == Approx(0.5));
  CHECK(m.actuator_load(x, c, 2.0)(0) == Approx(0.5 * 6.0));
  CHECK(m.actuator_load(x, c, 5.0)(0) == Approx(6.0));
  CHECK(m.actuator_load(x, c, 5.0)(5) == Approx(0.0725 * 2.0));
  // Integrated: by the end of the expansion the robot has gained less speed than the
  // always-expanded one, and the ODE sees t.
  const auto xe = run_rk4(m, c, x, 3.0, 0.01);
  const auto xf = run_rk4(base, c, x, 3.0, 0.01);
  CHECK(xe(3) < xf(3));
  CHECK(xe(3) > 0.0);
  CHECK_THROWS_AS((void)base.with_expansion(presets::fang2021_propellers(), 0.0, 0.0),
                  invalid_parameter);
}

TEST_CASE("Autodiff Jacobian of the actuated model") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 9, 1>>;
  using M = ActuatedModel<SurgeYaw<AD>, LaggedThrusters<AD, 4>>;
  const M m(SurgeYaw<AD>(kVehicle.cast<AD>()),
            presets::fang2021_lagged_thrusters<double>(0.2, 100.0).cast<AD>());
  M::state_type x;
  const double v[9] = {0, 0, 0, 0.5, 0.1, 1.0, 2.0, 0, 0};
  for (int i = 0; i < 9; ++i) x(i) = AD(v[i], 9, i);
  M::command_type c = M::command_type::Constant(AD(3.0));
  M::state_type dx;
  m.derivative(x, c, dx);
  const double mu = kM + kVehicle.added_mass().matrix()(0, 0);
  CHECK(dx(3).derivatives()(5) == Approx(1.0 / mu));    // du_dot / dF_L
  CHECK(dx(5).derivatives()(5) == Approx(-1.0 / 0.2));  // dF_dot / dF = -1/T
  CHECK(dx(5).derivatives()(3) == 0.0);
}
