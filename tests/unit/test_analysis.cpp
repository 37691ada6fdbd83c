// Steady states (trim), the paper's Fig. 13 maps and damping identification.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <lumbricus/analysis.hpp>
#include <lumbricus/lumbricus.hpp>

#include "../../examples/support/trim_report.hpp"  // format_trim: the maneuver --trim text
#include "../support/files.hpp"

using namespace lumbricus;
using namespace lumbricus::analysis;
using swim::format_trim;
using F4 = Vector4<double>;
using D = presets::Fang2021Data;

namespace {

const Vehicle<double, 4>& robot() {
  static const Vehicle<double, 4> v = presets::fang2021();
  return v;
}

double total_mass(int k) {
  return robot().mass_matrix()(k, k);
}

template <class Model>
typename Model::state_type settle(const Model& m, const F4& f, double t_end, double dt = 0.01) {
  auto sys = make_system(m, f);
  auto res =
      simulate(steppers::rk4<Model>{}, sys, Model::make_state(), 0.0, t_end, dt, NullObserver{});
  return res.state;
}

bool contains(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("closed forms: the root solves the one-DOF balance, and none exists without damping") {
  for (double F : {-3.0, -0.1, 0.0, 0.2, 7.5}) {
    const auto x = one_dof_steady_velocity(0.7, 2.5, 0.3, 1.5, F);
    REQUIRE(x.has_value());
    const double a = *x >= 0 ? 0.7 : 0.3, b = *x >= 0 ? 2.5 : 1.5;
    CHECK(std::copysign(a * std::abs(*x) + b * (*x) * (*x), *x) ==
          doctest::Approx(F).epsilon(1e-14));
  }
  CHECK_FALSE(one_dof_steady_velocity(0, 0, 0, 0, 1.0).has_value());
  CHECK(one_dof_steady_velocity(0, 0, 0, 0, 0.0).value() == 0.0);
  const Damping<double> d = presets::fang2021_damping();
  CHECK(surge_steady_speed(d, D::forward_force).value() ==
        doctest::Approx(D::forward_speed).epsilon(1e-14));
  CHECK(heave_steady_speed(d, D::sinking_force).value() ==
        doctest::Approx(D::sinking_speed).epsilon(1e-14));
  CHECK(surge_steady_speed(d, -0.6).value() == doctest::Approx(-D::forward_speed).epsilon(1e-14));
}

TEST_CASE("trim agrees with the closed forms of Surge, Heave and SurgeYaw (Eq. 4, 6, 9)") {
  Damping<double> d = presets::fang2021_damping();
  SUBCASE("pure quadratic (fang2021)") {}
  SUBCASE("linear + quadratic, with X_rr and N_r") {
    d.X_u = 0.8;
    d.Z_w = 1.5;
    d.X_rr = 0.3;
    d.N_r = 0.2;
  }
  const auto veh = robot().with_damping(d);
  const Surge<> surge(veh);
  const Heave<> heave(veh);
  const SurgeYaw<> sy(veh);
  for (double F : {-4.0, -0.6, 0.6, 2.0, 10.0}) {
    CAPTURE(F);
    const auto s = trim(surge, F4(F / 2, F / 2, 0, 0));
    REQUIRE(s.converged());
    CHECK(s.nu(0) == doctest::Approx(surge_steady_speed(d, F).value()).epsilon(1e-12));
    const auto h = trim(heave, F4(0, 0, F / 2, F / 2));
    REQUIRE(h.converged());
    CHECK(h.nu(2) == doctest::Approx(heave_steady_speed(d, F).value()).epsilon(1e-12));
  }
  for (const auto& f : {F4(10, -5, 0, 0), F4(-5, 10, 0, 0), F4(3, 1, 0, 0), F4(-2, -6, 0, 0)}) {
    CAPTURE(f.transpose());
    const auto t = trim(sy, f);
    REQUIRE(t.converged());
    const double L = D::propeller_span / 2;
    const auto cf = surge_yaw_steady_state(d, f(0) + f(1), (f(0) - f(1)) * L).value();
    CHECK(t.nu(0) == doctest::Approx(cf(0)).epsilon(1e-11));
    CHECK(t.nu(5) == doctest::Approx(cf(1)).epsilon(1e-11));
    CHECK(t.residual_norm <= t.tolerance);
  }
}

TEST_CASE("trim reproduces the paper's ODE45 steady states with the fang2021 preset") {
  const auto fwd = trim(Surge<>(robot()), F4(0.3, 0.3, 0, 0));
  CHECK(fwd.nu(0) == doctest::Approx(D::forward_speed).epsilon(1e-12));
  const auto sink = trim(Heave<>(robot()), F4(0, 0, 1, 1));
  CHECK(sink.nu(2) == doctest::Approx(D::sinking_speed).epsilon(1e-12));
  const auto c = trim(SurgeYaw<>(robot()), F4(D::circle_F_L, D::circle_F_R, 0, 0));
  REQUIRE(c.converged());
  CHECK(c.turning.category == TurnCategory::circle);
  CHECK(c.turning.direction == TurnDirection::right);  // F_L > F_R: yaw moment to starboard
  CHECK(c.turning.diameter == doctest::Approx(D::circle_diameter).epsilon(1e-3));
  CHECK(c.turning.speed == doctest::Approx(D::circle_speed).epsilon(1e-3));
  CHECK(c.turning.log10_diameter == doctest::Approx(std::log10(c.turning.diameter)));
}

TEST_CASE("trim agrees with long simulations (rk4) of SurgeYaw, Planar and SixDof") {
  SUBCASE("SurgeYaw circle") {
    const SurgeYaw<> m(robot());
    const F4 f(10, -5, 0, 0);
    const auto t = trim(m, f);
    const auto x = settle(m, f, 60.0);
    CHECK(x(3) == doctest::Approx(t.nu(0)).epsilon(1e-7));
    CHECK(x(4) == doctest::Approx(t.nu(5)).epsilon(1e-7));
  }
  SUBCASE("Planar circle: the stable steady state, not Newton's unstable one") {
    const Planar<> m(robot());
    const F4 f(10, -5, 0, 0);
    const auto t = trim(m, f);
    REQUIRE(t.converged());
    CHECK(t.stability == Stability::stable);
    CHECK(contains(t.message, "unstable"));  // the note about the unstable left turn
    const auto x = settle(m, f, 80.0);
    CHECK(x(3) == doctest::Approx(t.nu(0)).epsilon(1e-6));
    CHECK(x(4) == doctest::Approx(t.nu(1)).epsilon(1e-6));
    CHECK(x(5) == doctest::Approx(t.nu(5)).epsilon(1e-6));
    // Sway and the Munk moment tighten the turn well below Eq. (4)'s 1.733 m.
    CHECK(t.turning.direction == TurnDirection::right);
    CHECK(t.turning.diameter < 0.5 * D::circle_diameter);
  }
  SUBCASE("SixDof reduces to Planar for planar inputs") {
    const F4 f(10, -5, 0, 0);
    const auto p = trim(Planar<>(robot()), f);
    const auto s = trim(SixDof<>(robot()), f);
    REQUIRE(s.converged());
    for (int k = 0; k < 6; ++k) CHECK(s.nu(k) == doctest::Approx(p.nu(k)).epsilon(1e-9).scale(1));
    // In six DOF the same circle is unstable out of the plane: the Munk pitch moment
    // (lambda33 - lambda11) u w against pure quadratic heave/pitch damping.
    CHECK(s.stability == Stability::unstable);
    CHECK(contains(s.message, "unstable"));
  }
}

TEST_CASE("quadratic-damping transient closed form matches the simulation of Eq. (6)") {
  const Surge<> m(robot());
  const F4 f(0.3, 0.3, 0, 0);
  const double Xuu = robot().damping().X_uu;
  for (double T : {0.5, 2.0, 8.0}) {
    const auto x = settle(m, f, T, 1e-3);
    CHECK(x(1) ==
          doctest::Approx(quadratic_damping_transient(Xuu, 0.6, total_mass(0), T)).epsilon(1e-9));
  }
}

TEST_CASE("no steady state: a net load in an undamped DOF is reported, not a number") {
  Damping<double> d = presets::fang2021_damping();
  d.X_uu = 0;
  const Surge<> m(robot().with_damping(d));
  const auto t = trim(m, F4(0.3, 0.3, 0, 0));
  CHECK(t.status == TrimStatus::no_steady_state);
  CHECK_FALSE(t.converged());
  CHECK(contains(t.message, "DOF u"));
  CHECK(contains(joined(format_trim(t)), "no steady state found (no_steady_state)"));
  // SurgeYaw with no yaw damping: the yaw row has no steady state, the surge row does.
  Damping<double> d2 = presets::fang2021_damping();
  d2.N_r_absr = 0;
  const auto t2 = trim(SurgeYaw<>(robot().with_damping(d2)), F4(10, -5, 0, 0));
  CHECK(t2.status == TrimStatus::no_steady_state);
  CHECK(contains(t2.message, "DOF r"));
  CHECK_FALSE(contains(t2.message, "DOF u"));
  // Zero thrust in the undamped DOF: rest is a (non-isolated) steady state, marginal.
  const auto t3 = trim(m, F4(0, 0, 0, 0));
  CHECK(t3.converged());
  CHECK(t3.stability == Stability::marginal);
  // Bad options name the parameter.
  TrimOptions bad;
  bad.max_iterations = 0;
  CHECK_THROWS_AS((void)trim(m, F4(1, 1, 0, 0), bad), invalid_parameter);
  CHECK_THROWS_WITH_AS((void)trim(m, F4(NAN, 1, 0, 0)), doctest::Contains("forces"),
                       invalid_parameter);
}

TEST_CASE("stability: the circle of Eq. (4) is stable with the analytic eigenvalues") {
  const auto t = trim(SurgeYaw<>(robot()), F4(10, -5, 0, 0));
  REQUIRE(t.converged());
  CHECK(t.stability == Stability::stable);
  const auto& d = robot().damping();
  // d(u_dot)/du = -2 X_uu |u| / (m + lambda11), d(r_dot)/dr = -2 N_r|r| |r| / (I_z + lambda66).
  const double lu = -2 * d.X_uu * std::abs(t.nu(0)) / total_mass(0);
  const double lr = -2 * d.N_r_absr * std::abs(t.nu(5)) / total_mass(5);
  CHECK(t.jacobian(0, 0) == doctest::Approx(lu).epsilon(1e-7));
  CHECK(t.jacobian(1, 1) == doctest::Approx(lr).epsilon(1e-7));
  CHECK(std::abs(t.jacobian(0, 1)) < 1e-9);
  CHECK(t.eigenvalues.real().maxCoeff() < 0);
  const std::string s = joined(format_trim(t));
  CHECK(contains(s, "u = 1.07"));
  CHECK(contains(s, "diameter = 1.73"));
  CHECK(contains(s, "stable: yes"));
  // Spinning on the spot with pure quadratic surge damping: a zero eigenvalue, marginal.
  const auto spin = trim(SurgeYaw<>(robot()), F4(3, -3, 0, 0));
  CHECK(spin.turning.category == TurnCategory::spinning);
  CHECK(spin.stability == Stability::marginal);
  // The Planar straight line is unstable (the Munk moment of a slender body).
  const auto line = trim(Planar<>(robot()), F4(1, 1, 0, 0));
  CHECK(line.converged());
  CHECK(line.turning.category == TurnCategory::straight);
  CHECK(line.stability == Stability::unstable);
  CHECK(contains(joined(format_trim(line)), "stable: no"));
}

TEST_CASE("stability: the coupled models' straight line has the Munk eigenvalues +-sigma") {
  // docs/theory.md section 6: linearised about straight motion at speed U, the sway-yaw (and
  // heave-pitch) pair has s^2 = U^2 (m + l11)(l22 - l11) / ((m + l22)(I + l66)) > 0, beside the
  // surge eigenvalue -2 X_uu U / (m + l11).
  const auto& M = robot().mass_matrix();
  const double X_uu = robot().damping().X_uu;
  // The surge eigenvalue and -sigma differ by only 1 % for this body (both scale with U), so
  // each expected eigenvalue is matched to the nearest computed one.
  const auto has_eigenvalue = [](const auto& eig, double expected) {
    double best = 1e300;
    for (int i = 0; i < eig.size(); ++i) best = std::min(best, std::abs(eig(i) - expected));
    return best <= 1e-6 * std::abs(expected);
  };
  const auto check = [&](const auto& t, int lateral, int rotation) {
    REQUIRE(t.converged());
    CHECK(t.stability == Stability::unstable);
    const double U = t.nu(0);
    const double sigma = U * std::sqrt(M(0, 0) * (M(lateral, lateral) - M(0, 0)) /
                                       (M(lateral, lateral) * M(rotation, rotation)));
    REQUIRE(t.eigenvalues.size() == 3);
    CHECK(has_eigenvalue(t.eigenvalues, -2 * X_uu * U / M(0, 0)));
    CHECK(has_eigenvalue(t.eigenvalues, -sigma));
    CHECK(has_eigenvalue(t.eigenvalues, sigma));
    return sigma / U;
  };
  const double planar = check(trim(Planar<>(robot()), F4(0.3, 0.3, 0, 0)), 1, 5);
  const double vertical = check(trim(Vertical<>(robot()), F4(0.3, 0.3, 0, 0)), 2, 4);
  CHECK(planar == doctest::Approx(1.544).epsilon(1e-3));  // the figure docs/theory.md quotes
  CHECK(vertical == doctest::Approx(1.544).epsilon(1e-3));
}

TEST_CASE("pose: a constant current only carries a steady state (relative velocities unchanged)") {
  Current<double> c;
  c.velocity << 0.2, 0, 0;
  const SurgeYaw<> m(robot(), c);
  const auto circle = trim(m, F4(10, -5, 0, 0));
  REQUIRE(circle.converged());
  CHECK(circle.pose_independent);
  const auto still = trim(SurgeYaw<>(robot()), F4(10, -5, 0, 0));
  CHECK((circle.velocity - still.velocity).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(circle.turning.diameter == doctest::Approx(still.turning.diameter).epsilon(1e-12));
  const auto line = trim(m, F4(0.3, 0.3, 0, 0));
  REQUIRE(line.converged());
  CHECK(line.nu(0) ==
        doctest::Approx(D::forward_speed + 0.2).epsilon(1e-12));  // damping acts on nu_r
  // The preset (W = B, r_g = r_b = 0) is pose independent.
  CHECK(trim(SixDof<>(robot()), F4(10, -5, 0, 0)).pose_independent);
}

TEST_CASE("Fig. 13(a): horizontal always faster than vertical for the same coupled force") {
  const auto pts = coupled_force_speeds(Surge<>(robot()), Heave<>(robot()), linspace(0.5, 20, 40));
  const auto& d = robot().damping();
  for (const auto& p : pts) {
    CAPTURE(p.coupled_force);
    REQUIRE(p.horizontal_status == TrimStatus::converged);
    REQUIRE(p.vertical_status == TrimStatus::converged);
    CHECK(p.horizontal_speed > p.vertical_speed);
    CHECK(p.horizontal_speed / p.vertical_speed == doctest::Approx(std::sqrt(d.Z_w_absw / d.X_uu)));
  }
  for (std::size_t i = 1; i < pts.size(); ++i)
    CHECK(pts[i].horizontal_speed > pts[i - 1].horizontal_speed);
}

TEST_CASE(
    "Fig. 13(b)/(c): zero speed on F_L = -F_R, infinite diameter on F_L = F_R, mirror symmetry") {
  const auto grid = linspace(-10, 10, 21);
  const TurningMap map = turning_map(SurgeYaw<>(robot()), grid, grid, SweepOptions{2, {}});
  const std::size_t n = grid.size();
  REQUIRE(map.cells.size() == n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const auto& c = map.at(i, j);
      CAPTURE(c.F_L);
      CAPTURE(c.F_R);
      REQUIRE(c.status == TrimStatus::converged);
      CHECK_FALSE(std::isnan(c.turning.diameter));
      CHECK_FALSE(std::isnan(c.turning.log10_diameter));
      const auto& m = map.at(j, i);  // F_L <-> F_R
      CHECK(c.turning.speed == doctest::Approx(m.turning.speed).epsilon(1e-13));
      CHECK(c.r == doctest::Approx(-m.r).epsilon(1e-13));
      if (c.turning.category == TurnCategory::circle) {
        CHECK(c.turning.diameter == doctest::Approx(m.turning.diameter).epsilon(1e-13));
        CHECK(c.turning.direction != m.turning.direction);
        // Top left (F_L < F_R) turns left, bottom right turns right.
        CHECK(c.turning.direction == (c.F_L > c.F_R ? TurnDirection::right : TurnDirection::left));
      }
      if (c.F_L == -c.F_R && c.F_L != 0) {
        CHECK(c.turning.speed == 0.0);
        CHECK(c.turning.category == TurnCategory::spinning);
        CHECK(c.turning.log10_diameter == -INFINITY);
      } else if (c.F_L == c.F_R && c.F_L != 0) {
        CHECK(c.r == 0.0);
        CHECK(c.turning.category == TurnCategory::straight);
        CHECK(c.turning.diameter == INFINITY);
      } else if (c.F_L == 0 && c.F_R == 0) {
        CHECK(c.turning.category == TurnCategory::at_rest);
      } else {
        CHECK(c.turning.category == TurnCategory::circle);
        CHECK(std::isfinite(c.turning.log10_diameter));
      }
    }
  }
  // The paper's circle is a grid point: F_L = 10 (i = 20), F_R = -5 (j = 5).
  CHECK(map.at(20, 5).turning.diameter == doctest::Approx(D::circle_diameter).epsilon(1e-3));
  // CSV: header, one line per cell, the special regions spelled out.
  const std::string path = test::tmp_path("test_analysis_map.csv");
  write_csv(path, map);
  const std::string csv = test::read_file(path);
  CHECK(
      csv.rfind("F_L,F_R,status,u,v,r,speed,diameter,log10_diameter,category,direction,stability\n",
                0) == 0);
  CHECK(contains(csv, ",inf,inf,straight,"));
  CHECK(contains(csv, ",0,-inf,spinning,"));
  CHECK_FALSE(contains(csv, "nan"));
  CHECK(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == n * n + 1);
  CHECK_THROWS_AS(write_csv("/nonexistent-dir/x.csv", map), invalid_parameter);
}

TEST_CASE("a sweep is bit-identical with 1, 2 and 4 threads") {
  const auto gL = linspace(-8, 8, 13), gR = linspace(-6, 9, 11);
  const Planar<> m(robot());  // Newton + continuation: the hardest cells
  const TurningMap a = turning_map(m, gL, gR, SweepOptions{1, {}});
  const TurningMap b = turning_map(m, gL, gR, SweepOptions{2, {}});
  const TurningMap c = turning_map(m, gL, gR, SweepOptions{4, {}});
  REQUIRE(a.cells.size() == b.cells.size());
  REQUIRE(a.cells.size() == c.cells.size());
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    for (const TurningMap* o : {&b, &c}) {
      const auto& x = a.cells[k];
      const auto& y = o->cells[k];
      CHECK(same_bits(x.u, y.u));
      CHECK(same_bits(x.v, y.v));
      CHECK(same_bits(x.r, y.r));
      CHECK(same_bits(x.turning.diameter, y.turning.diameter));
      CHECK(x.status == y.status);
      CHECK(x.stability == y.stability);
    }
  }
  // The lowest failing index is rethrown, whatever the thread count.
  for (unsigned t : {1u, 3u}) {
    try {
      parallel_for(100, t, [](std::size_t i) {
        if (i % 7 == 3) throw std::runtime_error("cell " + std::to_string(i));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "cell 3");
    }
  }
}

TEST_CASE("identification recovers the fang2021 damping from the paper's three ODE45 results") {
  const SixDof<> prior(robot());
  const std::vector<std::string> names{"X_uu", "Z_w|w|", "N_r|r|"};
  const std::vector<SteadyTrial> paper{
      forward_trial(D::forward_force, D::forward_speed),
      sinking_trial(D::sinking_force, D::sinking_speed),
      circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter, false)};
  const auto r = identify_damping(prior, paper, names);
  REQUIRE(r.ok());
  const auto& d = presets::fang2021_damping();
  CHECK(r.value("X_uu") == doctest::Approx(d.X_uu).epsilon(1e-13));
  CHECK(r.value("Z_w|w|") == doctest::Approx(d.Z_w_absw).epsilon(1e-13));
  CHECK(r.value("N_r|r|") == doctest::Approx(d.N_r_absr).epsilon(1e-13));
  CHECK(r.degrees_of_freedom == 0);
  CHECK(r.residuals.cwiseAbs().maxCoeff() < 1e-12);
  CHECK(r.scaled_condition_number == doctest::Approx(1.0));  // each coefficient its own trial
  CHECK(r.physical);
  // The circle's surge equation too: X_uu from two trials, a 0.1 % consistency residual.
  auto joint_trials = paper;
  joint_trials[2] =
      circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter, true);
  const auto j = identify_damping(prior, joint_trials, names);
  REQUIRE(j.ok());
  CHECK(j.degrees_of_freedom == 1);
  CHECK(j.value("X_uu") == doctest::Approx(d.X_uu).epsilon(2e-3));
  CHECK(j.relative_residuals.cwiseAbs().maxCoeff() < 2e-3);
  CHECK(j.standard_errors(0) > 0);
  // The identified model reproduces the circle.
  const auto t = trim(SurgeYaw<>(robot().with_damping(r.damping)), F4(10, -5, 0, 0));
  CHECK(t.turning.diameter == doctest::Approx(D::circle_diameter).epsilon(1e-3));
}

TEST_CASE(
    "identification of linear + quadratic damping from synthetic trials, with and without noise") {
  Damping<double> truth = presets::fang2021_damping();
  truth.X_u = 0.9;
  truth.Z_w = 2.5;
  const auto veh = robot().with_damping(truth);
  std::vector<SteadyTrial> clean;
  for (double F : {0.3, 1.0, 2.5, 5.0, 9.0}) {
    clean.push_back(forward_trial(F, trim(Surge<>(veh), F4(F / 2, F / 2, 0, 0)).nu(0)));
    clean.push_back(sinking_trial(F, trim(Heave<>(veh), F4(0, 0, F / 2, F / 2)).nu(2)));
  }
  const std::vector<std::string> names{"X_u", "X_uu", "Z_w", "Z_w|w|"};
  const SixDof<> prior(robot());
  const auto r = identify_damping(prior, clean, names);
  REQUIRE(r.ok());
  CHECK(r.value("X_u") == doctest::Approx(0.9).epsilon(1e-9));
  CHECK(r.value("X_uu") == doctest::Approx(truth.X_uu).epsilon(1e-9));
  CHECK(r.value("Z_w") == doctest::Approx(2.5).epsilon(1e-9));
  CHECK(r.value("Z_w|w|") == doctest::Approx(truth.Z_w_absw).epsilon(1e-9));
  CHECK(r.rank == 4);
  CHECK(r.scaled_condition_number > 1.0);
  CHECK(std::isfinite(r.condition_number));

  std::mt19937 rng(20210101u);
  std::normal_distribution<double> noise(0.0, 0.002);  // 0.2 % speed noise
  std::vector<SteadyTrial> noisy = clean;
  for (auto& t : noisy) t.nu *= 1.0 + noise(rng);
  const auto n = identify_damping(prior, noisy, names);
  REQUIRE(n.ok());
  CHECK(n.value("X_uu") == doctest::Approx(truth.X_uu).epsilon(0.05));
  CHECK(n.value("Z_w|w|") == doctest::Approx(truth.Z_w_absw).epsilon(0.05));
  CHECK(std::abs(n.value("X_u") - 0.9) < 0.3);
  CHECK(std::abs(n.value("Z_w") - 2.5) < 1.0);
  CHECK(n.rms_residual > 0);
  CHECK((n.standard_errors.array() > 0).all());
  // The true values lie within 4 standard errors.
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double tv = truth.get(names[i]);
    CHECK(std::abs(n.values(static_cast<Eigen::Index>(i)) - tv) <
          4 * n.standard_errors(static_cast<Eigen::Index>(i)) + 1e-12);
  }
}

TEST_CASE("identification refuses problems that do not determine the coefficients") {
  const SixDof<> prior(robot());
  const std::vector<std::string> lin_quad{"X_u", "X_uu"};
  // One trial, two coefficients.
  const auto one =
      identify_damping(prior, std::vector<SteadyTrial>{forward_trial(0.6, 0.374)}, lin_quad);
  CHECK(one.status == IdentificationStatus::underdetermined);
  CHECK_FALSE(one.ok());
  CHECK(contains(one.message, "underdetermined"));
  CHECK_THROWS_AS((void)one.value("X_u"), invalid_parameter);
  // Two trials at one speed: rank deficient, naming both.
  const auto same = identify_damping(
      prior,
      std::vector<SteadyTrial>{forward_trial(0.6, 0.374, "a"), forward_trial(0.6, 0.374, "b")},
      lin_quad);
  CHECK(same.status == IdentificationStatus::rank_deficient);
  CHECK(contains(same.message, "X_u"));
  CHECK(contains(same.message, "X_uu"));
  CHECK(same.rank == 1);
  // A coefficient no equation involves.
  const auto unused = identify_damping(
      prior, std::vector<SteadyTrial>{forward_trial(0.6, 0.374), forward_trial(2, 0.7)},
      std::vector<std::string>{"X_uu", "N_r|r|"});
  CHECK(unused.status == IdentificationStatus::rank_deficient);
  CHECK(contains(unused.message, "N_r|r|"));
  // Invalid input names the parameter.
  CHECK_THROWS_WITH_AS(
      (void)identify_damping(prior, std::vector<SteadyTrial>{forward_trial(0.6, 0.374)},
                             std::vector<std::string>{"X_foo"}),
      doctest::Contains("coefficients"), invalid_parameter);
  CHECK_THROWS_AS((void)identify_damping(prior, std::vector<SteadyTrial>{forward_trial(0.6, 0.374)},
                                         std::vector<std::string>{"X_uu", "X_u|u|"}),
                  invalid_parameter);
  // An equation of a DOF the model does not have.
  CHECK_THROWS_WITH_AS(
      (void)identify_damping(Surge<>(robot()), std::vector<SteadyTrial>{sinking_trial(2, 0.234)},
                             std::vector<std::string>{"Z_w|w|"}),
      doctest::Contains("trials[0]"), invalid_parameter);
}

TEST_CASE("hydrostatic trim: pitch and roll with BG != 0 against the hand-computed angles") {
  // A bottom-heavy body (CG z_g = 2 cm below the CB, W = B) pushed by one propeller h = 0.2 m
  // below the CG, with a roll torque k F: the moments h F and k F are balanced by the
  // restoring moments z_g W sin(theta) and z_g W cos(theta) sin(phi) (u, w = 0 and no rates in
  // the steady state), so sin(theta) = h F / (z_g W), sin(phi) = k F / (z_g W cos(theta));
  // u = sqrt(F / X_uu).
  const double m = D::mass, W = m * D::gravity, zg = 0.02, h = 0.2, k = -0.1, F = 0.6;
  const Vector3<double> rg(0, 0, zg);
  const auto rb = RigidBody<double>::principal(m, D::Ix, D::Iy, D::Iz, rg);
  Restoring<double> g;
  g.weight = g.buoyancy = W;
  // Linear damping in the DOFs that are at rest in the steady state (so that the verdict is
  // not marginal) and equal translational added masses (no Munk moment): the velocity
  // Jacobian alone is then stable, and the pose stiffness decides.
  Damping<double> d = robot().damping();
  d.Y_v = d.Z_w = 1.0;
  d.N_r = 0.2;
  d.M_q = 0.5;
  d.K_p = 0.05;
  Vector6<double> lambdas;
  lambdas << 1.0, 1.0, 1.0, 0.0, 0.1, 0.1;
  const auto ma = AddedMass<double>::diagonal(lambdas);
  Eigen::Matrix<double, 6, 1> col;
  col << 1, 0, 0, k, h, 0;  // force along x at z = h below the CG: moment r x F = (0, h F, 0)
  const Vehicle<double, 1> v(rb, ma, d, g,
                             ThrusterArray<double, 1>(Eigen::Matrix<double, 6, 1>(col)));
  const Eigen::Matrix<double, 1, 1> f = Eigen::Matrix<double, 1, 1>::Constant(F);
  {
    const auto t = trim(Vertical<double, 1>(v), f);
    REQUIRE(t.converged());
    CHECK(t.attitude_trimmed);
    CHECK(t.eta(4) == doctest::Approx(std::asin(h * F / (zg * W))).epsilon(1e-9));
    CHECK(t.nu(0) == doctest::Approx(std::sqrt(F / d.X_uu)).epsilon(1e-9));
    CHECK(t.stability == Stability::stable);
    CHECK(t.pose_eigenvalues.size() == 4);
    // Without the trim at that angle the velocities balance but the pitch would drift.
    TrimOptions level;
    CHECK(analysis::detail::trim_at_pose(Vertical<double, 1>(v), f, level).status ==
          TrimStatus::not_stationary);
  }
  {
    const auto t = trim(SixDof<double, EulerAttitude, 1>(v), f);
    REQUIRE(t.converged());
    // Pitched, the roll moment arm shrinks: K_g = z_g W cos(theta) sin(phi) (Fossen Eq. 4.6).
    const double theta = std::asin(h * F / (zg * W));
    CHECK(t.eta(4) == doctest::Approx(theta).epsilon(1e-8));
    CHECK(t.eta(3) == doctest::Approx(std::asin(k * F / (zg * W * std::cos(theta)))).epsilon(1e-8));
    CHECK(t.stability == Stability::stable);
    CHECK(contains(joined(format_trim(t)), "hydrostatic trim: phi = "));
  }
  {
    // Top-heavy (CG above the CB): the same balance exists, but the pose stiffness is negative:
    // the verdict is unstable although the velocity Jacobian alone is stable.
    const auto rb_top = RigidBody<double>::principal(m, D::Ix, D::Iy, D::Iz, -rg);
    const Vehicle<double, 1> top(rb_top, v.added_mass(), d, g, v.thrusters());
    const auto t = trim(Vertical<double, 1>(top), f);
    REQUIRE(t.converged());
    CHECK(t.eta(4) == doctest::Approx(std::asin(-h * F / (zg * W))).epsilon(1e-9));
    CHECK(t.eigenvalues.real().maxCoeff() < 0.0);
    CHECK(t.stability == Stability::unstable);
  }
}

namespace {
// One to_string idiom: constexpr, noexcept, std::string_view, spelled like the enumerator.
template <class E>
constexpr bool one_idiom(E e, std::string_view spelled) {
  static_assert(std::is_same_v<decltype(to_string(e)), std::string_view>);
  static_assert(noexcept(to_string(e)));
  return to_string(e) == spelled;
}
static_assert(one_idiom(TrimStatus::no_steady_state, "no_steady_state"));
static_assert(one_idiom(TrimStatus::not_converged, "not_converged"));
static_assert(one_idiom(TrimStatus::not_stationary, "not_stationary"));
static_assert(one_idiom(TurnCategory::not_applicable, "not_applicable"));
static_assert(one_idiom(TurnCategory::at_rest, "at_rest"));
static_assert(one_idiom(TurnCategory::spinning, "spinning"));
static_assert(one_idiom(TurnDirection::left, "left"));
static_assert(one_idiom(Stability::marginal, "marginal"));
static_assert(one_idiom(IdentificationStatus::rank_deficient, "rank_deficient"));
static_assert(one_idiom(IdentificationStatus::not_finite, "not_finite"));
static_assert(one_idiom(SegmentState::idle_elongated, "idle_elongated"));
static_assert(one_idiom(Mode::expanding, "expanding"));
static_assert(one_idiom(control::GuidanceLaw::ilos, "ilos"));
}  // namespace

TEST_CASE("to_string: one idiom, the enumerator's spelling, also in the map CSV") {
  // A spinning cell of the Fig. 13 map is written as the enumerator: "spinning", not "spin".
  const TurningMap map = turning_map(SurgeYaw<>(robot()), {-5.0, 5.0}, {-5.0, 5.0});
  const TurningMapCell& spin = map.at(1, 0);  // F_L = 5, F_R = -5
  REQUIRE(spin.turning.category == TurnCategory::spinning);
  const std::string path = lumbricus::test::tmp_path("to_string_map.csv");
  write_csv(path, map);
  const std::string text = lumbricus::test::read_file(path);
  CHECK(text.find(",spinning,right,") != std::string::npos);
  CHECK(text.find(' ') == std::string::npos);  // every text field is one word
}
