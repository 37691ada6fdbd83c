// The paper's circle manoeuvre (F_L = 10 N, F_R = -5 N, SurgeYaw, Eq. 4) with three actuator
// models side by side: ideal (the paper's: thrust = command, instantly), a first-order thrust
// lag (T = 0.1 s), and propellers with motors whose thrust depends on the inflow (the commands
// turned into rotor speeds by the static curve at zero inflow). Prints the circle diameter, the
// steady speed, the transient (time to 90 % of the steady speed) and the delivered thrust.
//
//   actuated_circle [--csv PREFIX] [--png PREFIX]   (PNGs with gnuplot)
//
// CSV: PREFIXactuated_{ideal,lag,propeller}.csv with t,x,...,r,F_L,F_R,F_F,F_B.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <lumbricus/lumbricus.hpp>

#include "support/cli.hpp"
#include "support/plot.hpp"

namespace {
using namespace lumbricus;

struct Row {
  std::string name;
  double diameter = 0, speed = 0, t90 = 0;
  Vector4<double> thrust = Vector4<double>::Zero();
};

template <class Model>
Row run(const std::string& name, const Model& model, const Vector4<double>& command,
        const std::string& prefix) {
  using State = typename Model::state_type;
  const double T = 60.0, dt = 0.01;
  auto system = make_system(model, command);
  Trajectory<Model> traj;
  std::unique_ptr<CsvObserver<Model>> csv;
  if (!prefix.empty())
    csv = std::make_unique<CsvObserver<Model>>(prefix + "actuated_" + name + ".csv",
                                               ",F_L,F_R,F_F,F_B");
  auto observe = [&](const State& x, double t) {
    traj(x, t);
    if (csv) {
      const Vector4<double> F = model.thrust(x, command, t);
      csv->row(x, t, F.data(), 4);
    }
  };
  const auto res =
      simulate(steppers::rk4<Model>{}, system, Model::make_state(), 0.0, T, dt, std::ref(observe));
  if (csv) csv->close();  // a failed write of the last rows is an error, not silence
  Row r;
  r.name = name;
  r.speed = get<Model, Dof::u>(res.state);
  r.thrust = model.thrust(res.state, command, res.time);
  for (std::size_t i = 0; i < traj.size(); ++i)
    if (traj.velocity(i)(0) >= 0.9 * r.speed) {
      r.t90 = traj.times[i];
      break;
    }
  std::vector<double> px, py;
  for (std::size_t i = traj.size() / 2; i < traj.size(); ++i) {
    px.push_back(traj.pose(i)(0));
    py.push_back(traj.pose(i)(1));
  }
  r.diameter = fit_circle(px, py).diameter;
  return r;
}

constexpr const char* usage =
    R"(usage: actuated_circle [--csv PREFIX] [--png PREFIX]

The paper's circle (F_L = 10 N, F_R = -5 N, SurgeYaw) with ideal, lagged and propeller
actuators side by side: diameter, speed, time to 90 % speed, delivered thrust.
  --csv PREFIX  write PREFIXactuated_<ideal|lag|propeller>.csv
                (a directory needs its trailing slash: out/)
  --png PREFIX  draw PREFIXactuated_circle_trajectory.png and
                PREFIXactuated_circle_transient.png with gnuplot
                (examples/scripts/plot_actuated_circle.sh)
Exit codes: 0 success, 2 bad arguments, 1 a run failed or a file could not be written or drawn.
)";

int run_tool(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv", "--png"}, {});
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  const plot::FigureOutput out(args, /*multi=*/true);
  const std::string& prefix = out.csv();
  const Vector4<double> thrust(10, -5, 0, 0);
  const auto ideal = presets::fang2021_actuated<SurgeYaw<>>(IdealThrusters<double, 4>{});
  const auto lag = presets::fang2021_actuated<SurgeYaw<>>(presets::fang2021_lagged_thrusters());
  const auto props =
      presets::fang2021_actuated<SurgeYaw<>>(presets::fang2021_propeller_thrusters());
  std::vector<Row> rows;
  rows.push_back(run("ideal", ideal, thrust, prefix));
  rows.push_back(run("lag", lag, thrust, prefix));
  rows.push_back(run("propeller", props, props.thrusters().commands_for(thrust), prefix));
  std::cout << "The paper's circle (F_L = 10 N, F_R = -5 N, SurgeYaw) with three actuator "
               "models\n\n";
  std::cout << std::left << std::setw(11) << "actuators" << std::right << std::setw(14)
            << "diameter [m]" << std::setw(13) << "speed [m/s]" << std::setw(12) << "t90 [s]"
            << std::setw(26) << "delivered F_L, F_R [N]" << '\n';
  std::cout << std::fixed;
  for (const Row& r : rows)
    std::cout << std::left << std::setw(11) << r.name << std::right << std::setprecision(3)
              << std::setw(14) << r.diameter << std::setw(13) << r.speed << std::setw(12)
              << std::setprecision(2) << r.t90 << std::setw(16) << std::setprecision(2)
              << r.thrust(0) << ", " << std::setw(6) << r.thrust(1) << '\n';
  std::cout << "\nThe lag only delays the transient (same circle). The propellers lose thrust "
               "ahead as the\nrobot speeds up (K_T falls with J = u_a / (n D)) while the "
               "reversed one gains: slower,\nwith a different turn. Paper (ideal, ODE45): "
               "1.733 m at 1.079 m/s.\n";
  out.draw("plot_actuated_circle.sh");
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("actuated_circle", [&] { return run_tool(argc, argv); });
}
