// Currents: reduced models constrained relative to the water (Galilean invariance of all seven
// models), still-water results bit for bit as before, time-varying and Gauss-Markov currents.
#include <doctest/doctest.h>

#include <cstdio>
#include <string>

#include "../support/allocation_counter.hpp"
#include "../support/models.hpp"

using namespace lumbricus;
using namespace lumbricus::test;
using doctest::Approx;

namespace {
using SixDofQ = SixDof<double, QuaternionAttitude>;

Vector6<double> eta0() {
  Vector6<double> e;
  e << 0.1, -0.2, 0.3, 0.05, -0.1, 0.4;
  return e;
}
Vector6<double> nu0() {
  Vector6<double> n;
  n << 0.3, 0.05, -0.02, 0.1, -0.05, 0.2;
  return n;
}
const Vector4<double> kF(10, -5, 1.5, -0.5);

template <class M>
typename M::state_type run(const M& m, double T = 5.0) {
  return run_rk4(m, kF, M::make_state(eta0(), nu0()), T, 1e-2);
}

// Final states of the runs above in still water, printed (%a) by version 0.1 of the library
// (before the relative-velocity constraint): the still-water path must not change by one bit.
const char* const kVersion01[7] = {
    "0x1.3a5653b34e592p+2 0x1.144e862dedb4cp+0",
    "0x1.c4318ec9648fcp-1 0x1.4f75ef911002cp-3",
    "-0x1.3557aef7d240ap-1 -0x1.95718aa437d2cp-6 0x1.6f329140e4f17p+2 0x1.144e862dedb4cp+0 "
    "0x1.3e8e214d8bf5ap+0",
    "0x1.382f9f8cd0938p-1 0x1.4fd7077ab4becp-1 0x1.bf2094b9765a8p+2 0x1.5ef44fbf72964p-2 "
    "-0x1.19b88bd2d92cdp-2 0x1.7e4ea0788e0cbp+0",
    "0x1.a722efe8b2732p-1 0x1.255892d604a4ap+0 -0x1.7d208fd6a56f1p+2 0x1.cde52f27c7b12p-2 "
    "-0x1.0926b5c3c30ebp-2 -0x1.695744cbd9521p+0",
    "0x1.be055a487a0aep-1 0x1.2f43705af6db1p-1 0x1.1b1516cca60a9p+0 -0x1.29bb234244e33p-1 "
    "-0x1.5f228bf409de6p-1 0x1.07efea71baf5fp+3 0x1.2e9e68da80db8p-2 -0x1.0a0bed87353dep-2 "
    "-0x1.c62e8faee6a9bp-5 0x1.1ef7832009a98p-3 -0x1.ea05134d9420ep-1 0x1.84ad4a41b467fp+0",
    "0x1.be055a453e7b9p-1 0x1.2f4370510713p-1 0x1.1b1516d10e8acp+0 -0x1.2970604c40393p-1 "
    "-0x1.e3c260049fab7p-4 0x1.9d0a56e55f7d6p-2 -0x1.64e28b4a1802ep-1 0x1.2e9e68da80db8p-2 "
    "-0x1.0a0bed87353dep-2 -0x1.c62e8faee6a9bp-5 0x1.1ef7832009a98p-3 -0x1.ea05134d9420ep-1 "
    "0x1.84ad4a41b467fp+0"};

template <class S>
std::string hex(const S& x) {
  std::string out;
  char buf[64];
  for (int i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%a", i ? " " : "", x(i));
    out += buf;
  }
  return out;
}

// Galilean invariance: in the uniform current v_c the path is the still-water path plus v_c t
// (same thrust, same initial velocity relative to the water).
template <class M>
void check_galilean(const Vector3<double>& vc, double T = 20.0) {
  const M still(kVehicle);
  const M moving(kVehicle, Current<double>{vc});
  const auto a = run(still, T), b = run(moving, T);
  const Vector6<double> ea = M::pose(a), eb = M::pose(b);
  CHECK((eb.head<3>() - ea.head<3>() - T * vc).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((eb.tail<3>() - ea.tail<3>()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((M::relative_velocity(b) - M::relative_velocity(a)).cwiseAbs().maxCoeff() < 1e-9);
  // reported velocity over ground = relative + the body-frame current
  const Vector6<double> nu = moving.velocity(b, T);
  const Vector6<double> nu_r = M::relative_velocity(b);
  CHECK((nu.head<3>() - nu_r.head<3>() - M::rotation(b).transpose() * vc).cwiseAbs().maxCoeff() <
        1e-12);
}
}  // namespace

TEST_CASE("no current: every model's result is bit for bit that of version 0.1") {
  CHECK(hex(run(Surge<>(kVehicle))) == kVersion01[0]);
  CHECK(hex(run(Heave<>(kVehicle))) == kVersion01[1]);
  CHECK(hex(run(SurgeYaw<>(kVehicle))) == kVersion01[2]);
  CHECK(hex(run(Planar<>(kVehicle))) == kVersion01[3]);
  CHECK(hex(run(Vertical<>(kVehicle))) == kVersion01[4]);
  CHECK(hex(run(SixDof<>(kVehicle))) == kVersion01[5]);
  CHECK(hex(run(SixDofQ(kVehicle))) == kVersion01[6]);
}

TEST_CASE("Galilean invariance: all seven models in a uniform current") {
  check_galilean<Surge<>>(Vector3<double>(0.2, 0, 0));
  check_galilean<Heave<>>(Vector3<double>(0, 0, -0.1));
  check_galilean<SurgeYaw<>>(Vector3<double>(0.2, -0.1, 0));
  check_galilean<Planar<>>(Vector3<double>(0.2, -0.1, 0));
  check_galilean<Vertical<>>(Vector3<double>(0.2, 0, 0.1));
  check_galilean<SixDof<>>(Vector3<double>(0.2, -0.1, 0.05));
  check_galilean<SixDofQ>(Vector3<double>(0.2, -0.1, 0.05));
}

TEST_CASE("Galilean invariance with r_g != 0 and W != B (C_RB evaluated at nu, not nu_r)") {
  // A bottom-heavy, slightly buoyant body: the rigid-body Coriolis terms couple with the CG
  // offset, which is where a general-formula C_RB(nu_r) would go wrong in a current.
  const Vector3<double> rg(0.01, -0.005, 0.02);
  const auto rb = RigidBody<double>::principal(kM, 0.05, 0.7, 0.7, rg);
  Restoring<double> g;
  g.weight = kM * 9.81;
  g.buoyancy = 1.01 * g.weight;
  g.r_g = rg;
  const Vehicle<double, 4> v(rb, kVehicle.added_mass(), kVehicle.damping(), g,
                             kVehicle.thrusters());
  const Vector3<double> vc(0.3, -0.2, 0.1);
  const SixDof<> still(v), moving(v, Current<double>{vc});
  const double T = 10.0;
  const auto a = run_rk4(still, kF, SixDof<>::make_state(eta0(), nu0()), T, 1e-2);
  const auto b = run_rk4(moving, kF, SixDof<>::make_state(eta0(), nu0()), T, 1e-2);
  CHECK((b.head<3>() - a.head<3>() - T * vc).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((b.tail<9>() - a.tail<9>()).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("the paper's circle in a 0.2 m/s north current is the still-water circle + (12, 0) m") {
  // SurgeYaw, F_L = 10, F_R = -5, 60 s from rest relative to the water. (Version 0.1 held sway
  // at zero over ground and ended (-7.95, 21.04) m away from the still-water end point.)
  const Vector4<double> F(10, -5, 0, 0);
  const SurgeYaw<> still(kVehicle), moving(kVehicle, Current<double>{Vector3<double>(0.2, 0, 0)});
  const auto a = run_rk4(still, F, SurgeYaw<>::make_state(), 60.0, 1e-2);
  const auto b = run_rk4(moving, F, SurgeYaw<>::make_state(), 60.0, 1e-2);
  CHECK(b(0) - a(0) == Approx(12.0).epsilon(1e-10));
  CHECK(std::abs(b(1) - a(1)) < 1e-9);
  CHECK(std::abs(b(2) - a(2)) < 1e-9);
}

TEST_CASE("a six-DOF run in a plane equals the planar model in a current") {
  const Current<double> c{Vector3<double>(0.15, 0.25, 0)};
  const SixDof<> six(kVehicle, c);
  const Planar<> planar(kVehicle, c);
  Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
  eta(5) = 0.3;
  nu << 0.4, 0.05, 0, 0, 0, 0.1;
  const Vector4<double> F(3, -1, 0, 0);
  const auto xs = run_rk4(six, F, SixDof<>::make_state(eta, nu), 20.0, 1e-2);
  const auto xp = run_rk4(planar, F, Planar<>::make_state(eta, nu), 20.0, 1e-2);
  CHECK((SixDof<>::pose(xs) - Planar<>::pose(xp)).cwiseAbs().maxCoeff() < 1e-11);
  CHECK((six.velocity(xs, 20.0) - planar.velocity(xp, 20.0)).cwiseAbs().maxCoeff() < 1e-11);
}

TEST_CASE("time-varying current: a body at rest relative to uniformly accelerating water") {
  // Neutrally buoyant (rho V = B m / W = m), r_g = r_b = 0: the pressure gradient of the
  // accelerating water (Froude-Krylov) accelerates the body exactly with it, so nu_r stays 0
  // and the position is x0 + v0 t + a t^2 / 2 (rk4 is exact on this quadratic).
  const Vector3<double> v0(0.1, -0.05, 0.02), a(0.02, 0.01, -0.005);
  const auto c = Current<double>::uniform_acceleration(v0, a, 0.0, 100.0);
  CHECK(c.is_time_varying());
  const SixDof<> m(kVehicle, c);
  Vector6<double> eta = Vector6<double>::Zero();
  eta(5) = 0.6;
  const double T = 30.0;
  const auto x = run_rk4(m, Vector4<double>::Zero(), SixDof<>::make_state(eta), T, 1e-2);
  CHECK((x.head<3>() - (v0 * T + 0.5 * a * T * T)).cwiseAbs().maxCoeff() < 1e-11);
  CHECK(SixDof<>::relative_velocity(x).cwiseAbs().maxCoeff() < 1e-13);
  CHECK((m.velocity(x, T).head<3>() - rotation_zyx(0.0, 0.0, 0.6).transpose() * (v0 + a * T))
            .cwiseAbs()
            .maxCoeff() < 1e-13);

  // A body with half the water's mass per volume lags: with no damping,
  // (m + lambda11) u_r' = (rho V - m) a, so u_r(t) = -(m / 2) a t / (m + lambda11).
  Restoring<double> g = kVehicle.restoring();
  g.buoyancy = 0.5 * g.weight;
  const Vehicle<double, 4> light = kVehicle.with_damping(Damping<double>{}).with_restoring(g);
  const Surge<> s(light, Current<double>::uniform_acceleration(
                             Vector3<double>::Zero(), Vector3<double>(0.04, 0, 0), 0.0, 100.0));
  const auto xs = run_rk4(s, Vector4<double>::Zero(), Surge<>::make_state(), 10.0, 1e-2);
  const double l11 = kVehicle.added_mass().lambda(1, 1);
  CHECK(xs(1) == Approx(-0.5 * kM * 0.04 * 10.0 / (kM + l11)).epsilon(1e-12));
  // Without a time the derivative is refused.
  Surge<>::state_type d;
  CHECK_THROWS_AS(s.derivative(xs, Vector4<double>::Zero(), d), simulation_error);
}

TEST_CASE("time-varying current: a sampled function and the profile's rate") {
  const auto c = Current<double>::sampled(
      [](double t) { return Vector3<double>(0.1 * t, 0.0, 0.0); }, 0.0, 10.0, 11);
  CHECK(c.at(2.5)(0) == Approx(0.25));
  CHECK(c.rate(2.5)(0) == Approx(0.1));
  CHECK(c.at(20.0)(0) == Approx(1.0));  // held after the last sample
  CHECK(c.rate(20.0)(0) == 0.0);
  CHECK(c.rate(-1.0)(0) == 0.0);
  Current<double> bad = c;
  bad.profile[3].t = bad.profile[2].t;
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("current.profile[3].t"),
                       invalid_parameter);
}

TEST_CASE("Gauss-Markov current: seeded, limited, and the Euler decay without noise") {
  GaussMarkovCurrentOptions o;
  o.speed = 0.5;
  o.speed_mu = 0.1;
  o.speed_sigma = 0.0;
  o.direction_sigma = 0.0;
  o.direction = 0.3;
  o.step = 0.5;
  o.duration = 20.0;
  const auto quiet = gauss_markov_current(o);
  REQUIRE(quiet.profile.size() == 41);
  // V_k = V_0 (1 - h mu)^k, direction constant.
  const double Vk = 0.5 * std::pow(1.0 - 0.5 * 0.1, 40);
  CHECK(quiet.profile.back().velocity.norm() == Approx(Vk).epsilon(1e-12));
  CHECK(std::atan2(quiet.profile.back().velocity(1), quiet.profile.back().velocity(0)) ==
        Approx(0.3).epsilon(1e-12));
  o.speed_sigma = 0.2;
  o.direction_sigma = 0.05;
  o.max_speed = 0.6;
  const auto a = gauss_markov_current(o), b = gauss_markov_current(o);
  o.seed = 2;
  const auto c = gauss_markov_current(o);
  bool same = true, differs = false, limited = true;
  for (std::size_t k = 0; k < a.profile.size(); ++k) {
    same = same && a.profile[k].velocity == b.profile[k].velocity;
    differs = differs || a.profile[k].velocity != c.profile[k].velocity;
    limited = limited && a.profile[k].velocity.norm() <= 0.6 + 1e-15;
  }
  CHECK(same);
  CHECK(differs);
  CHECK(limited);
  o.max_speed = 0.1;
  CHECK_THROWS_WITH_AS(gauss_markov_current(o), doctest::Contains("speed: must lie in"),
                       invalid_parameter);
  // A model drifts with it (neutrally buoyant, at rest relative to the water).
  const Planar<> m(kVehicle, a);
  const auto x = run_rk4(m, Vector4<double>::Zero(), Planar<>::make_state(), 20.0, 1e-2);
  CHECK(Planar<>::relative_velocity(x).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("the real-time loop sees a current changed between ticks, without allocating") {
  SurgeYaw<> m(kVehicle, Current<double>{Vector3<double>(0.2, 0, 0)});
  RealtimeOptions opt;
  opt.tick = 0.01;
  RealtimeLoop<SurgeYaw<>> loop(m, SurgeYaw<>::make_state(), 0.0, opt);
  auto zero = [](double, const SurgeYaw<>::state_type&) { return Vector4<double>::Zero(); };
  loop.run(100, zero);
  CHECK(loop.state()(0) == Approx(0.2).epsilon(1e-12));
  const Current<double> east{Vector3<double>(0, 0.3, 0)};
  const std::size_t before = lumbricus::test::allocations();
  m.set_current(east);
  loop.run(100, zero);
  CHECK(lumbricus::test::allocations() == before);
  CHECK(loop.state()(0) == Approx(0.2).epsilon(1e-12));
  CHECK(loop.state()(1) == Approx(0.3).epsilon(1e-12));
  // a refused current leaves the model as it was
  CHECK_THROWS_AS(m.set_current(Current<double>{Vector3<double>(0, 0, 1)}), invalid_parameter);
  CHECK(m.current().velocity == east.velocity);
}
