// Integration: every odeint stepper category through simulate(), convergence order, error
// reporting, observers, inputs.
#include <doctest/doctest.h>

#include <array>
#include <boost/numeric/odeint/integrate/integrate_const.hpp>
#include <cstdio>
#include <fstream>
#include <lumbricus/lumbricus.hpp>

#include "../support/files.hpp"

using namespace lumbricus;
using doctest::Approx;

using lumbricus::test::tmp_path;

namespace {
const auto kVehicle = presets::fang2021<double>();

// Surge closed form: u(t) = V tanh(t X_uu V / (m + lambda11)).
double surge_exact(double F, double t) {
  const double Xuu = kVehicle.damping().X_uu, M = kVehicle.mass_matrix()(0, 0);
  const double V = std::sqrt(F / Xuu);
  return V * std::tanh(t * Xuu * V / M);
}
}  // namespace

namespace {
// Whether make_system binds a model given as M (an lvalue or an rvalue), with and without a load.
template <class M>
concept binds_model = requires(M&& m) {
  make_system(std::forward<M>(m), Vector4<double>());
};
template <class M>
concept binds_model_with_load = requires(M&& m) {
  make_system(std::forward<M>(m), Vector4<double>(), Vector6<double>());
};
}  // namespace

TEST_CASE("make_system binds a model variable and refuses a temporary (it would dangle)") {
  static_assert(binds_model<const Surge<>&> && binds_model<Surge<>&>);
  static_assert(!binds_model<Surge<>> && !binds_model<const Surge<>>);
  static_assert(binds_model_with_load<const Surge<>&>);
  static_assert(!binds_model_with_load<Surge<>>);
  const Surge<> m(presets::fang2021());
  auto sys = make_system(m, Vector4<double>(1, 1, 0, 0));
  CHECK(&sys.model() == &m);  // held by reference: the variable, not a copy
}

TEST_CASE("rk4's global error falls 16x when the step halves") {
  Surge<> m(kVehicle);
  auto sys = make_system(m, Vector4<double>(2.5, 2.5, 0, 0));
  double err[4];
  const double dts[4] = {0.1, 0.05, 0.025, 0.0125};
  for (int i = 0; i < 4; ++i) {
    const auto r = simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), 0.0, 4.0, dts[i],
                            NullObserver{});
    err[i] = std::abs(get<Surge<>, Dof::u>(r.state) - surge_exact(5.0, 4.0));
  }
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(err[i] / err[i + 1] == Approx(16.0).epsilon(0.06));
  }
  // Euler is first order: 2x.
  double e1[2];
  for (int i = 0; i < 2; ++i) {
    const auto r = simulate(steppers::euler<Surge<>>{}, sys, Surge<>::make_state(), 0.0, 4.0,
                            dts[2 + i] / 10, NullObserver{});
    e1[i] = std::abs(get<Surge<>, Dof::u>(r.state) - surge_exact(5.0, 4.0));
  }
  CHECK(e1[0] / e1[1] == Approx(2.0).epsilon(0.05));
}

TEST_CASE("every stepper category plugs in and agrees within its tolerance") {
  using M = SixDof<>;
  M m(kVehicle, Current<double>{Vector3<double>(0.05, 0.02, 0)});
  auto ctrl = [](double t, const M::state_type& x) {
    // A feedback law: hold the depth at 0.5 m with the vertical propellers, turn with the rest.
    const double z = get<M, Pose::z>(x), w = get<M, Dof::w>(x);
    const double fz = 20.0 * (0.5 - z) - 20.0 * w;
    return Vector4<double>(3.0 + std::sin(t), 1.0, fz / 2, fz / 2);
  };
  auto sys = make_system(m, ctrl);
  Vector6<double> eta, nu;
  eta << 0, 0, 0, 0.05, -0.1, 0.3;
  nu << 0.2, 0, 0, 0.1, 0, 0;
  const M::state_type x0 = M::make_state(eta, nu);
  const double T = 15.0;
  const auto ref = simulate(steppers::rk4<M>{}, sys, x0, 0.0, T, 1e-3, NullObserver{}).state;

  auto dense = steppers::make_dense<steppers::dopri5<M>>(1e-10, 1e-10);
  auto ctl_dp = steppers::make_controlled<steppers::dopri5<M>>(1e-10, 1e-10);
  auto ctl_ck = steppers::make_controlled<steppers::cash_karp54<M>>(1e-10, 1e-10);
  auto ctl_f78 = steppers::make_controlled<steppers::fehlberg78<M>>(1e-10, 1e-10);
  steppers::bulirsch_stoer<M> bs(1e-10, 1e-10);
  steppers::bulirsch_stoer_dense<M> bsd(1e-10, 1e-10);
  steppers::dopri5<M> plain_dp;  // an error stepper used as a plain fixed-step stepper
  const M::state_type xs[] = {
      simulate(dense, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(ctl_dp, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(ctl_ck, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(ctl_f78, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(bs, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(bsd, sys, x0, 0.0, T, 0.1, NullObserver{}).state,
      simulate(plain_dp, sys, x0, 0.0, T, 1e-3, NullObserver{}).state,
  };
  for (const auto& x : xs) CHECK((x - ref).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(std::abs(ref(2)) > 0.05);  // a genuinely three-dimensional run
  CHECK(std::abs(M::pose(ref)(3)) > 0.01);
  // Tolerance matters: a loose run is further from the reference than a tight one.
  auto loose = steppers::make_dense<steppers::dopri5<M>>(1e-3, 1e-3);
  const auto xl = simulate(loose, sys, x0, 0.0, T, 0.1, NullObserver{}).state;
  CHECK((xl - ref).cwiseAbs().maxCoeff() > 1e-7);
  CHECK((xl - ref).cwiseAbs().maxCoeff() < 1e-1);
}

TEST_CASE("observers see t0, every dt, and t1; adaptive runs land on the observation times") {
  SurgeYaw<> m(kVehicle);
  auto sys = make_system(m, [](double) { return Vector4<double>(10, -5, 0, 0); });
  Trajectory<SurgeYaw<>> a, b;
  const auto ra = simulate(steppers::rk4<SurgeYaw<>>{}, sys, SurgeYaw<>::make_state(), 0.0, 1.05,
                           0.1, std::ref(a));
  CHECK(a.size() == 12);
  CHECK(a.times.back() == 1.05);
  CHECK(a.times[3] == Approx(0.3));
  CHECK(ra.observations == 12);
  auto c = steppers::make_controlled<steppers::cash_karp54<SurgeYaw<>>>(1e-9, 1e-9);
  simulate(c, sys, SurgeYaw<>::make_state(), 0.0, 1.05, 0.1, std::ref(b));
  REQUIRE(b.size() == 12);
  for (std::size_t i = 0; i < b.size(); ++i) {
    CHECK(b.times[i] == Approx(a.times[i]).epsilon(1e-14));
    CHECK((b.states[i] - a.states[i]).cwiseAbs().maxCoeff() < 1e-6);
  }
}

TEST_CASE("a non-finite state stops the run naming the time and the state; the CSV is complete") {
  Heave<> m(kVehicle);
  const std::string path = tmp_path("lumbricus_nan.csv");
  std::size_t rows = 0;
  {
    CsvObserver<Heave<>> csv(path);
    auto sys = make_system(m, [](double t) {
      return Vector4<double>(0, 0, t <= 1.0 ? 1.0 : std::numeric_limits<double>::quiet_NaN(), 0);
    });
    try {
      simulate(steppers::rk4<Heave<>>{}, sys, Heave<>::make_state(), 0.0, 5.0, 0.1, std::ref(csv));
      FAIL("expected a simulation_error");
    } catch (const simulation_error& e) {
      const std::string what = e.what();
      CHECK(what.find("non-finite state at t = 1.1") != std::string::npos);
      CHECK(what.find(" s: z = nan") != std::string::npos);
      CHECK(e.time() == Approx(1.1));
    }
    rows = csv.rows();
    // flushed by simulate() before rethrowing: readable while the observer is still alive
    std::ifstream in(path);
    std::string line, last;
    int n = 0;
    while (std::getline(in, line)) {
      if (n == 0) CHECK(line == "t,x,y,z,phi,theta,psi,u,v,w,p,q,r");
      last = line;
      ++n;
    }
    CHECK(n == static_cast<int>(rows) + 1);
    CHECK(last.rfind("1,", 0) == 0);  // the last good row, t = 1.0, complete
    CHECK(std::count(last.begin(), last.end(), ',') == 12);
  }
  CHECK(rows == 11);
  std::remove(path.c_str());
}

TEST_CASE("Euler attitude near theta = 90 deg stops with a clear error; the quaternion does not") {
  Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
  eta(4) = 1.2;  // pitched 69 deg nose up ...
  nu(4) = 1.0;   // ... and pitching up at 1 rad/s, without damping to stop it: a loop
  Damping<double> d;
  const auto v = kVehicle.with_damping(d);
  SixDof<> e(v);
  auto sys = make_system(e, Vector4<double>::Zero());
  try {
    simulate(steppers::rk4<SixDof<>>{}, sys, SixDof<>::make_state(eta, nu), 0.0, 5.0, 1e-4,
             NullObserver{});
    FAIL("expected a simulation_error");
  } catch (const simulation_error& err) {
    CHECK(std::string(err.what()).find("Euler attitude singular") != std::string::npos);
    CHECK(std::string(err.what()).find("QuaternionAttitude") != std::string::npos);
    CHECK(err.time() < 1.0);
  }
  SixDof<double, QuaternionAttitude> q(v);
  auto sq = make_system(q, Vector4<double>::Zero());
  const auto r = simulate(steppers::rk4<decltype(q)>{}, sq, decltype(q)::make_state(eta, nu), 0.0,
                          5.0, 1e-3, NullObserver{});
  CHECK(r.state.segment<4>(3).norm() == Approx(1.0).epsilon(1e-12));
  // Angular momentum about the pitch axis is conserved without damping: q stays ~1 rad/s.
  CHECK(decltype(q)::velocity(r.state)(4) == Approx(1.0).epsilon(0.05));
}

TEST_CASE("bad arguments to simulate() are refused by name") {
  Surge<> m(kVehicle);
  auto sys = make_system(m, Vector4<double>::Zero());
  CHECK_THROWS_WITH_AS(
      simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), 0.0, 1.0, 0.0, NullObserver{}),
      doctest::Contains("dt: must be positive"), invalid_parameter);
  CHECK_THROWS_WITH_AS(
      simulate(steppers::rk4<Surge<>>{}, sys, Surge<>::make_state(), 1.0, 0.0, 0.1, NullObserver{}),
      doctest::Contains("t1: must not be before t0"), invalid_parameter);
  CHECK_THROWS_WITH_AS(CsvObserver<Surge<>>("/nonexistent-dir/x.csv"),
                       doctest::Contains("csv: cannot open"), invalid_parameter);
}

TEST_CASE("the first adaptive trial step comes from the derivative's scale: no wasted trials") {
  SurgeYaw<> m(kVehicle);
  auto sys = make_system(m, Vector4<double>(10, -5, 0, 0));
  // The paper's circle observed once, at 60 s: the old first trial of 60 s (initial_step = dt)
  // against the starting step chosen from the derivative (the default): fewer rejected trials
  // and fewer evaluations.
  for (double tol : {1e-3, 1e-10}) {
    auto a = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(tol, tol);
    auto b = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(tol, tol);
    CHECK(a.abs_tol() == tol);
    CHECK(a.rel_tol() == tol);
    const auto ra = simulate(a, sys, SurgeYaw<>::make_state(), 0.0, 60.0, 60.0, NullObserver{});
    SimulationOptions o;
    o.initial_step = 60.0;
    const auto rb = simulate(b, sys, SurgeYaw<>::make_state(), 0.0, 60.0, 60.0, NullObserver{}, o);
    CHECK(ra.observations == 2);
    // (Some trials are still rejected later: odeint's step control growing the step.)
    CHECK(ra.rejected < rb.rejected);
    CHECK(ra.steps + ra.rejected < rb.steps + rb.rejected);
    // The first trial itself is accepted.
    auto c = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(tol, tol);
    auto x = SurgeYaw<>::make_state();
    double t = 0.0;
    double h = starting_step(sys, x, 0.0, 60.0, tol, tol, 4);
    CHECK(h < 60.0);
    CHECK(c.try_step(std::ref(sys), x, t, h) == boost::numeric::odeint::success);
    CHECK((ra.state - rb.state).cwiseAbs().maxCoeff() < 1e3 * tol);
  }
  // A given initial step is used (and checked).
  auto c = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(1e-10, 1e-10);
  SimulationOptions o;
  o.initial_step = -1;
  CHECK_THROWS_WITH_AS(simulate(c, sys, SurgeYaw<>::make_state(), 0.0, 1.0, 0.1, NullObserver{}, o),
                       doctest::Contains("initial_step"), invalid_parameter);
}

TEST_CASE("starting_step: ode45's rule in closed form, and a first trial that is accepted") {
  using X = std::array<double, 1>;
  namespace odeint = boost::numeric::odeint;
  for (double lambda : {1e-2, 1.0, 1e2, 1e4}) {
    auto decay = [lambda](const X& x, X& dxdt, double) { dxdt[0] = -lambda * x[0]; };
    for (double rtol : {1e-3, 1e-6, 1e-10}) {
      // x0 = 1 above the threshold atol / rtol = 1: rh = lambda / (0.8 rtol^(1/5)).
      const X x0{2.0};
      const double expected = 0.8 * std::pow(rtol, 0.2) / lambda;
      const double h = starting_step(decay, x0, 0.0, 1e9, rtol, rtol, 4);
      CHECK(h == Approx(expected).epsilon(1e-12));
      CHECK(starting_step(decay, x0, 0.0, 0.25 * h, rtol, rtol, 4) == 0.25 * h);  // h_max caps
      auto s = steppers::make_controlled<odeint::runge_kutta_dopri5<X>>(rtol, rtol);
      X x = x0;
      double t = 0.0, step = h;
      CHECK(s.try_step(decay, x, t, step) == odeint::success);
      CHECK(x[0] == Approx(2.0 * std::exp(-lambda * h)).epsilon(10 * rtol));
    }
  }
  // A state at rest with no derivative: the whole interval, not a division by zero.
  auto rest = [](const X&, X& dxdt, double) { dxdt[0] = 0.0; };
  CHECK(starting_step(rest, X{0.0}, 0.0, 1.0, 1e-6, 1e-6, 4) == 1.0);
}

namespace {
// n steps of `Stepper` from x0 under the forces f.
template <class Model, class Stepper>
typename Model::state_type steps_of(const Model& m, typename Model::state_type x,
                                    const typename Model::force_type& f, int n, double dt) {
  auto sys = make_system(m, f);
  Stepper s;
  for (int k = 0; k < n; ++k)
    s.do_step(std::ref(sys), x, 0.01 * k, typename Model::scalar_type(dt));
  return x;
}
// The start of the fused-against-odeint comparisons: a pose and velocity with every
// component non-zero (so no stage sum or rate is trivially zero).
template <class Model>
typename Model::state_type fused_test_state() {
  using S = typename Model::scalar_type;
  Vector6<S> eta, nu;
  eta << S(0.1), S(-0.2), S(0.3), S(0.1), S(0.2), S(0.3);
  nu << S(0.5), S(0.1), S(0.05), S(0.1), S(0.05), S(0.2);
  return Model::make_state(eta, nu);
}
template <class Model>
void check_fused_equals_odeint() {
  using S = typename Model::scalar_type;
  const Model m(kVehicle.cast<S>());
  const auto x0 = fused_test_state<Model>();
  const typename Model::force_type f(S(10), S(-5), S(1), S(0.5));
  namespace ode = boost::numeric::odeint;
  using X = typename Model::state_type;
  const X a = steps_of<Model, steppers::rk4<Model>>(m, x0, f, 500, 0.01);
  const X b = steps_of<Model, ode::runge_kutta4<X, S, X, S>>(m, x0, f, 500, 0.01);
  CHECK((a - b).cwiseAbs().maxCoeff() == S(0));
  const X c = steps_of<Model, steppers::euler<Model>>(m, x0, f, 500, 0.001);
  const X d = steps_of<Model, ode::euler<X, S, X, S>>(m, x0, f, 500, 0.001);
  CHECK((c - d).cwiseAbs().maxCoeff() == S(0));
  // The out-of-place and given-derivative forms agree with the in-place one.
  auto sys = make_system(m, f);
  steppers::rk4<Model> s;
  X in = x0, out, dxdt;
  sys(in, dxdt, S(0));
  s.do_step(std::ref(sys), in, dxdt, S(0), out, S(0.01));
  X inplace = x0;
  s.do_step(std::ref(sys), inplace, S(0), S(0.01));
  CHECK((out - inplace).cwiseAbs().maxCoeff() == S(0));
  s.do_step(std::ref(sys), in, S(0), out, S(0.01));
  CHECK((out - inplace).cwiseAbs().maxCoeff() == S(0));
  X given = x0;
  s.do_step(std::ref(sys), given, dxdt, S(0), S(0.01));
  CHECK((given - inplace).cwiseAbs().maxCoeff() == S(0));
}
}  // namespace

TEST_CASE("the fused rk4 and Euler steppers are odeint's runge_kutta4 and euler bit for bit") {
  check_fused_equals_odeint<Surge<>>();
  check_fused_equals_odeint<SurgeYaw<>>();
  check_fused_equals_odeint<SixDof<>>();
  check_fused_equals_odeint<SixDof<double, QuaternionAttitude>>();
  check_fused_equals_odeint<SixDof<float>>();
  // odeint's own integrate functions take the fused stepper (Stepper concept).
  SurgeYaw<> m(kVehicle);
  auto sys = make_system(m, Vector4<double>(10, -5, 0, 0));
  auto x = SurgeYaw<>::make_state();
  const std::size_t n = boost::numeric::odeint::integrate_const(steppers::rk4<SurgeYaw<>>{},
                                                                std::ref(sys), x, 0.0, 1.0, 0.01);
  CHECK(n == 100);
  CHECK(get<SurgeYaw<>, Dof::u>(x) > 0.1);
}

// ---- simulate(stepper, system, ...): odeint's order, temporaries, plain systems ----

namespace {
// Whether simulate accepts (stepper, system) in this order with a model state.
template <class St, class Sys>
concept simulates = requires(St&& st, Sys&& sys) {
  simulate(std::forward<St>(st), std::forward<Sys>(sys), SurgeYaw<>::make_state(), 0.0, 1.0, 0.1);
};
}  // namespace

TEST_CASE(
    "the model concepts: every swimming model is a VehicleModel, an actuated one a ForcedModel") {
  static_assert(VehicleModel<Surge<>> && VehicleModel<Heave<float>> && VehicleModel<Planar<>> &&
                VehicleModel<Vertical<>> && VehicleModel<SixDof<>> &&
                VehicleModel<SixDof<double, QuaternionAttitude, 3>>);
  using Actuated = ActuatedModel<Surge<>, LaggedThrusters<double, 4>>;
  static_assert(ForcedModel<Actuated> && CheckedModel<Actuated>);
  static_assert(!VehicleModel<Actuated>);  // no pose/velocity access of its own: not for trim()
  static_assert(!CheckedModel<Vehicle<double>> && !ForcedModel<Eigen::Vector2d>);
  const Surge<> m(kVehicle);
  static_assert(ModelSystem<decltype(make_system(m, Vector4<double>()))>);
  CHECK(ForcedModel<Surge<>>);
}

TEST_CASE("simulate: the deprecated system-first order is the same run, bit for bit") {
  using M = SurgeYaw<>;
  const M m(kVehicle);
  auto sys = make_system(m, [](double t) { return Vector4<double>(8.0 + std::sin(t), -4, 0, 0); });
  const M::state_type x0 = M::make_state();
  auto ctl = steppers::make_controlled<steppers::dopri5<M>>(1e-9, 1e-9);
  auto dense = steppers::make_dense<steppers::dopri5<M>>(1e-9, 1e-9);
  const auto a_rk4 = simulate(steppers::rk4<M>{}, sys, x0, 0.0, 20.0, 0.01, NullObserver{});
  const auto a_ctl = simulate(ctl, sys, x0, 0.0, 20.0, 0.5, NullObserver{});
  const auto a_dense = simulate(dense, sys, x0, 0.0, 20.0, 0.5, NullObserver{});
  auto ctl2 = steppers::make_controlled<steppers::dopri5<M>>(1e-9, 1e-9);
  auto dense2 = steppers::make_dense<steppers::dopri5<M>>(1e-9, 1e-9);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  const auto b_rk4 = simulate(sys, steppers::rk4<M>{}, x0, 0.0, 20.0, 0.01, NullObserver{});
  const auto b_ctl = simulate(sys, ctl2, x0, 0.0, 20.0, 0.5, NullObserver{});
  const auto b_dense = simulate(sys, dense2, x0, 0.0, 20.0, 0.5, NullObserver{});
#pragma GCC diagnostic pop
  CHECK(a_rk4.state == b_rk4.state);
  CHECK(a_ctl.state == b_ctl.state);
  CHECK(a_ctl.steps == b_ctl.steps);
  CHECK(a_ctl.rejected == b_ctl.rejected);
  CHECK(a_dense.state == b_dense.state);
  CHECK(a_dense.steps == b_dense.steps);
  CHECK(std::abs(get<M, Pose::psi>(a_rk4.state)) > 1.0);  // it turned: a run worth comparing
}

TEST_CASE("simulate: temporary steppers and temporary systems, never a system-first mix-up") {
  using M = SurgeYaw<>;
  const M m(kVehicle);
  const Vector4<double> f(6, 2, 0, 0);
  auto sys = make_system(m, f);
  steppers::rk4<M> rk;
  const auto ref = simulate(rk, sys, M::make_state(), 0.0, 10.0, 0.01).state;
  // a temporary system and a temporary stepper, the observer and options left out
  const auto tmp =
      simulate(steppers::rk4<M>{}, make_system(m, f), M::make_state(), 0.0, 10.0, 0.01);
  CHECK(tmp.state == ref);
  CHECK(tmp.observations == 1001);
  CHECK(get<Dof::u>(m, tmp.state) > 0.1);  // it moved forward
  // the contracts: a stepper first, then a system bound to a model (or a plain odeint system)
  static_assert(simulates<steppers::rk4<M>, decltype(sys)&>);
  static_assert(simulates<steppers::rk4<M>&, decltype(sys)>);
  static_assert(!simulates<decltype(sys)&, M>);  // the model is not a system
  static_assert(!simulates<M, steppers::rk4<M>>);
  static_assert(ModelSystem<decltype(sys)> && OdeintStepper<steppers::rk4<M>>);
  static_assert(OdeintStepper<std::reference_wrapper<steppers::rk4<M>>>);
  static_assert(!OdeintStepper<M> && !ModelSystem<M>);
}

TEST_CASE("simulate: a plain odeint system (harmonic oscillator) follows its closed form") {
  // x'' = -w^2 x, x(0) = 1, x'(0) = 0: x = cos(w t), x' = -w sin(w t).
  const double w = 2.0, T = 3.0;
  auto oscillator = [w](const Eigen::Vector2d& x, Eigen::Vector2d& dxdt, double) {
    dxdt(0) = x(1);
    dxdt(1) = -w * w * x(0);
  };
  using X = Eigen::Vector2d;
  static_assert(!ModelSystem<decltype(oscillator)>);
  std::size_t seen = 0;
  double last_t = -1.0;
  const auto r = simulate(steppers::fused_rk4<X, double>{}, oscillator, X(1.0, 0.0), 0.0, T, 1e-3,
                          [&](const X&, double t) {
                            ++seen;
                            last_t = t;
                          });
  CHECK(std::abs(r.state(0) - std::cos(w * T)) < 1e-10);
  CHECK(std::abs(r.state(1) + w * std::sin(w * T)) < 1e-10);
  CHECK(seen == 3001);
  CHECK(last_t == T);
  // rk4 is fourth order on it: ten times the step, about 10^4 times the error.
  const auto coarse =
      simulate(steppers::fused_rk4<X, double>{}, oscillator, X(1.0, 0.0), 0.0, T, 1e-2);
  const double e_fine = std::abs(r.state(0) - std::cos(w * T));
  const double e_coarse = std::abs(coarse.state(0) - std::cos(w * T));
  CHECK(e_coarse / e_fine > 3e3);
  CHECK(e_coarse / e_fine < 3e4);
  // an adaptive dense-output stepper, an Eigen expression as x0, a std::vector state
  namespace odeint = boost::numeric::odeint;
  auto dense = odeint::make_dense_output(1e-11, 1e-11, odeint::runge_kutta_dopri5<X>{});
  const auto rd = simulate(dense, oscillator, X::UnitX(), 0.0, T, 0.1);
  CHECK(std::abs(rd.state(0) - std::cos(w * T)) < 1e-8);
  CHECK(rd.steps > 10);
  using V = std::vector<double>;
  auto osc_v = [w](const V& x, V& dxdt, double) {
    dxdt[0] = x[1];
    dxdt[1] = -w * w * x[0];
  };
  const auto rv = simulate(odeint::runge_kutta4<V>{}, osc_v, V{1.0, 0.0}, 0.0, T, 1e-3);
  CHECK(rv.state[0] == doctest::Approx(r.state(0)).epsilon(1e-12));
}

TEST_CASE("simulate: a plain system that blows up stops naming the time and the component") {
  // x' = 1e300 x^2 from x(0) = 1: the second Euler step overflows.
  using X = Eigen::Matrix<double, 1, 1>;
  auto blowup = [](const X& x, X& dxdt, double) { dxdt(0) = 1e300 * x(0) * x(0); };
  std::size_t seen = 0;
  std::string what;
  try {
    simulate(steppers::fused_euler<X, double>{}, blowup, X(1.0), 0.0, 2.0, 0.1,
             [&](const X&, double) { ++seen; });
  } catch (const simulation_error& e) {
    what = e.what();
  }
  CHECK(what.find("non-finite state at t = 0.2") == 0);
  CHECK(what.find("x[0] = inf") != std::string::npos);
  CHECK(seen == 2);  // t = 0 and t = 0.1 were observed before the failure
}

namespace {
// The fused dopri5 against odeint's runge_kutta_dopri5: the error-stepper forms, the controlled
// and the dense-output runs through simulate(), bit for bit.
template <class Model>
void check_fused_dopri5_equals_odeint() {
  using S = typename Model::scalar_type;
  using X = typename Model::state_type;
  namespace ode = boost::numeric::odeint;
  const Model m(kVehicle.cast<S>());
  const X x0 = fused_test_state<Model>();
  auto sys = make_system(m, typename Model::force_type(S(10), S(-5), S(1), S(0.5)));
  // One error step, in place and out of place.
  steppers::dopri5<Model> f;
  steppers::odeint_dopri5<Model> o;
  X xf = x0, xo = x0, ef, eo, dxf, dxo;
  sys(x0, dxf, S(0));
  dxo = dxf;
  f.do_step(std::ref(sys), xf, dxf, S(0), S(0.05), ef);
  o.do_step(std::ref(sys), xo, dxo, S(0), S(0.05), eo);
  CHECK((xf - xo).cwiseAbs().maxCoeff() == S(0));
  CHECK((dxf - dxo).cwiseAbs().maxCoeff() == S(0));
  CHECK((ef - eo).cwiseAbs().maxCoeff() == S(0));
  CHECK(ef.cwiseAbs().maxCoeff() > S(0));  // an error estimate, not zeros
  // Controlled and dense runs with the same starting step: same steps, same states.
  const S tol = std::is_same_v<S, float> ? S(1e-5) : S(1e-9);
  auto cf = steppers::make_controlled<steppers::dopri5<Model>>(tol, tol);
  auto co = steppers::make_controlled<steppers::odeint_dopri5<Model>>(tol, tol);
  const auto rf = simulate(cf, sys, x0, S(0), S(5), S(0.5), NullObserver{});
  const auto ro = simulate(co, sys, x0, S(0), S(5), S(0.5), NullObserver{});
  CHECK(rf.steps == ro.steps);
  CHECK(rf.rejected == ro.rejected);
  CHECK((rf.state - ro.state).cwiseAbs().maxCoeff() == S(0));
  auto df = steppers::make_dense<steppers::dopri5<Model>>(tol, tol);
  auto dn = steppers::make_dense<steppers::odeint_dopri5<Model>>(tol, tol);
  const auto qf = simulate(df, sys, x0, S(0), S(5), S(0.3), NullObserver{});
  const auto qo = simulate(dn, sys, x0, S(0), S(5), S(0.3), NullObserver{});
  CHECK(qf.steps == qo.steps);
  CHECK((qf.state - qo.state).cwiseAbs().maxCoeff() == S(0));
}
}  // namespace

TEST_CASE(
    "the fused dopri5 is odeint's runge_kutta_dopri5 bit for bit (error, controlled, dense)") {
  check_fused_dopri5_equals_odeint<SurgeYaw<>>();
  check_fused_dopri5_equals_odeint<SixDof<double, QuaternionAttitude>>();
  check_fused_dopri5_equals_odeint<SixDof<float>>();
}

TEST_CASE(
    "the controlled fused dopri5 takes odeint's controlled_runge_kutta's trials bit for bit, in "
    "its three try_step forms, with max_dt, reset and initialize") {
  using Model = Planar<>;
  using X = Model::state_type;
  namespace ode = boost::numeric::odeint;
  const Model m(kVehicle);
  const X x0 = fused_test_state<Model>();
  auto sys = make_system(m, Model::force_type(10.0, -5.0, 1.0, 0.5));
  static_assert(std::is_same_v<steppers::controlled_dopri5<Model>,
                               steppers::fused_controlled_dopri5<X, double>>);
  static_assert(std::is_base_of_v<ode::explicit_controlled_stepper_fsal_tag,
                                  steppers::controlled_dopri5<Model>::stepper_category>);
  // The odeint reference: controlled_runge_kutta of runge_kutta_dopri5, default checker and
  // adjuster (odeint's make_controlled), with and without max_dt.
  auto ref = ode::make_controlled(1e-10, 1e-9, steppers::odeint_dopri5<Model>());
  auto lib = ode::make_controlled(1e-10, 1e-9, steppers::dopri5<Model>());
  static_assert(std::is_same_v<decltype(lib), steppers::controlled_dopri5<Model>>);
  // Form 1, try_step(sys, x, t, dt), from a first trial of 1 s (rejected several times).
  X xl = x0, xr = x0;
  double tl = 0.0, tr = 0.0, hl = 1.0, hr = 1.0;
  int rejected = 0, accepted = 0;
  while (accepted < 300) {
    const auto a = lib.try_step(std::ref(sys), xl, tl, hl);
    const auto b = ref.try_step(std::ref(sys), xr, tr, hr);
    REQUIRE(a == b);
    CHECK(hl == hr);
    CHECK(tl == tr);
    CHECK((xl - xr).cwiseAbs().maxCoeff() == 0.0);
    (a == ode::success ? accepted : rejected) += 1;
  }
  CHECK(rejected >= 3);  // the 1 s trial was cut back: the decrease path ran
  CHECK(lib.is_initialized());
  // reset(): the next form-1 trial from another state evaluates its derivative (without the
  // reset it would reuse the kept one of xl).
  lib.reset();
  ref.reset();
  CHECK_FALSE(lib.is_initialized());
  {
    X a = x0, b = x0;
    double ta = tl, tb = tr, ha = 1e-3, hb = 1e-3;
    REQUIRE(lib.try_step(std::ref(sys), a, ta, ha) == ref.try_step(std::ref(sys), b, tb, hb));
    CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
    CHECK(ha == hb);
    lib.reset();
    ref.reset();
  }
  // Form 3, try_step(sys, x, dxdt, t, dt): x and dxdt advance together on success.
  X dl, dr;
  sys(xl, dl, tl);
  dr = dl;
  for (int i = 0; i < 50; ++i) {
    const auto a = lib.try_step(std::ref(sys), xl, dl, tl, hl);
    const auto b = ref.try_step(std::ref(sys), xr, dr, tr, hr);
    REQUIRE(a == b);
    CHECK(hl == hr);
    CHECK(tl == tr);
    CHECK((xl - xr).cwiseAbs().maxCoeff() == 0.0);
    CHECK((dl - dr).cwiseAbs().maxCoeff() == 0.0);
  }
  X d_check;
  sys(xl, d_check, tl);
  CHECK((dl - d_check).cwiseAbs().maxCoeff() == 0.0);  // FSAL: the kept derivative is f(x)
  // Form 4, out of place, a rejected then an accepted trial: the same dt, t, out and dxdt_out
  // as odeint's (a rejected trial leaves t alone; out holds its result, not to be taken).
  {
    X ol, dol, orr, dor;
    double t4l = tl, t4r = tr, h4l = 5.0, h4r = 5.0;
    REQUIRE(lib.try_step(std::ref(sys), xl, dl, t4l, ol, dol, h4l) == ode::fail);
    REQUIRE(ref.try_step(std::ref(sys), xr, dr, t4r, orr, dor, h4r) == ode::fail);
    CHECK(t4l == tl);
    CHECK(h4l == h4r);
    CHECK(h4l >= 1.0);  // shrunk by at most 5x
    CHECK(h4l < 5.0);
    h4l = h4r = 1e-3;
    REQUIRE(lib.try_step(std::ref(sys), xl, dl, t4l, ol, dol, h4l) == ode::success);
    REQUIRE(ref.try_step(std::ref(sys), xr, dr, t4r, orr, dor, h4r) == ode::success);
    CHECK(t4l == t4r);
    CHECK(h4l == h4r);
    CHECK((ol - orr).cwiseAbs().maxCoeff() == 0.0);
    CHECK((dol - dor).cwiseAbs().maxCoeff() == 0.0);
  }
  // initialize(dxdt) keeps a given derivative: the next form-1 trial uses it (a perturbed one
  // here, so that a controller that ignored it would differ).
  auto lib2 = ode::make_controlled(1e-10, 1e-9, steppers::dopri5<Model>());
  auto ref2 = ode::make_controlled(1e-10, 1e-9, steppers::odeint_dopri5<Model>());
  X d0;
  sys(x0, d0, 0.0);
  d0 *= 1.5;
  lib2.initialize(d0);
  ref2.initialize(d0);
  CHECK(lib2.is_initialized());
  X a2 = x0, b2 = x0, c2 = x0;
  double ta2 = 0.0, tb2 = 0.0, ha2 = 1e-3, hb2 = 1e-3;
  CHECK(lib2.try_step(std::ref(sys), a2, ta2, ha2) == ref2.try_step(std::ref(sys), b2, tb2, hb2));
  CHECK((a2 - b2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(ha2 == hb2);
  auto lib3 = ode::make_controlled(1e-10, 1e-9, steppers::dopri5<Model>());
  double tc2 = 0.0, hc2 = 1e-3;
  lib3.try_step(std::ref(sys), c2, tc2, hc2);  // its own derivative
  CHECK((a2 - c2).cwiseAbs().maxCoeff() > 0.0);
  // max_dt: a trial above it fails at once with dt = max_dt; every step stays within it.
  auto lm = ode::make_controlled(1e-10, 1e-9, 0.01, steppers::dopri5<Model>());
  auto rm = ode::make_controlled(1e-10, 1e-9, 0.01, steppers::odeint_dopri5<Model>());
  CHECK(lm.max_dt() == 0.01);
  X xm = x0, xn = x0;
  double tm = 0.0, tn = 0.0, hm = 0.5, hn = 0.5;
  CHECK(lm.try_step(std::ref(sys), xm, tm, hm) == ode::fail);
  CHECK(hm == 0.01);
  CHECK(tm == 0.0);
  rm.try_step(std::ref(sys), xn, tn, hn);
  for (int i = 0; i < 200; ++i) {
    const double before = tm;
    const auto a = lm.try_step(std::ref(sys), xm, tm, hm);
    REQUIRE(a == rm.try_step(std::ref(sys), xn, tn, hn));
    CHECK(tm - before <= 0.01 * (1.0 + 1e-12));  // (t + dt) - t: round-off of t
    CHECK(hm <= 0.01);
  }
  CHECK(tm == tn);
  CHECK((xm - xn).cwiseAbs().maxCoeff() == 0.0);
}

namespace {
// A fused embedded pair (cash-karp54, fehlberg78) against odeint's own: the error step in
// place and out of place, and a controlled run through simulate(), bit for bit.
template <template <class> class Fused, template <class> class Odeint, class Model>
void check_fused_pair_equals_odeint() {
  using S = typename Model::scalar_type;
  using X = typename Model::state_type;
  const Model m(kVehicle.cast<S>());
  const X x0 = fused_test_state<Model>();
  auto sys = make_system(m, typename Model::force_type(S(10), S(-5), S(1), S(0.5)));
  Fused<Model> f;
  Odeint<Model> o;
  X xf = x0, xo = x0, ef, eo, yf, yo;
  f.do_step(std::ref(sys), xf, S(0), S(0.05), ef);
  o.do_step(std::ref(sys), xo, S(0), S(0.05), eo);
  CHECK((xf - xo).cwiseAbs().maxCoeff() == S(0));
  CHECK((ef - eo).cwiseAbs().maxCoeff() == S(0));
  CHECK(ef.cwiseAbs().maxCoeff() > S(0));           // an error estimate, not zeros
  f.do_step(std::ref(sys), x0, S(0), yf, S(0.05));  // plain step, out of place
  o.do_step(std::ref(sys), x0, S(0), yo, S(0.05));
  CHECK((yf - yo).cwiseAbs().maxCoeff() == S(0));
  CHECK((yf - xf).cwiseAbs().maxCoeff() == S(0));  // the same solution advances either way
  const S tol = std::is_same_v<S, float> ? S(1e-5) : S(1e-9);
  auto cf = steppers::make_controlled<Fused<Model>>(tol, tol);
  auto co = steppers::make_controlled<Odeint<Model>>(tol, tol);
  const auto rf = simulate(cf, sys, x0, S(0), S(5), S(0.5), NullObserver{});
  const auto ro = simulate(co, sys, x0, S(0), S(5), S(0.5), NullObserver{});
  CHECK(rf.steps == ro.steps);
  CHECK(rf.rejected == ro.rejected);
  CHECK(rf.steps > 2);
  CHECK((rf.state - ro.state).cwiseAbs().maxCoeff() == S(0));
}
}  // namespace

TEST_CASE("the fused cash-karp54 and fehlberg78 are odeint's steppers bit for bit") {
  using namespace steppers;
  check_fused_pair_equals_odeint<cash_karp54, odeint_cash_karp54, SurgeYaw<>>();
  check_fused_pair_equals_odeint<fehlberg78, odeint_fehlberg78, SurgeYaw<>>();
  check_fused_pair_equals_odeint<cash_karp54, odeint_cash_karp54,
                                 SixDof<double, QuaternionAttitude>>();
  check_fused_pair_equals_odeint<fehlberg78, odeint_fehlberg78, SixDof<float>>();
  static_assert(cash_karp54<SurgeYaw<>>::error_order_value == 4 &&
                fehlberg78<SurgeYaw<>>::error_order_value == 7 &&
                fehlberg78<SurgeYaw<>>::order_value == 8);
}
