// closed_loop_missions: the six-DOF robot (quaternion attitude) under its autopilots.
//  1. heading and depth hold for 600 s in a 0.1 m/s cross current with sensor noise and bias,
//     through lagged, saturated actuators (first-order thrust lag, T = 0.1 s, |F| <= 10 N);
//  2. a 20 m square waypoint mission at 1-2 m depth by integral LOS in the same current, through
//     the same actuators, with a PNG of the path (closed_loop_square.png in the working
//     directory or --png FILE).
// Prints the hold's error statistics and the mission's waypoint times.
#include <cmath>
#include <iostream>
#include <numbers>

#include "support/cli.hpp"
#include "support/closed_loop.hpp"

int main(int argc, char** argv) {
  std::string png = "closed_loop_square.png";
  try {
    cli::Args args(argc, argv, {"--png"}, {"--help"});
    if (args.help()) {
      std::cout << "usage: closed_loop_missions [--png FILE]\n";
      return 0;
    }
    if (args.has("--png")) png = args.get("--png");
    if (png.empty()) throw cli::UsageError{"--png", "needs a file name"};
  } catch (const cli::UsageError& e) {
    return cli::report("closed_loop_missions", e);
  }
  const double deg = std::numbers::pi / 180.0;
  try {
    // Both runs: the quaternion six-DOF robot at 0.3 m/s for 600 s in the 0.1 m/s cross
    // current, with sensor noise (seed 2026) and the lagged, saturated thrust.
    closed_loop::Options common;
    common.model = "six-dof-quat";
    common.duration = 600.0;
    common.speed = 0.3;
    common.current = {0.0, 0.1, 0.0};
    common.seed = 2026;
    common.actuators = "lag";
    common.time_constant = 0.1;
    common.max_thrust = 10.0;

    closed_loop::Options hold = common;
    hold.heading = 45.0 * deg;
    hold.depth = 1.5;
    const auto r = closed_loop::run(hold);
    double se_psi = 0, se_z = 0, max_psi = 0, max_z = 0, max_f = 0;
    std::size_t n = 0;
    for (const auto& row : r.rows) {
      max_f = std::max(max_f, row.force.cwiseAbs().maxCoeff());
      if (row.t < 300.0) continue;  // statistics over the second half
      const double ep = lumbricus::control::ssa(*hold.heading - row.eta(5)),
                   ez = *hold.depth - row.eta(2);
      se_psi += ep * ep;
      se_z += ez * ez;
      max_psi = std::max(max_psi, std::abs(ep));
      max_z = std::max(max_z, std::abs(ez));
      ++n;
    }
    std::cout << "heading and depth hold, 600 s, 0.1 m/s cross current, sensor noise, lagged "
                 "thrust (T = 0.1 s, |F| <= 10 N):\n"
              << "  heading 45 deg: RMS error " << std::sqrt(se_psi / double(n)) / deg
              << " deg, max " << max_psi / deg << " deg (t > 300 s)\n"
              << "  depth 1.5 m: RMS error " << std::sqrt(se_z / double(n)) << " m, max " << max_z
              << " m (t > 300 s)\n"
              << "  largest delivered thrust " << max_f << " N (limit 10 N)\n";

    closed_loop::Options sq = common;
    sq.guidance.law = lumbricus::control::GuidanceLaw::ilos;
    sq.guidance.lookahead = 5.0;
    sq.waypoints = {{20, 0, 1}, {20, 20, 2}, {0, 20, 2}, {0, 0, 1}};
    const auto m = closed_loop::run(sq);
    std::cout << "square mission (20 m, ILOS, same current, noise and actuators):\n";
    for (std::size_t i = 0; i < sq.waypoints.size(); ++i)
      std::cout << "  waypoint " << i + 1 << ": reached at " << m.reached[i]
                << " s, max cross-track error " << m.max_cross_track[i] << " m\n";
    if (!closed_loop::write_path_png(png, m, sq.waypoints)) {
      std::cerr << "closed_loop_missions: --png: cannot write '" << png << "'\n";
      return 1;
    }
    std::cout << "png: " << png << '\n';
    if (!m.finished) {
      std::cerr << "closed_loop_missions: the square mission did not finish in 600 s\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "closed_loop_missions: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
