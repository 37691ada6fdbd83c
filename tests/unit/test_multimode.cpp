// Multi-mode transition (Fig. 10): the exit event against analytic crossing times, continuity of
// position and velocity across the mode changes, mode labels and deployment, the swimming phase
// against a direct simulate() and the closed-form surge solution, validation, several models.
#include <lumbricus/gait.hpp>
#include <lumbricus/lumbricus.hpp>
#include <lumbricus/multimode.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "../support/type_names.hpp"

// Counts heap allocations, to show that sampling does not allocate (the main comes linked in).
#include "../../examples/support/paper_transition.hpp"
#include "../support/allocation_counter.hpp"

using namespace lumbricus;

// Every member of every public class template compiles for the supported scalars and models.
template class lumbricus::Transition<SurgeYaw<double>>;
template class lumbricus::Transition<Surge<double>, LinearRamp, Smoothstep>;
template class lumbricus::Transition<Planar<double>>;
template class lumbricus::Transition<SixDof<double, QuaternionAttitude>>;
template class lumbricus::Transition<SurgeYaw<float>>;
template struct lumbricus::TransitionSetup<float>;

namespace {

constexpr double pi = 3.14159265358979323846;

// A small, fast scenario: the mouth 0.1234 m ahead of the module, so the exit falls inside an
// actuation, and the expansion ends mid-actuation, so the crawl is moving at the switch.
template <class Scalar = double>
TransitionSetup<Scalar> small_setup() {
  TransitionSetup<Scalar> s;
  s.body_length = Scalar(1.34);
  s.station = Scalar(0.67);
  s.origin = Scalar(0.60);
  s.head_start = Scalar(1.0);
  s.pipe_mouth = Scalar(1.0 - 0.67 + 0.1234);
  s.expansion_time = Scalar(0.75);
  s.swim_duration = Scalar(5.0);
  s.sample_interval = Scalar(0.01);
  return s;
}

template <class Model, class Profile = CosineRamp>
Transition<Model, Profile> small_transition(
    const GaitKinematics<typename Model::scalar_type, Profile>& crawl,
    TransitionSetup<typename Model::scalar_type> s = small_setup<typename Model::scalar_type>()) {
  using S = typename Model::scalar_type;
  return Transition<Model, Profile>(crawl, s, presets::fang2021<S>(),
                                    presets::fang2021_propellers<S>());
}

GaitKinematics<double> paper_crawl() {
  return GaitKinematics<double>(fang2021_gait::ExperimentGait{}, fang2021_gait::stroke,
                                fang2021_gait::actuation_time, fang2021_gait::stroke_efficiency);
}

// Analytic first time at which X(t) = eta V dt (n + s(tau)) reaches D, for s = CosineRamp
// (inverse: tau = acos(1 - 2 s) / pi) or LinearRamp (tau = s).
double analytic_crossing(double D, double per_actuation, double dt, bool cosine) {
  const double q = D / per_actuation;
  const double n = std::floor(q);
  const double s = q - n;
  const double tau = cosine ? std::acos(1 - 2 * s) / pi : s;
  return (n + tau) * dt;
}

}  // namespace

TEST_CASE("exit event: LinearRamp crossing time is D / (eta V), exactly located") {
  // Several gaits of Table 1, k > 1 and N / nR not an integer.
  const std::vector<GaitParameters> gaits{GaitParameters(6, 1, 1, 1), GaitParameters(6, 1, 2, 1),
                                          GaitParameters(6, 1, 1, 2), GaitParameters(8, 2, 1, 1),
                                          GaitParameters(7, 1, 1, 2)};
  for (const GaitParameters& g : gaits) {
    CAPTURE(g.segments());
    CAPTURE(g.anchoring_segments());
    CAPTURE(g.relaxing_segments());
    const GaitKinematics<double, LinearRamp> crawl(g, 0.02773, 1.0, 0.6);
    for (double D : {0.0123, 0.1234, 0.5, 1.13}) {
      CAPTURE(D);
      const double t = *crossing_time(crawl, D);
      const double exact = D / crawl.average_speed();
      CHECK(std::abs(t - exact) < 1e-11);
      CHECK(crawl.mean_displacement(t) >= D - 1e-14);
    }
  }
}

TEST_CASE("exit event: CosineRamp crossing time inverts the servo profile") {
  const GaitKinematics<double> crawl = paper_crawl();
  const double P = crawl.average_speed() * crawl.dt();
  for (double D : {0.001, 0.0123, 0.1234, 1.13}) {
    CAPTURE(D);
    const double t = *crossing_time(crawl, D);
    CHECK(std::abs(t - analytic_crossing(D, P, 1.0, true)) < 1e-10);
  }
  // At a stroke end the servo is at rest (ds/dtau = 0): the crossing is ill-conditioned, a
  // rounding delta of X moves it by sqrt(delta / (eta V)) ~ 1e-8 s. The located time is still
  // the first one at which X >= D.
  for (double D : {3 * P, 3 * P + 1e-9}) {
    CAPTURE(D);
    const double t = *crossing_time(crawl, D);
    CHECK(std::abs(t - analytic_crossing(D, P, 1.0, true)) < 1e-7);
    CHECK(crawl.mean_displacement(t) >= D);
    CHECK(crawl.mean_displacement(t - 1e-7) < D);
  }
  // Away from the stroke ends (where ds/dtau -> 0 makes the inverse ill-conditioned) the
  // crossing is located to the requested 1e-12 s.
  for (double D : {0.0123, 0.1234, 1.13}) {
    const double t = *crossing_time(crawl, D);
    CHECK(std::abs(t - analytic_crossing(D, P, 1.0, true)) < 2e-12);
  }
  // A larger tolerance is honoured too (the located time is never before the crossing).
  const double coarse = *crossing_time(crawl, 0.1234, 1e-3);
  const double exact = analytic_crossing(0.1234, P, 1.0, true);
  CHECK(coarse >= exact - 1e-12);
  CHECK(coarse - exact < 1e-3);
}

TEST_CASE("transition: the exit event is a sample at the exact crossing, module at the mouth") {
  const GaitKinematics<double> crawl = paper_crawl();
  const auto mission = small_transition<SurgeYaw<>>(crawl);
  const double P = crawl.average_speed() * crawl.dt();
  const double exact = analytic_crossing(0.1234, P, 1.0, true);
  CHECK(std::abs(mission.exit_time() - exact) < 2e-12);
  // Not on the sampling grid: a fixed-step detection would be up to h = 10 ms late.
  CHECK(std::fmod(exact, 0.01) > 1e-4);
  const auto tr = mission.run(fang2021_transition::forward_forces());
  CHECK(tr.exit_time == mission.exit_time());
  CHECK(tr.expanded_time == doctest::Approx(exact + 0.75).epsilon(1e-15));
  const auto& at_exit = tr.at_exit();
  CHECK(at_exit.t == tr.exit_time);
  CHECK(at_exit.mode == Mode::expanding);
  CHECK(at_exit.deployment == 0.0);
  CHECK(std::abs(at_exit.module_x - small_setup().pipe_mouth) < 1e-12);
  CHECK(tr.samples[tr.exit_index - 1].mode == Mode::crawling);
  CHECK(tr.samples[tr.exit_index - 1].module_x < small_setup().pipe_mouth);
  const auto& at_expanded = tr.at_expanded();
  CHECK(at_expanded.t == tr.expanded_time);
  CHECK(at_expanded.mode == Mode::swimming);
  CHECK(at_expanded.deployment == 1.0);
  CHECK(tr.samples[tr.expanded_index - 1].mode == Mode::expanding);
  CHECK(tr.end_time == doctest::Approx(tr.expanded_time + 5.0).epsilon(1e-14));
  CHECK(tr.samples.back().t == tr.end_time);
}

TEST_CASE("transition: modes monotone, times increasing, deployment 0 before and 1 after") {
  const auto mission = small_transition<SurgeYaw<>>(paper_crawl());
  const auto tr = mission.run(fang2021_transition::forward_forces());
  REQUIRE(tr.samples.size() > 10);
  CHECK(tr.samples.front().t == 0.0);
  CHECK(tr.samples.front().mode == Mode::crawling);
  int counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < tr.samples.size(); ++i) {
    const auto& s = tr.samples[i];
    ++counts[static_cast<int>(s.mode)];
    CHECK(s.mode == mission.mode(s.t));
    if (i > 0) {
      const auto& p = tr.samples[i - 1];
      CHECK(s.t > p.t);
      CHECK(static_cast<int>(s.mode) >= static_cast<int>(p.mode));
      CHECK(s.deployment >= p.deployment);
    }
    if (s.mode == Mode::crawling) CHECK(s.deployment == 0.0);
    if (s.mode == Mode::swimming) CHECK(s.deployment == 1.0);
    if (s.mode == Mode::expanding) {
      CHECK(s.deployment >= 0.0);
      CHECK(s.deployment < 1.0);
    }
  }
  CHECK(counts[0] > 0);
  CHECK(counts[1] == 76);  // the exit instant + the 75 grid points inside the 0.75 s expansion
  CHECK(counts[2] == 501);
  // CosineRamp expansion: half deployed at half the expansion time.
  CHECK(mission.deployment(mission.exit_time() + 0.375) == doctest::Approx(0.5).epsilon(1e-12));
  // The partial thrust map: half the thrust, half-way arms.
  const auto B = mission.thrusters_at(mission.exit_time() + 0.375).matrix();
  CHECK(B(0, 0) == doctest::Approx(0.5));
  CHECK(mission.thrusters_at(0.0).matrix()(0, 0) == 0.0);
  CHECK(mission.thrusters_at(mission.end_time()).matrix()(0, 0) == 1.0);
}

TEST_CASE("transition: position is continuous across every mode change") {
  const auto mission = small_transition<SurgeYaw<>>(paper_crawl());
  const auto tr = mission.run(fang2021_transition::forward_forces());
  // Left limits of the in-pipe kinematics at the two events equal the event samples.
  for (std::size_t index : {tr.exit_index, tr.expanded_index}) {
    const auto& event = tr.samples[index];
    const auto left = mission.crawl_sample(event.t - 1e-12);
    CHECK(std::abs(left.position(0) - event.position(0)) < 1e-12);
    CHECK(event.position(1) == 0.0);
    CHECK(event.position(2) == 0.0);
  }
  // No jumps anywhere: |dx| <= max speed * dt between consecutive samples.
  double vmax = 0;
  for (const auto& s : tr.samples) vmax = std::max(vmax, s.speed);
  for (std::size_t i = 1; i < tr.samples.size(); ++i) {
    const auto& a = tr.samples[i - 1];
    const auto& b = tr.samples[i];
    CHECK((b.position - a.position).norm() <= vmax * (b.t - a.t) * (1 + 1e-9) + 1e-15);
  }
  // The swimming model starts exactly where the crawl is at t_exit + T_e.
  const auto x0 = mission.initial_swim_state();
  const auto c = mission.crawl_sample(mission.expanded_time());
  CHECK(SurgeYaw<>::pose(x0)(0) == c.position(0));
  CHECK(tr.at_expanded().position(0) == c.position(0));
  CHECK(std::abs(tr.at_expanded().module_x - c.module_x) < 1e-15);
}

TEST_CASE("transition: velocity is continuous at the switch to swimming") {
  const GaitKinematics<double> crawl = paper_crawl();
  const auto mission = small_transition<SurgeYaw<>>(crawl);
  const double ts = mission.expanded_time();
  // The crawl's instantaneous velocity, from the displacement by central differences.
  const double h = 1e-6;
  const double fd = (crawl.mean_displacement(ts + h) - crawl.mean_displacement(ts - h)) / (2 * h);
  CHECK(fd > 1e-3);  // mid-stroke: the crawl is moving
  CHECK(crawl_velocity(crawl, ts) == doctest::Approx(fd).epsilon(1e-7));
  const auto x0 = mission.initial_swim_state();
  const Vector6<double> nu = SurgeYaw<>::velocity(x0);
  CHECK(nu(0) == crawl_velocity(crawl, ts));
  CHECK(nu.tail<5>().norm() == 0.0);
  CHECK(SurgeYaw<>::pose(x0)(5) == 0.0);  // heading along the pipe axis
  const auto tr = mission.run(fang2021_transition::forward_forces());
  const auto& first = tr.at_expanded();
  const auto& second = tr.samples[tr.expanded_index + 1];
  const auto& before = tr.samples[tr.expanded_index - 1];
  CHECK(first.u == crawl_velocity(crawl, ts));
  // Finite acceleration on both sides: the crawl's (at most pi^2/2 eta V = 0.035 m/s^2) and the
  // thrust's (at most 0.6 N / (m + lambda11) = 0.107 m/s^2).
  CHECK(std::abs(first.u - before.u) < 0.036 * (first.t - before.t));
  CHECK(std::abs(second.u - first.u) < 0.11 * (second.t - first.t));
}

TEST_CASE("transition: the swimming phase matches a direct simulate() and the closed form") {
  const GaitKinematics<double> crawl = paper_crawl();
  auto compare = [&](auto model_tag) {
    using M = typename decltype(model_tag)::type;
    const auto mission = small_transition<M>(crawl);
    const Vector4<double> f = fang2021_transition::forward_forces();
    const auto tr = mission.run(f);
    // Direct: the same model, state and stepper.
    M model(presets::fang2021().with_thrusters(presets::fang2021_propellers().at(1.0)));
    auto sys = make_system(model, f);
    Trajectory<M> direct;
    simulate(steppers::rk4<M>{}, sys, mission.initial_swim_state(), mission.expanded_time(),
             mission.end_time(), 0.01, std::ref(direct));
    REQUIRE(direct.times.size() == tr.samples.size() - tr.expanded_index);
    for (std::size_t i = 0; i < direct.times.size(); ++i) {
      const auto& s = tr.samples[tr.expanded_index + i];
      CHECK(s.t == direct.times[i]);
      CHECK(std::abs(s.position(0) - direct.pose(i)(0)) < 1e-12);
      CHECK(std::abs(s.u - direct.velocity(i)(0)) < 1e-12);
    }
    // Closed form of pure quadratic surge damping from u0: u = V tanh(a t + atanh(u0 / V)).
    const auto& vehicle = mission.model().vehicle();
    const double X_uu = vehicle.damping().X_uu;
    const double m = vehicle.mass_matrix()(0, 0);
    const double V = std::sqrt(0.6 / X_uu);
    const double u0 = tr.at_expanded().u;
    const double T = tr.end_time - tr.expanded_time;
    const double closed = V * std::tanh(X_uu * V / m * T + std::atanh(u0 / V));
    CHECK(tr.samples.back().u == doctest::Approx(closed).epsilon(1e-7));
    CHECK(std::abs(tr.samples.back().position(1)) < 1e-12);  // symmetric thrust: straight
  };
  compare(std::type_identity<SurgeYaw<double>>{});
  compare(std::type_identity<Surge<double>>{});
}

TEST_CASE("transition: forces from a callable f(t), adaptive steppers") {
  const auto mission = small_transition<SurgeYaw<>>(paper_crawl());
  const double t_on = mission.expanded_time() + 1.0;
  // No thrust for the first second of swimming: the crawl's velocity decays, then thrust.
  auto schedule = [&](double t) -> Vector4<double> {
    return t < t_on ? Vector4<double>::Zero() : fang2021_transition::forward_forces();
  };
  auto controlled = steppers::make_controlled<steppers::dopri5<SurgeYaw<>>>(1e-10, 1e-10);
  const auto tr = mission.run(schedule, controlled);
  const auto& start = tr.at_expanded();
  const auto& coast = tr.at_or_after(t_on - 1e-9);
  CHECK(coast.u < start.u);
  CHECK(coast.u > 0.0);
  CHECK(tr.samples.back().u > 0.3);
  auto dense_stepper = steppers::make_dense<steppers::dopri5<SurgeYaw<>>>(1e-10, 1e-10);
  const auto dense = mission.run(fang2021_transition::forward_forces(), dense_stepper);
  const auto plain = mission.run(fang2021_transition::forward_forces());
  CHECK(dense.samples.size() == plain.samples.size());
  CHECK(dense.samples.back().u == doctest::Approx(plain.samples.back().u).epsilon(1e-8));
}

using QuaternionSixDof = SixDof<double, QuaternionAttitude>;

TEST_CASE_TEMPLATE("transition: any swimming model with surge", M, Surge<double>, SurgeYaw<double>,
                   Planar<double>, Vertical<double>, SixDof<double>, QuaternionSixDof) {
  const auto mission = small_transition<M>(paper_crawl());
  const auto tr = mission.run(fang2021_transition::forward_forces());
  const auto& end = tr.samples.back();
  CHECK(end.mode == Mode::swimming);
  // All models agree on a straight symmetric forward swim: the surge closed form.
  const auto reference = small_transition<Surge<double>>(paper_crawl())
                             .run(fang2021_transition::forward_forces())
                             .samples.back();
  CHECK(end.u == doctest::Approx(reference.u).epsilon(1e-9));
  CHECK(end.position(0) == doctest::Approx(reference.position(0)).epsilon(1e-9));
  CHECK(end.position.template tail<2>().norm() < 1e-9);
  CHECK(std::abs(end.heading) < 1e-12);
  CHECK(end.speed == doctest::Approx(end.u).epsilon(1e-12));
  CHECK(std::abs(tr.at_exit().module_x - small_setup().pipe_mouth) < 1e-12);
}

TEST_CASE("transition: float scalar") {
  const GaitKinematics<float> crawl(fang2021_gait::ExperimentGait{}, 0.02773f, 1.0f, 0.3859f);
  const Transition<SurgeYaw<float>> mission(crawl, small_setup<float>(), presets::fang2021<float>(),
                                            presets::fang2021_propellers<float>());
  const double P = 0.3859 * 0.02773 * 4 / 6;
  CHECK(mission.exit_time() ==
        doctest::Approx(analytic_crossing(0.1234, P, 1.0, true)).epsilon(1e-5));
  const auto tr = mission.run(fang2021_transition::forward_forces<float>());
  CHECK(tr.samples.back().u > 0.3f);
}

TEST_CASE("transition: a gait that cannot anchor never exits, and says so") {
  // The experiment's segments in a 200 mm pipe: the contracted segments do not reach the wall.
  const PipeCrawler<double> loose(
      fang2021_gait::ExperimentGait{}, fang2021_gait::segment_geometry(), fang2021_gait::stroke,
      fang2021_gait::actuation_time, 0.200, fang2021_gait::stroke_efficiency);
  REQUIRE_FALSE(loose.anchors());
  CHECK_FALSE(crossing_time(loose.kinematics(), 0.1).has_value());
  try {
    const Transition<SurgeYaw<>> mission(loose, small_setup(), presets::fang2021(),
                                         presets::fang2021_propellers());
    FAIL("an unanchored crawl must be reported");
  } catch (const invalid_parameter& e) {
    CHECK(e.parameter() == "crawl");
    CHECK(std::string(e.what()).find("never reach the pipe mouth") != std::string::npos);
    CHECK(std::string(e.what()).find("anchoring") != std::string::npos);
  }
  const auto unanchored =
      GaitKinematics<double>::unanchored(fang2021_gait::ExperimentGait{}, 0.02773, 1.0);
  CHECK_THROWS_AS(small_transition<SurgeYaw<>>(unanchored), invalid_parameter);
  // The experiment's own pipe anchors and exits.
  CHECK_NOTHROW((void)Transition<SurgeYaw<>>(fang2021_gait::experiment_crawler(), small_setup(),
                                             presets::fang2021(), presets::fang2021_propellers()));
}

TEST_CASE("transition: bad parameters are named") {
  const GaitKinematics<double> crawl = paper_crawl();
  auto expect = [&](TransitionSetup<double> s, const char* name) {
    CAPTURE(name);
    try {
      (void)small_transition<SurgeYaw<>>(crawl, s);
      FAIL("expected invalid_parameter");
    } catch (const invalid_parameter& e) {
      CHECK(e.parameter() == name);
    }
  };
  auto s = small_setup();
  s.expansion_time = -1.0;
  expect(s, "expansion_time");
  s = small_setup();
  s.expansion_time = 0.0;
  expect(s, "expansion_time");
  s = small_setup();
  s.station = 1.5;  // beyond the 1.34 m body
  expect(s, "station");
  s = small_setup();
  s.station = -0.1;
  expect(s, "station");
  s = small_setup();
  s.origin = 2.0;
  expect(s, "origin");
  s = small_setup();
  s.body_length = 0.0;
  expect(s, "body_length");
  s = small_setup();
  s.pipe_mouth = s.head_start - s.station - 0.1;  // module already out of the pipe
  expect(s, "pipe_mouth");
  s = small_setup();
  s.pipe_mouth = std::nan("");
  expect(s, "pipe_mouth");
  s = small_setup();
  s.swim_duration = -1.0;
  expect(s, "swim_duration");
  s = small_setup();
  s.sample_interval = 0.0;
  expect(s, "sample_interval");
  s = small_setup();
  s.time_tolerance = 0.0;
  expect(s, "time_tolerance");
  const auto mission = small_transition<SurgeYaw<>>(crawl);
  CHECK_THROWS_AS((void)mission.crawl_sample(-1.0), invalid_parameter);
  CHECK_THROWS_AS((void)mission.crawl_sample(mission.expanded_time() + 1.0), invalid_parameter);
  CHECK_THROWS_AS((void)crossing_time(crawl, -1.0), invalid_parameter);
  CHECK_THROWS_AS((void)crossing_time(crawl, 1.0, 0.0), invalid_parameter);
}

TEST_CASE("transition: zero swim duration ends at the expansion") {
  auto s = small_setup();
  s.swim_duration = 0.0;
  const auto tr =
      small_transition<SurgeYaw<>>(paper_crawl(), s).run(fang2021_transition::forward_forces());
  CHECK(tr.expanded_index + 1 == tr.samples.size());
  CHECK(tr.samples.back().mode == Mode::swimming);
  CHECK(tr.end_time == tr.expanded_time);
}

TEST_CASE("transition: sampling does not allocate (only the reserved trajectory)") {
  const auto mission = small_transition<SurgeYaw<>>(paper_crawl());
  const std::size_t before = lumbricus::test::allocations();
  double sum = 0;
  for (int i = 0; i < 1000; ++i) sum += mission.crawl_sample(i * 1e-3).position(0);
  const auto x0 = mission.initial_swim_state();
  for (int i = 0; i < 1000; ++i) sum += mission.swim_sample(x0, 1.0).u;
  sum += crawl_velocity(mission.crawl(), 0.3);
  CHECK(lumbricus::test::allocations() == before);
  CHECK(sum > 0);
  const std::size_t before_run = lumbricus::test::allocations();
  const auto tr = mission.run(fang2021_transition::forward_forces());
  CHECK(lumbricus::test::allocations() - before_run == 1);  // the reserve
  CHECK(tr.samples.size() <= mission.sample_capacity());
}

TEST_CASE("transition: CSV has the documented header and one line per sample") {
  const auto tr =
      small_transition<SurgeYaw<>>(paper_crawl()).run(fang2021_transition::forward_forces());
  std::ostringstream os;
  write_csv(os, tr);
  std::istringstream is(os.str());
  std::string line;
  std::getline(is, line);
  CHECK(line == "t,mode,x,y,z,psi,u,speed,deployment,module_x");
  std::size_t rows = 0;
  std::string exit_row;
  while (std::getline(is, line)) {
    if (rows == tr.exit_index) exit_row = line;
    ++rows;
  }
  CHECK(rows == tr.samples.size());
  CHECK(exit_row.find(",expanding,") != std::string::npos);
  CHECK(os.str().find(",crawling,") != std::string::npos);
  CHECK(os.str().find(",swimming,") != std::string::npos);
  CHECK(to_string(Mode::expanding) == "expanding");
  CHECK_THROWS_AS(write_csv("/nonexistent-dir/x.csv", tr), invalid_parameter);
}

TEST_CASE("fig10: the paper's scenario") {
  const paper::Fig10Summary s = paper::fig10_summary();
  // 1.13 m to crawl at the fitted 7.133 mm/s, servo-profile resolved.
  const double P = fang2021_gait::stroke_efficiency * fang2021_gait::stroke * 4 / 6;
  CHECK(s.exit_time == doctest::Approx(analytic_crossing(1.13, P, 1.0, true)).epsilon(1e-12));
  CHECK(s.exit_time == doctest::Approx(1.13 / 0.0071333).epsilon(0.01));
  CHECK(s.expanded_time == doctest::Approx(s.exit_time + 1.0));
  CHECK(s.exit_x == doctest::Approx(1.8).epsilon(1e-12));  // station = origin = mid-length
  CHECK(s.crawl_speed == doctest::Approx(0.428 / 60).epsilon(1e-9));
  CHECK(s.switch_speed >= 0.0);
  CHECK(s.switch_speed < 0.0113);
  CHECK(s.speed_after > 0.35);
  CHECK(s.speed_after < 0.374);
  CHECK(s.distance_swum > 2.0);
  CHECK(s.distance_swum < 3.74);
}
