// The circle manoeuvre for the peer comparison (benchmarks/peers/run_peers.py): prints JSON with
// the SurgeYaw constants of the fang2021 preset (so the peers do not retype them), the final
// state of lumbricus at each tolerance, and its CPU time per manoeuvre (median of batches).
// CPU time (CLOCK_PROCESS_CPUTIME_ID), like the peers' process time: on a shared machine it is
// far less sensitive to other processes than wall time.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common.hpp"

namespace {
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

int main() {
  using namespace lumbricus_bench;
  const auto& v = vehicle();
  const SurgeYaw<> m(v);
  const auto& B = v.thrusters().matrix();
  std::printf(
      "{\n  \"constants\": {\"m_u\": %.17g, \"m_r\": %.17g, \"X_uu\": %.17g, "
      "\"N_rr\": %.17g, \"L_L\": %.17g, \"L_R\": %.17g, \"F_L\": %.17g, \"F_R\": %.17g, "
      "\"t1\": 60.0},\n",
      v.mass_matrix()(0, 0), v.mass_matrix()(5, 5), v.damping().X_uu, v.damping().N_r_absr, B(5, 0),
      -B(5, 1), presets::Fang2021Data::circle_F_L, presets::Fang2021Data::circle_F_R);
  std::printf("  \"runs\": [\n");
  const std::pair<double, double> tols[] = {{1e-3, 1e-6}, {1e-10, 1e-12}};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto [rtol, atol] = tols[i];
    CircleResult r = circle(m, rtol, atol);
    // Batches of n runs lasting >= 20 ms each; the median batch gives the time per run.
    std::size_t n = 1;
    for (;;) {
      const double t0 = cpu_seconds();
      for (std::size_t k = 0; k < n; ++k) r = circle(m, rtol, atol);
      if (cpu_seconds() - t0 > 0.02) break;
      n *= 2;
    }
    std::vector<double> per_run;
    for (int b = 0; b < 9; ++b) {
      const double t0 = cpu_seconds();
      for (std::size_t k = 0; k < n; ++k) {
        r = circle(m, rtol, atol);
        benchmark::DoNotOptimize(r.state);
      }
      per_run.push_back((cpu_seconds() - t0) / double(n));
    }
    std::sort(per_run.begin(), per_run.end());
    std::printf(
        "    {\"rtol\": %g, \"atol\": %g, \"seconds\": %.6e, \"steps\": %zu, "
        "\"rejected\": %zu, \"state\": [%.17g, %.17g, %.17g, %.17g, %.17g]}%s\n",
        rtol, atol, per_run[per_run.size() / 2], r.steps, r.rejected, r.state(0), r.state(1),
        r.state(2), r.state(3), r.state(4), i == 0 ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
