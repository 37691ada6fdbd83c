// Thrust allocation: exact inverse for the paper's square configuration, weighted
// pseudo-inverse otherwise, direction-preserving saturation against a brute-force search,
// deployment, validation, and no heap on the call.
#include <doctest/doctest.h>

#include <lumbricus/control.hpp>
#include <lumbricus/presets/fang2021.hpp>
#include <random>

#include "../support/allocation_counter.hpp"

using namespace lumbricus;
using control::ThrustAllocator;
using doctest::Approx;

namespace {
// The paper's robot allocating (X, Z, M, N); Y and K cannot be produced.
ThrustAllocator<double, 4> paper_allocator(double limit, double s = 1.0) {
  return ThrustAllocator<double, 4>(presets::fang2021_propellers().at(s),
                                    Vector4<double>::Constant(-limit),
                                    Vector4<double>::Constant(limit));
}

// Five thrusters in the plane (X, Y, N) with a null space of dimension 2.
ThrusterArray<double, 5> planar_five() {
  using T = Thruster<double>;
  return ThrusterArray<double, 5>(std::array<T, 5>{{
      {Vector3<double>(0.3, -0.1, 0), Vector3<double>(1, 0.2, 0)},
      {Vector3<double>(0.3, 0.1, 0), Vector3<double>(1, -0.3, 0)},
      {Vector3<double>(-0.4, 0, 0), Vector3<double>(0, 1, 0)},
      {Vector3<double>(0.5, 0, 0), Vector3<double>(0.1, 1, 0)},
      {Vector3<double>(-0.2, 0.2, 0), Vector3<double>(1, 1, 0)},
  }});
}

// Largest alpha with lower <= alpha fp + N z <= upper for z on a grid (brute force, 2-D null
// space): a lower bound of the exact optimum that approaches it as the grid is refined.
double brute_force_scale(const Eigen::Matrix<double, 5, 1>& fp,
                         const Eigen::Matrix<double, 5, 2>& Z, double lo, double hi, int n,
                         double range) {
  double best = 0;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      const Eigen::Vector2d z(range * (2.0 * a / n - 1), range * (2.0 * b / n - 1));
      const Eigen::Matrix<double, 5, 1> g = Z * z;
      // alpha fp_i + g_i in [lo, hi] for every i: an interval of alpha.
      double amin = 0, amax = 1e9;
      bool ok = true;
      for (int i = 0; i < 5 && ok; ++i) {
        if (std::abs(fp(i)) < 1e-14) {
          ok = g(i) >= lo && g(i) <= hi;
          continue;
        }
        double t1 = (lo - g(i)) / fp(i), t2 = (hi - g(i)) / fp(i);
        if (t1 > t2) std::swap(t1, t2);
        amin = std::max(amin, t1);
        amax = std::min(amax, t2);
      }
      if (ok && amax >= amin) best = std::max(best, amax);
    }
  }
  return best;
}
}  // namespace

TEST_CASE("Allocation: the paper's configuration is the two 2x2 inverses, exact when feasible") {
  const auto alloc = paper_allocator(100.0);
  CHECK(alloc.rank() == 4);
  CHECK(alloc.null_space_dimension() == 0);
  const double L = 0.0725, Lv = 0.40;
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> d(-5, 5);
  for (int k = 0; k < 50; ++k) {
    const double X = d(gen), Z = d(gen), M = 0.2 * d(gen), Nn = 0.2 * d(gen);
    Vector6<double> tau;
    tau << X, 0, Z, 0, M, Nn;
    const auto r = alloc.allocate(tau);
    // X = F_L + F_R, N = L (F_L - F_R); Z = F_F + F_B, M = Lv (F_B - F_F).
    CHECK(r.command(0) == Approx(0.5 * (X + Nn / L)).epsilon(1e-12));
    CHECK(r.command(1) == Approx(0.5 * (X - Nn / L)).epsilon(1e-12));
    CHECK(r.command(2) == Approx(0.5 * (Z - M / Lv)).epsilon(1e-12));
    CHECK(r.command(3) == Approx(0.5 * (Z + M / Lv)).epsilon(1e-12));
    CHECK(r.scale == 1.0);
    CHECK_FALSE(r.saturated);
    CHECK(r.residual.norm() < 1e-12);
  }
  // Sway and roll cannot be produced: they are the residual, nothing is commanded for them.
  Vector6<double> sway = Vector6<double>::Zero();
  sway(1) = 3.0;
  sway(3) = 0.5;
  const auto r = alloc.allocate(sway);
  CHECK(r.command.norm() < 1e-12);
  CHECK(r.residual(1) == Approx(3.0));
  CHECK(r.residual(3) == Approx(0.5));
}

TEST_CASE("Allocation: saturation keeps the direction, no per-thruster clipping") {
  // The paper's circle demand (F_L = 10, F_R = -5) with 2 N propellers.
  const auto alloc = paper_allocator(2.0);
  Vector6<double> tau = Vector6<double>::Zero();
  tau(0) = 5.0;            // X = F_L + F_R
  tau(5) = 15.0 * 0.0725;  // N = L (F_L - F_R)
  const auto r = alloc.allocate(tau);
  CHECK(r.saturated);
  // Clipping would give (2, -2): X = 0, a pure turn. Direction-preserving: alpha (10, -5) with
  // the largest alpha = 0.2, i.e. (2, -1).
  CHECK(r.scale == Approx(0.2));
  CHECK(r.command(0) == Approx(2.0));
  CHECK(r.command(1) == Approx(-1.0));
  CHECK((r.achieved - 0.2 * tau).norm() < 1e-12);
  CHECK((r.residual - 0.8 * tau).norm() < 1e-12);
}

TEST_CASE("Allocation: weighted pseudo-inverse and redistribution in a redundant configuration") {
  const auto B = planar_five();
  Vector6<double> q;
  q << 1, 1, 0, 0, 0, 1;  // allocate X, Y, N; Z, K, M free (the thrusters cannot make them)
  Eigen::Matrix<double, 5, 1> w;
  w << 1, 2, 1, 3, 1;
  const Eigen::Matrix<double, 5, 1> lo = Eigen::Matrix<double, 5, 1>::Constant(-1.0),
                                    hi = Eigen::Matrix<double, 5, 1>::Constant(1.0);
  const ThrustAllocator<double, 5> alloc(B, lo, hi, q, w);
  CHECK(alloc.rank() == 3);
  CHECK(alloc.null_space_dimension() == 2);
  // Unconstrained: the closed-form weighted pseudo-inverse W^-1 B_s^T (B_s W^-1 B_s^T)^-1.
  Eigen::Matrix<double, 3, 5> Bs;
  Bs << B.matrix().row(0), B.matrix().row(1), B.matrix().row(5);
  const Eigen::Matrix<double, 5, 5> Wi = w.cwiseInverse().asDiagonal();
  const Eigen::Matrix<double, 5, 3> P = Wi * Bs.transpose() * (Bs * Wi * Bs.transpose()).inverse();
  Vector6<double> tau = Vector6<double>::Zero();
  tau << 0.3, -0.2, 0, 0, 0, 0.05;
  const auto r = alloc.allocate(tau);
  CHECK((r.command - P * Eigen::Vector3d(0.3, -0.2, 0.05)).norm() < 1e-12);
  CHECK(r.residual.norm() < 1e-12);

  // Random loads, many of them beyond the limits: exact LP optimum vs a brute-force grid over
  // the null space; the achieved load is always alpha times the demand.
  Eigen::Matrix<double, 5, 2> Z;
  {
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 5>> svd(Bs, Eigen::ComputeFullV);
    Z = svd.matrixV().rightCols<2>();
  }
  std::mt19937 gen(2021);
  std::uniform_real_distribution<double> d(-4, 4);
  const ThrustAllocator<double, 5> plain(B, lo, hi, q);
  int saturated = 0, redistributed = 0;
  for (int k = 0; k < 30; ++k) {
    tau << d(gen), d(gen), 0, 0, 0, 0.3 * d(gen);
    const auto a = plain.allocate(tau);
    CAPTURE(k);
    CHECK(a.command.maxCoeff() <= 1.0);
    CHECK(a.command.minCoeff() >= -1.0);
    Eigen::Vector3d ach(a.achieved(0), a.achieved(1), a.achieved(5));
    const Eigen::Vector3d want(tau(0), tau(1), tau(5));
    CHECK((ach - a.scale * want).norm() < 1e-9 * want.norm());
    const Eigen::Matrix<double, 5, 1> fp = plain.pseudo_inverse() * tau;
    const double brute = brute_force_scale(fp, Z, -1.0, 1.0, 120, 2.5);
    if (brute < 1.0) {
      ++saturated;
      CHECK(a.saturated);
      CHECK(a.scale >= brute - 1e-9);         // never worse than the search
      CHECK(a.scale <= brute * 1.03 + 1e-9);  // and the search gets close to it
    } else {
      CHECK(a.scale == 1.0);
      CHECK(a.residual.norm() < 1e-9);
      if (fp.cwiseAbs().maxCoeff() > 1.0) ++redistributed;
    }
  }
  CHECK(saturated >= 5);
  CHECK(redistributed >= 1);
}

TEST_CASE("Allocation during the expansion: folded propellers get no command") {
  // s = 0: the left/right columns are zero; only Z and M can be made.
  auto alloc = paper_allocator(10.0, 0.0);
  CHECK(alloc.rank() == 2);
  Vector6<double> tau;
  tau << 1, 0, 2, 0, 0.1, 0.05;
  auto r = alloc.allocate(tau);
  CHECK(r.command(0) == 0.0);
  CHECK(r.command(1) == 0.0);
  CHECK(r.achieved(2) == Approx(2.0));
  CHECK(r.residual(0) == Approx(1.0));
  // Half deployed: a thruster delivers s f, so the commands double for the same load.
  const auto full = paper_allocator(10.0, 1.0).allocate(tau);
  alloc.reconfigure(presets::fang2021_propellers().at(0.5));
  r = alloc.allocate(tau);
  CHECK(r.residual.norm() < 1e-12);
  CHECK(r.command(0) + r.command(1) == Approx(2 * (full.command(0) + full.command(1))));
}

TEST_CASE("Allocation: validation names the parameter; the call never allocates") {
  const auto B = presets::fang2021_propellers().at(1.0);
  const Vector4<double> lo = Vector4<double>::Constant(-1), hi = Vector4<double>::Constant(1);
  auto msg = [&](const Vector4<double>& l, const Vector4<double>& h) -> std::string {
    try {
      ThrustAllocator<double, 4> a(B, l, h);
    } catch (const invalid_parameter& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(msg(Vector4<double>(0.5, -1, -1, -1), hi).find("lower[0]") != std::string::npos);
  CHECK(msg(lo, Vector4<double>(1, 1, -0.1, 1)).find("upper[2]") != std::string::npos);
  CHECK(msg(Vector4<double>(-1, -1, -1, std::nan("")), hi).find("lower[3]") != std::string::npos);
  const ThrustAllocator<double, 4> alloc(B, lo, hi);
  Vector6<double> tau;
  tau << 5, 0, -3, 0, 0.4, 0.7;
  control::AllocationResult<double, 4> out;
  const std::size_t before = lumbricus::test::allocations();
  alloc.allocate(tau, out);
  auto copy = alloc;
  copy.reconfigure(presets::fang2021_propellers().at(0.3));
  copy.allocate(tau, out);
  CHECK(lumbricus::test::allocations() == before);
  CHECK(out.saturated);
  // The preset's allocator: the propellers' static limits ahead and astern.
  const auto fa = presets::fang2021_allocator();
  CHECK(fa.upper()(0) == Approx(presets::fang2021_max_thrust()));
  CHECK(fa.lower()(0) == Approx(-presets::fang2021_max_reverse_thrust()));
  CHECK(fa.upper()(0) >= 10.0);
  CHECK(-fa.lower()(1) >= 5.0);  // the circle's -5 N astern is within reach
}
