// Swimming models: state layouts, closed forms, the paper's equations, restrictions of the
// six-DOF model (properties in test_models_properties.cpp).
#include <doctest/doctest.h>

#include <lumbricus/lumbricus.hpp>
#include <random>

#include "../support/models.hpp"

using namespace lumbricus;
using namespace lumbricus::test;
using doctest::Approx;

TEST_CASE("state layouts follow from the DOF set") {
  static_assert(Surge<>::state_size == 2 && Surge<>::pose_size == 1);
  static_assert(Heave<>::state_size == 2);
  static_assert(SurgeYaw<>::state_size == 5 && SurgeYaw<>::pose_size == 3);
  static_assert(Planar<>::state_size == 6);
  static_assert(Vertical<>::state_size == 6);
  static_assert(SixDof<>::state_size == 12);
  static_assert(SixDof<double, QuaternionAttitude>::state_size == 13);
  CHECK(SurgeYaw<>::state_name(0) == "x");
  CHECK(SurgeYaw<>::state_name(1) == "y");
  CHECK(SurgeYaw<>::state_name(2) == "psi");
  CHECK(SurgeYaw<>::state_name(3) == "u");
  CHECK(SurgeYaw<>::state_name(4) == "r");
  CHECK(Vertical<>::state_name(1) == "z");
  CHECK(Vertical<>::state_name(2) == "theta");
  CHECK(Vertical<>::state_name(5) == "q");
  CHECK(Heave<>::state_name(0) == "z");
  CHECK(SixDof<double, QuaternionAttitude>::state_name(3) == "qw");
  Vector6<double> eta, nu;
  eta << 1, 2, 3, 0.1, 0.2, 0.3;
  nu << 4, 5, 6, 0.4, 0.5, 0.6;
  const auto x = Planar<>::make_state(eta, nu);
  CHECK(x(0) == 1);
  CHECK(x(1) == 2);
  CHECK(x(2) == 0.3);
  CHECK(x(3) == 4);
  CHECK(x(4) == 5);
  CHECK(x(5) == 0.6);
  CHECK(Planar<>::velocity(x)(2) == 0.0);
  CHECK(Planar<>::pose(x)(4) == 0.0);
  const auto q = SixDof<double, QuaternionAttitude>::make_state(eta, nu);
  CHECK(SixDof<double, QuaternionAttitude>::pose(q).isApprox(eta, 1e-12));
}

TEST_CASE("Surge and Heave against the closed-form tanh solution (Eq. 6, Eq. 9)") {
  const double F = 0.6;
  const double Xuu = kVehicle.damping().X_uu, l11 = kVehicle.added_mass().lambda(1, 1);
  const double V = std::sqrt(F / Xuu);
  Surge<> surge(kVehicle);
  for (double T : {0.5, 2.0, 10.0, 40.0}) {
    const auto x =
        run_rk4(surge, Vector4<double>(F / 2, F / 2, 0, 0), Surge<>::make_state(), T, 1e-3);
    const double u_exact = V * std::tanh(T * Xuu * V / (kM + l11));
    const double x_exact = (kM + l11) / Xuu * std::log(std::cosh(T * Xuu * V / (kM + l11)));
    CAPTURE(T);
    CHECK(x(1) == Approx(u_exact).epsilon(1e-10));
    CHECK(x(0) == Approx(x_exact).epsilon(1e-10));
  }
  CHECK(V == Approx(0.374).epsilon(1e-12));  // Fig. 12(c), ODE45
  const double Fz = 2.0;
  const double Zww = kVehicle.damping().Z_w_absw, l33 = kVehicle.added_mass().lambda(3, 3);
  const double W = std::sqrt(Fz / Zww);
  Heave<> heave(kVehicle);
  for (double T : {0.5, 3.0, 20.0}) {
    const auto x = run_rk4(heave, Vector4<double>(0, 0, 1, 1), Heave<>::make_state(), T, 1e-3);
    CAPTURE(T);
    CHECK(x(1) == Approx(W * std::tanh(T * Zww * W / (kM + l33))).epsilon(1e-10));
  }
  CHECK(W == Approx(0.234).epsilon(1e-12));  // Fig. 12(d), ODE45
  // Reverse thrust: the odd extension u|u| gives the mirror image.
  const auto xr =
      run_rk4(surge, Vector4<double>(-F / 2, -F / 2, 0, 0), Surge<>::make_state(), 40.0, 1e-2);
  CHECK(xr(1) == Approx(-V).epsilon(1e-9));
}

TEST_CASE("SurgeYaw is exactly the paper's Eq. 4") {
  SurgeYaw<> m(kVehicle);
  const double l11 = kVehicle.added_mass().lambda(1, 1), l66 = kVehicle.added_mass().lambda(6, 6);
  const double Iz = 0.685918, L = 0.0725;
  const auto& d = kVehicle.damping();
  std::mt19937 g(4);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int i = 0; i < 50; ++i) {
    SurgeYaw<>::state_type x;
    for (int k = 0; k < 5; ++k) x(k) = U(g);
    const double FL = 5 * U(g), FR = 5 * U(g), u = x(3), r = x(4), psi = x(2);
    SurgeYaw<>::state_type dx;
    m.derivative(x, Vector4<double>(FL, FR, U(g), U(g)), dx);
    // (m + lambda11) u_dot = -(X_uu u|u| + X_rr r^2) + F_L + F_R
    CHECK(dx(3) == Approx((-(d.X_uu * u * std::abs(u) + d.X_rr * r * r) + FL + FR) / (kM + l11)));
    // (I_z + lambda66) r_dot = -(N_r r + N_r|r| r|r|) + F_L L_L - F_R L_R
    CHECK(dx(4) ==
          Approx((-(d.N_r * r + d.N_r_absr * r * std::abs(r)) + FL * L - FR * L) / (Iz + l66)));
    CHECK(dx(0) == Approx(u * std::cos(psi)));
    CHECK(dx(1) == Approx(u * std::sin(psi)));
    CHECK(dx(2) == Approx(r));
  }
}

TEST_CASE("Planar is exactly the paper's Eq. 2-3 and Vertical its Eq. 7-8") {
  // A vehicle with every planar and vertical damping term set and a general diagonal M_A.
  Damping<double> d;
  d.X_uu = 4.0;
  d.X_vv = 1.5;
  d.X_rr = 0.3;
  d.X_vr = -0.2;
  d.Y_v = 0.8;
  d.Y_r = 0.4;
  d.Y_v_absv = 30;
  d.Y_r_absr = 0.7;
  d.Y_v_absr = 0.9;
  d.N_v = 0.3;
  d.N_r = 0.2;
  d.N_v_absv = 0.5;
  d.N_r_absr = 0.7;
  d.N_v_absr = 0.1;
  d.Z_w = 0.6;
  d.Z_absw = 0.2;
  d.Z_q = 0.3;
  d.Z_w_absw = 36;
  d.Z_ww = 0.4;
  d.Z_w_absq = 0.5;
  d.Z_q_absq = 0.6;
  d.M_w = 0.2;
  d.M_absw = 0.1;
  d.M_q = 0.3;
  d.M_w_absw = 0.4;
  d.M_ww = 0.05;
  d.M_w_absq = 0.2;
  d.M_q_absq = 0.7;
  Vector6<double> lam;
  lam << 0.08, 5.39, 5.2, 0.01, 0.45, 0.46;
  const auto v = kVehicle.with_damping(d).with_added_mass(AddedMass<double>::diagonal(lam));
  Planar<> planar(v);
  Vertical<> vertical(v);
  const double m = kM, Iy = 0.684939, Iz = 0.685918, L = 0.0725, Lv = 0.40;
  std::mt19937 g(8);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int i = 0; i < 50; ++i) {
    const double u = U(g), vv = U(g), w = U(g), q = U(g), r = U(g), psi = U(g), th = U(g);
    const double FL = 4 * U(g), FR = 4 * U(g), FF = 4 * U(g), FB = 4 * U(g);
    const Vector4<double> F(FL, FR, FF, FB);
    {
      Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
      eta(5) = psi;
      nu << u, vv, 0, 0, 0, r;
      Planar<>::state_type dx;
      planar.derivative(Planar<>::make_state(eta, nu), F, dx);
      const double ud = dx(3), vd = dx(4), rd = dx(5);
      // Eq. 3 with p = q = w = 0.
      const double XI = -lam(0) * ud + lam(1) * vv * r;
      const double YI = -lam(1) * vd - lam(0) * u * r;
      const double NI = -lam(5) * rd + (lam(0) - lam(1)) * u * vv;
      const double Xv =
          -(d.X_uu * u * std::abs(u) + d.X_vv * vv * vv + d.X_rr * r * r + d.X_vr * vv * r);
      const double Yv = -(d.Y_v * vv + d.Y_r * r + d.Y_v_absv * vv * std::abs(vv) +
                          d.Y_r_absr * r * std::abs(r) + d.Y_v_absr * vv * std::abs(r));
      const double Nv = -(d.N_v * vv + d.N_r * r + d.N_v_absv * vv * std::abs(vv) +
                          d.N_r_absr * r * std::abs(r) + d.N_v_absr * vv * std::abs(r));
      CHECK(m * (ud - r * vv) == Approx(XI + Xv + FL + FR).epsilon(1e-9));
      CHECK(m * (vd + r * u) == Approx(YI + Yv).epsilon(1e-9));
      CHECK(Iz * rd == Approx(NI + Nv + FL * L - FR * L).epsilon(1e-9));
    }
    {
      Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
      eta(4) = th;
      nu << u, 0, w, 0, q, 0;
      Vertical<>::state_type dx;
      vertical.derivative(Vertical<>::make_state(eta, nu), F, dx);
      const double ud = dx(3), wd = dx(4), qd = dx(5);
      // Eq. 8 with v = p = r = 0.
      const double XI = -lam(0) * ud - lam(2) * w * q;
      const double ZI = -lam(2) * wd + lam(0) * u * q;
      const double MI = -lam(4) * qd + (lam(2) - lam(0)) * u * w;
      const double aw = std::abs(w), aq = std::abs(q);
      const double Xv = -(d.X_uu * u * std::abs(u));
      const double Zv = -(d.Z_w * w + d.Z_absw * aw + d.Z_q * q + d.Z_w_absw * w * aw +
                          d.Z_ww * w * w + d.Z_w_absq * w * aq + d.Z_q_absq * q * aq);
      const double Mv = -(d.M_w * w + d.M_absw * aw + d.M_q * q + d.M_w_absw * w * aw +
                          d.M_ww * w * w + d.M_w_absq * w * aq + d.M_q_absq * q * aq);
      CHECK(m * (ud + q * w) == Approx(XI + Xv + FL + FR).epsilon(1e-9));
      CHECK(m * (wd - q * u) == Approx(ZI + Zv + FF + FB).epsilon(1e-9));
      CHECK(Iy * qd == Approx(MI + Mv - FF * Lv + FB * Lv).epsilon(1e-9));
      CHECK(dx(0) == Approx(u * std::cos(th) + w * std::sin(th)));
      CHECK(dx(1) == Approx(-u * std::sin(th) + w * std::cos(th)));
      CHECK(dx(2) == Approx(q));
    }
  }
}

TEST_CASE("SurgeYaw reproduces the paper's steady circle (Fig. 12a/b)") {
  SurgeYaw<> m(kVehicle);
  const auto x = run_rk4(m, Vector4<double>(10, -5, 0, 0), SurgeYaw<>::make_state(), 60.0, 1e-2);
  const double u = x(3), r = x(4);
  CHECK(u == Approx(1.079).epsilon(0.005));
  CHECK(2 * u / r == Approx(1.733).epsilon(0.005));
  CHECK(r > 0);  // F_L > F_R: a turn to starboard (psi increasing)
}

TEST_CASE("SixDof restricted to a plane reproduces Planar and Vertical to round-off") {
  SixDof<> six(kVehicle);
  Planar<> planar(kVehicle);
  Vertical<> vertical(kVehicle);
  {
    Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
    eta << 0.3, -0.2, 0, 0, 0, 0.4;
    nu << 0.2, 0.05, 0, 0, 0, -0.1;
    auto ctrl = [](double t) { return Vector4<double>(6 + 2 * std::sin(t), -3, 0, 0); };
    const auto xs = run_rk4(six, ctrl, SixDof<>::make_state(eta, nu), 30.0, 1e-2);
    const auto xp = run_rk4(planar, ctrl, Planar<>::make_state(eta, nu), 30.0, 1e-2);
    CHECK((SixDof<>::pose(xs) - Planar<>::pose(xp)).cwiseAbs().maxCoeff() < 1e-11);
    CHECK((SixDof<>::velocity(xs) - Planar<>::velocity(xp)).cwiseAbs().maxCoeff() < 1e-11);
    CHECK(std::abs(SixDof<>::velocity(xs)(1)) > 0.01);  // sway really is excited
  }
  {
    Vector6<double> eta = Vector6<double>::Zero(), nu = Vector6<double>::Zero();
    eta << 0.1, 0, 0.5, 0, 0.2, 0;
    nu << 0.2, 0, 0.05, 0, 0.05, 0;
    auto ctrl = [](double t) { return Vector4<double>(1, 1, 0.5 + 0.3 * std::cos(t), 0.5); };
    // The Munk moment (lambda33 - lambda11) u w pitches the body over within a few seconds;
    // the Euler six-DOF model stops at theta = 90 deg (tested elsewhere), so compare it up to
    // 3 s, and the quaternion model through the loops for 30 s.
    const auto xs = run_rk4(six, ctrl, SixDof<>::make_state(eta, nu), 3.0, 1e-2);
    const auto xv = run_rk4(vertical, ctrl, Vertical<>::make_state(eta, nu), 3.0, 1e-2);
    CHECK((SixDof<>::pose(xs) - Vertical<>::pose(xv)).cwiseAbs().maxCoeff() < 1e-11);
    CHECK((SixDof<>::velocity(xs) - Vertical<>::velocity(xv)).cwiseAbs().maxCoeff() < 1e-11);
    using Q = SixDof<double, QuaternionAttitude>;
    const Q sixq(kVehicle);
    const auto xq = run_rk4(sixq, ctrl, Q::make_state(eta, nu), 30.0, 1e-2);
    const auto xv30 = run_rk4(vertical, ctrl, Vertical<>::make_state(eta, nu), 30.0, 1e-2);
    CHECK((xq.head<3>() - Vertical<>::pose(xv30).head<3>()).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((Q::velocity(xq) - Vertical<>::velocity(xv30)).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((Q::rotation(xq) - Vertical<>::rotation(xv30)).cwiseAbs().maxCoeff() < 1e-8);
    CHECK(std::abs(Vertical<>::pose(xv30)(4)) > 3.2);  // it really looped
  }
}

TEST_CASE(
    "Planar with the same inputs turns a different circle than SurgeYaw (physics, not a bug)") {
  Planar<> planar(kVehicle);
  const auto x =
      run_rk4(planar, Vector4<double>(10, -5, 0, 0), Planar<>::make_state(), 120.0, 1e-2);
  const double speed = std::hypot(x(3), x(4)), r = x(5);
  const double D = 2 * speed / std::abs(r);
  CHECK(std::abs(x(4)) > 0.01);  // a steady sideslip develops
  CHECK(std::abs(D / 1.733 - 1.0) > 0.3);
}

TEST_CASE("typed state access: get<Dof>/get<Pose> and the named pose parts on every layout") {
  Vector6<double> eta, nu;
  eta << 1, 2, 3, 0.1, 0.2, 0.3;
  nu << 4, 5, 6, 0.4, 0.5, 0.6;
  // The indices follow each model's layout (and agree with state_name).
  static_assert(state_index<Surge<>>(Dof::u) == 1 && state_index<Surge<>>(Pose::x) == 0);
  static_assert(state_index<Surge<>>(Dof::r) == -1 && state_index<Surge<>>(Pose::y) == -1);
  static_assert(state_index<SurgeYaw<>>(Pose::psi) == 2 && state_index<SurgeYaw<>>(Dof::r) == 4);
  static_assert(state_index<Vertical<>>(Pose::theta) == 2 && state_index<Vertical<>>(Dof::q) == 5);
  using Q = SixDof<double, QuaternionAttitude>;
  static_assert(state_index<Q>(Quat::w) == 3 && state_index<Q>(Dof::u) == 7);
  static_assert(!holds_v<Q, Pose::psi> && holds_v<Q, Pose::z> && !holds_v<SixDof<>, Quat::w>);
  auto check_layout = [&]<class M>(M*) {
    const auto x = M::make_state(eta, nu);
    for (int i = 0; i < M::state_size; ++i) {
      const std::string name = M::state_name(i);
      const char* all[] = {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"};
      for (int k = 0; k < 12; ++k)
        if (name == all[k])
          CHECK((k < 6 ? state_index<M>(static_cast<Pose>(k))
                       : state_index<M>(static_cast<Dof>(k - 6))) == i);
    }
    CHECK(body_velocity<M>(x) == M::relative_velocity(x));
    CHECK((position<M>(x) - M::pose(x).template head<3>()).norm() < 1e-15);
    CHECK((euler_angles<M>(x) - M::pose(x).template tail<3>()).norm() < 1e-12);
  };
  check_layout(static_cast<Surge<>*>(nullptr));
  check_layout(static_cast<Heave<>*>(nullptr));
  check_layout(static_cast<SurgeYaw<>*>(nullptr));
  check_layout(static_cast<Planar<>*>(nullptr));
  check_layout(static_cast<Vertical<>*>(nullptr));
  check_layout(static_cast<SixDof<>*>(nullptr));
  check_layout(static_cast<Q*>(nullptr));
  // By reference, writable, and through a model object.
  const Planar<> m(presets::fang2021());
  auto x = Planar<>::make_state(eta, nu);
  CHECK(get<Dof::u>(m, x) == 4);
  CHECK(get<Planar<>, Pose::psi>(x) == 0.3);
  get<Dof::r>(m, x) = -0.25;
  CHECK(Planar<>::relative_velocity(x)(5) == -0.25);
  auto xq = Q::make_state(eta, nu);
  CHECK(get<Q, Quat::w>(xq) == Q::quaternion(xq)(0));
  CHECK(position<Q>(xq) == Vector3<double>(1, 2, 3));
  CHECK(euler_angles<Q>(xq)(2) == Approx(0.3).epsilon(1e-12));
  // An actuated model's states start with its swimming model's.
  using A = ActuatedModel<Surge<>, LaggedThrusters<double, 4>>;
  static_assert(state_index<A>(Dof::u) == 1 && A::state_size > Surge<>::state_size);
}
