#pragma once
// One swimming run of the fang2021 robot from a set of options, shared by the maneuver tool,
// the Fig. 12 examples and the showcase. Not part of the library.

#include <array>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include <lumbricus/lumbricus.hpp>

namespace swim {

using lumbricus::Vector4;
using lumbricus::Vector6;

/// What to run.
struct Options {
  std::array<double, 4> thrust{};   // F_L, F_R, F_F, F_B [N]
  double duration = 60.0;           // [s]
  double dt = 0.01;                 // step (rk4) or output interval (adaptive) [s]
  std::string stepper = "rk4";      // rk4|dopri5|cash-karp|fehlberg78|bulirsch-stoer
  double rtol = 1e-6, atol = 1e-9;  // adaptive steppers
  std::array<double, 3> current{};  // global frame [m/s]
  std::array<double, 6> initial{};  // u v w p q r [m/s, rad/s]
  std::string csv;                  // optional CSV output path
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
};

/// Names of the steppers, as the maneuver tool spells them.
inline bool known_stepper(const std::string& s) {
  return s == "rk4" || s == "dopri5" || s == "cash-karp" || s == "fehlberg78" ||
         s == "bulirsch-stoer";
}

/// Runs one model; with AllSteppers = false only rk4 is compiled in (faster builds for the
/// examples that need no other stepper).
template <class Model, bool AllSteppers = true>
Summary run(const Options& o) {
  using namespace lumbricus;
  using State = typename Model::state_type;
  const Current<double> current{Vector3<double>(o.current[0], o.current[1], o.current[2])};
  const Model model(presets::fang2021<double>(), current);
  auto system = make_system(model, Vector4<double>(o.thrust[0], o.thrust[1], o.thrust[2], o.thrust[3]));
  Vector6<double> nu0;
  for (int i = 0; i < 6; ++i) nu0(i) = o.initial[static_cast<std::size_t>(i)];
  const State x0 = Model::make_state(Vector6<double>::Zero(), nu0);
  Trajectory<Model> traj;
  traj.reserve(static_cast<std::size_t>(o.duration / o.dt) + 2);
  std::unique_ptr<CsvObserver<Model>> csv;
  if (!o.csv.empty()) csv = std::make_unique<CsvObserver<Model>>(o.csv);
  struct Both {
    Trajectory<Model>* t;
    CsvObserver<Model>* c;
    void operator()(const State& x, double tt) {
      (*t)(x, tt);
      if (c) (*c)(x, tt);
    }
    void flush() {
      if (c) c->flush();
    }
  } obs{&traj, csv.get()};
  SimulationResult<State, double> res;
  if (!AllSteppers || o.stepper == "rk4") {
    res = simulate(system, steppers::rk4<Model>{}, x0, 0.0, o.duration, o.dt, std::ref(obs));
  } else if constexpr (!AllSteppers) {
  } else if (o.stepper == "dopri5") {
    auto s = steppers::make_dense<steppers::dopri5<Model>>(o.atol, o.rtol);
    res = simulate(system, s, x0, 0.0, o.duration, o.dt, std::ref(obs));
  } else if (o.stepper == "cash-karp") {
    auto s = steppers::make_controlled<steppers::cash_karp54<Model>>(o.atol, o.rtol);
    res = simulate(system, s, x0, 0.0, o.duration, o.dt, std::ref(obs));
  } else if (o.stepper == "fehlberg78") {
    auto s = steppers::make_controlled<steppers::fehlberg78<Model>>(o.atol, o.rtol);
    res = simulate(system, s, x0, 0.0, o.duration, o.dt, std::ref(obs));
  } else {
    steppers::bulirsch_stoer<Model> s(o.atol, o.rtol);
    res = simulate(system, s, x0, 0.0, o.duration, o.dt, std::ref(obs));
  }
  Summary sum;
  sum.t = res.time;
  sum.eta = Model::pose(res.state);
  sum.nu = Model::velocity(res.state);
  sum.speed = sum.nu.template head<3>().norm();
  sum.steps = res.steps;
  // The turn: heading (xy) or pitch (xz) change over the second half of the run.
  const std::size_t n = traj.size(), h = n / 2;
  if (n >= 8) {
    // Unwrapped angle change from the stored states (Euler models keep psi unwrapped; the
    // quaternion's yaw is wrapped, so integrate the body rates instead).
    double dpsi = 0, dth = 0;
    for (std::size_t i = h + 1; i < n; ++i) {
      const double dt = traj.times[i] - traj.times[i - 1];
      const Vector6<double> a = traj.velocity(i - 1), b = traj.velocity(i);
      dpsi += 0.5 * (a(5) + b(5)) * dt;
      dth += 0.5 * (a(4) + b(4)) * dt;
    }
    const bool yaw_turn = std::abs(dpsi) > 1.0, pitch_turn = std::abs(dth) > 1.0;
    if (yaw_turn || pitch_turn) {
      sum.turning = true;
      const int j = yaw_turn ? 1 : 2;
      sum.plane[1] = yaw_turn ? 'y' : 'z';
      std::vector<double> px, py;
      for (std::size_t i = h; i < n; ++i) {
        const Vector6<double> e = traj.pose(i);
        px.push_back(e(0));
        py.push_back(e(j));
      }
      sum.circle = fit_circle(px, py);
      sum.turning = sum.circle.valid;
    }
  }
  return sum;
}

/// Runs the model named as the maneuver tool spells it; false if the name is unknown.
template <bool AllSteppers = true>
std::optional<Summary> run_named(const std::string& model, const Options& o) {
  using namespace lumbricus;
  if (model == "surge") return run<Surge<>, AllSteppers>(o);
  if (model == "heave") return run<Heave<>, AllSteppers>(o);
  if (model == "surge-yaw") return run<SurgeYaw<>, AllSteppers>(o);
  if (model == "planar") return run<Planar<>, AllSteppers>(o);
  if (model == "vertical") return run<Vertical<>, AllSteppers>(o);
  if (model == "six-dof") return run<SixDof<>, AllSteppers>(o);
  if (model == "six-dof-quat") return run<SixDof<double, QuaternionAttitude>, AllSteppers>(o);
  return std::nullopt;
}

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
  if (s.turning) {
    os << "circle diameter: " << s.circle.diameter << " m (fitted in the " << s.plane
       << " plane over the second half of the run)\n";
  } else {
    os << "circle diameter: none (the path does not turn)\n";
  }
}

}  // namespace swim
