// Fig. 10 of the paper: the robot crawls out of the 1.8 m pipe with gait (k, nA, nR) = (1, 1, 1)
// (fitted stroke efficiency, 7.13 mm/s), expands its left/right propellers when the propeller
// module passes the pipe mouth, then swims forward with F_L = F_R = 0.3 N (the forward test of
// Fig. 12c). The paper gives the sequence, not numbers: crawl in the pipe at moments A, B, C,
// propellers expanded at D, swimming forward until E. Prints the located event times and the
// table of the five moments; the scenario's assumptions are listed in
// include/lumbricus/presets/fang2021/transition.hpp (the summary: support/paper_transition.hpp).
//
//   fig10_transition [--swim SECONDS] [--csv FILE] [--png FILE]     (--swim in [0, 3600])
//
// --csv writes t,mode,x,y,z,psi,u,speed,deployment,module_x (io/csv.hpp); --png draws
// the PNG with gnuplot (examples/scripts/plot_fig10.sh); a PNG that cannot be drawn fails the
// run (exit 1).
#include <lumbricus/lumbricus.hpp>
#include <lumbricus/multimode.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "support/cli.hpp"
#include "support/paper_transition.hpp"
#include "support/plot.hpp"

namespace {
constexpr const char* usage =
    R"(usage: fig10_transition [--swim SECONDS] [--csv FILE] [--png FILE]

Fig. 10 of the paper: crawl out of the pipe, expand the propellers, swim forward.
  --swim SECONDS  time swum after the expansion, in [0, 3600] (default 10; the trajectory is
                  held in memory, 100 samples a second)
  --csv FILE      write t,mode,x,y,z,psi,u,speed,deployment,module_x to FILE
  --png FILE      plot with gnuplot (examples/scripts/plot_fig10.sh)
Exit codes: 0 success, 2 bad arguments, 1 a file could not be written or drawn.
)";

int run(int argc, char** argv) {
  namespace fig10 = lumbricus::fang2021_transition;
  const cli::Args args(argc, argv, {"--swim", "--csv", "--png"}, {});
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  const plot::FigureOutput out(args, /*multi=*/false, "fig10.csv");
  const std::string& csv_path = out.csv();
  double swim = fig10::swim_duration;
  if (args.has("--swim")) swim = cli::parse_in("--swim", args.get("--swim"), 0.0, 3600.0);

  using Model = lumbricus::SurgeYaw<double>;
  const lumbricus::Transition<Model> mission = fig10::transition<Model>(swim);
  const auto tr = mission.run(fig10::forward_forces());
  const paper::Fig10Summary summary = paper::fig10_summary<Model>(swim);

  std::printf("Fig. 10: crawl out of the %.1f m pipe, expand, swim (SurgeYaw, rk4, h = %.2f s)\n",
              fig10::pipe_length, fig10::sample_interval);
  std::printf(
      "crawl: gait (1, 1, 1), eta = %.4f -> %.3f mm/s (paper: %.2f mm/s); robot %.2f m, "
      "head at x = %.2f m, mouth at x = %.2f m\n",
      lumbricus::fang2021_gait::stroke_efficiency, 1000 * summary.crawl_speed,
      1000 * lumbricus::fang2021_gait::measured_speed, fig10::body_length, fig10::head_start,
      fig10::pipe_mouth);
  std::printf("propeller module %.2f m behind the head: %.3f m to the mouth\n", fig10::station,
              mission.setup().exit_distance());
  std::printf(
      "events: exit (module at the mouth) t = %.9f s, expanded t = %.9f s "
      "(T_e = %.1f s), end t = %.3f s\n",
      summary.exit_time, summary.expanded_time, fig10::expansion_time, summary.end_time);
  std::printf(
      "swim: F_L = F_R = %.1f N from u = %.4f m/s (the crawl's) -> u = %.4f m/s after "
      "%.1f s, %.3f m swum (steady: paper ODE45 %.3f m/s)\n\n",
      fig10::forward_thrust, summary.switch_speed, summary.speed_after, summary.swim_seconds,
      summary.distance_swum, summary.steady_speed);

  struct Moment {
    const char* name;
    const char* paper;
    const lumbricus::TransitionSample<double>* sample;
  };
  const Moment moments[] = {
      {"A", "crawling in the pipe", &tr.samples.front()},
      {"B", "crawling in the pipe", &tr.at_or_after(0.5 * tr.exit_time)},
      {"C", "module at the mouth", &tr.at_exit()},
      {"D", "propellers expanded", &tr.at_expanded()},
      {"E", "swimming forward", &tr.samples.back()},
  };
  std::printf(
      "moment  paper                          t [s]      mode       x [m]   module_x [m]"
      "  u [m/s]   deployment\n");
  for (const Moment& m : moments)
    std::printf("%-7s %-30s %10.4f  %-10s %7.4f  %7.4f       %8.5f  %5.3f\n", m.name, m.paper,
                m.sample->t, std::string(lumbricus::to_string(m.sample->mode)).c_str(),
                m.sample->position(0), m.sample->module_x, m.sample->u, m.sample->deployment);

  if (!csv_path.empty()) {
    try {
      lumbricus::write_csv(csv_path, tr);
    } catch (const lumbricus::invalid_parameter& e) {
      throw cli::Failure{std::string(out.csv_requested() ? "--csv" : "--png") + ": " + e.what()};
    }
    if (out.csv_requested()) std::cout << "csv: " << csv_path << '\n';
  }
  out.draw("plot_fig10.sh");
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("fig10_transition", [&] { return run(argc, argv); });
}
