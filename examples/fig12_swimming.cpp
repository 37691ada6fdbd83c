// Fig. 12 of the paper recomputed: the circle manoeuvre (a, b) with the paper's SurgeYaw model
// and with the coupled Planar and SixDof models, the forward run (c) and the sinking run (d).
//
//   fig12_swimming [--csv PREFIX] [--png PREFIX]     (PNGs with gnuplot)
//
// Why the circles differ: the paper's Eq. 4 suppresses sway. The coupled models let the body
// side-slip; the slender body's Munk moment (lambda11 - lambda22) u v then turns it further
// into the turn, the sway drag Y_v|v| v|v| slows it, and the circle comes out about 3x tighter
// and 2.5x slower with the same propeller forces. That is the physics Eq. 4 leaves out.
#include <iostream>
#include <string>

#include "support/cli.hpp"
#include "support/paper_swimming.hpp"
#include "support/plot.hpp"

namespace {
constexpr const char* usage =
    R"(usage: fig12_swimming [--csv PREFIX] [--png PREFIX]

Fig. 12 a-d of the paper recomputed (circle, forward, sinking) and tabulated.
  --csv PREFIX  write PREFIXfig12ab_surge_yaw.csv, PREFIXfig12ab_planar.csv,
                PREFIXfig12ab_six_dof.csv, PREFIXfig12c_forward.csv, PREFIXfig12d_sinking.csv
                (a directory needs its trailing slash: out/)
  --png PREFIX  draw PREFIXfig12ab_trajectory.png, PREFIXfig12b_speed.png and
                PREFIXfig12cd_speed.png with gnuplot (examples/scripts/plot_fig12.sh)
Exit codes: 0 success, 2 bad arguments, 1 a file could not be written or drawn.
)";

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv", "--png"}, {});
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  const plot::FigureOutput out(args, /*multi=*/true);
  std::cout << "Fig. 12: swimming of the fang2021 robot (lumbricus::presets::fang2021)\n\n";
  table::print(paper::fig12_rows(out.csv()));
  std::cout
      << "\nThe SurgeYaw rows reproduce the paper's ODE45 numbers (the damping was identified\n"
         "from them). Planar/SixDof keep sway: the Munk moment and the sway drag give a\n"
         "tighter, slower circle with the same forces (physics, not a bug).\n";
  out.draw("plot_fig12.sh");
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("fig12_swimming", [&] { return run(argc, argv); });
}
