// lumbricus benchmark suite: startup checks and tables, then Google Benchmark, then the ratios
// of the library to the hand-written baseline measured in this same run.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "common.hpp"

namespace lumbricus_bench {
namespace {

void print_sizes() {
  std::printf("\nsizeof (bytes; every object is fixed-size, nothing on the heap):\n");
  auto row = [](const char* what, std::size_t n) { std::printf("  %-52s %6zu\n", what, n); };
  auto model = [&](auto tag, const char* name) {
    using M = decltype(tag);
    std::string s = std::string(name);
    row((s + " model").c_str(), sizeof(M));
    row((s + "   state_type").c_str(), sizeof(typename M::state_type));
    row((s + "   rk4 stepper").c_str(), sizeof(steppers::rk4<M>));
    row((s + "   controlled dopri5").c_str(), sizeof(steppers::controlled_dopri5<M>));
    row((s + "   dense-output dopri5").c_str(), sizeof(steppers::dense_dopri5<M>));
    row((s + "   RealtimeLoop<rk4> (incl. 8.5 KB histogram)").c_str(), sizeof(RealtimeLoop<M>));
  };
  model(Surge<>(vehicle()), "Surge");
  model(Heave<>(vehicle()), "Heave");
  model(SurgeYaw<>(vehicle()), "SurgeYaw");
  model(Planar<>(vehicle()), "Planar");
  model(Vertical<>(vehicle()), "Vertical");
  model(SixDof<>(vehicle()), "SixDofEuler");
  model(SixDofQ(vehicle()), "SixDofQuaternion");
  row("Vehicle<double, 4>", sizeof(Vehicle<double, 4>));
  row("TickStatistics<>", sizeof(TickStatistics<>));
}

void print_circle() {
  const SurgeYaw<> m(vehicle());
  std::printf(
      "\ncircle manoeuvre, 60 s, F_L = 10 N, F_R = -5 N, controlled dopri5, final state:\n");
  for (auto [rtol, atol] : {std::pair{1e-3, 1e-6}, std::pair{1e-10, 1e-12}}) {
    const CircleResult r = circle(m, rtol, atol);
    std::printf(
        "  rtol %.0e atol %.0e: x %.12f y %.12f psi %.12f u %.12f r %.12f (%zu steps, "
        "%zu rejected)\n",
        rtol, atol, r.state(0), r.state(1), r.state(2), r.state(3), r.state(4), r.steps,
        r.rejected);
  }
}

// Console output as usual, plus the median (or single) CPU time per iteration of every run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const std::string name = r.run_name.str();
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name == "median") median_[name] = r.GetAdjustedCPUTime();
      } else {
        single_[name] = r.GetAdjustedCPUTime();
        auto it = r.counters.find("p99_ns");
        if (it != r.counters.end()) p99_[name] = it->second.value;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Time per iteration [ns]; < 0 if the benchmark did not run.
  double time(const std::string& name) const {
    if (auto it = median_.find(name); it != median_.end()) return it->second;
    if (auto it = single_.find(name); it != single_.end()) return it->second;
    return -1.0;
  }
  double p99(const std::string& name) const {
    auto it = p99_.find(name);
    return it == p99_.end() ? -1.0 : it->second;
  }

 private:
  std::map<std::string, double> median_, single_, p99_;
};

void print_ratios(const RatioReporter& rep) {
  std::printf(
      "\nlibrary / hand-written baseline (CPU time per call, same run; target for rk4 <= "
      "1.05):\n");
  for (const char* model :
       {"Surge", "Heave", "SurgeYaw", "Planar", "Vertical", "SixDofEuler", "SixDofQuaternion"}) {
    for (const char* what : {"derivative", "rk4", "dopri5_controlled"}) {
      const double lib = rep.time(std::string(what) + "/" + model);
      const double base = rep.time(std::string(what) + "_baseline/" + model);
      if (lib < 0 || base < 0) continue;
      std::printf(
          "  %-17s %-16s library %8.1f ns  baseline %8.1f ns  ratio %.3f%s\n", what, model, lib,
          base, lib / base,
          std::string(what) == "rk4"
              ? (lib / base <= 1.05 ? "  (met)" : "  (MISSED)")
              : (std::string(what) == "dopri5_controlled"
                     ? (lib / base <= 1.10 ? "  (met, target 1.10)" : "  (MISSED, target 1.10)")
                     : ""));
    }
  }
  for (const char* model : {"SurgeYaw", "SixDofEuler", "SixDofQuaternion"}) {
    const double p = rep.p99(std::string("realtime_loop/") + model);
    if (p >= 0)
      std::printf("  real-time loop %-16s tick p99 %7.1f ns (target < 1000 ns: %s)\n", model, p,
                  p < 1000.0 ? "met" : "MISSED");
  }
}

}  // namespace
}  // namespace lumbricus_bench

int main(int argc, char** argv) {
  using namespace lumbricus_bench;
#ifdef LUMBRICUS_BENCHMARK_NATIVE
  std::printf("built with -march=native (LUMBRICUS_BENCHMARK_NATIVE=ON)\n");
#endif
  check_baseline<Surge<>, lumbricus_baseline::Surge>("Surge", "lumbricus_benchmarks");
  check_baseline<Heave<>, lumbricus_baseline::Heave>("Heave", "lumbricus_benchmarks");
  check_baseline<SurgeYaw<>, lumbricus_baseline::SurgeYaw>("SurgeYaw", "lumbricus_benchmarks");
  check_baseline<Planar<>, lumbricus_baseline::Planar>("Planar", "lumbricus_benchmarks");
  check_baseline<Vertical<>, lumbricus_baseline::Vertical>("Vertical", "lumbricus_benchmarks");
  check_baseline<SixDof<>, lumbricus_baseline::SixDofEuler>("SixDofEuler", "lumbricus_benchmarks");
  check_baseline<SixDofQ, lumbricus_baseline::SixDofQuaternion>("SixDofQuat",
                                                                "lumbricus_benchmarks");
  print_sizes();
  print_circle();
  std::printf("\n");
  std::fflush(stdout);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_ratios(reporter);
  benchmark::Shutdown();
  return 0;
}
