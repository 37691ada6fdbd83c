// The paper's Fig. 13 locomotion maps from the library's steady states.
//
//   fig13_locomotion_maps [--out DIR] [--png] [--threads N] [--n POINTS] [--range F_MAX]
//                         [--planar]
//
// (a) steady speed against coupled force, horizontal (Surge, Eq. 6) vs vertical (Heave, Eq. 10);
// (b) tangential speed and (c) log10 turning diameter over F_L x F_R with the circle model
//     (SurgeYaw, Eq. 4), or the coupled Planar model with --planar.
// Writes DIR/fig13a.csv and DIR/fig13bc.csv (columns documented in
// lumbricus/analysis/locomotion_maps.hpp) and, with --png, the PNG heat maps via
// examples/scripts/plot_fig13.sh (gnuplot).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <lumbricus/analysis.hpp>
#include <lumbricus/lumbricus.hpp>

using namespace lumbricus;
using namespace lumbricus::analysis;

namespace {

int usage(const char* why) {
  std::cerr << "fig13_locomotion_maps: " << why << "\n"
            << "usage: fig13_locomotion_maps [--out DIR] [--png] [--threads N] [--n POINTS] "
               "[--range F_MAX] [--planar]\n";
  return 2;
}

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
              tl.F_R, to_string(tl.turning.direction), br.F_L, br.F_R,
              to_string(br.turning.direction));
  std::printf("  sample cells (F_L, F_R) -> speed [m/s], diameter [m], LD, category:\n");
  for (std::size_t iL = 0; iL < map.F_L.size();
       iL += std::max<std::size_t>(1, map.F_L.size() / 4)) {
    for (std::size_t iR = 0; iR < map.F_R.size();
         iR += std::max<std::size_t>(1, map.F_R.size() / 4)) {
      const auto& c = map.at(iL, iR);
      std::printf("    (%6.2f, %6.2f) -> %8.4f  %10.4g  %8.4g  %s %s\n", c.F_L, c.F_R,
                  c.turning.speed, c.turning.diameter, c.turning.log10_diameter,
                  to_string(c.turning.category), to_string(c.turning.direction));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = ".";
  bool png = false, planar = false;
  unsigned threads = 0;
  std::size_t n = 41;
  double range = 10.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--out") {
      const char* v = next();
      if (!v) return usage("--out needs a directory");
      out = v;
    } else if (a == "--png") {
      png = true;
    } else if (a == "--planar") {
      planar = true;
    } else if (a == "--threads") {
      const char* v = next();
      if (!v) return usage("--threads needs a number");
      threads = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    } else if (a == "--n") {
      const char* v = next();
      if (!v || std::strtoul(v, nullptr, 10) < 2) return usage("--n needs a number >= 2");
      n = std::strtoul(v, nullptr, 10);
    } else if (a == "--range") {
      const char* v = next();
      if (!v || !(std::strtod(v, nullptr) > 0)) return usage("--range needs a positive force [N]");
      range = std::strtod(v, nullptr);
    } else if (a == "--help" || a == "-h") {
      usage("the paper's Fig. 13 maps");
      return 0;
    } else {
      return usage(("unknown argument " + a).c_str());
    }
  }
  std::filesystem::create_directories(out);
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
  write_csv(pts, out + "/fig13a.csv");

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
  map.write_csv(out + "/fig13bc.csv");
  std::printf("\nwrote %s/fig13a.csv and %s/fig13bc.csv\n", out.c_str(), out.c_str());

  if (png) {
    std::fflush(stdout);
    const auto script = std::filesystem::path(__FILE__).parent_path() / "scripts" / "plot_fig13.sh";
    const std::string cmd = "bash \"" + script.string() + "\" \"" + out + "\"";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      std::cerr << "fig13_locomotion_maps: plotting failed (" << cmd << ")\n";
      return 1;
    }
  }
  return 0;
}
