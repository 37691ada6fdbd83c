// maneuver: one swimming manoeuvre of the fang2021 robot from the command line.
//
//   maneuver --model surge|heave|surge-yaw|planar|vertical|six-dof|six-dof-quat
//            --thrust FL,FR,FF,FB --duration SECONDS [--dt SECONDS] [--vehicle FILE]
//            [--stepper rk4|dopri5|cash-karp|fehlberg78|bulirsch-stoer] [--rtol R] [--atol A]
//            [--current CX,CY,CZ] [--initial U,V,W,P,Q,R] [--csv FILE] [--max-steps N] [--trim]
//            [--actuators ideal|lag|propeller] [--time-constant T] [--max-thrust F]
//
// Prints the final state and, when the path turns, the fitted circle's diameter and the speed.
// With --trim it does not simulate: it prints the steady state for the model and thrust.
// CSV: t,x,y,z,phi,theta,psi,u,v,w,p,q,r (absent DOFs 0; positions global, velocities body),
// with --actuators lag|propeller followed by F_L,F_R,F_F,F_B (delivered thrust [N]).
// Exit codes: 0 success, 2 bad arguments (one line on stderr naming the flag), 1 the run failed.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/swim.hpp"
#include "support/trim.hpp"

namespace {
constexpr const char* usage =
    R"(usage: maneuver --model MODEL --thrust F1,F2,... --duration SECONDS [--dt SECONDS]
                [--vehicle FILE]
                [--stepper rk4|dopri5|cash-karp|fehlberg78|bulirsch-stoer] [--rtol R] [--atol A]
                [--current CX,CY,CZ] [--initial U,V,W,P,Q,R] [--csv FILE] [--max-steps N]
                [--actuators ideal|lag|propeller] [--time-constant T] [--max-thrust F]
       maneuver --trim --model MODEL --thrust F1,F2,... [--current CX,CY,CZ] [--vehicle FILE]

Simulates the paper's robot (lumbricus::presets::fang2021), or the vehicle of a file, from rest
relative to the water at the origin.
  --model      surge | heave | surge-yaw | planar | vertical | six-dof | six-dof-quat
  --thrust     one force per thruster [N]: for the paper's robot F_L,F_R (horizontal, +x) and
               F_F,F_B (vertical, +z down); for --vehicle FILE as many as its "thrusters"
  --vehicle    a vehicle file (JSON, docs/vehicles.md; e.g. data/vehicles/remus100.json);
               not with --actuators lag|propeller (the preset's actuators)
  --duration   simulated time [s], > 0
  --dt         rk4 step, or output interval of the adaptive steppers [s] (default 0.01)
  --stepper    integrator (default rk4); dopri5 is MATLAB's ode45 pair (dense output)
  --rtol/--atol  tolerances of the adaptive steppers (default 1e-6 / 1e-9; > 0, rtol at least
               2.2e-15; no effect with rk4: a warning says so)
  --current    water velocity in the global frame [m/s] (default 0,0,0)
  --initial    initial body velocities relative to the water u,v,w [m/s], p,q,r [rad/s]
               (default 0)
  --csv        write t,x,y,z,phi,theta,psi,u,v,w,p,q,r to FILE (streamed: whole rows, flushed
               at least once a second, so a killed run keeps all but its last second)
  --actuators  ideal (default: thrust = --thrust, instantly), lag (first-order thrust lag with a
               magnitude limit) or propeller (propellers and motors; --thrust is turned into
               rotor-speed commands by the static curve at zero inflow); lag and propeller use
               presets/fang2021/actuators.hpp and the rk4 or dopri5 stepper; the CSV then
               appends F_L,F_R,F_F,F_B, the delivered thrust [N]
  --time-constant  lag of the thrust level or of the motor [s], > 0 (default 0.1)
  --max-thrust per-propeller thrust limit [N], > 0 (ideal: clamps --thrust; lag: |F| limit,
               default 13.5; propeller: n_max giving this thrust ahead at zero inflow)
  --max-steps  most integrator steps of the run (default 1e8); an adaptive run that needs
               more stops with an error naming it
  --trim       instead of simulating, print the steady state (u, v, w, p, q, r; for a turn the
               diameter, the speed and whether it is stable), or why there is none
Output: the final state, the speed and, when the path turns, the fitted circle diameter.
A --dt beyond rk4's stability bound (checked from the Jacobian's eigenvalues at the start,
after the first step and at the end) gives a warning on stderr; a blow-up is reported as one.
Exit codes: 0 success, 2 bad arguments, 1 the simulation failed or a file could not be written.
)";

// The tool's flags: add a new one here, to the usage above and to parse() below.
const std::vector<std::string> valued_flags{
    "--model",     "--thrust",    "--duration",      "--dt",         "--stepper",
    "--rtol",      "--atol",      "--current",       "--initial",    "--csv",
    "--max-steps", "--actuators", "--time-constant", "--max-thrust", "--vehicle"};
const std::vector<std::string> switch_flags{"--trim"};

// Library parameters that come straight from a flag (a library refusal names the flag).
const cli::ParameterFlags parameter_flags{
    {"abs_tol", "--atol"}, {"rel_tol", "--rtol"},        {"dt", "--dt"},
    {"t1", "--duration"},  {"max_steps", "--max-steps"}, {"current", "--current"}};

// --actuators, --time-constant, --max-thrust (see the usage text).
void parse_actuators(const cli::Args& args, swim::Options& o) {
  if (args.has("--actuators")) {
    o.actuators = args.get("--actuators");
    if (o.actuators != "ideal" && o.actuators != "lag" && o.actuators != "propeller")
      throw cli::UsageError{
          "--actuators", "unknown actuators '" + o.actuators + "' (" + swim::actuator_names + ")"};
  }
  if (args.has("--time-constant")) {
    if (o.actuators == "ideal")
      throw cli::UsageError{"--time-constant", "does not apply with --actuators ideal"};
    o.time_constant = cli::parse_positive("--time-constant", args.get("--time-constant"));
  }
  if (args.has("--max-thrust")) {
    o.max_thrust = cli::parse_positive("--max-thrust", args.get("--max-thrust"));
    if (o.actuators == "ideal")
      for (double& f : o.thrust) f = std::clamp(f, -o.max_thrust, o.max_thrust);
  }
  if (o.actuators != "ideal" && !o.vehicle.empty())
    throw cli::UsageError{"--actuators",
                          "lag and propeller model the paper's robot: not with --vehicle"};
  if (o.actuators != "ideal" && o.stepper != "rk4" && o.stepper != "dopri5")
    throw cli::UsageError{"--stepper", "with --actuators " + o.actuators + " one of " +
                                           swim::actuated_stepper_names + " (got '" + o.stepper +
                                           "')"};
}

int run_trim(const std::string& model, const swim::Options& o) {
  std::cout << "model: " << model << '\n';
  const auto lines = swim::trim_named(model, o);
  for (const auto& l : lines) std::cout << l << '\n';
  return 0;
}

int run(int argc, char** argv) {
  swim::Options o;
  const cli::Args args(argc, argv, valued_flags, switch_flags);
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  const std::string model = args.get("--model");
  if (model != "surge" && model != "heave" && model != "surge-yaw" && model != "planar" &&
      model != "vertical" && model != "six-dof" && model != "six-dof-quat")
    throw cli::UsageError{"--model", "unknown model '" + model +
                                         "' (surge|heave|surge-yaw|planar|vertical|six-dof|"
                                         "six-dof-quat)"};
  std::size_t n_thrust = 4;
  if (args.has("--vehicle")) {
    o.vehicle = args.get("--vehicle");
    try {
      n_thrust = static_cast<std::size_t>(swim::load_vehicle(o.vehicle).thrusters.cols());
    } catch (const lumbricus::invalid_parameter& e) {
      throw cli::UsageError{"--vehicle", cli::one_line(e.what())};
    }
  }
  o.thrust = cli::parse_list("--thrust", args.get("--thrust"), n_thrust);
  if (args.has("--current")) o.current = cli::parse_list<3>("--current", args.get("--current"));
  if (args.has("--trim")) {
    args.refuse({"--duration", "--dt", "--stepper", "--rtol", "--atol", "--initial", "--csv",
                 "--max-steps", "--actuators", "--time-constant", "--max-thrust"},
                "with --trim");
    return run_trim(model, o);
  }
  o.duration = cli::parse_positive("--duration", args.get("--duration"));
  if (args.has("--dt")) o.dt = cli::parse_positive("--dt", args.get("--dt"));
  if (o.dt > o.duration) throw cli::UsageError{"--dt", "must not exceed --duration"};
  if (args.has("--max-steps"))
    o.max_steps = static_cast<std::size_t>(cli::parse_count(
        "--max-steps", args.get("--max-steps"), 1, static_cast<std::int64_t>(o.max_steps)));
  if (o.duration / o.dt > static_cast<double>(o.max_steps))
    throw cli::UsageError{"--dt", "gives more than --max-steps = " + std::to_string(o.max_steps) +
                                      " observation intervals for this --duration"};
  if (args.has("--stepper")) {
    o.stepper = args.get("--stepper");
    if (!swim::known_stepper(o.stepper))
      throw cli::UsageError{"--stepper",
                            "unknown stepper '" + o.stepper + "' (" + swim::stepper_names + ")"};
  }
  if (args.has("--rtol")) o.rtol = cli::parse_positive("--rtol", args.get("--rtol"));
  if (args.has("--atol")) o.atol = cli::parse_positive("--atol", args.get("--atol"));
  if (o.stepper == "rk4") {
    for (const char* f : {"--rtol", "--atol"})
      if (args.has(f)) cli::warn("maneuver", std::string(f) + " has no effect with --stepper rk4");
  } else {
    lumbricus::steppers::check_tolerances(o.atol, o.rtol);  // refused by flag, before the run
  }
  if (args.has("--initial")) o.initial = cli::parse_list<6>("--initial", args.get("--initial"));
  if (args.has("--csv")) o.csv = args.get("--csv");
  parse_actuators(args, o);
  try {
    const auto s = swim::run_named(model, o);
    std::cout << "model: " << model << '\n';
    swim::print(std::cout, *s);
    if (!s->unstable_step.empty()) cli::warn("maneuver", s->unstable_step);
  } catch (const swim::BlowUp& e) {
    throw cli::Failure{std::string("simulation failed: ") + e.what()};
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::guarded(
      "maneuver", [&] { return run(argc, argv); }, parameter_flags);
}
