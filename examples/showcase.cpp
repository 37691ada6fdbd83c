// showcase: every result of the paper that lumbricus reproduces, in one table
// (quantity, paper value, lumbricus value, relative difference).
//
//   showcase [--csv PREFIX]     (also writes the runs' CSVs with that prefix)
//
// Swimming (Fig. 12) with the fang2021 preset, crawling (Fig. 14, Fig. 6) with the
// fang2021 gait constants, the crawl -> expand -> swim transition (Fig. 10).
#include <iostream>

#include <lumbricus/gait.hpp>
#include <lumbricus/multimode.hpp>

#include "support/cli.hpp"
#include "support/paper_swimming.hpp"

namespace {
std::vector<table::Row> crawling_rows() {
  namespace g = lumbricus::fang2021_gait;
  std::vector<table::Row> rows;
  const auto speeds = g::table1_speeds<double>();
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const auto& gait = g::table1_gaits[i];
    rows.push_back({"Fig. 14 speed, gait " + std::to_string(i + 1) + " (k,nA,nR)=(" +
                        std::to_string(gait.modules()) + "," + std::to_string(gait.anchoring()) +
                        "," + std::to_string(gait.relaxing()) + "), Eq. 11",
                    100 * g::table1_paper_speeds[i], 100 * speeds[i], "cm/s", "ideal, no slip"});
  }
  const double x60 = g::displacement_in_10_periods<double>();
  rows.push_back({"Fig. 6 displacement in 10 periods (60 s), (1,1,1)", g::measured_displacement,
                  x60, "m", "stroke efficiency fitted: " + std::to_string(g::stroke_efficiency)});
  rows.push_back({"Fig. 6 measured crawling speed, (1,1,1)", 1000 * g::measured_speed,
                  1000 * x60 / g::measured_duration, "mm/s", "= 38.6 % of Eq. 11's 18.49 mm/s"});
  return rows;
}

std::vector<table::Row> transition_rows() {
  namespace g = lumbricus::fang2021_gait;
  const auto f = lumbricus::fang2021_transition::fig10_summary<>(30.0);
  return {
      {"Fig. 10 crawl speed before the exit, (1,1,1)", 1000 * g::measured_speed,
       1000 * f.crawl_speed, "mm/s", "pipe 1.8 m; module at the mouth at t = " +
                                         std::to_string(f.exit_time) + " s"},
      {"Fig. 10 swimming speed 30 s after the expansion", lumbricus::presets::Fang2021Data::forward_speed,
       f.speed_after, "m/s", "F_L = F_R = 0.3 N; expanded at t = " +
                                 std::to_string(f.expanded_time) + " s; paper: steady 0.374"},
  };
}
}  // namespace

int main(int argc, char** argv) {
  std::string prefix;
  try {
    cli::Args args(argc, argv, {"--csv"}, {"--help"});
    if (args.has("--help")) {
      std::cout << "usage: showcase [--csv PREFIX]\n";
      return 0;
    }
    if (args.has("--csv")) prefix = args.get("--csv");
  } catch (const cli::UsageError& e) {
    return cli::report("showcase", e);
  }
  std::cout << "lumbricus showcase: the paper's results (Fang, He & Xu) recomputed\n\n";
  auto rows = paper::fig12_rows(prefix);
  const auto crawl = crawling_rows();
  rows.insert(rows.end(), crawl.begin(), crawl.end());
  const auto trans = transition_rows();
  rows.insert(rows.end(), trans.begin(), trans.end());
  table::print(rows);
  std::cout
      << "\nNotes: the preset's damping was identified from the paper's ODE45 steady states, so\n"
         "the SurgeYaw / Surge / Heave rows agree by construction (the circle to 0.06 %: its\n"
         "surge speed comes from the forward run's X_uu). The coupled Planar/SixDof circle\n"
         "differs because sway and the Munk moment are kept. Fig. 14 is Eq. 11 exactly; Fig. 6\n"
         "uses one fitted stroke efficiency.\n";
  return 0;
}
