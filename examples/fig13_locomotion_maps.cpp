// The paper's Fig. 13 locomotion maps from the library's steady states.
//
//   fig13_locomotion_maps [--csv PREFIX] [--png PREFIX] [--threads N] [--n POINTS] [--range F_MAX]
//                         [--planar]          (--out DIR: the old spelling of --csv DIR/)
//
// (a) steady speed against coupled force, horizontal (Surge, Eq. 6) vs vertical (Heave, Eq. 10);
// (b) tangential speed and (c) log10 turning diameter over F_L x F_R with the circle model
//     (SurgeYaw, Eq. 4), or the coupled Planar model with --planar.
// With --csv writes PREFIXfig13a.csv and PREFIXfig13bc.csv (columns documented in
// lumbricus/analysis/locomotion_maps.hpp); with --png PREFIX the PNG maps via
// examples/scripts/plot_fig13.sh (gnuplot).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <lumbricus/analysis.hpp>
#include <lumbricus/lumbricus.hpp>

#include "support/cli.hpp"
#include "support/plot.hpp"

using namespace lumbricus;
using namespace lumbricus::analysis;

namespace {

constexpr const char* usage =
    R"(usage: fig13_locomotion_maps [--csv PREFIX] [--png PREFIX] [--threads N] [--n POINTS]
                             [--range F_MAX] [--planar]

The paper's Fig. 13 maps from the library's steady states.
  --csv PREFIX  write PREFIXfig13a.csv and PREFIXfig13bc.csv (a directory stands for DIR/;
                --out DIR, the old spelling, is the same as --csv DIR/)
  --png PREFIX  draw PREFIXfig13a.png, PREFIXfig13b.png and PREFIXfig13c.png with gnuplot
                (examples/scripts/plot_fig13.sh)
  --threads N   worker threads, 0 = all cores (default 0, at most 1024)
  --n POINTS    grid points per force axis, 2 .. 401 (default 41)
  --range F_MAX forces in [-F_MAX, F_MAX] N, 0 < F_MAX <= 1000 (default 10)
  --planar      the coupled Planar model instead of the paper's SurgeYaw
Exit codes: 0 success, 2 bad arguments, 1 a file could not be written or a thread not started.
)";

template <class Model>
void summarise(const TurningMap& map, double seconds, unsigned threads, const char* model_name) {
  std::size_t counts[5] = {};
  double vmax = 0, ldmin = 1e300, ldmax = -1e300, vmax_on_anti = 0;
  std::size_t stable = 0, failed = 0;
  for (const auto& c : map.cells) {
    if (c.status != TrimStatus::converged) ++failed;
    counts[static_cast<int>(c.turning.category)]++;
    vmax = std::max(vmax, c.turning.speed);
    if (c.F_L == -c.F_R) vmax_on_anti = std::max(vmax_on_anti, c.turning.speed);
    if (c.turning.category == TurnCategory::circle) {
      ldmin = std::min(ldmin, c.turning.log10_diameter);
      ldmax = std::max(ldmax, c.turning.log10_diameter);
    }
    if (c.stability == Stability::stable) ++stable;
  }
  std::printf("\nFig. 13(b)/(c): %zu x %zu grid, F in [%g, %g] N, model %s, %u threads, %.3f s\n",
              map.F_L.size(), map.F_R.size(), map.F_L.front(), map.F_L.back(), model_name, threads,
              seconds);
  std::printf(
      "  cells: %zu circle, %zu straight (LD = +inf), %zu spin (LD = -inf), %zu rest, "
      "%zu without a steady state; %zu linearly stable\n",
      counts[4], counts[2], counts[3], counts[1], failed, stable);
  std::printf("  (b) tangential speed: max %.4f m/s; max on F_L = -F_R: %.3g m/s\n", vmax,
              vmax_on_anti);
  std::printf(
      "      paper: \"if the left propeller force equal negative right propeller force the "
      "velocity always equal 0, the robot rotates about the original point\"\n");
  if (counts[4] > 0)
    std::printf(
        "  (c) LD = log10(D / m) over the circles: [%.3f, %.3f]  (D from %.4g m to %.4g m)\n",
        ldmin, ldmax, std::pow(10.0, ldmin), std::pow(10.0, ldmax));
  std::printf(
      "      paper: \"F_L = -F_R: the diameter always equals 0 ... LD equals infinitesimal; "
      "F_L nearly equal F_R: the diameter tends to infinity and LD equals infinite\"\n");
  std::printf(
      "      paper: \"the top left corner means left-circle, the bottom right corner "
      "right-circle\"\n");
  const auto& tl = map.at(0, map.F_R.size() - 1);
  const auto& br = map.at(map.F_L.size() - 1, 0);
  std::printf("      library: F_L = %g, F_R = %g turns %s; F_L = %g, F_R = %g turns %s\n", tl.F_L,
              tl.F_R, std::string(to_string(tl.turning.direction)).c_str(), br.F_L, br.F_R,
              std::string(to_string(br.turning.direction)).c_str());
  std::printf("  sample cells (F_L, F_R) -> speed [m/s], diameter [m], LD, category:\n");
  for (std::size_t iL = 0; iL < map.F_L.size();
       iL += std::max<std::size_t>(1, map.F_L.size() / 4)) {
    for (std::size_t iR = 0; iR < map.F_R.size();
         iR += std::max<std::size_t>(1, map.F_R.size() / 4)) {
      const auto& c = map.at(iL, iR);
      std::printf("    (%6.2f, %6.2f) -> %8.4f  %10.4g  %8.4g  %s %s\n", c.F_L, c.F_R,
                  c.turning.speed, c.turning.diameter, c.turning.log10_diameter,
                  std::string(to_string(c.turning.category)).c_str(),
                  std::string(to_string(c.turning.direction)).c_str());
    }
  }
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv", "--png", "--out", "--threads", "--n", "--range"},
                       {"--planar"});
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  if (args.has("--csv") && args.has("--out"))
    throw cli::UsageError{"--out", "is the old spelling of --csv: give one of them"};
  const plot::FigureOutput out(
      args.has("--out") ? args.get("--out") + "/" : args.get_or("--csv", ""),
      args.get_or("--png", ""), /*multi=*/true);
  const std::string& prefix = out.csv();
  const bool planar = args.has("--planar");
  const auto threads = static_cast<unsigned>(
      args.has("--threads") ? cli::parse_count("--threads", args.get("--threads"), 0, 1024) : 0);
  const auto n = static_cast<std::size_t>(
      args.has("--n") ? cli::parse_count("--n", args.get("--n"), 2, 401) : 41);
  const double range =
      args.has("--range") ? cli::parse_in("--range", args.get("--range"), 0, 1000) : 10.0;
  if (!(range > 0))
    throw cli::UsageError{"--range", "must be positive (got '" + args.get("--range") + "')"};
  const auto robot = presets::fang2021();
  SweepOptions opts;
  opts.threads = threads;
  const unsigned used = sweep_threads(threads, n * n);

  // (a)
  const auto pts =
      coupled_force_speeds(Surge<>(robot), Heave<>(robot),
                           linspace(0.0, 2 * range, 2 * static_cast<std::size_t>(range) + 1), opts);
  std::printf("Fig. 13(a): steady straight-line speed vs coupled force (fang2021 preset)\n");
  std::printf("  %10s  %16s  %16s  %8s\n", "F [N]", "horizontal [m/s]", "vertical [m/s]", "ratio");
  for (const auto& p : pts)
    std::printf("  %10.2f  %16.4f  %16.4f  %8.4f\n", p.coupled_force, p.horizontal_speed,
                p.vertical_speed,
                p.vertical_speed > 0 ? p.horizontal_speed / p.vertical_speed : 0.0);
  std::printf(
      "  paper: \"with the same coupled force the robot horizontal line direction is always "
      "fast that the vertical line direction\"\n");
  std::printf(
      "  library: ratio sqrt(Z_w|w| / X_uu) = %.4f at every force (pure quadratic damping); "
      "0.6 N -> %.4f m/s (paper 0.374), 2 N -> %.4f m/s sinking (paper 0.234)\n",
      std::sqrt(robot.damping().Z_w_absw / robot.damping().X_uu),
      surge_steady_speed(robot.damping(), 0.6).value(),
      heave_steady_speed(robot.damping(), 2.0).value());
  if (!prefix.empty()) lumbricus::write_csv(prefix + "fig13a.csv", pts);

  // (b), (c)
  const auto grid = linspace(-range, range, n);
  const auto t0 = std::chrono::steady_clock::now();
  TurningMap map = planar ? turning_map(Planar<>(robot), grid, grid, opts)
                          : turning_map(SurgeYaw<>(robot), grid, grid, opts);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summarise<SurgeYaw<>>(map, secs, used,
                        planar ? "Planar (Eq. 2-3)" : "SurgeYaw (Eq. 4, the paper's)");
  const auto circle = trim(SurgeYaw<>(robot), Vector4<double>(10, -5, 0, 0));
  std::printf(
      "  the paper's circle F_L = 10, F_R = -5 (Eq. 4): D = %.4f m (paper ODE45 1.733, CFD 1.756), "
      "V = %.4f m/s (paper ODE45 1.079, CFD 0.855)\n",
      circle.turning.diameter, circle.turning.speed);
  if (!prefix.empty()) {
    lumbricus::write_csv(prefix + "fig13bc.csv", map);
    if (out.csv_requested())
      std::printf("\nwrote %sfig13a.csv and %sfig13bc.csv\n", prefix.c_str(), prefix.c_str());
  }
  std::fflush(stdout);
  out.draw("plot_fig13.sh");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("fig13_locomotion_maps", [&] { return run(argc, argv); });
}
