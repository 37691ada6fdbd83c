// showcase: every result of the paper that lumbricus reproduces, in one table
// (quantity, paper value, lumbricus value, relative difference).
//
//   showcase [--csv PREFIX]     (also writes the runs' CSVs with that prefix)
//
// Swimming (Fig. 12) with the fang2021 preset, crawling (Fig. 14, Fig. 6) with the
// fang2021 gait constants, the crawl -> expand -> swim transition (Fig. 10).
#include <iostream>

#include <lumbricus/analysis.hpp>
#include <lumbricus/gait.hpp>
#include <lumbricus/multimode.hpp>
#include <lumbricus/presets.hpp>

#include "support/cli.hpp"
#include "support/paper_swimming.hpp"
#include "support/paper_transition.hpp"

namespace {
std::vector<table::Row> crawling_rows() {
  namespace g = lumbricus::fang2021_gait;
  std::vector<table::Row> rows;
  const auto speeds = g::table1_speeds<double>();
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const auto& gait = g::table1_gaits[i];
    rows.push_back({"Fig. 14 speed, gait " + std::to_string(i + 1) + " (k,nA,nR)=(" +
                        std::to_string(gait.modules()) + "," +
                        std::to_string(gait.anchoring_segments()) + "," +
                        std::to_string(gait.relaxing_segments()) + "), Eq. 11",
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
  const auto f = paper::fig10_summary<>(30.0);
  return {
      {"Fig. 10 crawl speed before the exit, (1,1,1)", 1000 * g::measured_speed,
       1000 * f.crawl_speed, "mm/s",
       "pipe 1.8 m; module at the mouth at t = " + std::to_string(f.exit_time) + " s"},
      {"Fig. 10 swimming speed 30 s after the expansion",
       lumbricus::presets::Fang2021Data::forward_speed, f.speed_after, "m/s",
       "F_L = F_R = 0.3 N; expanded at t = " + std::to_string(f.expanded_time) +
           " s; paper: steady 0.374"},
  };
}
std::vector<table::Row> identification_rows() {
  using namespace lumbricus;
  using namespace lumbricus::analysis;
  using D = presets::Fang2021Data;
  const SixDof<> prior(presets::fang2021());
  const std::vector<SteadyTrial> trials{
      forward_trial(D::forward_force, D::forward_speed),
      sinking_trial(D::sinking_force, D::sinking_speed),
      circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter, false)};
  const auto r = identify_damping(prior, trials, {"X_uu", "Z_w|w|", "N_r|r|"});
  const auto pre = presets::fang2021_damping();
  return {
      {"X_uu identified from Fig. 12c (least squares)", pre.X_uu, r.value("X_uu"), "N s^2/m^2",
       "paper value: 0.6 / 0.374^2"},
      {"Z_w|w| identified from Fig. 12d", pre.Z_w_absw, r.value("Z_w|w|"), "N s^2/m^2",
       "paper value: 2 / 0.234^2"},
      {"N_r|r| identified from Fig. 12a/b", pre.N_r_absr, r.value("N_r|r|"), "N m s^2",
       "from 1.079 m/s on 1.733 m"},
  };
}

// Fig. 13 has no printed numbers, only statements: check each one over a grid.
void fig13_statements() {
  using namespace lumbricus;
  using namespace lumbricus::analysis;
  const auto robot = presets::fang2021();
  const Surge<> surge(robot);
  const Heave<> heave(robot);
  const auto forces = linspace(0.2, 20.0, 25);
  const auto a = coupled_force_speeds(surge, heave, forces);
  bool faster = true;
  double ratio = 0;
  for (const auto& p : a) {
    faster = faster && p.horizontal_speed > p.vertical_speed;
    ratio = p.horizontal_speed / p.vertical_speed;
  }
  const SurgeYaw<> sy(robot);
  const auto grid = linspace(-10, 10, 21);
  const auto map = turning_map(sy, grid, grid);
  bool zero_on_antidiagonal = true, infinite_on_diagonal = true;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const auto& anti = map.at(i, grid.size() - 1 - i);
    zero_on_antidiagonal = zero_on_antidiagonal && anti.turning.speed == 0.0;
    const auto& diag = map.at(i, i);
    if (grid[i] != 0.0)
      infinite_on_diagonal = infinite_on_diagonal && std::isinf(diag.turning.diameter);
  }
  std::printf("\nFig. 13 (the paper states these; lumbricus checks them on a grid):\n");
  std::printf(
      "  (a) horizontal faster than vertical at every coupled force 0.2..20 N: %s "
      "(ratio %.3f = sqrt(Z_w|w| / X_uu))\n",
      faster ? "yes" : "NO", ratio);
  std::printf("  (b) tangential speed 0 wherever F_L = -F_R (spinning on the spot): %s\n",
              zero_on_antidiagonal ? "yes" : "NO");
  std::printf("  (c) diameter infinite wherever F_L = F_R != 0 (straight line): %s\n",
              infinite_on_diagonal ? "yes" : "NO");
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv"}, {});
  if (args.help()) {
    std::cout << "usage: showcase [--csv PREFIX]\n"
                 "Exit codes: 0 success, 2 bad arguments, 1 a file could not be written.\n";
    return 0;
  }
  const std::string prefix = args.get_or("--csv", "");
  std::cout << "lumbricus showcase: the paper's results (Fang, He & Xu) recomputed\n\n";
  auto rows = paper::fig12_rows(prefix);
  const auto crawl = crawling_rows();
  rows.insert(rows.end(), crawl.begin(), crawl.end());
  const auto trans = transition_rows();
  rows.insert(rows.end(), trans.begin(), trans.end());
  const auto ident = identification_rows();
  rows.insert(rows.end(), ident.begin(), ident.end());
  table::print(rows);
  fig13_statements();
  std::cout
      << "\nNotes: the preset's damping was identified from the paper's ODE45 steady states, so\n"
         "the SurgeYaw / Surge / Heave rows agree by construction (the circle to 0.06 %: its\n"
         "surge speed comes from the forward run's X_uu). The coupled Planar/SixDof circle\n"
         "differs because sway and the Munk moment are kept. Fig. 14 is Eq. 11 exactly; Fig. 6\n"
         "uses one fitted stroke efficiency.\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("showcase", [&] { return run(argc, argv); });
}
