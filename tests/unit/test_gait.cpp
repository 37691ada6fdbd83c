// In-pipe peristaltic gait: policy and validation, schedule, Eq. (11), time-resolved kinematics
// against an independent step-by-step simulation that holds the anchors, belt-arc geometry,
// wall contact, and the paper's stroke efficiency.
#include <lumbricus/gait.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace lumbricus;

// Every member of every public class template compiles for both scalars.
template class lumbricus::GaitKinematics<double>;
template class lumbricus::GaitKinematics<float>;
template class lumbricus::GaitKinematics<double, Smoothstep>;
template class lumbricus::GaitKinematics<double, LinearRamp>;
template class lumbricus::PipeCrawler<double>;
template class lumbricus::PipeCrawler<float>;
template class lumbricus::SegmentGeometry<double>;
template class lumbricus::SegmentGeometry<float>;

namespace {

constexpr double pi = 3.14159265358979323846;

// The gait taken literally, one actuation at a time, with nothing shared with the library but
// the phase convention: every module elongates the nR segments at the front of its block and
// contracts the nR segments just behind it; an anchored segment is held still and the nodes
// are rebuilt from the segment lengths.
class ReferenceCrawl {
 public:
  ReferenceCrawl(int N, int k, int nA, int nR, double dl, double length)
      : N_(N),
        k_(k),
        nA_(nA),
        nR_(nR),
        dl_(dl),
        length_(length),
        L_(static_cast<std::size_t>(N), length),
        x_(static_cast<std::size_t>(N) + 1, 0.0) {
    for (int m = 0; m < k; ++m) {
      starts_.push_back(m * N / k);
      for (int i = 0; i < nA + nR; ++i) L_[wrap(starts_.back() + i)] -= dl;
    }
    for (int j = 0; j < N; ++j) x_[static_cast<std::size_t>(j) + 1] = x_[idx(j)] - L_[idx(j)];
    x0_ = x_;
  }

  // One actuation; returns false if a segment was asked for an impossible length.
  bool step() {
    std::vector<double> delta(static_cast<std::size_t>(N_), 0.0);
    std::vector<int> anchors;
    for (int m = 0; m < k_; ++m) {
      const int b = starts_[idx(m)];
      for (int i = 0; i < nR_; ++i) {
        delta[wrap(b + i)] += dl_;
        delta[wrap(b + nA_ + nR_ + i)] -= dl_;
      }
      anchors.push_back(static_cast<int>(wrap(b + nR_)));
    }
    const std::vector<double> before = x_;
    for (int j = 0; j < N_; ++j) {
      L_[idx(j)] += delta[idx(j)];
      const bool elongated = std::abs(L_[idx(j)] - length_) < 1e-12;
      const bool contracted = std::abs(L_[idx(j)] - (length_ - dl_)) < 1e-12;
      if (!elongated && !contracted) return false;
    }
    const int a = anchors.front();  // hold module 0's first anchored segment
    for (int i = a - 1; i >= 0; --i) x_[idx(i)] = x_[idx(i) + 1] + L_[idx(i)];
    for (int i = a; i < N_; ++i) x_[idx(i) + 1] = x_[idx(i)] - L_[idx(i)];
    for (int anchor : anchors) {  // every anchor must have stayed where it was
      if (std::abs(x_[idx(anchor)] - before[idx(anchor)]) > 1e-12) return false;
      if (std::abs(x_[idx(anchor) + 1] - before[idx(anchor) + 1]) > 1e-12) return false;
    }
    for (int& b : starts_) b = static_cast<int>(wrap(b + nR_));
    return true;
  }

  [[nodiscard]] double node(int i) const { return x_[idx(i)] - x0_[idx(i)]; }
  [[nodiscard]] double mean() const { return midpoint_mean(x_) - midpoint_mean(x0_); }

 private:
  [[nodiscard]] std::size_t wrap(int j) const { return static_cast<std::size_t>(j % N_); }
  static std::size_t idx(int j) { return static_cast<std::size_t>(j); }
  [[nodiscard]] double midpoint_mean(const std::vector<double>& x) const {
    double sum = 0.0;
    for (int j = 0; j < N_; ++j) sum += 0.5 * (x[idx(j)] + x[idx(j) + 1]);
    return sum / N_;
  }

  int N_, k_, nA_, nR_;
  double dl_, length_;
  std::vector<int> starts_;
  std::vector<double> L_, x_, x0_;
};

struct GaitCase {
  int N, k, nA, nR;
};

// Every valid gait with N <= 13, k <= 3, nA <= 4, nR <= 4 (includes k > 1, N/nR not an integer,
// blocks wrapping onto themselves and the standing limit N == k (nA + nR)).
std::vector<GaitCase> many_gaits() {
  std::vector<GaitCase> gaits;
  for (int N = 2; N <= 13; ++N)
    for (int k = 1; k <= 3; ++k)
      for (int nA = 1; nA <= 4; ++nA)
        for (int nR = 1; nR <= 4; ++nR)
          if (N >= k * (nA + nR)) gaits.push_back({N, k, nA, nR});
  return gaits;
}

char code(SegmentState s) {
  switch (s) {
    case SegmentState::anchored: return 'A';
    case SegmentState::elongating: return 'E';
    case SegmentState::contracting: return 'C';
    case SegmentState::idle_elongated: return '-';
    case SegmentState::idle_contracted: return 'c';
  }
  return '?';
}

std::string row(const GaitSchedule& schedule, std::int64_t n) {
  std::string out;
  for (int j = 0; j < schedule.gait().segments(); ++j) out += code(schedule.state(j, n));
  return out;
}

template <class F>
std::string thrown_parameter(F&& f) {
  try {
    f();
  } catch (const invalid_parameter& e) {
    return e.parameter();
  }
  return "(nothing thrown)";
}

}  // namespace

TEST_CASE("gait policy converts to the runtime gait and reports motion") {
  using G = Gait<6, 1, 1, 1>;
  static_assert(GaitPolicy<G>);
  static_assert(G::segments == 6 && G::modules == 1 && G::anchoring_segments == 1 &&
                G::relaxing_segments == 1);
  static_assert(G::moves);
  static_assert(!Gait<6, 1, 4, 2>::moves);  // N == k (nA + nR): allowed, V = 0
  constexpr GaitParameters g = G{};
  static_assert(g == GaitParameters(6, 1, 1, 1));
  static_assert(g.free_segments() == 4 && g.block_size() == 2);
  CHECK(ideal_average_speed(GaitParameters(6, 1, 4, 2), 0.02773, 1.0) == 0.0);
  CHECK(ideal_average_speed(Gait<9, 3, 1, 1>{}, 0.01, 1.0) ==
        doctest::Approx((9.0 - 6.0) / 9.0 * 0.01).epsilon(1e-15));
}

TEST_CASE("runtime gait errors name the broken parameter") {
  CHECK(thrown_parameter([] { (void)GaitParameters(6, 1, 0, 1); }) == "nA");
  CHECK(thrown_parameter([] { (void)GaitParameters(6, 1, 1, 0); }) == "nR");
  CHECK(thrown_parameter([] { (void)GaitParameters(6, 0, 1, 1); }) == "k");
  CHECK(thrown_parameter([] { (void)GaitParameters(6, 2, 2, 2); }) == "N");
  CHECK(thrown_parameter([] { (void)GaitParameters(-3, 1, 1, 1); }) == "N");
  CHECK_THROWS_WITH_AS((void)GaitParameters(5, 1, 4, 2),
                       doctest::Contains("at least k*(nA+nR) = 6"), invalid_parameter);
  CHECK_NOTHROW((void)GaitParameters(6, 1, 4, 2));
  const GaitParameters g(6, 1, 1, 1);
  CHECK(thrown_parameter([&] { (void)gait_period(g, 0.0); }) == "dt");
  CHECK(thrown_parameter([&] { (void)ideal_average_speed(g, -0.01, 1.0); }) == "dl");
  CHECK(thrown_parameter([&] { (void)ideal_average_speed(g, 0.01, std::nan("")); }) == "dt");
  CHECK(thrown_parameter([&] { (void)GaitKinematics<>(g, 0.01, 1.0, 0.0); }) == "efficiency");
  CHECK(thrown_parameter([&] { (void)GaitKinematics<>(g, 0.01, 1.0, 1.01); }) == "efficiency");
  CHECK(thrown_parameter([&] { (void)GaitKinematics<>(g, 0.01, 1.0).sample(-1.0); }) == "t");
  const GaitSchedule schedule(g);
  CHECK(thrown_parameter([&] { (void)schedule.state(6, 0); }) == "segment");
  CHECK(thrown_parameter([&] { (void)schedule.state(0, -1); }) == "actuation");
  CHECK(thrown_parameter([&] { (void)schedule.block_start(1, 0); }) == "module");
  std::array<double, 6> too_short{};
  CHECK(thrown_parameter(
            [&] { GaitKinematics<>(g, 0.01, 1.0).node_displacements(0.0, too_short); }) == "out");
}

TEST_CASE("schedule of the paper's gait N = 6, (k, nA, nR) = (1, 1, 1), step by step") {
  // A anchored, E elongating, C contracting, - idle elongated, c idle contracted; head first.
  const GaitSchedule s(Gait<6, 1, 1, 1>{});
  CHECK(row(s, 0) == "EAC---");
  CHECK(row(s, 1) == "-EAC--");
  CHECK(row(s, 2) == "--EAC-");
  CHECK(row(s, 3) == "---EAC");
  CHECK(row(s, 4) == "C---EA");  // the wave leaves the tail and re-enters at the head
  CHECK(row(s, 5) == "AC---E");
  CHECK(row(s, 6) == row(s, 0));  // period T = N / nR = 6 actuations
  CHECK(s.actuations_per_cycle() == 6);
  CHECK(gait_period(s.gait(), 1.0) == 6.0);
  for (int j = 0; j < 6; ++j) {
    CHECK(s.contracted(j, 0) == (j <= 1));  // block = paper's segments 1 .. nA + nR
    CHECK(s.contracted(j, 3) == (j >= 3 && j <= 4));
  }
  std::array<SegmentState, 6> states{};
  s.states(4, states);
  CHECK(states[0] == SegmentState::contracting);
  CHECK(states[5] == SegmentState::anchored);
  CHECK(to_string(states[4]) == "elongating");
}

TEST_CASE("schedules of other gaits: nR = 2, tight wrap, several modules") {
  const GaitSchedule g5(GaitParameters(6, 1, 1, 2));  // Table 1 gait 5, T = 3 s
  CHECK(row(g5, 0) == "EEACC-");
  CHECK(row(g5, 1) == "C-EEAC");
  CHECK(row(g5, 2) == "ACC-EE");
  CHECK(row(g5, 3) == row(g5, 0));
  CHECK(gait_period(g5.gait(), 1.0) == 3.0);

  // N < k (nA + 2 nR): the contracting pair wraps onto the block's own front segment, which
  // stays contracted; the block still moves nR = 2 back.
  const GaitSchedule tight(GaitParameters(4, 1, 1, 2));
  CHECK(row(tight, 0) == "cEAC");
  CHECK(row(tight, 1) == "ACcE");
  CHECK(row(tight, 2) == row(tight, 0));

  // N/nR not an integer: N = 5, nR = 2 repeats after 5 actuations (2 periods of 2.5 s).
  const GaitSchedule odd(GaitParameters(5, 1, 1, 2));
  CHECK(odd.actuations_per_cycle() == 5);
  CHECK(gait_period(odd.gait(), 1.0) == 2.5);
  CHECK(row(odd, 0) == "EEACC");
  CHECK(row(odd, 1) == "CCEEA");
  CHECK(row(odd, 5) == row(odd, 0));
  CHECK(row(odd, 3) != row(odd, 0));

  // k = 2 modules on N = 7 segments: blocks start at floor(m N / k) = 0 and 3.
  const GaitSchedule two(GaitParameters(7, 2, 1, 1));
  CHECK(two.block_start(0, 0) == 0);
  CHECK(two.block_start(1, 0) == 3);
  CHECK(row(two, 0) ==
        "EAC"
        "EAC"
        "-");
  CHECK(row(two, 1) ==
        "-EAC"
        "EAC");
  CHECK(row(two, 2) ==
        "C-EAC"
        "EA");
  CHECK(two.block_start(1, 9) == (3 + 9) % 7);
}

TEST_CASE("Eq. (11) for every gait of Table 1") {
  const std::array<double, 6> paper_cm_s{1.849, 1.386, 0.924, 0.462, 2.773, 1.849};
  const std::array<double, 6> exact_cm_s{4.0 / 6.0 * 2.773, 3.0 / 6.0 * 2.773, 2.0 / 6.0 * 2.773,
                                         1.0 / 6.0 * 2.773, 3.0 / 3.0 * 2.773, 2.0 / 3.0 * 2.773};
  const std::array<double, 6> library = fang2021_gait::table1_speeds();
  for (std::size_t i = 0; i < 6; ++i) {
    CAPTURE(i);
    CHECK(library[i] * 100.0 == doctest::Approx(exact_cm_s[i]).epsilon(1e-14));
    CHECK(std::abs(library[i] * 100.0 - paper_cm_s[i]) < 1e-3);
    CHECK(std::abs(fang2021_gait::table1_paper_speeds[i] * 100.0 - paper_cm_s[i]) < 1e-12);
  }
  CHECK(library[4] == doctest::Approx(0.02773).epsilon(1e-15));  // maximum: nA = 1, nR = 2
  CHECK(library[3] * 100.0 == doctest::Approx(0.46216666666666667).epsilon(1e-14));  // minimum
}

TEST_CASE("the mean advances exactly V dt per actuation, for many gaits, as held anchors give") {
  const double dl = 0.02773;
  const double dt = 0.7;
  const auto gaits = many_gaits();
  REQUIRE(gaits.size() > 150);
  int with_modules = 0, non_integer = 0, tight = 0;
  for (const GaitCase& c : gaits) {
    CAPTURE(c.N);
    CAPTURE(c.k);
    CAPTURE(c.nA);
    CAPTURE(c.nR);
    with_modules += c.k > 1;
    non_integer += c.N % c.nR != 0;
    tight += c.N < c.k * (c.nA + 2 * c.nR);
    const GaitParameters gait(c.N, c.k, c.nA, c.nR);
    const GaitKinematics<double> kin(gait, dl, dt);
    const double step = ideal_average_speed(gait, dl, dt) * dt;
    ReferenceCrawl reference(c.N, c.k, c.nA, c.nR, dl, 0.08);
    std::vector<double> nodes(static_cast<std::size_t>(c.N) + 1);
    const int actuations = 2 * static_cast<int>(GaitSchedule(gait).actuations_per_cycle()) + 1;
    double previous = 0.0;
    for (int n = 1; n <= actuations; ++n) {
      REQUIRE(reference.step());
      // the literal, anchor-holding simulation advances its mean by exactly V dt ...
      REQUIRE(reference.mean() - previous == doctest::Approx(step).epsilon(1e-12).scale(dl));
      previous = reference.mean();
      // ... and the library's nodes are that simulation's nodes
      kin.node_displacements(n * dt, nodes);
      for (int i = 0; i <= c.N; ++i)
        REQUIRE(nodes[static_cast<std::size_t>(i)] ==
                doctest::Approx(reference.node(i)).epsilon(1e-12).scale(dl));
      REQUIRE(kin.mean_displacement(n * dt) == doctest::Approx(n * step).epsilon(1e-12).scale(dl));
    }
  }
  CHECK(with_modules > 30);
  CHECK(non_integer > 50);
  CHECK(tight > 20);
}

TEST_CASE("anchored segments hold still inside every actuation; the motion is smooth") {
  const double dl = 0.02;
  for (const GaitCase& c : many_gaits()) {
    CAPTURE(c.N);
    CAPTURE(c.k);
    CAPTURE(c.nA);
    CAPTURE(c.nR);
    const GaitParameters gait(c.N, c.k, c.nA, c.nR);
    const GaitKinematics<double> kin(gait, dl, 1.0);
    std::vector<double> start(static_cast<std::size_t>(c.N) + 1), now(start.size());
    for (int n = 0; n < 4; ++n) {
      kin.node_displacements(n, start);
      for (double tau : {0.2, 0.5, 0.9}) {
        kin.node_displacements(n + tau, now);
        for (int j = 0; j < c.N; ++j) {
          if (kin.schedule().state(j, n) != SegmentState::anchored) continue;
          REQUIRE(now[static_cast<std::size_t>(j)] ==
                  doctest::Approx(start[static_cast<std::size_t>(j)]).scale(dl));
          REQUIRE(now[static_cast<std::size_t>(j) + 1] ==
                  doctest::Approx(start[static_cast<std::size_t>(j) + 1]).scale(dl));
        }
      }
    }
  }
  // The default cosine servo ramp: half the stroke at mid-actuation, at rest at its ends.
  const GaitKinematics<double> kin(Gait<6, 1, 1, 1>{}, dl, 1.0);
  const double V = kin.ideal_speed();
  CHECK(kin.mean_displacement(2.5) == doctest::Approx(2.5 * V).epsilon(1e-14));
  CHECK(kin.mean_displacement(2.25) ==
        doctest::Approx(V * (2.0 + 0.5 * (1.0 - std::cos(0.25 * pi)))).epsilon(1e-14));
  const double h = 1e-6;
  const double head_rate_before = (kin.sample(3.0).head - kin.sample(3.0 - h).head) / h;
  const double head_rate_after = (kin.sample(3.0 + h).head - kin.sample(3.0).head) / h;
  CHECK(std::abs(head_rate_before) < 1e-6);
  CHECK(std::abs(head_rate_after) < 1e-6);
  const double mid_rate = (kin.sample(3.5 + h).head - kin.sample(3.5 - h).head) / (2 * h);
  CHECK(mid_rate == doctest::Approx(0.5 * pi * dl).epsilon(1e-6));  // gait (1,1,1): head +dl
  // head and tail advance dl per actuation while the block is inside the body; when it wraps
  // (actuations 4 and 5) the head does not move: it is anchored, or its segment contracts
  // while the one behind elongates
  CHECK(kin.sample(1.0).head == doctest::Approx(dl).epsilon(1e-14));
  CHECK(kin.sample(1.0).tail == doctest::Approx(dl).epsilon(1e-14));
  CHECK(kin.sample(4.0).head == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(4.5).head == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(5.5).head == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(4.5).tail == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(6.0).head == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(6.0).tail == doctest::Approx(4 * dl).epsilon(1e-14));
  CHECK(kin.sample(6.0).mean == doctest::Approx(4 * dl).epsilon(1e-14));
  // a smoothstep servo reaches the same places at the same whole actuations
  const GaitKinematics<double, Smoothstep> smooth(Gait<6, 1, 1, 1>{}, dl, 1.0);
  CHECK(smooth.sample(4.0).tail == doctest::Approx(kin.sample(4.0).tail).epsilon(1e-14));
  CHECK(smooth.sample(4.25).mean == doctest::Approx(V * (4 + 0.15625)).epsilon(1e-14));
}

TEST_CASE_TEMPLATE("kinematics in float and double", Scalar, float, double) {
  const GaitKinematics<Scalar> kin(GaitParameters(6, 1, 1, 2), Scalar(0.02773), Scalar(1));
  CHECK(kin.period() == Scalar(3));
  CHECK(kin.ideal_speed() == doctest::Approx(0.02773).epsilon(1e-6));
  CHECK(kin.mean_displacement(Scalar(30)) == doctest::Approx(30 * 0.02773).epsilon(1e-5));
  std::array<Scalar, 7> nodes{};
  kin.node_displacements(Scalar(3), nodes);  // one period: every node moved V T
  for (Scalar x : nodes) CHECK(x == doctest::Approx(3 * 0.02773).epsilon(1e-5));
  CHECK(kin.node_displacement(6, Scalar(3)) == doctest::Approx(3 * 0.02773).epsilon(1e-5));
}

TEST_CASE("stroke efficiency reproduces the paper's 0.428 m in 60 s for gait (1, 1, 1)") {
  CHECK(fang2021_gait::stroke_efficiency == doctest::Approx(0.428 / 1.1092).epsilon(1e-14));
  CHECK(fang2021_gait::fitted_stroke_efficiency() == doctest::Approx(0.385864).epsilon(1e-6));
  const auto crawler = fang2021_gait::experiment_crawler();
  REQUIRE(crawler.anchors());
  CHECK(crawler.kinematics().period() == 6.0);
  CHECK(crawler.kinematics().ideal_speed() == doctest::Approx(0.018486666666666667));
  const CrawlSample<double> end = crawler.sample(60.0);
  CHECK(end.mean == doctest::Approx(0.428).epsilon(1e-13));
  CHECK(end.head == doctest::Approx(0.428).epsilon(1e-13));  // 10 whole periods: rigid shift
  CHECK(end.tail == doctest::Approx(0.428).epsilon(1e-13));
  CHECK(fang2021_gait::displacement_in_10_periods() == doctest::Approx(0.428).epsilon(1e-13));
  CHECK(std::abs(crawler.average_speed() - fang2021_gait::measured_speed) < 5e-6);
  // each actuation loses (1 - eta) of its ideal progress
  const double eta = fang2021_gait::stroke_efficiency;
  CHECK(crawler.sample(7.0).mean - crawler.sample(6.0).mean ==
        doctest::Approx(eta * 4.0 / 6.0 * 0.02773).epsilon(1e-12));
  CHECK(fang2021_gait::displacement_in_10_periods<float>() == doctest::Approx(0.428).epsilon(1e-5));
}

TEST_CASE_TEMPLATE("belt arc geometry against hand-computed values", Scalar, float, double) {
  const double tol = std::is_same_v<Scalar, float> ? 1e-6 : 1e-14;
  const Scalar s(0.08);
  // theta = pi/2: a half circle, c = 2 s / pi, h = s / pi
  CHECK(belt_bulge(s, Scalar(2 * 0.08 / pi)) == doctest::Approx(0.08 / pi).epsilon(tol));
  // theta = pi/3: c / s = 3 sqrt(3) / (2 pi), h = 3 s / (4 pi)
  const double e3 = 1.0 - 3.0 * std::sqrt(3.0) / (2.0 * pi);
  CHECK(belt_half_angle(Scalar(e3)) == doctest::Approx(pi / 3).epsilon(tol));
  CHECK(belt_bulge_from_stroke(s, Scalar(0.08 * e3)) ==
        doctest::Approx(3 * 0.08 / (4 * pi)).epsilon(tol));
  // the paper's stroke 27.73 mm (high-precision reference values)
  CHECK(belt_half_angle(Scalar(0.02773 / 0.08)) == doctest::Approx(1.529190106882994).epsilon(tol));
  CHECK(belt_bulge(s, Scalar(0.08 - 0.02773)) ==
        doctest::Approx(0.025069630745514347).epsilon(tol));
  CHECK(belt_bulge_from_stroke(s, Scalar(0.003)) ==
        doctest::Approx(0.009361401689592560).epsilon(tol));
  // cord pull: 145 deg on the paper's drum is 27.73 mm
  CHECK(fang2021_gait::drum_radius == doctest::Approx(0.0109574).epsilon(1e-5));
  CHECK(cord_pull(Scalar(fang2021_gait::drum_radius), Scalar(145 * pi / 180)) ==
        doctest::Approx(0.02773).epsilon(tol));
}

TEST_CASE("belt arc limits: flat belt, small-angle series, round trips, errors") {
  const double s = 0.08;
  CHECK(belt_bulge(s, s) == 0.0);  // flat belt: no bulge
  CHECK(belt_bulge_from_stroke(s, 0.0) == 0.0);
  CHECK(belt_half_angle(0.0) == 0.0);
  // tiny stroke: h / s = sqrt(6 e) / 4 (1 - 0.35 e + O(e^2)), full relative precision
  for (double e : {1e-4, 1e-7, 1e-10, 1e-14}) {
    CAPTURE(e);
    CHECK(belt_bulge_from_stroke(s, e * s) / s ==
          doctest::Approx(std::sqrt(6 * e) / 4 * (1 - 0.35 * e)).epsilon(1e-7 * e + 1e-15));
  }
  CHECK(belt_bulge_from_stroke(s, 0.000008) ==
        doctest::Approx(0.000489880801796867).epsilon(1e-14));
  // round trip theta -> e (closed form in long double) -> theta, across the series threshold
  for (double theta : {0.01, 0.2, 0.2499, 0.25, 0.2501, 0.7, 1.5, 2.5, 3.0, 3.1}) {
    CAPTURE(theta);
    const long double t = theta;
    const auto e = static_cast<double>(1.0L - std::sin(t) / t);
    CHECK(belt_half_angle(e) == doctest::Approx(theta).epsilon(1e-13));
  }
  // the bulge grows with the stroke up to theta = tan(theta / 2), theta = 2.3311, where
  // the arc is well past a half circle (dl = 0.689 s); beyond, the shrinking radius wins
  const double theta_peak = 2.3311223704144226;
  const double dl_peak = s * (1 - std::sin(theta_peak) / theta_peak);
  double previous = 0.0;
  for (double dl = 0.001; dl < dl_peak; dl += 0.001) {
    const double h = belt_bulge_from_stroke(s, dl);
    REQUIRE(h > previous);
    previous = h;
  }
  const double h_peak = belt_bulge_from_stroke(s, dl_peak);
  CHECK(h_peak == doctest::Approx(s * (1 - std::cos(theta_peak)) / (2 * theta_peak)));
  CHECK(belt_bulge_from_stroke(s, dl_peak - 1e-4) < h_peak);
  CHECK(belt_bulge_from_stroke(s, dl_peak + 1e-4) < h_peak);
  CHECK(belt_bulge_from_stroke(s, 0.0799) < h_peak);
  CHECK(thrown_parameter([] { (void)belt_bulge(0.08, 0.081); }) == "chord");
  CHECK(thrown_parameter([] { (void)belt_bulge(0.0, 0.05); }) == "belt_length");
  CHECK(thrown_parameter([] { (void)belt_bulge_from_stroke(0.08, 0.08); }) == "dl");
  CHECK(thrown_parameter([] { (void)belt_half_angle(1.0); }) == "stroke_ratio");
  CHECK(thrown_parameter([] { (void)belt_half_angle(-0.1); }) == "stroke_ratio");
  CHECK(thrown_parameter([] { (void)cord_pull(0.01, -1.0); }) == "servo_angle");
}

TEST_CASE("wall contact in the paper's 129 mm pipe, and no progress in a too-wide pipe") {
  const auto geometry = fang2021_gait::segment_geometry();
  CHECK(geometry.relaxed_chord() == 0.08);
  CHECK(geometry.stroke(fang2021_gait::servo_angle) == doctest::Approx(0.02773));
  CHECK(geometry.diameter(0.0) == 0.105);
  CHECK(geometry.diameter(0.02773) == doctest::Approx(0.15513926149102869).epsilon(1e-13));

  const WallContact<double> pipe = wall_contact(geometry, 0.02773, 0.129);
  CHECK(pipe.anchors);
  CHECK(pipe.radial_interference() == doctest::Approx(0.013069630745514347).epsilon(1e-12));

  const WallContact<double> wide = wall_contact(geometry, 0.02773, 0.2);
  CHECK_FALSE(wide.anchors);
  CHECK(wide.radial_interference() < 0.0);
  CHECK_FALSE(wall_contact(geometry, 0.003, 0.129).anchors);  // a small stroke: 123.7 mm < 129 mm
  CHECK(thrown_parameter([&] { (void)wall_contact(geometry, 0.02, 0.1); }) == "pipe_diameter");
  CHECK(thrown_parameter([&] { (void)wall_contact(geometry, 0.08, 0.129); }) == "dl");

  const PipeCrawler<double> in_pipe(Gait<6, 1, 1, 1>{}, geometry, 0.02773, 1.0, 0.129);
  CHECK(in_pipe.anchors());
  CHECK(in_pipe.average_speed() == doctest::Approx(0.018486666666666667).epsilon(1e-14));
  CHECK(in_pipe.sample(6.0).mean == doctest::Approx(6 * 0.018486666666666667).epsilon(1e-14));

  // too wide: the library says so (anchors() false, speed 0); the body changes shape in place
  const PipeCrawler<double> lost(Gait<6, 1, 1, 1>{}, geometry, 0.02773, 1.0, 0.2, 0.5);
  CHECK_FALSE(lost.anchors());
  CHECK_FALSE(lost.kinematics().anchors());
  CHECK(lost.average_speed() == 0.0);
  for (double t : {1.0, 2.5, 6.0, 60.0}) CHECK(lost.sample(t).mean == 0.0);
  CHECK(std::abs(lost.sample(0.5).head) > 1e-3);  // segments still move
  CHECK(lost.sample(60.0).head == doctest::Approx(0.0).scale(0.02773));
  CHECK(in_pipe.kinematics().anchors());
  CHECK(in_pipe.wall_contact().contracted_diameter == geometry.diameter(0.02773));
  // The 0.1 names still answer, with the same values (deprecated aliases).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  CHECK(lost.kinematics().anchored() == lost.kinematics().anchors());
  CHECK(in_pipe.anchoring().pipe_diameter == in_pipe.wall_contact().pipe_diameter);
  const Anchoring<double> old = anchoring(geometry, 0.02773, 0.2);
  CHECK(old.radial_interference() == wide.radial_interference());
  CHECK(geometry.shortening(1.0) == geometry.stroke(1.0));
  CHECK(belt_bulge_from_shortening(0.08, 0.02) == belt_bulge_from_stroke(0.08, 0.02));
  const GaitParameters g(8, 1, 2, 3);
  CHECK(g.anchoring() == g.anchoring_segments());
  CHECK(g.relaxing() == g.relaxing_segments());
  static_assert(Gait<8, 1, 2, 3>::anchoring == 2 && Gait<8, 1, 2, 3>::relaxing == 3);
#pragma GCC diagnostic pop
  CHECK(thrown_parameter([&] {
          (void)PipeCrawler<double>(Gait<6, 1, 1, 1>{}, geometry, 0.02773, 1.0, 0.2, 2.0);
        }) == "efficiency");
  CHECK(thrown_parameter([&] {
          (void)PipeCrawler<double>(Gait<6, 1, 1, 1>{}, geometry, 0.09, 1.0, 0.129);
        }) == "dl");
}

TEST_CASE("kinematics: a stroke or a time whose displacement overflows is refused by name") {
  const GaitParameters g(6, 1, 1, 1);
  const double big = std::numeric_limits<double>::max();
  // The body's shape sums reach about N^2 dl / 2: a stroke beyond max / N^2 is refused.
  CHECK_THROWS_WITH_AS(GaitKinematics<double>(g, big, 1.0),
                       doctest::Contains("dl: must be at most"), invalid_parameter);
  CHECK_NOTHROW(GaitKinematics<double>(g, big / 36.0, 1.0));
  // A representable stroke whose crawled distance overflows late in the run: every sampler
  // refuses that time by name, and earlier samples stay finite.
  const GaitKinematics<double> k(g, 1e300, 1.0);
  const double late = 1e12;  // within max_actuations() dt, but 1e12 steps of ~1e299 m
  REQUIRE(late <= GaitKinematics<double>::max_actuations());
  CHECK(std::isfinite(k.sample(3.0).tail));
  CHECK_THROWS_WITH_AS((void)k.sample(late), doctest::Contains("t: the crawled distance"),
                       invalid_parameter);
  CHECK_THROWS_WITH_AS((void)k.mean_displacement(late), doctest::Contains("t: "),
                       invalid_parameter);
  CHECK_THROWS_WITH_AS((void)k.node_displacement(6, late), doctest::Contains("t: "),
                       invalid_parameter);
  std::array<double, 7> nodes{};
  CHECK_THROWS_WITH_AS(k.node_displacements(late, nodes), doctest::Contains("t: "),
                       invalid_parameter);
}
