// Vehicle physics: rigid body, added mass (Lamb), Coriolis, damping, restoring, current,
// thrusters, validation, and the fang2021 preset.
#include <doctest/doctest.h>

#include <lumbricus/models.hpp>
#include <lumbricus/presets/fang2021.hpp>
#include <lumbricus/vehicle.hpp>
#include <random>

using namespace lumbricus;
using doctest::Approx;

namespace {
Vector6<double> random_vector(std::mt19937& g, double scale = 1.0) {
  std::uniform_real_distribution<double> d(-scale, scale);
  Vector6<double> v;
  for (int i = 0; i < 6; ++i) v(i) = d(g);
  return v;
}
Matrix6<double> random_spd(std::mt19937& g) {
  Matrix6<double> A;
  std::uniform_real_distribution<double> d(-1, 1);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = d(g);
  return A * A.transpose() + Matrix6<double>::Identity();
}
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const invalid_parameter& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("Lamb's prolate-spheroid coefficients against the classical table") {
  // Lamb, Hydrodynamics (1932) §373: a/b, k1, k2, k' (three decimals).
  struct Row {
    double ratio, k1, k2, kp;
  };
  const Row table[] = {{1.0, 0.500, 0.500, 0.000},  {2.0, 0.210, 0.704, 0.240},
                       {3.99, 0.082, 0.860, 0.608}, {6.01, 0.045, 0.918, 0.764},
                       {8.01, 0.029, 0.945, 0.840}, {9.97, 0.021, 0.960, 0.883}};
  for (const Row& r : table) {
    CAPTURE(r.ratio);
    const auto c = lamb_coefficients(r.ratio, 1.0);
    CHECK(std::abs(c.k1 - r.k1) < 1.5e-3);
    CHECK(std::abs(c.k2 - r.k2) < 1.5e-3);
    CHECK(std::abs(c.k_prime - r.kp) < 1.5e-3);
    CHECK(c.alpha0 + 2 * c.beta0 == Approx(2.0).epsilon(1e-13));
  }
}

TEST_CASE("Lamb coefficients: identity, sphere limit and continuity across the series switch") {
  for (double ratio : {1.0, 1.0000001, 1.001, 1.1, 1.5, 3.0, 12.76, 100.0, 1e4}) {
    const auto c = lamb_coefficients(ratio, 1.0);
    CAPTURE(ratio);
    CHECK(c.alpha0 + 2 * c.beta0 == Approx(2.0).epsilon(1e-12));
    CHECK(c.k1 > 0);
    CHECK(c.k2 >= 0.5 - 1e-12);
    CHECK(c.k_prime >= 0);
    CHECK(c.k_prime <= 1.0);
  }
  const auto s = lamb_coefficients(1.0, 1.0);
  CHECK(s.k1 == Approx(0.5).epsilon(1e-15));
  CHECK(s.k2 == Approx(0.5).epsilon(1e-15));
  CHECK(s.k_prime == 0.0);
  // Near the sphere k' ~ e^4 / 6.
  const auto n = lamb_coefficients(1.0 / std::sqrt(1 - 1e-4), 1.0);  // e^2 = 1e-4
  CHECK(n.k_prime == Approx(1e-8 / 6).epsilon(1e-3));
  // The series (e < 0.5) and the closed form (e >= 0.5) agree where they meet.
  const double r_switch = 1.0 / std::sqrt(1 - 0.25);
  const auto lo = lamb_coefficients(r_switch * (1 - 1e-9), 1.0);
  const auto hi = lamb_coefficients(r_switch * (1 + 1e-9), 1.0);
  CHECK(lo.k1 == Approx(hi.k1).epsilon(1e-7));
  CHECK(lo.k2 == Approx(hi.k2).epsilon(1e-7));
  CHECK(lo.k_prime == Approx(hi.k_prime).epsilon(1e-6));
  // Slender limit: k1 -> 0, k2 -> 1, k' -> 1.
  const auto sl = lamb_coefficients(1e6, 1.0);
  CHECK(sl.k1 < 1e-9);
  CHECK(sl.k2 == Approx(1.0).epsilon(1e-9));
  CHECK(sl.k_prime == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("fang2021 preset: added mass, damping and thrusters as in the design") {
  const auto v = presets::fang2021<double>();
  const auto c = lamb_coefficients(0.67, 0.0525);
  CHECK(c.k1 == Approx(0.0140840).epsilon(1e-5));
  CHECK(c.k2 == Approx(0.972604).epsilon(1e-6));
  CHECK(c.k_prime == Approx(0.919223).epsilon(1e-6));
  CHECK(v.added_mass().lambda(1, 1) == Approx(0.0780535).epsilon(1e-6));
  CHECK(v.added_mass().lambda(2, 2) == Approx(5.390170).epsilon(1e-6));
  CHECK(v.added_mass().lambda(3, 3) == Approx(5.390170).epsilon(1e-6));
  CHECK(v.added_mass().lambda(4, 4) == 0.0);
  CHECK(v.added_mass().lambda(6, 6) == Approx(0.460178).epsilon(1e-6));
  CHECK(v.added_mass().lambda(5, 5) == Approx(0.460178).epsilon(1e-6));
  CHECK(v.rigid_body().mass() == 5.542);
  CHECK(v.mass_matrix()(5, 5) == Approx(0.685918 + 0.460178).epsilon(1e-6));
  const auto& d = v.damping();
  CHECK(d.X_uu == Approx(0.6 / (0.374 * 0.374)));
  CHECK(d.Z_w_absw == Approx(2.0 / (0.234 * 0.234)));
  CHECK(d.Y_v_absv == d.Z_w_absw);
  const double r = 2 * 1.079 / 1.733;
  CHECK(d.N_r_absr == Approx(15 * 0.0725 / (r * r)));
  CHECK(d.M_q_absq == d.N_r_absr);
  CHECK(d.K_p == 0.01);
  CHECK(d.get("X_vv") == 0.0);
  CHECK(v.restoring().weight == v.restoring().buoyancy);
  // Float preset agrees.
  const auto f = presets::fang2021<float>();
  CHECK(f.added_mass().lambda(2, 2) == Approx(5.390170).epsilon(1e-5));
}

TEST_CASE("general Coriolis formula reproduces the paper's expanded inertial terms (Eq. 3, 8)") {
  std::mt19937 g(20211);
  const auto v = presets::fang2021<double>();
  // A general diagonal added mass with distinct lambdas, so that every term is visible.
  Vector6<double> lam;
  lam << 0.3, 2.1, 3.7, 0.05, 0.9, 1.3;
  const auto ma = AddedMass<double>::diagonal(lam);
  const double l11 = lam(0), l22 = lam(1), l33 = lam(2), l44 = lam(3), l55 = lam(4), l66 = lam(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector6<double> nu = random_vector(g, 2.0);
    const double u = nu(0), vv = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
    const Vector6<double> load = -ma.coriolis(nu) * nu;     // the added-mass inertial load
    CHECK(load(0) == Approx(-l33 * w * q + l22 * vv * r));  // X_I
    CHECK(load(1) == Approx(-l11 * u * r + l33 * w * p));   // Y_I
    CHECK(load(2) == Approx(l11 * u * q - l22 * vv * p));   // Z_I
    CHECK(load(4) == Approx((l33 - l11) * u * w + (l66 - l44) * p * r));   // M_I
    CHECK(load(5) == Approx((l11 - l22) * u * vv + (l44 - l55) * p * q));  // N_I
    // Rigid body at the CG: m(u_dot - r v + q w) etc., i.e. C_RB nu = m (omega x v) ...
    const Vector6<double> crb = v.rigid_body().coriolis(nu) * nu;
    const double m = 5.542;
    CHECK(crb(0) == Approx(m * (q * w - r * vv)));  // ma_x = m(u_dot - r v + q w)
    CHECK(crb(1) == Approx(m * (r * u - p * w)));   // ma_y = m(v_dot + r u - p w)
    CHECK(crb(2) == Approx(m * (p * vv - q * u)));  // ma_z = m(w_dot - q u + p v)
    CHECK(coriolis_term<double>(ma.matrix(), nu).isApprox(ma.coriolis(nu) * nu, 1e-12));
  }
}

TEST_CASE("Coriolis matrices are skew-symmetric: nu^T C(nu) nu = 0 for any SPD mass") {
  std::mt19937 g(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix6<double> M = random_spd(g);
    const Vector6<double> nu = random_vector(g, 3.0);
    const Matrix6<double> C = coriolis_matrix<double>(M, nu);
    CHECK((C + C.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(std::abs(nu.dot(C * nu)) < 1e-10);
  }
  const auto v = presets::fang2021<double>();
  const Vector6<double> nu = random_vector(g);
  const Matrix6<double> C = v.rigid_body().coriolis(nu) + v.added_mass().coriolis(nu);
  CHECK((C + C.transpose()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("Munk moment of the slender body is destabilising") {
  const auto v = presets::fang2021<double>();
  Vector6<double> nu = Vector6<double>::Zero();
  nu(0) = 1.0;  // forward
  nu(1) = 0.1;  // drifting to starboard: velocity 5.7 deg right of the nose
  const Vector6<double> load = -v.added_mass().coriolis(nu) * nu;
  const double l11 = v.added_mass().lambda(1, 1), l22 = v.added_mass().lambda(2, 2);
  CHECK(load(5) == Approx((l11 - l22) * 1.0 * 0.1));
  // N < 0 turns the nose to port, away from the velocity: the sideslip angle grows.
  CHECK(load(5) < 0);
  nu(1) = -0.1;
  CHECK((-v.added_mass().coriolis(nu) * nu)(5) > 0);
}

TEST_CASE("damping power is non-negative and the odd extension damps reverse motion") {
  std::mt19937 g(3);
  const auto d = presets::fang2021_damping<double>();
  for (int trial = 0; trial < 200; ++trial) {
    const Vector6<double> nu = random_vector(g, 3.0);
    CHECK(nu.dot(d.term(nu)) >= 0.0);
  }
  Damping<double> r;
  std::uniform_real_distribution<double> pos(0, 5);
  r.X_u = pos(g);
  r.X_uu = pos(g);
  r.Y_v = pos(g);
  r.Y_v_absv = pos(g);
  r.Z_w = pos(g);
  r.Z_w_absw = pos(g);
  r.K_p = pos(g);
  r.K_p_absp = pos(g);
  r.M_q = pos(g);
  r.M_q_absq = pos(g);
  r.N_r = pos(g);
  r.N_r_absr = pos(g);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector6<double> nu = random_vector(g, 3.0);
    CHECK(nu.dot(r.term(nu)) >= 0.0);
  }
  Vector6<double> fwd = Vector6<double>::Zero(), rev = Vector6<double>::Zero();
  fwd(0) = 0.5;
  rev(0) = -0.5;
  CHECK(d.term(fwd)(0) == Approx(d.X_uu * 0.25));
  CHECK(d.term(rev)(0) == Approx(-d.X_uu * 0.25));  // u|u|, not u^2
  // Every paper term in its place (Eq. 3 / Eq. 8), one coefficient at a time.
  Vector6<double> nu;
  nu << 0.3, -0.4, 0.5, 0.2, -0.6, 0.7;
  const double u = 0.3, v = -0.4, w = 0.5, p = 0.2, q = -0.6, rr = 0.7;
  struct Term {
    const char* name;
    int row;
    double value;
  };
  const Term terms[] = {{"X_vv", 0, v * v},
                        {"X_rr", 0, rr * rr},
                        {"X_vr", 0, v * rr},
                        {"Y_r", 1, rr},
                        {"Y_r|r|", 1, rr * std::abs(rr)},
                        {"Y_v|r|", 1, v * std::abs(rr)},
                        {"Z_|w|", 2, std::abs(w)},
                        {"Z_q", 2, q},
                        {"Z_ww", 2, w * w},
                        {"Z_w|q|", 2, w * std::abs(q)},
                        {"Z_q|q|", 2, q * std::abs(q)},
                        {"K_p|p|", 3, p * std::abs(p)},
                        {"M_w", 4, w},
                        {"M_|w|", 4, std::abs(w)},
                        {"M_w|w|", 4, w * std::abs(w)},
                        {"M_ww", 4, w * w},
                        {"M_w|q|", 4, w * std::abs(q)},
                        {"N_v", 5, v},
                        {"N_v|v|", 5, v * std::abs(v)},
                        {"N_v|r|", 5, v * std::abs(rr)},
                        {"X_u", 0, u}};
  for (const Term& t : terms) {
    CAPTURE(t.name);
    Damping<double> one;
    one.set(t.name, 2.0);
    const Vector6<double> f = one.term(nu);
    for (int i = 0; i < 6; ++i) CHECK(f(i) == Approx(i == t.row ? 2.0 * t.value : 0.0));
  }
}

TEST_CASE("damping rows with held velocities equal the full damping vector") {
  Damping<double> d;
  std::mt19937 g(99);
  std::uniform_real_distribution<double> c(0.1, 3.0);
  for (const auto& e : Damping<double>::table()) d.*(e.member) = c(g);
  for (int trial = 0; trial < 50; ++trial) {
    // (term() itself is checked term by term against Eq. 3 / Eq. 8 in the test above.)
    Vector6<double> nu = random_vector(g, 2.0);
    // Vertical (bits u, w, q): v = p = r = 0; the pruned rows equal the full vector.
    Vector6<double> nv = nu;
    nv(1) = nv(3) = nv(5) = 0;
    const Vector6<double> full = d.term(nv);
    CHECK(d.term_row<0x15, 0>(nv) == Approx(full(0)));
    CHECK(d.term_row<0x15, 2>(nv) == Approx(full(2)));
    CHECK(d.term_row<0x15, 4>(nv) == Approx(full(4)));
    // Surge-yaw (bits u and r): v = w = p = q = 0.
    nu(1) = nu(2) = nu(3) = nu(4) = 0;
    const Vector6<double> sy = d.term(nu);
    CHECK(d.term_row<0x21, 0>(nu) == Approx(sy(0)));
    CHECK(d.term_row<0x21, 5>(nu) == Approx(sy(5)));
  }
}

TEST_CASE("restoring term: hand-computed cases with CG/CB offsets, Euler and matrix forms") {
  Restoring<double> g;
  g.weight = 50.0;
  g.buoyancy = 54.0;
  g.r_g = Vector3<double>(0.0, 0.0, 0.02);  // CG 2 cm below the origin
  g.r_b = Vector3<double>(0.0, 0.0, 0.0);
  // Level, 4 N positively buoyant: g(2) = -(W - B) = 4, so the load -g pushes the body up
  // (z points down).
  const Vector6<double> g0 = g.term(Matrix3<double>::Identity());
  CHECK(g0(2) == Approx(4.0));
  CHECK(g0.tail<3>().norm() < 1e-15);
  // Rolled by phi: the low CG gives a righting moment K = -g(3) = -zg W sin(phi).
  const double phi = 0.3;
  const Vector6<double> gr = g.term(rotation_zyx(phi, 0.0, 0.0));
  CHECK(-gr(3) == Approx(-0.02 * 50.0 * std::sin(phi)));
  // Pitched nose-up by theta: the righting moment brings the nose down, M = -zg W sin(theta).
  const double th = 0.2;
  const Vector6<double> gp = g.term(rotation_zyx(0.0, th, 0.0));
  CHECK(-gp(4) == Approx(-0.02 * 50.0 * std::sin(th)));
  CHECK(gp(0) == Approx((50.0 - 54.0) * std::sin(th)));
  // The Euler-angle form (Fossen Eq. 4.6) equals the rotation-matrix form everywhere.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> a(-1.4, 1.4);
  g.r_g = Vector3<double>(0.01, -0.02, 0.03);
  g.r_b = Vector3<double>(-0.02, 0.01, -0.01);
  for (int i = 0; i < 20; ++i) {
    const double f = a(rng), t = a(rng), p = a(rng);
    CHECK(g.term(rotation_zyx(f, t, p)).isApprox(g.term_euler(f, t), 1e-12));
  }
  // Neutral, centred: g = 0 at any attitude (the paper's assumption 1).
  Restoring<double> n{10.0, 10.0, Vector3<double>::Zero(), Vector3<double>::Zero()};
  CHECK(n.term(rotation_zyx(0.4, -0.7, 2.0)).norm() < 1e-14);
}

TEST_CASE("current: body-frame components and the rate a rotating body sees") {
  Current<double> c{Vector3<double>(0.3, -0.1, 0.05)};
  const double psi = 0.5;
  const Matrix3<double> R = rotation_zyx(0.0, 0.0, psi);
  const Vector6<double> nc = c.body(R);
  CHECK(nc(0) == Approx(0.3 * std::cos(psi) - 0.1 * std::sin(psi)));
  CHECK(nc(1) == Approx(-0.3 * std::sin(psi) - 0.1 * std::cos(psi)));
  CHECK(nc(2) == Approx(0.05));
  CHECK(nc.tail<3>().norm() == 0.0);
  // d/dt R^T v_c = -omega x R^T v_c; check by finite differences of yaw at r = 0.7 rad/s.
  const double r = 0.7, h = 1e-6;
  const Vector6<double> fd =
      (c.body(rotation_zyx(0.0, 0.0, psi + r * h)) - c.body(rotation_zyx(0.0, 0.0, psi - r * h))) /
      (2 * h);
  CHECK(c.body_rate(R, Vector3<double>(0, 0, r)).isApprox(fd, 1e-6));
}

TEST_CASE("thrust map reproduces X_T, N_T, Z_T, M_T of the paper") {
  const auto v = presets::fang2021<double>();
  const double FL = 10, FR = -5, FF = 1.5, FB = 0.5, L = 0.0725, Lv = 0.40;
  const Vector6<double> tau = v.thrusters().load(Vector4<double>(FL, FR, FF, FB));
  CHECK(tau(0) == Approx(FL + FR));
  CHECK(tau(1) == Approx(0.0));
  CHECK(tau(2) == Approx(FF + FB));
  CHECK(tau(3) == Approx(0.0));
  CHECK(tau(4) == Approx(-FF * Lv + FB * Lv));
  CHECK(tau(5) == Approx(FL * L - FR * L));
  // Asymmetric arms in the general layout.
  const auto t = four_propeller_layout(0.1, 0.2, 0.3, 0.4);
  const Vector6<double> ta = t.load(Vector4<double>(1, 2, 3, 4));
  CHECK(ta(5) == Approx(1 * 0.1 - 2 * 0.2));
  CHECK(ta(4) == Approx(-3 * 0.3 + 4 * 0.4));
  // Contracted propellers give no horizontal thrust; half-deployed gives half.
  const auto fp = presets::fang2021_propellers<double>();
  const Vector6<double> tc = fp.at(0.0).load(Vector4<double>(10, 10, 1, 1));
  CHECK(tc(0) == 0.0);
  CHECK(tc(5) == 0.0);
  CHECK(tc(2) == Approx(2.0));
  CHECK(fp.at(0.5).load(Vector4<double>(10, 10, 0, 0))(0) == Approx(10.0));
  CHECK(fp.at(1.0).matrix().isApprox(v.thrusters().matrix()));
}

TEST_CASE(
    "loads and terms: load = -term; damping opposes motion, restoring rights, thrust is B f") {
  std::mt19937 g(23);
  // Damping: the load -d(nu) opposes the motion (passivity, nu . load <= 0).
  const auto d = presets::fang2021_damping<double>();
  for (int trial = 0; trial < 100; ++trial) {
    const Vector6<double> nu = random_vector(g, 3.0);
    CHECK(nu.dot(d.load(nu)) <= 0.0);
    CHECK(d.load(nu) == -d.term(nu));
  }
  Vector6<double> ahead = Vector6<double>::Zero();
  ahead(0) = 0.8;
  CHECK(d.load(ahead)(0) == Approx(-(d.X_u * 0.8 + d.X_uu * 0.64)));  // drag points aft
  // Restoring: neutral body, centre of gravity BG = 3 cm below the centre of buoyancy (z down).
  // Pitched nose-up, the load pitches it back (M < 0); rolled to starboard, it rolls it back.
  Restoring<double> r{100.0, 100.0, Vector3<double>(0.0, 0.0, 0.05), Vector3<double>(0, 0, 0.02)};
  const double BG = 0.03, th = 0.25, phi = 0.3;
  CHECK(r.load(rotation_zyx(0.0, th, 0.0))(4) == Approx(-BG * 100.0 * std::sin(th)));
  CHECK(r.load(rotation_zyx(0.0, -th, 0.0))(4) > 0.0);
  CHECK(r.load(rotation_zyx(phi, 0.0, 0.0))(3) == Approx(-BG * 100.0 * std::sin(phi)));
  CHECK(r.load(rotation_zyx(phi, th, 0.4)) == -r.term(rotation_zyx(phi, th, 0.4)));
  Restoring<double> heavy{110.0, 100.0, Vector3<double>::Zero(), Vector3<double>::Zero()};
  CHECK(heavy.load(Matrix3<double>::Identity())(2) == Approx(10.0));  // sinks: +z is down
  // Thrust: the load is B f, forward thrust pushes forward.
  const auto v = presets::fang2021<double>();
  const Vector4<double> f(3.0, 2.0, -1.0, 0.5);
  CHECK(v.thrusters().load(f) == v.thrusters().matrix() * f);
  CHECK(v.thrusters().load(Vector4<double>(1, 1, 0, 0))(0) == Approx(2.0));
  // Coriolis: the term C(nu) nu does no work, and the added-mass load is -C_A(nu) nu.
  const Vector6<double> nu = random_vector(g, 2.0);
  const Matrix6<double> M = v.mass_matrix();
  CHECK(std::abs(nu.dot(coriolis_term<double>(M, nu))) < 1e-12);
  CHECK(coriolis_term<double>(v.added_mass().matrix(), nu)
            .isApprox(v.added_mass().coriolis(nu) * nu, 1e-12));
  // The deprecated names are the terms, not the loads.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  CHECK(d.force(nu) == d.term(nu));
  CHECK(d.force_row<0x3F, 5>(nu) == d.term(nu)(5));
  CHECK(r.vector(rotation_zyx(phi, th, 0.0)) == r.term(rotation_zyx(phi, th, 0.0)));
  CHECK(r.vector_euler(phi, th) == r.term_euler(phi, th));
  CHECK(coriolis_force<double>(M, nu) == coriolis_term<double>(M, nu));
  CHECK(coriolis_force_from_momentum<double>(M * nu, nu) == coriolis_term<double>(M, nu));
#pragma GCC diagnostic pop
}

TEST_CASE("validation names the parameter and the rule") {
  const Matrix3<double> I = Vector3<double>(1, 2, 2.5).asDiagonal();
  CHECK(error_of([&] { RigidBody<double>(-1.0, I); }).find("mass: must be positive") == 0);
  CHECK(error_of([&] { RigidBody<double>(std::nan(""), I); }).find("mass: must be finite") == 0);
  CHECK(error_of([&] { RigidBody<double>::principal(1.0, -1.0, 1.0, 1.0); }).find("Ix") == 0);
  Matrix3<double> asym = I;
  asym(0, 1) = 0.3;
  CHECK(error_of([&] { RigidBody<double>(1.0, asym); }).find("inertia: must be symmetric") == 0);
  CHECK(error_of([&] {
          RigidBody<double>::principal(1.0, 1.0, 1.0, 5.0);
        }).find("triangle inequality") != std::string::npos);
  Matrix6<double> Ma = Matrix6<double>::Identity();
  Ma(2, 2) = -0.5;
  CHECK(error_of([&] { AddedMass<double>{Ma}; }).find("added_mass: must be symmetric positive") ==
        0);
  CHECK(error_of([&] {
          lamb_coefficients(0.05, 0.1);
        }).find("a: semi-major axis must satisfy a >= b") == 0);
  CHECK(error_of([&] { lamb_coefficients(0.1, 0.0); }).find("b: must be positive") == 0);
  Damping<double> d;
  CHECK(error_of([&] { d.set("N_r|r|", -1.0); }).find("N_r|r|: must be non-negative") == 0);
  CHECK(error_of([&] { d.set("X_bogus", 1.0); }).find("X_bogus: is not a damping coefficient") ==
        0);
  CHECK(error_of([&] {
          d.set("Y_r", std::numeric_limits<double>::infinity());
        }).find("Y_r: must be finite") == 0);
  CHECK_NOTHROW(d.set("Y_r", -2.0));  // cross terms have no sign rule
  CHECK(error_of([&] {
          (void)presets::fang2021_propellers<double>().at(1.5);
        }).find("deployment: must be in [0, 1]") == 0);
  CHECK(error_of([&] { four_propeller_layout(-0.1, 0.1, 0.4, 0.4); }).find("L_L") == 0);
  Restoring<double> g;
  g.weight = -1;
  const auto v = presets::fang2021<double>();
  CHECK(error_of([&] { (void)v.with_restoring(g); }).find("weight: must be non-negative") == 0);
  CHECK(error_of([&] {
          ThrusterArray<double, 1>(
              {Thruster<double>{Vector3<double>::Zero(), Vector3<double>::Zero()}});
        }).find("thruster[0].direction: must be a non-zero vector") == 0);
  CHECK(error_of([&] {
          Current<double>{Vector3<double>(std::nan(""), 0, 0)}.validate();
        }).find("current: must be finite") == 0);
}

TEST_CASE("rigid body with a CG offset: M_RB blocks and the parallel-axis theorem") {
  const Vector3<double> rg(0.1, 0.0, 0.05);
  const auto rb = RigidBody<double>::principal(2.0, 0.1, 0.2, 0.25, rg);
  const Matrix6<double>& M = rb.mass_matrix();
  CHECK((M - M.transpose()).norm() < 1e-15);
  CHECK(M(0, 4) == Approx(2.0 * 0.05));                             // m z_g in the X row, q column
  CHECK(M(2, 4) == Approx(-2.0 * 0.1));                             // -m x_g
  CHECK(M(4, 4) == Approx(0.2 + 2.0 * (0.1 * 0.1 + 0.05 * 0.05)));  // I_y about the origin
  CHECK(M(5, 5) == Approx(0.25 + 2.0 * 0.1 * 0.1));
  // Rigid-body Coriolis with offset still skew-symmetric.
  std::mt19937 g(5);
  const Vector6<double> nu = random_vector(g);
  CHECK(std::abs(nu.dot(rb.coriolis(nu) * nu)) < 1e-12);
}

TEST_CASE("lift-type and cross coefficients: each in its row, with its sign") {
  // nu = [u v w p q r], all positive and distinct: each term enters d (load -d) of its row only.
  Vector6<double> nu;
  nu << 1.5, 0.3, 0.2, 0.7, 0.4, 0.5;
  const double u = nu(0), v = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
  struct Case {
    const char* name;
    int row;
    double term;
  };
  const Case cases[] = {
      {"X_ww", 0, w * w}, {"X_qq", 0, q * q}, {"X_wq", 0, w * q}, {"Y_uv", 1, u * v},
      {"Y_ur", 1, u * r}, {"Y_wp", 1, w * p}, {"Y_pq", 1, p * q}, {"Z_uw", 2, u * w},
      {"Z_uq", 2, u * q}, {"Z_vp", 2, v * p}, {"Z_rp", 2, r * p}, {"M_uw", 4, u * w},
      {"M_uq", 4, u * q}, {"M_vp", 4, v * p}, {"M_rp", 4, r * p}, {"N_uv", 5, u * v},
      {"N_ur", 5, u * r}, {"N_wp", 5, w * p}, {"N_pq", 5, p * q}, {"K_pp", 3, p * p}};
  for (const Case& c : cases) {
    CAPTURE(c.name);
    Damping<double> d;
    d.set(c.name, 2.0);
    CHECK(d.get(c.name) == 2.0);
    const Vector6<double> f = d.term(nu);
    for (int i = 0; i < 6; ++i) CHECK(f(i) == Approx(i == c.row ? 2.0 * c.term : 0.0));
    // Sign rule: a positive coefficient gives a load -c * term opposing the motion (all
    // velocities positive here): the load in its row is negative.
    CHECK(-f(c.row) < 0.0);
    // Prestero's Y_uv = -28.6 kg/m (a derivative) is stored as +28.6: the sway lift opposes v.
  }
  // Forward-speed sway lift acts like linear sway damping: Y_uv u is the effective Y_v.
  Damping<double> lift;
  lift.set("Y_uv", 28.6);
  Damping<double> linear;
  linear.set("Y_v", 28.6 * u);
  CHECK(lift.term(nu)(1) == Approx(linear.term(nu)(1)));
  // The compile-time pruned rows agree with the full rows for every new term.
  Damping<double> all;
  for (const Case& c : cases) all.set(c.name, 1.0 + 0.1 * c.row);
  Vector6<double> planar = nu;
  planar(2) = planar(3) = planar(4) = 0;
  CHECK(all.term_row<0x23, 1>(planar) == Approx(all.term(planar)(1)));
  CHECK(all.term_row<0x23, 5>(planar) == Approx(all.term(planar)(5)));
  Vector6<double> vertical = nu;
  vertical(1) = vertical(3) = vertical(5) = 0;
  CHECK(all.term_row<0x15, 2>(vertical) == Approx(all.term(vertical)(2)));
  CHECK(all.term_row<0x15, 4>(vertical) == Approx(all.term(vertical)(4)));
  CHECK(all.term_row<0x15, 0>(vertical) == Approx(all.term(vertical)(0)));
  // An unknown name lists the valid ones.
  const std::string e = error_of([] { Damping<double>{}.set("Y_vv", 1.0); });
  CHECK(e.find("Y_vv: is not a damping coefficient") == 0);
  CHECK(e.find("valid names: X_u, X_uu,") != std::string::npos);
  CHECK(e.find("N_ur") != std::string::npos);
}

TEST_CASE("one centre of gravity: restoring takes r_g from the rigid body or refuses a mismatch") {
  const Vector3<double> rg(0.0, 0.0, 0.0196);
  const auto rb = RigidBody<double>::principal(30.48, 0.177, 3.45, 3.45, rg);
  Restoring<double> g;
  g.weight = 299.0;
  g.buoyancy = 306.0;
  const Vehicle<double, 1> v(rb, AddedMass<double>{}, Damping<double>{}, g,
                             ThrusterArray<double, 1>(std::array<Thruster<double>, 1>{}));
  CHECK(v.restoring().r_g == rg);
  // Pitched by theta, the low CG rights the body: M = -zg W sin(theta) from the one r_g.
  const double th = 0.1;
  CHECK(v.restoring().load(rotation_zyx(0.0, th, 0.0))(4) ==
        Approx(-0.0196 * 299.0 * std::sin(th)));
  g.r_g = Vector3<double>(0.0, 0.0, 0.02);
  CHECK(error_of([&] {
          Vehicle<double, 1>(rb, AddedMass<double>{}, Damping<double>{}, g,
                             ThrusterArray<double, 1>(std::array<Thruster<double>, 1>{}));
        }).find("restoring.r_g: must equal the rigid body's centre of gravity") == 0);
  g.r_g = rg;  // the same value is accepted
  CHECK_NOTHROW(Vehicle<double, 1>(rb, AddedMass<double>{}, Damping<double>{}, g,
                                   ThrusterArray<double, 1>(std::array<Thruster<double>, 1>{})));
}

TEST_CASE("inertia about the body origin is converted to the CG (parallel-axis theorem)") {
  const double m = 2.0;
  const Vector3<double> rg(0.1, -0.2, 0.3);
  Matrix3<double> Ig;
  Ig << 0.5, 0.01, -0.02, 0.01, 0.6, 0.03, -0.02, 0.03, 0.7;
  const RigidBody<double> a(m, Ig, rg);
  // Hand-computed: I_o = I_cg + m (|r|^2 I - r r^T).
  const Matrix3<double> Io =
      Ig + m * (rg.squaredNorm() * Matrix3<double>::Identity() - rg * rg.transpose());
  CHECK(a.inertia_origin().isApprox(Io, 1e-14));
  CHECK(Io(0, 0) == Approx(0.5 + m * (0.04 + 0.09)));
  CHECK(Io(0, 1) == Approx(0.01 - m * (0.1 * -0.2)));
  const auto b = RigidBody<double>::from_origin_inertia(m, Io, rg);
  CHECK(b.inertia_cg().isApprox(Ig, 1e-14));
  CHECK(b.mass_matrix().isApprox(a.mass_matrix(), 1e-14));
}

TEST_CASE("the SPD check's smallest eigenvalue (Jacobi) against a known spectrum") {
  // Q diag(l) Q^T with a random orthogonal Q (Householder reflections of random vectors):
  // the smallest eigenvalue comes back to round-off, also for an indefinite or singular
  // spectrum and for scales far from 1.
  std::mt19937 g(7);
  for (const double scale : {1e-9, 1.0, 1e12}) {
    for (const double lmin : {3.0, 1e-7, 0.0, -2.5}) {
      const Vector6<double> l(lmin, 4.0, 9.0, 10.0, 55.0, 120.0);
      Matrix6<double> Q = Matrix6<double>::Identity();
      for (int k = 0; k < 3; ++k) {
        const Vector6<double> v = random_vector(g).normalized();
        Q = (Matrix6<double>::Identity() - 2.0 * v * v.transpose()) * Q;
      }
      const Matrix6<double> A = scale * (Q * l.asDiagonal() * Q.transpose());
      const double got = detail::smallest_symmetric_eigenvalue<6>(A);
      CHECK(got == Approx(scale * lmin).epsilon(1e-12).scale(scale * 120.0));
    }
  }
  // The checks it serves: definite accepted, semi-definite only where allowed, by name.
  const Matrix6<double> I = Matrix6<double>::Identity();
  const auto spd = [](const Matrix6<double>& M, bool semi) {
    return error_of([&] { detail::require_spd<double, 6>(M, "M", semi); });
  };
  CHECK(spd(I, false) == "no error");
  Matrix6<double> S = I;
  S(2, 2) = 0.0;
  CHECK(spd(S, true) == "no error");
  CHECK(spd(S, false).find("M: must be symmetric positive definite") != std::string::npos);
  S(2, 2) = -1.0;
  CHECK(spd(S, true).find("semi-definite (smallest eigenvalue -1") != std::string::npos);
}

TEST_CASE("with_rigid_body: a new M_RB in M, the restoring forces at the new centre of gravity") {
  const auto v = presets::fang2021<double>();
  const Vector3<double> rg(0.0, 0.0, 0.03);
  const auto rb = RigidBody<double>::principal(2.0 * v.rigid_body().mass(), 0.01, 0.2, 0.2, rg);
  const auto heavy = v.with_rigid_body(rb);
  CHECK(heavy.rigid_body().mass() == 2.0 * v.rigid_body().mass());
  CHECK((heavy.mass_matrix() - (rb.mass_matrix() + v.added_mass().matrix())).norm() < 1e-12);
  CHECK(heavy.restoring().r_g == rg);  // one centre of gravity: moved with the rigid body
  CHECK(heavy.restoring().weight == v.restoring().weight);  // kept, as documented
  CHECK(heavy.damping().X_uu == v.damping().X_uu);
  // The original is an unchanged value.
  CHECK((v.mass_matrix() - (v.rigid_body().mass_matrix() + v.added_mass().matrix())).norm() <
        1e-12);
}

TEST_CASE("kinetic energy 1/2 nu^T (M_RB + M_A) nu: closed forms, symmetry, positivity [J]") {
  const auto v = presets::fang2021<double>();
  const double m = v.rigid_body().mass();
  // Pure surge: T = (m + lambda11) u^2 / 2; pure yaw: (I_z + lambda66) r^2 / 2.
  Vector6<double> nu = Vector6<double>::Zero();
  nu(0) = 0.4;
  CHECK(v.kinetic_energy(nu) ==
        Approx(0.5 * (m + v.added_mass().lambda(1, 1)) * 0.16).epsilon(1e-14));
  nu.setZero();
  nu(5) = 0.3;
  CHECK(v.kinetic_energy(nu) ==
        Approx(0.5 * (v.rigid_body().mass_matrix()(5, 5) + v.added_mass().lambda(6, 6)) * 0.09)
            .epsilon(1e-14));
  std::mt19937 g(17);
  for (int k = 0; k < 20; ++k) {
    const Vector6<double> n = random_vector(g);
    const double T = v.kinetic_energy(n);
    CHECK(T > 0.0);
    CHECK(v.kinetic_energy(-n) == Approx(T).epsilon(1e-14));
    CHECK(v.kinetic_energy(2.0 * n) == Approx(4.0 * T).epsilon(1e-14));  // quadratic
  }
  CHECK(v.kinetic_energy(Vector6<double>::Zero()) == 0.0);
  // Without damping, restoring and thrust the six-DOF model conserves it: the Coriolis loads
  // do no work, dT/dt = nu^T M nu_dot = 0 at any state.
  const SixDof<> free(v.with_damping(Damping<double>{}).with_restoring(Restoring<double>{}));
  for (int k = 0; k < 5; ++k) {
    const Vector6<double> eta = 0.3 * random_vector(g), n = random_vector(g);
    SixDof<>::state_type x = SixDof<>::make_state(eta, n), dx;
    free.derivative_tau(x, Vector6<double>::Zero(), dx);
    const Vector6<double> nu_dot = SixDof<>::velocity(dx);
    CHECK(std::abs(n.dot(v.mass_matrix() * nu_dot)) < 1e-10 * (1.0 + v.kinetic_energy(n)));
  }
}

TEST_CASE("AddedMass::lambda counts from 1 (paper notation), matrix() from 0") {
  Matrix6<double> A = Matrix6<double>::Identity();
  A(1, 5) = A(5, 1) = 0.25;  // lambda26 = lambda62
  A(0, 0) = 3.0;             // lambda11
  const AddedMass<double> ma(A);
  CHECK(ma.lambda(1, 1) == 3.0);
  CHECK(ma.lambda(2, 6) == 0.25);
  CHECK(ma.lambda(6, 2) == 0.25);
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) CHECK(ma.lambda(i, j) == ma.matrix()(i - 1, j - 1));
  CHECK(error_of([&] { (void)ma.lambda(0, 0); }).find("lambda index: must be in 1..6") == 0);
  CHECK(error_of([&] { (void)ma.lambda(1, 7); }).find("matrix() counts from 0") !=
        std::string::npos);
}
