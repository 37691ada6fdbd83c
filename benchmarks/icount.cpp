// lumbricus_icount: instruction counts of the benchmarks' loops, library against hand-written
// baseline, taken by callgrind (valgrind --tool=callgrind; scripts/run-benchmarks.sh runs it
// through benchmarks/icount.py). The loops are those of common.hpp that lumbricus_benchmarks
// times, run here a fixed number of times: each measurement is a warm-up (uncounted), then n
// and 2n chained calls, each bracketed exactly by callgrind client requests (the counters are
// zeroed when the loop begins and dumped as "<label>/n=<count>" when it ends), so
// (Ir(2n) - Ir(n)) / n is the cost of one call without any one-time cost; an empty loop
// measured the same way gives the loop's own overhead, which icount.py subtracts.
//
// stdout: one line "measure <label> <n>" per measurement (what icount.py must find in the
// dumps), then the agreement checks: library and baseline produced the same derivatives and
// states in the counted loops (relative tolerances), the circle also the same step and
// rejection counts (and check_baseline, the benchmarks' start-up check). Without valgrind the
// client requests are no-ops and only the checks run.
// Usage: lumbricus_icount [n]   (n >= 1, default 1000; the circle manoeuvre runs 1 and 2 times)
// Exit status: 0, 1 for a bad argument, 2 if library and baseline disagree.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define LUMBRICUS_ICOUNT_CALLGRIND 1
#else
#define LUMBRICUS_ICOUNT_CALLGRIND 0
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(name) ((void)(name))
#define RUNNING_ON_VALGRIND 0
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common.hpp"

namespace lumbricus_bench {
namespace {

// A range of n iterations for the loops of common.hpp. With a name, begin() zeroes callgrind's
// counters and the end of the loop dumps them under that name: a dump holds the loop and
// nothing else (set-up, warm-up and result handling are outside it).
class Counted {
 public:
  Counted(std::int64_t n, const std::string* name) : n_(n), name_(name) {}

  struct [[maybe_unused]] Value {};
  struct Iterator {
    std::int64_t i;
    const Counted* range;
    bool operator!=(const Iterator& end) const {
      if (i != end.i) return true;
      range->finish();
      return false;
    }
    Iterator& operator++() {
      ++i;
      return *this;
    }
    Value operator*() const { return {}; }
  };
  Iterator begin() const {
    if (name_) CALLGRIND_ZERO_STATS;
    return {0, this};
  }
  Iterator end() const { return {n_, this}; }

 private:
  void finish() const {
    if (name_) CALLGRIND_DUMP_STATS_AT(name_->c_str());
  }
  std::int64_t n_;
  const std::string* name_;
};

bool g_disagrees = false;

// Runs kernel(range) on a warm-up range (uncounted), then on ranges of n and 2n iterations
// counted as "<label>/n=<n>" and "<label>/n=<2n>"; returns the result of the 2n run.
template <class Kernel>
auto measure(const std::string& label, std::int64_t n, Kernel&& kernel) {
  std::printf("measure %s %lld\n", label.c_str(), static_cast<long long>(n));
  std::fflush(stdout);
  kernel(Counted(std::min<std::int64_t>(n, 10), nullptr));
  const std::string once = label + "/n=" + std::to_string(n);
  const std::string twice = label + "/n=" + std::to_string(2 * n);
  kernel(Counted(n, &once));
  return kernel(Counted(2 * n, &twice));
}

// Library against baseline, max norm relative to the larger of max |lib| and 1e-300.
template <class Lib, class Base>
void agree(const std::string& label, const Lib& lib, const Base& base, double limit) {
  double scale = 1e-300, diff = 0.0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const double a = lib(static_cast<Eigen::Index>(i));
    scale = std::max(scale, std::abs(a));
    diff = std::max(diff, std::abs(a - base[i]));
  }
  const bool ok = diff <= limit * scale;
  std::printf("agree %-32s max |library - baseline| / max |x| = %.2e (limit %.0e)%s\n",
              label.c_str(), diff / scale, limit, ok ? "" : "  DISAGREES");
  if (!ok) g_disagrees = true;
}

// Derivative, rk4 step, controlled dopri5 step (and a real-time tick for the models that
// lumbricus_benchmarks times one of), library and baseline, n and 2n calls each.
template <class Model, class Baseline>
void model_counts(std::int64_t n) {
  const Model m(vehicle());
  const std::string name = model_name<Model>();
  auto label = [&](const char* kind, const char* side) {
    return std::string(kind) + "/" + name + "/" + side;
  };
  using R = const Counted&;
  agree("derivative/" + name,
        measure(label("derivative", "library"), n, [&](R r) { return derivative_loop(r, m); }),
        measure(label("derivative", "baseline"), n,
                [](R r) { return baseline_derivative_loop<Baseline, Model>(r); }),
        1e-12);
  agree("rk4/" + name,
        measure(label("rk4", "library"), n,
                [&](R r) { return rk4_loop(r, m, forces(), busy_state<Model>()); }),
        measure(label("rk4", "baseline"), n,
                [](R r) { return baseline_rk4_loop<Baseline, Model>(r); }),
        1e-12);
  const auto lib =
      measure(label("dopri5_controlled", "library"), n, [&](R r) { return dopri5_loop(r, m); });
  const auto base = measure(label("dopri5_controlled", "baseline"), n,
                            [](R r) { return baseline_dopri5_loop<Baseline, Model>(r); });
  agree("dopri5_controlled/" + name, lib.x, base.x, 1e-6);
  if constexpr (std::is_same_v<Model, SurgeYaw<>> || std::is_same_v<Model, SixDof<>> ||
                std::is_same_v<Model, SixDofQ>) {
    agree("tick/" + name,
          measure(label("tick", "library"), n, [&](R r) { return tick_loop(r, m); }),
          measure(label("tick", "baseline"), n,
                  [](R r) { return baseline_tick_loop<Baseline, Model>(r); }),
          1e-12);
  }
  check_baseline<Model, Baseline>(name.c_str(), "lumbricus_icount");
}

// The circle manoeuvre end to end (model and baseline parameters built beforehand), library
// and baseline, 1 and 2 manoeuvres: the same steps, rejections and final state.
void circle_counts(const char* tag, double rtol, double atol) {
  const SurgeYaw<> m(vehicle());
  const auto p = lumbricus_baseline::from_vehicle(vehicle());
  const std::string kind = std::string("circle/") + tag;
  // Manoeuvres of `run` (library or baseline), one per iteration.
  auto manoeuvres = [](auto run) {
    return [run](const Counted& r) {
      decltype(run()) c;
      for (auto _ : r) {
        c = run();
        benchmark::DoNotOptimize(c.state);
      }
      return c;
    };
  };
  const CircleResult lib =
      measure(kind + "/library", 1, manoeuvres([&] { return circle(m, rtol, atol); }));
  const BaselineCircleResult base =
      measure(kind + "/baseline", 1, manoeuvres([&] { return baseline_circle(p, rtol, atol); }));
  std::printf("agree %-32s library %zu steps + %zu rejected, baseline %zu + %zu%s\n", kind.c_str(),
              lib.steps, lib.rejected, base.steps, base.rejected,
              lib.steps == base.steps && lib.rejected == base.rejected ? "" : "  DISAGREES");
  if (lib.steps != base.steps || lib.rejected != base.rejected) g_disagrees = true;
  agree(kind, lib.state, base.state, 1e-9);
}

}  // namespace
}  // namespace lumbricus_bench

int main(int argc, char** argv) {
  using namespace lumbricus_bench;
  long long n = 1000;
  if (argc > 2 || (argc == 2 && (n = std::atoll(argv[1])) < 1)) {
    std::fprintf(stderr, "usage: lumbricus_icount [n]   (n: calls per measurement, >= 1)\n");
    return 1;
  }
  if (!LUMBRICUS_ICOUNT_CALLGRIND)
    std::printf("built without <valgrind/callgrind.h>: no counts, the agreement checks only\n");
  else if (!RUNNING_ON_VALGRIND)
    std::printf(
        "not under valgrind: no counts, the agreement checks only (run it with valgrind "
        "--tool=callgrind, as benchmarks/icount.py does)\n");
  // The loop's own cost: the same range around nothing but the optimisation barrier.
  measure("overhead/empty/loop", n, [](const Counted& r) {
    double x = 0.0;
    for (auto _ : r) benchmark::DoNotOptimize(x);
    return x;
  });
  model_counts<Surge<>, lumbricus_baseline::Surge>(n);
  model_counts<Heave<>, lumbricus_baseline::Heave>(n);
  model_counts<SurgeYaw<>, lumbricus_baseline::SurgeYaw>(n);
  model_counts<Planar<>, lumbricus_baseline::Planar>(n);
  model_counts<Vertical<>, lumbricus_baseline::Vertical>(n);
  model_counts<SixDof<>, lumbricus_baseline::SixDofEuler>(n);
  model_counts<SixDofQ, lumbricus_baseline::SixDofQuaternion>(n);
  circle_counts("rtol1e-3", 1e-3, 1e-6);
  circle_counts("rtol1e-10", 1e-10, 1e-12);
  if (g_disagrees) {
    std::fprintf(stderr,
                 "lumbricus_icount: library and baseline disagree; the counts would be "
                 "meaningless\n");
    return 2;
  }
  std::printf("library and baseline agree in every counted loop\n");
  return 0;
}
