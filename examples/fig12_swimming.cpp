// Fig. 12 of the paper recomputed: the circle manoeuvre (a, b) with the paper's SurgeYaw model
// and with the coupled Planar and SixDof models, the forward run (c) and the sinking run (d).
//
//   fig12_swimming [--csv PREFIX] [--png]     (--png needs --csv; uses gnuplot)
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

int main(int argc, char** argv) {
  std::string prefix;
  bool png = false;
  try {
    cli::Args args(argc, argv, {"--csv"}, {"--png", "--help"});
    if (args.has("--help")) {
      std::cout << "usage: fig12_swimming [--csv PREFIX] [--png]\n";
      return 0;
    }
    if (args.has("--csv")) prefix = args.get("--csv");
    png = args.has("--png");
    if (png && prefix.empty()) throw cli::UsageError{"--png", "needs --csv PREFIX"};
  } catch (const cli::UsageError& e) {
    return cli::report("fig12_swimming", e);
  }
  std::cout << "Fig. 12: swimming of the fang2021 robot (lumbricus::presets::fang2021)\n\n";
  table::print(paper::fig12_rows(prefix));
  std::cout
      << "\nThe SurgeYaw rows reproduce the paper's ODE45 numbers (the damping was identified\n"
         "from them). Planar/SixDof keep sway: the Munk moment and the sway drag give a\n"
         "tighter, slower circle with the same forces (physics, not a bug).\n";
  if (png) {
    const plot::Outcome plotted = plot::run_script("plot_fig12.sh", {prefix});
    if (plotted == plot::Outcome::done)
      std::cout << "PNGs written with prefix " << prefix << '\n';
    else if (plotted == plot::Outcome::failed)
      std::cout << "no PNG written (see the message above); the CSVs are there\n";
  }
  return 0;
}
