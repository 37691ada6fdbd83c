// Swimming models: Euler vs quaternion attitude, passivity, the Munk moment, currents, autodiff
// Jacobians, float (the paper's equations are in test_models.cpp).
#include <doctest/doctest.h>

#include <lumbricus/lumbricus.hpp>
#include <numbers>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "../support/models.hpp"
#include "../support/type_names.hpp"

using namespace lumbricus;
using namespace lumbricus::test;
using doctest::Approx;

TEST_CASE("Euler and quaternion six-DOF agree on a fully three-dimensional run") {
  SixDof<> e(kVehicle);
  SixDof<double, QuaternionAttitude> q(kVehicle);
  auto ctrl = [](double t) {
    return Vector4<double>(4 + std::sin(t), 1.0, 1.5 * std::cos(0.7 * t),
                           -0.5 + 0.3 * std::sin(2 * t));
  };
  Vector6<double> eta, nu;
  eta << 0, 0, 0, 0.2, -0.3, 0.5;
  nu << 0.3, -0.1, 0.05, 0.4, 0.2, -0.3;
  const auto xe = run_rk4(e, ctrl, SixDof<>::make_state(eta, nu), 20.0, 1e-3);
  const auto xq = run_rk4(q, ctrl, decltype(q)::make_state(eta, nu), 20.0, 1e-3);
  const Vector6<double> pe = SixDof<>::pose(xe), pq = decltype(q)::pose(xq);
  CHECK((pe.head<3>() - pq.head<3>()).cwiseAbs().maxCoeff() < 1e-8);
  // Angles compared through the attitude (the quaternion's Euler angles are wrapped to +-pi).
  CHECK((SixDof<>::rotation(xe) - decltype(q)::rotation(xq)).cwiseAbs().maxCoeff() < 1e-8);
  CHECK((SixDof<>::velocity(xe) - decltype(q)::velocity(xq)).cwiseAbs().maxCoeff() < 1e-8);
  CHECK(std::abs(pe(3)) + std::abs(pe(4)) > 0.05);  // it really is three-dimensional
  CHECK(xq.segment<4>(3).norm() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE_TEMPLATE("with thrust off and no current, kinetic energy never increases", Model, Surge<>,
                   Heave<>, SurgeYaw<>, Planar<>, Vertical<>, SixDof<>,
                   SixDof<double, QuaternionAttitude>) {
  Model m(kVehicle);
  Vector6<double> eta, nu;
  eta << 0, 0, 0, 0.1, 0.2, 0.3;
  nu << 1.0, -0.6, 0.4, 0.8, -0.5, 0.7;
  Trajectory<Model> tr;
  auto sys = make_system(m, Vector4<double>::Zero());
  simulate(steppers::rk4<Model>{}, sys, Model::make_state(eta, nu), 0.0, 20.0, 5e-3, std::ref(tr));
  double prev = kinetic_energy(m, tr.states.front());
  CHECK(prev > 0);
  for (const auto& x : tr.states) {
    const double T = kinetic_energy(m, x);
    REQUIRE(T <= prev * (1 + 1e-12) + 1e-15);
    prev = T;
  }
  CHECK(prev < 0.5 * kinetic_energy(m, tr.states.front()));
}

TEST_CASE("Munk moment destabilises straight swimming in the coupled Planar model") {
  // Without yaw damping a small sideslip grows into a turn (the slender body is directionally
  // unstable); this is what separates Planar from the paper's sway-suppressed Eq. 4.
  Damping<double> d = kVehicle.damping();
  d.N_r_absr = 0.0;
  Planar<> m(kVehicle.with_damping(d));
  Vector6<double> nu = Vector6<double>::Zero();
  nu << 0.5, 0.01, 0, 0, 0, 0;
  const auto x = run_rk4(m, Vector4<double>(0.3, 0.3, 0, 0),
                         Planar<>::make_state(Vector6<double>::Zero(), nu), 5.0, 1e-3);
  CHECK(x(5) < -0.01);  // nose swings to port, away from the starboard drift ...
  CHECK(std::abs(x(2)) > 0.01);
}

TEST_CASE("a body in a current drifts with it") {
  const Current<double> c{Vector3<double>(0.2, -0.15, 0.05)};
  {
    // From rest over ground, quadratic drag drags the body up to the water's speed: the state
    // holds u_r = u - c, (m + lambda11) u_r' = -X_uu u_r |u_r|, u_r(0) = -c, so
    // u_r(t) = -c / (1 + c X_uu t / (m + lambda11)).
    const double c = 0.2, Xuu = kVehicle.damping().X_uu, l11 = kVehicle.added_mass().lambda(1, 1);
    Surge<> m(kVehicle, Current<double>{Vector3<double>(c, 0, 0)});
    const auto x0 = m.state_from_ground(Vector6<double>::Zero(), Vector6<double>::Zero());
    CHECK(x0(1) == -c);
    for (double T : {1.0, 10.0, 400.0}) {
      const auto x = run_rk4(m, Vector4<double>::Zero(), x0, T, 1e-2);
      CHECK(x(1) == Approx(-c / (1 + c * Xuu * T / (kM + l11))).epsilon(1e-9));
      CHECK(m.velocity(x, T)(0) == Approx(x(1) + c).epsilon(1e-12));  // over ground
    }
    const double cz = -0.1, Zww = kVehicle.damping().Z_w_absw,
                 l33 = kVehicle.added_mass().lambda(3, 3);
    Heave<> h(kVehicle, Current<double>{Vector3<double>(0, 0, cz)});
    const auto z =
        run_rk4(h, Vector4<double>::Zero(),
                h.state_from_ground(Vector6<double>::Zero(), Vector6<double>::Zero()), 50.0, 1e-2);
    CHECK(z(1) == Approx(-cz / (1 - cz * Zww * 50.0 / (kM + l33))).epsilon(1e-9));
  }
  {
    // Moving with the water (nu_r = 0), a six-DOF body keeps drifting exactly at v_c, even while
    // it turns (nu_c changes in the body frame: the -omega x R^T v_c term).
    SixDof<> m(kVehicle, c);
    Vector6<double> eta = Vector6<double>::Zero();
    eta(5) = 0.7;
    const Matrix3<double> R = rotation_zyx(0.0, 0.0, 0.7);
    Vector6<double> nu = Vector6<double>::Zero();
    nu.head<3>() = R.transpose() * c.velocity;
    const auto x0 = m.state_from_ground(eta, nu);
    CHECK(SixDof<>::relative_velocity(x0).norm() < 1e-15);
    const auto x = run_rk4(m, Vector4<double>::Zero(), x0, 10.0, 1e-2);
    CHECK((x.head<3>() - 10.0 * c.velocity).norm() < 1e-10);
    CHECK((m.velocity(x, 10.0) - nu).norm() < 1e-10);
  }
  {
    // A reduced model holds its suppressed DOFs relative to the water: a SurgeYaw body in a cross
    // current does not slip sideways through the water, the water carries it.
    SurgeYaw<> m(kVehicle, Current<double>{Vector3<double>(0, 0.3, 0)});
    const auto x = run_rk4(m, Vector4<double>::Zero(), SurgeYaw<>::make_state(), 5.0, 1e-2);
    CHECK(x(1) == Approx(1.5).epsilon(1e-12));  // y = v_c t
    CHECK(std::abs(x(0)) < 1e-15);
    CHECK(m.velocity(x, 5.0)(1) == Approx(0.3).epsilon(1e-12));  // v over ground: the current's
    // A current along a position the model does not hold is refused by name.
    CHECK_THROWS_WITH_AS(SurgeYaw<>(kVehicle, Current<double>{Vector3<double>(0, 0, 0.1)}),
                         doctest::Contains("current: has a component along z (down)"),
                         invalid_parameter);
    CHECK_THROWS_WITH_AS(Surge<>(kVehicle, Current<double>{Vector3<double>(0, 0.1, 0)}),
                         doctest::Contains("along y (east)"), invalid_parameter);
  }
}

TEST_CASE("the autodiff Jacobian of the derivative matches finite differences") {
  using Model = SixDof<double>;
  constexpr int N = Model::state_size + 4;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
  using ModelAD = SixDof<AD>;
  ModelAD mad(kVehicle.cast<AD>(), Current<AD>{Vector3<AD>(AD(0.1), AD(-0.05), AD(0.02))});
  Model m(kVehicle, Current<double>{Vector3<double>(0.1, -0.05, 0.02)});
  Eigen::Matrix<double, N, 1> z;
  z << 0.1, 0.2, 0.3, 0.2, -0.3, 0.5, 0.3, -0.1, 0.05, 0.4, 0.2, -0.3, 3.0, -1.0, 0.5, 0.7;
  ModelAD::state_type xa;
  ModelAD::force_type fa;
  for (int i = 0; i < N; ++i) {
    AD s(z(i), N, i);
    if (i < Model::state_size)
      xa(i) = s;
    else
      fa(i - Model::state_size) = s;
  }
  ModelAD::state_type dxa;
  mad.derivative(xa, fa, dxa);
  auto f = [&](const Eigen::Matrix<double, N, 1>& zz) {
    Model::state_type x = zz.head<Model::state_size>(), dx;
    m.derivative(x, Vector4<double>(zz.tail<4>()), dx);
    return dx;
  };
  const Model::state_type f0 = f(z);
  for (int i = 0; i < Model::state_size; ++i) CHECK(dxa(i).value() == Approx(f0(i)).epsilon(1e-14));
  double max_err = 0;
  for (int j = 0; j < N; ++j) {
    const double h = 1e-6;
    Eigen::Matrix<double, N, 1> zp = z, zm = z;
    zp(j) += h;
    zm(j) -= h;
    const Model::state_type col = (f(zp) - f(zm)) / (2 * h);
    for (int i = 0; i < Model::state_size; ++i)
      max_err =
          std::max(max_err, std::abs(col(i) - dxa(i).derivatives()(j)) / (1 + std::abs(col(i))));
  }
  CHECK(max_err < 1e-7);
}

TEST_CASE_TEMPLATE("models work in float and agree with double", Model, SurgeYaw<float>,
                   SixDof<float>) {
  using ModelD = SwimmingModel<double, typename Model::dofs>;
  Model m(presets::fang2021<float>());
  ModelD md(kVehicle);
  auto sys = make_system(m, Vector4<float>(10.f, -5.f, 0.5f, 0.f));
  auto sysd = make_system(md, Vector4<double>(10, -5, 0.5, 0));
  const auto res = simulate(steppers::rk4<Model>{}, sys, Model::make_state(), 0.0f, 20.0f, 0.01f,
                            NullObserver{});
  const auto resd = simulate(steppers::rk4<ModelD>{}, sysd, ModelD::make_state(), 0.0, 20.0, 0.01,
                             NullObserver{});
  const Vector6<float> nu = Model::velocity(res.state);
  const Vector6<double> nud = ModelD::velocity(resd.state);
  CHECK(nu(0) > 0.1f);
  for (int i = 0; i < 6; ++i) CHECK(double(nu(i)) == Approx(nud(i)).epsilon(1e-3).scale(1.0));
}

namespace {
// A vehicle of the kernel's structure (diagonal mass) with every direct damping term, a few
// lift-type and cross terms, and restoring (W != B, r_b above r_g = 0), so that every branch of
// the kernel is exercised.
Vehicle<double, 4> busy_diagonal_vehicle() {
  Damping<double> d = kVehicle.damping();
  for (const char* name : {"X_u", "Y_v", "Z_w", "K_p|p|", "M_q", "N_r"}) d.set(name, 0.7);
  d.set("Y_uv", 1.3).set("N_ur", -0.4).set("Z_uw", 0.9).set("M_uq", 0.2).set("X_vv", 0.3);
  Restoring<double> g = kVehicle.restoring();
  g.buoyancy = 1.02 * g.weight;
  g.r_b = Vector3<double>(0.0, 0.0, -0.01);
  return kVehicle.with_damping(d).with_restoring(g);
}
// Only the direct terms, one row with both linear and quadratic, one with neither.
Vehicle<double, 4> direct_only_vehicle() {
  Damping<double> d = kVehicle.damping();
  d.set("X_u", 0.5).set("K_p", 0.0).set("K_p|p|", 0.0);
  return kVehicle.with_damping(d);
}

// Only the direct terms and a restoring term (W != B, r_b above r_g): the full kernel (out of
// line) with the direct damping form, where the two vehicles above take the lean one (inlined,
// no restoring) and the full one with every damping term.
Vehicle<double, 4> direct_restoring_vehicle() {
  Restoring<double> g = kVehicle.restoring();
  g.buoyancy = 0.97 * g.weight;
  g.r_b = Vector3<double>(0.01, -0.02, -0.03);
  return direct_only_vehicle().with_restoring(g);
}

template <class Model>
void check_kernel_equals_general(const Vehicle<double, 4>& v, double tol) {
  using S = typename Model::scalar_type;
  const Model m(v.template cast<S>());
  REQUIRE(m.uses_kernel());
  std::uint64_t seed = 12345;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(seed >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 50; ++k) {
    Vector6<double> eta, nu;
    for (int i = 0; i < 6; ++i) {
      eta(i) = uniform(-1.0, 1.0);
      nu(i) = uniform(-1.5, 1.5);
    }
    const auto x = Model::make_state(eta.cast<S>(), nu.cast<S>());
    typename Model::force_type f;
    for (int i = 0; i < f.size(); ++i) f(i) = S(uniform(-10.0, 10.0));
    typename Model::state_type a, b;
    m.derivative(x, f, a, S(0));
    m.derivative_general(x, f, b, S(0));
    for (int i = 0; i < Model::state_size; ++i) {
      INFO(Model::state_name(i), " at sample ", k);
      CHECK(std::abs(double(a(i) - b(i))) <= tol * (1.0 + std::abs(double(b(i)))));
    }
  }
}
}  // namespace

TEST_CASE_TEMPLATE("the structured derivative kernel equals the general path", Model, Surge<>,
                   Heave<>, SurgeYaw<>, Planar<>, Vertical<>, SixDof<>,
                   SixDof<double, QuaternionAttitude>, SurgeYaw<float>, SixDof<float>) {
  const double tol =
      std::is_same_v<typename Model::scalar_type, float> ? 1e-6 : 4.0 * 2.220446049250313e-16;
  check_kernel_equals_general<Model>(kVehicle, tol);
  check_kernel_equals_general<Model>(busy_diagonal_vehicle(), tol);
  check_kernel_equals_general<Model>(direct_only_vehicle(), tol);
  check_kernel_equals_general<Model>(direct_restoring_vehicle(), tol);
}

namespace {
// The derivative at x and at x with every position moved by 100 m (positions are the first
// pose states) must agree bit for bit: on the lean kernel, the full kernel, the general path
// and in a constant and an accelerating current.
template <class Model>
void check_translation_invariant(const Model& m, double t) {
  Vector6<double> eta, nu;
  eta << 0.3, -0.4, 0.2, 0.1, -0.2, 0.7;
  nu << 0.6, -0.1, 0.05, 0.2, -0.1, 0.3;
  const auto x = Model::make_state(eta, nu);
  auto moved = x;
  int positions = 0;
  for (int k = 0; k < 3; ++k) positions += Model::attitude_policy::holds_position(k) ? 1 : 0;
  REQUIRE(positions >= 1);
  for (int i = 0; i < positions; ++i) moved(i) += 100.0 * (i + 1);
  const typename Model::force_type f = Model::force_type::Constant(3.0);
  typename Model::state_type a, b, ga, gb;
  m.derivative(x, f, a, t);
  m.derivative(moved, f, b, t);
  m.derivative_general(x, f, ga, t);
  m.derivative_general(moved, f, gb, t);
  for (int i = 0; i < Model::state_size; ++i) {
    INFO(Model::state_name(i));
    CHECK(a(i) == b(i));
    CHECK(ga(i) == gb(i));
  }
}
}  // namespace

TEST_CASE_TEMPLATE("the derivative does not depend on the position (translation invariance)", Model,
                   Surge<>, Heave<>, SurgeYaw<>, Planar<>, Vertical<>, SixDof<>,
                   SixDof<double, QuaternionAttitude>) {
  // A current along the held positions only (a model refuses one along a held-still axis).
  Vector3<double> vc = Vector3<double>::Zero();
  for (int k = 0; k < 3; ++k)
    if (Model::attitude_policy::holds_position(k)) vc(k) = 0.2 + 0.1 * k;
  const Model lean(kVehicle);
  REQUIRE(lean.uses_lean_kernel());
  check_translation_invariant(lean, 0.0);
  const Model full(busy_diagonal_vehicle());
  REQUIRE(full.uses_kernel());  // the full kernel (out of line), not the general path
  REQUIRE_FALSE(full.uses_lean_kernel());
  check_translation_invariant(full, 0.0);
  check_translation_invariant(Model(kVehicle, Current<double>{vc}), 0.0);
  check_translation_invariant(
      Model(busy_diagonal_vehicle(),
            Current<double>::uniform_acceleration(vc, Vector3<double>(0.5 * vc), 0.0, 10.0)),
      2.5);
}

TEST_CASE("the kernel is taken only where the structure allows it") {
  CHECK(SixDof<>(kVehicle).uses_kernel());
  CHECK(SurgeYaw<>(kVehicle).uses_kernel());
  // A current: the general path (the relative-velocity terms).
  SurgeYaw<> m(kVehicle, Current<double>{Vector3<double>(0.2, 0.0, 0.0)});
  CHECK_FALSE(m.uses_kernel());
  m.set_current(Current<double>{});
  CHECK(m.uses_kernel());
  // A centre of gravity off the origin couples the mass matrix: the general path.
  const auto rb = RigidBody<double>::principal(kM, 0.05, 0.7, 0.7, Vector3<double>(0.0, 0.0, 0.02));
  Restoring<double> g = kVehicle.restoring();
  g.r_g = Vector3<double>(0.0, 0.0, 0.02);
  const Vehicle<double, 4> offset(rb, kVehicle.added_mass(), kVehicle.damping(), g,
                                  kVehicle.thrusters());
  CHECK_FALSE(SixDof<>(offset).uses_kernel());
  CHECK_FALSE(Planar<>(offset).uses_kernel());
  // Surge alone: the off-diagonal terms of r_g = (0, 0, z) couple u with q, not with u.
  CHECK_FALSE(Surge<>(offset).uses_kernel());
  CHECK(Heave<>(offset).uses_kernel());
}

TEST_CASE("the lean kernel is taken for direct damping without restoring only") {
  // The preset: direct damping only, W = B and r_g = r_b: the lean kernel (inlined).
  CHECK(SixDof<>(kVehicle).uses_lean_kernel());
  CHECK(SixDof<double, QuaternionAttitude>(kVehicle).uses_lean_kernel());
  CHECK(SurgeYaw<>(kVehicle).uses_lean_kernel());
  CHECK(Surge<>(direct_only_vehicle()).uses_lean_kernel());
  // A restoring term, or lift-type and cross damping: the full kernel, out of line.
  const SixDof<> busy(busy_diagonal_vehicle()), restoring(direct_restoring_vehicle());
  CHECK(busy.uses_kernel());
  CHECK_FALSE(busy.uses_lean_kernel());
  CHECK(restoring.uses_kernel());
  CHECK_FALSE(restoring.uses_lean_kernel());
  // A current: the general path, and the lean kernel again without it.
  SurgeYaw<> m(kVehicle, Current<double>{Vector3<double>(0.2, 0.0, 0.0)});
  CHECK_FALSE(m.uses_lean_kernel());
  m.set_current(Current<double>{});
  CHECK(m.uses_lean_kernel());
}

// Whether a system type declares fast_path() (a swimming model, a force_type input, no load).
template <class S>
concept HasFastPath = requires(const S& s) {
  s.fast_path();
};

TEST_CASE(
    "a system has a fast path exactly when its model takes the lean kernel, and a controlled "
    "dopri5 takes odeint's trials bit for bit on either path") {
  namespace ode = boost::numeric::odeint;
  const Vector4<double> F(10.0, -5.0, 1.0, 0.5);
  const Planar<> lean(kVehicle), restoring(direct_restoring_vehicle()),
      busy(busy_diagonal_vehicle());
  const Planar<> current(kVehicle, Current<double>{Vector3<double>(0.2, 0.1, 0.0)});
  const auto sys = make_system(lean, F);
  REQUIRE(sys.has_fast_path());
  CHECK_FALSE(make_system(restoring, F).has_fast_path());
  CHECK_FALSE(make_system(busy, F).has_fast_path());
  CHECK_FALSE(make_system(current, F).has_fast_path());
  CHECK_FALSE(make_system(lean, F, Vector6<double>::Zero()).has_fast_path());  // a load
  // A callable returning a run-time sized force vector keeps the checked path.
  CHECK_FALSE(make_system(lean, [](double, const Planar<>::state_type&) {
                Eigen::VectorXd f(4);
                f << 10.0, -5.0, 1.0, 0.5;
                return f;
              }).has_fast_path());
  const Planar<float> lean_float(kVehicle.cast<float>());
  CHECK(make_system(lean_float, Vector4<float>(10, -5, 1, 0.5f)).has_fast_path());
  // A feedback returning the force vector by value has it; one returning an Eigen expression
  // (converted per call) and a time-varying current do not.
  using X6 = Planar<>::state_type;
  CHECK(make_system(lean, [&](double, const X6&) { return Vector4<double>(F); }).has_fast_path());
  const auto expr = make_system(lean, [&](double, const X6&) { return F * 1.0; });
  CHECK_FALSE(expr.has_fast_path());
  const Planar<> varying(
      kVehicle, Current<double>::uniform_acceleration(Vector3<double>(0.1, 0.0, 0.0),
                                                      Vector3<double>(0.01, 0.0, 0.0), 0.0, 100.0));
  CHECK_FALSE(make_system(varying, F).has_fast_path());
  // An actuated model (thruster dynamics in the state) has no fast path at all, and its
  // controlled dopri5 compiles and steps on the one path.
  using Lagged = ActuatedModel<Surge<>, LaggedThrusters<double, 4>>;
  const Lagged act(Surge<>(kVehicle),
                   LaggedThrusters<double, 4>::uniform(FirstOrderLag<double>{0.1}));
  const auto act_sys = make_system(act, F);
  static_assert(!HasFastPath<std::remove_cvref_t<decltype(act_sys)>>);
  static_assert(HasFastPath<std::remove_cvref_t<decltype(sys)>>);
  CHECK_FALSE(act_sys.has_fast_path());
  {
    auto c = steppers::make_controlled<steppers::dopri5<Lagged>>(1e-9, 1e-9);
    auto xa = Lagged::state_type::Zero().eval();
    double ta = 0.0, ha = 1e-3;
    for (int i = 0; i < 20; ++i) c.try_step(std::ref(act_sys), xa, ta, ha);
    CHECK(ta > 0.0);
    CHECK(xa.allFinite());
  }
  // The fast path is the same derivative, bit for bit, at a busy state.
  Vector6<double> eta, nu;
  eta << 0.1, -0.2, 0.3, 0.1, 0.2, 0.3;
  nu << 0.5, 0.1, 0.05, 0.1, 0.05, 0.2;
  const auto x = Planar<>::make_state(eta, nu);
  Planar<>::state_type a, b;
  sys(x, a, 0.0);
  sys.fast_path()(x, b, 0.0);
  CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
  CHECK(a.cwiseAbs().maxCoeff() > 0.0);
  // Controlled runs with and without the fast path against odeint's controlled_runge_kutta of
  // runge_kutta_dopri5: the same trials (accepted and rejected), the same states.
  const auto compare = [&](const Planar<>& m) {
    const auto s = make_system(m, F);
    auto lib = ode::make_controlled(1e-10, 1e-9, steppers::dopri5<Planar<>>());
    auto ref = ode::make_controlled(1e-10, 1e-9, steppers::odeint_dopri5<Planar<>>());
    auto xl = x, xr = x;
    double tl = 0.0, tr = 0.0, hl = 0.5, hr = 0.5;
    int trials = 0, rejected = 0;
    while (tl < 3.0 && trials < 100000) {
      const auto rl = lib.try_step(std::ref(s), xl, tl, hl);
      REQUIRE(rl == ref.try_step(std::ref(s), xr, tr, hr));
      rejected += rl == ode::fail;
      ++trials;
    }
    CHECK(tl == tr);
    CHECK(hl == hr);
    CHECK((xl - xr).cwiseAbs().maxCoeff() == 0.0);
    CHECK(rejected >= 1);  // the 0.5 s first trial was cut back
  };
  compare(lean);       // the fast path
  compare(restoring);  // the checked path (the full kernel, out of line)
}

TEST_CASE("a quaternion state from a position, a quaternion and a velocity") {
  using Q = SixDof<double, QuaternionAttitude>;
  Vector6<double> eta, nu;
  eta << 1.0, -2.0, 3.0, 0.2, -0.3, 0.5;
  nu << 0.3, -0.1, 0.05, 0.4, 0.2, -0.3;
  const auto ref = Q::make_state(eta, nu);
  // The same attitude given as a scaled quaternion: normalised, the same state.
  const Vector4<double> q = 2.5 * quaternion_from_euler(0.2, -0.3, 0.5);
  const auto x = Q::make_quaternion_state(Vector3<double>(1.0, -2.0, 3.0), q, nu);
  CHECK((x - ref).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((Q::position(x) - Vector3<double>(1.0, -2.0, 3.0)).norm() == 0.0);
  CHECK(Q::quaternion(x).norm() == Approx(1.0).epsilon(1e-15));
  CHECK((Q::pose(x) - eta).cwiseAbs().maxCoeff() < 1e-12);
  CHECK_THROWS_WITH_AS(Q::make_quaternion_state(Vector3<double>::Zero(), Vector4<double>::Zero()),
                       doctest::Contains("quaternion"), invalid_parameter);
  CHECK_THROWS_AS(Q::make_quaternion_state(Vector3<double>::Zero(),
                                           Vector4<double>(std::nan(""), 1.0, 0.0, 0.0)),
                  invalid_parameter);
}

TEST_CASE("the attitude policies: J(eta) in closed form, dR/dt = R S(omega), unit quaternions") {
  using All = Dofs<Dof::u, Dof::v, Dof::w, Dof::p, Dof::q, Dof::r>;
  using E = EulerAttitude::policy<double, All>;
  using Q = QuaternionAttitude::policy<double, All>;
  struct NotAnAttitude {};
  static_assert(AttitudeRepresentation<EulerAttitude, double, Dofs<Dof::u, Dof::r>> &&
                AttitudeRepresentation<QuaternionAttitude, float, All> &&
                !AttitudeRepresentation<NotAnAttitude, double, All>);
  const auto S = [](const Vector3<double>& w) {  // S(w) v = w x v
    Matrix3<double> s;
    s << 0, -w(2), w(1), w(2), 0, -w(0), -w(1), w(0), 0;
    return s;
  };
  const double phi = 0.3, theta = -0.4, psi = 1.1, h = 1e-6;
  Vector6<double> eta, nu;
  eta << 1.0, -2.0, 3.0, phi, theta, psi;
  nu << 0.5, -0.2, 0.1, 0.3, -0.25, 0.4;
  const Vector3<double> omega = nu.tail<3>();

  // Euler: the pose round-trips, R is rotation_zyx, T is Fossen's closed form T(phi, theta).
  Eigen::Matrix<double, 12, 1> x, dx;
  E::set_pose(x, eta);
  x.tail<6>() = nu;
  CHECK(E::pose(x) == eta);
  Matrix3<double> R, T;
  E::rotation_and_rates(x, R, T);
  CHECK(R == rotation_zyx(phi, theta, psi));
  Matrix3<double> Tc;
  Tc << 1, std::sin(phi) * std::tan(theta), std::cos(phi) * std::tan(theta),  //
      0, std::cos(phi), -std::sin(phi),                                       //
      0, std::sin(phi) / std::cos(theta), std::cos(phi) / std::cos(theta);
  CHECK((T - Tc).cwiseAbs().maxCoeff() < 1e-15);
  const Vector3<double> p_dot = R * nu.head<3>();
  E::kinematics(x, p_dot, nu, T, dx);
  CHECK(dx.head<3>() == p_dot);
  const Vector3<double> a_dot = dx.segment<3>(3);
  CHECK((a_dot - Tc * omega).norm() < 1e-15);
  // The Euler rates turn R as the body rate does: dR/dt = R S(omega) (central difference).
  const Matrix3<double> dR_euler =
      (rotation_zyx(phi + h * a_dot(0), theta + h * a_dot(1), psi + h * a_dot(2)) -
       rotation_zyx(phi - h * a_dot(0), theta - h * a_dot(1), psi - h * a_dot(2))) /
      (2 * h);
  CHECK((dR_euler - R * S(omega)).cwiseAbs().maxCoeff() < 1e-8);
  CHECK_FALSE(E::normalize(x, 1e-12));
  // Singular at theta = +-90 deg and beyond, only where theta moves with phi or psi.
  CHECK_NOTHROW(E::check(x, 0.0));
  for (double th : {std::numbers::pi / 2 - 1e-7, -std::numbers::pi / 2, 2.0}) {
    eta(4) = th;
    E::set_pose(x, eta);
    CAPTURE(th);
    CHECK_THROWS_WITH_AS(E::check(x, 1.5), doctest::Contains("theta"), simulation_error);
  }
  using V = EulerAttitude::policy<double, Dofs<Dof::u, Dof::w, Dof::q>>;  // pitch alone: T = 1
  static_assert(!V::can_be_singular && V::pose_size == 3);
  Eigen::Matrix<double, 6, 1> xv = Eigen::Matrix<double, 6, 1>::Zero();
  V::set_pose(xv, eta);
  CHECK(xv(2) == eta(4));
  CHECK_NOTHROW(V::check(xv, 1.5));
  // Surge-yaw: [x y psi], psi_dot = r, no current along z can be carried.
  using SY = EulerAttitude::policy<double, Dofs<Dof::u, Dof::r>>;
  static_assert(SY::pose_size == 3 && SY::holds_position(1) && !SY::holds_position(2));
  CHECK(std::string(SY::pose_name(2)) == "psi");
  Eigen::Matrix<double, 5, 1> xs = Eigen::Matrix<double, 5, 1>::Zero(), ds;
  Matrix3<double> Rs, Ts;
  SY::rotation_and_rates(xs, Rs, Ts);
  SY::kinematics(xs, Vector3<double>(0.5, 0.0, 0.0), nu, Ts, ds);
  CHECK(ds(2) == nu(5));

  // Quaternion: a unit q of the same attitude and the same R; q_dot keeps |q| to first order
  // (q . q_dot = 0) and turns R(q) as dR/dt = R S(omega).
  Eigen::Matrix<double, 13, 1> xq, dq;
  eta(4) = theta;
  Q::set_pose(xq, eta);
  xq.tail<6>() = nu;
  CHECK(xq.segment<4>(3).norm() == Approx(1.0).epsilon(1e-15));
  CHECK((Q::rotation(xq) - R).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((Q::pose(xq) - eta).cwiseAbs().maxCoeff() < 1e-14);
  Q::rates_type none;
  Q::kinematics(xq, p_dot, nu, none, dq);
  CHECK(dq.head<3>() == p_dot);
  const Vector4<double> q = xq.segment<4>(3), q_dot = dq.segment<4>(3);
  CHECK(std::abs(q.dot(q_dot)) < 1e-16);
  const Matrix3<double> dR_quat =
      (rotation_quaternion<double>(q + h * q_dot) - rotation_quaternion<double>(q - h * q_dot)) /
      (2 * h);
  CHECK((dR_quat - R * S(omega)).cwiseAbs().maxCoeff() < 1e-8);
  // normalize restores |q| = 1 without changing the attitude; a unit q is left alone.
  xq.segment<4>(3) *= 1.01;
  CHECK(Q::normalize(xq, 1e-12));
  CHECK(xq.segment<4>(3).norm() == Approx(1.0).epsilon(1e-15));
  CHECK((Q::pose(xq) - eta).cwiseAbs().maxCoeff() < 1e-14);
  CHECK_FALSE(Q::normalize(xq, 1e-12));
  eta(4) = std::numbers::pi / 2;  // no singularity
  Q::set_pose(xq, eta);
  CHECK_NOTHROW(Q::check(xq, 1.5));
}
