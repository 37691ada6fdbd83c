#pragma once
// One swimming run of the fang2021 robot (or of a vehicle file) from a set of options, shared
// by the maneuver tool, the Fig. 12 examples and the showcase (compiled once, in swim.cpp). Not
// part of the library.

#include <array>
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <lumbricus/integration/stepper_registry.hpp>
#include <lumbricus/lumbricus.hpp>
#include <lumbricus/models/registry.hpp>

namespace swim {

using lumbricus::Vector4;
using lumbricus::Vector6;

/// What to run.
struct Options {
  std::vector<double> thrust = std::vector<double>(4, 0.0);  // one force per thruster [N]
  std::string vehicle;              // vehicle file (JSON); empty: the fang2021 preset
  double duration = 60.0;           // [s]
  double dt = 0.01;                 // step (rk4) or output interval (adaptive) [s]
  std::string stepper = "rk4";      // rk4|dopri5|cash-karp|fehlberg78|bulirsch-stoer
  double rtol = 1e-6, atol = 1e-9;  // adaptive steppers
  std::array<double, 3> current{};  // global frame [m/s]
  std::array<double, 6> initial{};  // u v w p q r relative to the water [m/s, rad/s]
  std::string csv;                  // optional CSV output path
  std::size_t max_steps = lumbricus::SimulationOptions{}.max_steps;  // integrator steps
  std::string actuators = "ideal";  // ideal|lag|propeller (see run_actuated_named)
  double time_constant = 0;         // lag / motor time constant [s] (0: the preset's)
  double max_thrust = 0;            // per-propeller thrust limit [N] (0: the preset's / none)
};

/// What came out.
struct Summary {
  double t = 0;          // final time [s]
  Vector6<double> eta;   // final pose [x y z phi theta psi]
  Vector6<double> nu;    // final body velocity [u v w p q r]
  double speed = 0;      // |[u v w]| at the end [m/s]
  bool turning = false;  // the path turns (heading or pitch changed by > 1 rad in the 2nd half)
  char plane[3] = "xy";  // plane of the turn
  lumbricus::CircleFit circle;  // fitted over the second half of the run
  std::size_t steps = 0;
  /// rk4 only: set when the fixed step is beyond rk4's stability bound at the initial state,
  /// the first observation or the end (the result cannot be trusted); says where and by how
  /// much. Empty otherwise.
  std::string unstable_step;
  bool actuated = false;                             // run with actuator dynamics
  Vector4<double> thrust = Vector4<double>::Zero();  // delivered F_L F_R F_F F_B at the end [N]
};

/// How far a fixed rk4 step h is beyond the stability bound at a state: the largest
/// |R(h lambda)| (R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, rk4's amplification factor) over the
/// eigenvalues lambda of the state Jacobian with Re lambda < 0 (central differences). Above 1
/// the step amplifies what the dynamics damp: the run is numerically unstable. Eigenvalues
/// with Re lambda >= 0 (an unstable vehicle) are growth of the physics and left out.
struct StepStability {
  double amplification = 0;  // max |R(h lambda)| over the damped eigenvalues
  double bound = 0;          // the largest stable step for the worst eigenvalue [s] (approx.)
  bool unstable() const { return amplification > 1.0 + 1e-9; }
};

/// The steppers' names as the maneuver tool spells them, for messages (the library's registry).
inline constexpr const char* stepper_names = lumbricus::stepper_names_joined.data();
/// The steppers of the actuated runs (fewer instantiations).
inline constexpr const char* actuated_stepper_names = "rk4|dopri5";
/// The actuator models of the maneuver tool's --actuators.
inline constexpr const char* actuator_names = "ideal|lag|propeller";

/// Names of the steppers, as the maneuver tool spells them.
inline bool known_stepper(const std::string& s) {
  return lumbricus::known_stepper(s);
}

/// The vehicle of a run with its thrusters as a 6 x n matrix B: the models are compiled once,
/// with 6 generalised inputs (the body load tau = B f), for the preset and every vehicle file.
struct RunVehicle {
  lumbricus::Vehicle<double, 6> body;                  // thruster map: identity
  Eigen::Matrix<double, 6, Eigen::Dynamic> thrusters;  // B, one column per thruster
};

/// The fang2021 preset (path empty) or the vehicle file at path; invalid_parameter naming the
/// file and the JSON path for a bad file.
RunVehicle load_vehicle(const std::string& path);

/// The body load tau = B f of the options' thrust [N, N m]; invalid_parameter("thrust") when
/// it does not hold one force per thruster of the vehicle.
Vector6<double> thrust_load(const RunVehicle& v, const Options& o);

/// Calls f(std::type_identity<Model>{}) for the model named as the maneuver tool spells it
/// (surge, heave, surge-yaw, planar, vertical, six-dof, six-dof-quat), each with 6 generalised
/// inputs (see RunVehicle); nullopt if the name is unknown.
template <class F>
auto with_model(const std::string& model, F&& f)
    -> std::optional<decltype(f(std::type_identity<lumbricus::Surge<double, 6>>{}))> {
  using namespace lumbricus;
  if (model == "surge") return f(std::type_identity<Surge<double, 6>>{});
  if (model == "heave") return f(std::type_identity<Heave<double, 6>>{});
  if (model == "surge-yaw") return f(std::type_identity<SurgeYaw<double, 6>>{});
  if (model == "planar") return f(std::type_identity<Planar<double, 6>>{});
  if (model == "vertical") return f(std::type_identity<Vertical<double, 6>>{});
  if (model == "six-dof") return f(std::type_identity<SixDof<double, EulerAttitude, 6>>{});
  if (model == "six-dof-quat")
    return f(std::type_identity<SixDof<double, QuaternionAttitude, 6>>{});
  return std::nullopt;
}

/// Runs the model named as the maneuver tool spells it (surge, heave, surge-yaw, planar,
/// vertical, six-dof, six-dof-quat) with the fang2021 preset (or o.vehicle) from rest
/// relative to the water at the origin; nullopt if
/// the name is unknown. Compiled once, in support/swim.cpp (every model with every stepper), and
/// shared by the examples that swim.
std::optional<Summary> run_named(const std::string& model, const Options& o);

/// As run_named, with the actuator dynamics of o.actuators ("lag": the preset's thrust-level
/// lag, "propeller": propellers and motors, --thrust turned into rotor speeds by the static
/// curve) on presets::fang2021 (presets/fang2021/actuators.hpp). The CSV appends the delivered
/// thrust F_L,F_R,F_F,F_B [N]. Compiled once, in support/swim_actuated.cpp (rk4 and dopri5).
std::optional<Summary> run_actuated_named(const std::string& model, const Options& o);

/// Failure of a run, thrown by run_named instead of simulation_error when the stepper is rk4
/// and the step is beyond its stability bound at the last good state: a blow-up.
struct BlowUp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Prints the final state and, for a turning path, the fitted circle.
inline void print(std::ostream& os, const Summary& s) {
  const char* names[12] = {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"};
  os << std::setprecision(10);
  os << "final time: " << s.t << " s\n";
  os << "final state:";
  for (int i = 0; i < 6; ++i) os << ' ' << names[i] << '=' << s.eta(i) + 0.0;
  for (int i = 0; i < 6; ++i) os << ' ' << names[6 + i] << '=' << s.nu(i) + 0.0;
  os << '\n';
  os << "speed: " << s.speed << " m/s\n";
  if (s.actuated)
    os << "delivered thrust: F_L=" << s.thrust(0) << " F_R=" << s.thrust(1)
       << " F_F=" << s.thrust(2) << " F_B=" << s.thrust(3) << " N\n";
  if (s.turning) {
    os << "circle diameter: " << s.circle.diameter << " m (fitted in the " << s.plane
       << " plane over the second half of the run)\n";
  } else {
    os << "circle diameter: none (the path does not turn)\n";
  }
}

}  // namespace swim
