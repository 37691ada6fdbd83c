#pragma once
// What every binding source of the lumbricus Python module shares: the type-erased model
// (AnyModel, ModelImpl<M>) whose members are defined one concept per source file
// (bindings_simulate.cpp, bindings_analysis.cpp, ...) and instantiated there for every model of
// the registry, so the module's many model x stepper instantiations compile in parallel.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lumbricus/analysis/identification.hpp>
#include <lumbricus/analysis/locomotion_maps.hpp>
#include <lumbricus/analysis/trim.hpp>
#include <lumbricus/integration/realtime.hpp>
#include <lumbricus/integration/simulate.hpp>
#include <lumbricus/integration/stepper_registry.hpp>
#include <lumbricus/models/registry.hpp>
#include <lumbricus/multimode/transition.hpp>
#include <lumbricus/vehicle/vehicle.hpp>

namespace lumbricus::python {

namespace py = pybind11;

/// The vehicle every bound model uses: double precision, four propellers (F_L, F_R, F_F, F_B).
using VehicleD = Vehicle<double, 4>;
/// The six-DOF quaternion model (an alias without a comma, for the instantiation macros).
using SixDofQuat = SixDof<double, QuaternionAttitude>;
/// Row-major dynamic matrix: the layout of numpy's default arrays.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Calls X(Model) for every model of the registry (the order of lumbricus::model_names).
#define LUMBRICUS_PY_ALL_MODELS(X) \
  X(::lumbricus::Surge<>)          \
  X(::lumbricus::Heave<>)          \
  X(::lumbricus::SurgeYaw<>)       \
  X(::lumbricus::Planar<>)         \
  X(::lumbricus::Vertical<>) X(::lumbricus::SixDof<>) X(::lumbricus::python::SixDofQuat)

// A concept source compiled for a subset of the models defines LUMBRICUS_PY_MODELS(X) (the
// build generates one wrapper per subset); by default it instantiates all of them.
#ifndef LUMBRICUS_PY_MODELS
#define LUMBRICUS_PY_MODELS LUMBRICUS_PY_ALL_MODELS
#endif

/// A thrust given from Python: constant forces, a table over time (linear interpolation,
/// held beyond its ends) or a Python callable f(t, x) -> forces (called with the GIL).
struct ThrustSpec {
  enum class Kind { constant, table, callable };
  Kind kind = Kind::constant;
  Eigen::Vector4d constant = Eigen::Vector4d::Zero();  ///< [N]
  std::vector<double> times;                           ///< table times [s], increasing
  std::vector<Eigen::Vector4d> forces;                 ///< table rows [N]
  py::object fn;                                       ///< callable (t, x) -> 4 forces

  /// The forces at time t (a table: np.interp's formula, per column).
  [[nodiscard]] Eigen::Vector4d at_time(double t) const;
};

/// Arguments of simulate() from Python.
struct SimArgs {
  ThrustSpec thrust;
  double t0 = 0.0, duration = 0.0, dt = 0.01;
  std::string stepper = "rk4";
  double rtol = 1e-6, atol = 1e-9;
  /// Initial state: the swimming model's (actuators at rest) or, with actuators, the whole
  /// actuated state.
  Eigen::VectorXd x0;
  SimulationOptions options;
  /// Actuator dynamics (maneuver --actuators): "ideal" (thrust as commanded), "lag" (thrust-level
  /// lag) or "propeller" (propellers and motors), the latter two from
  /// presets/fang2021_actuators.hpp.
  std::string actuators = "ideal";
  double time_constant = 0.0;  ///< lag / motor time constant [s] (0: the preset's 0.1 s)
  double max_thrust = 0.0;     ///< per-propeller thrust limit [N] (0: none / the preset's)
};

/// What simulate() hands back: observation times, the CSV columns (pose, velocity) and the
/// model states, one row per observation.
struct SimOut {
  std::vector<double> t;
  std::vector<double> columns;           ///< n x 12: x y z phi theta psi u v w p q r
  std::vector<double> states;            ///< n x state_names.size()
  std::vector<std::string> state_names;  ///< names of the state components
  /// n x 4 F_L F_R F_F F_B [N]: the delivered thrust (actuated) or the held controller output
  /// (sampled); empty otherwise.
  std::vector<double> thrust;
  std::vector<double> references;  ///< n x 3 psi_ref z_ref u_ref [rad, m, m/s] (autopilot)
  std::size_t steps = 0, rejected = 0, samples = 0;
  double final_time = 0.0;
};

/// Appends one observation to `out`: time t [s], the pose eta (global) and body velocity nu as
/// the 12 CSV columns, and the state x. `plus_zero`: + 0.0, no negative zeros (as the maneuver
/// tool's CSV; the autopilot tool writes the values as they are).
template <class State>
void record(SimOut& out, double t, const Vector6<double>& eta, const Vector6<double>& nu,
            const State& x, bool plus_zero = true) {
  const double z = plus_zero ? 0.0 : -0.0;  // x + -0.0 is x, negative zeros included
  out.t.push_back(t);
  for (int i = 0; i < 6; ++i) out.columns.push_back(eta(i) + z);
  for (int i = 0; i < 6; ++i) out.columns.push_back(nu(i) + z);
  for (int i = 0; i < x.size(); ++i) out.states.push_back(x(i));
}

/// The names of the state components of a model type.
template <class Model>
std::vector<std::string> state_names_of() {
  std::vector<std::string> n;
  for (int i = 0; i < Model::state_size; ++i) n.push_back(Model::state_name(i));
  return n;
}

/// Arguments of simulate_sampled() from Python: a controller f(t, x) -> 4 forces [N] called
/// once per sample period, its output held.
struct SampledArgs {
  py::object controller;  ///< callable (t [s], x: the model state) -> F_L, F_R, F_F, F_B [N]
  double t0 = 0.0, duration = 0.0, period = 0.1;
  double step = 0.0;  ///< rk4 step [s] (0: one step per period)
  Eigen::VectorXd x0;
  SimulationOptions options;
};

/// Arguments of the built-in autopilots (the autopilot tool's run, from rest at the origin).
struct AutopilotArgs {
  std::optional<double> speed, heading, depth;  ///< set-points [m/s], [rad], [m]
  double duration = 120.0;                      ///< [s]
  double rate = 10.0;                           ///< controller sample rate [Hz]
  double step = 0.01;                           ///< rk4 step [s]
  double max_thrust = 10.0;                     ///< per propeller [N]
  std::optional<std::uint64_t> seed;            ///< sensor noise (SensorSpec::typical())
};

/// A trim result without the model type: fixed-size members as dynamic Eigen objects.
struct TrimOut {
  std::string status, message, stability;
  Eigen::VectorXd velocity, residual, state;
  Eigen::Matrix<double, 6, 1> nu;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXcd eigenvalues;
  double residual_norm = 0, tolerance = 0;
  int iterations = 0;
  analysis::TurningState turning;
  bool pose_independent = true;
  std::vector<std::string> lines;  ///< format_trim(): the maneuver --trim output
};

/// The Fig. 10 transition from Python: the paper's scenario with its overridable numbers.
struct TransitionArgs {
  TransitionSetup<double> setup;
  ThrustSpec thrust;
};

/// A transition trajectory as columns.
struct TransitionOut {
  std::vector<double> t, x, y, z, heading, u, speed, deployment, module_x;
  std::vector<std::string> mode;
  double exit_time = 0, expanded_time = 0, end_time = 0;
  std::size_t exit_index = 0, expanded_index = 0;
  double crawl_speed = 0;
};

/// A real-time loop of some model (rk4), type-erased.
class AnyRealtime {
 public:
  virtual ~AnyRealtime() = default;
  /// Runs `ticks` ticks under constant forces (GIL released) or a callable f(t, x).
  virtual RealtimeReport run(std::uint64_t ticks, const ThrustSpec& thrust) = 0;
  virtual Eigen::VectorXd state() const = 0;
  virtual double time() const = 0;
  virtual std::uint64_t ticks() const = 0;
  virtual void reset(const Eigen::VectorXd& x0, double t0) = 0;
};

/// A swimming model of the registry behind one interface.
class AnyModel {
 public:
  virtual ~AnyModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual int state_size() const = 0;
  [[nodiscard]] virtual std::vector<std::string> state_names() const = 0;
  [[nodiscard]] virtual std::vector<std::string> dof_names() const = 0;
  [[nodiscard]] virtual const VehicleD& vehicle() const = 0;
  [[nodiscard]] virtual Eigen::Vector3d current() const = 0;
  [[nodiscard]] virtual Eigen::VectorXd make_state(const Vector6<double>& eta,
                                                   const Vector6<double>& nu) const = 0;
  [[nodiscard]] virtual Vector6<double> pose(const Eigen::VectorXd& x) const = 0;
  [[nodiscard]] virtual Vector6<double> velocity(const Eigen::VectorXd& x) const = 0;
  [[nodiscard]] virtual Eigen::VectorXd derivative(const Eigen::VectorXd& x,
                                                   const Eigen::Vector4d& f) const = 0;
  virtual void check(const Eigen::VectorXd& x, double t) const = 0;
  // bindings_simulate.cpp
  [[nodiscard]] virtual SimOut simulate(const SimArgs& args) const = 0;
  // bindings_analysis.cpp
  [[nodiscard]] virtual TrimOut trim(const Eigen::Vector4d& f,
                                     const analysis::TrimOptions& o) const = 0;
  [[nodiscard]] virtual std::vector<TrimOut> trim_sweep(const std::vector<Eigen::Vector4d>& forces,
                                                        const analysis::SweepOptions& o) const = 0;
  [[nodiscard]] virtual analysis::TurningMap turning_map(std::vector<double> F_L,
                                                         std::vector<double> F_R,
                                                         const analysis::SweepOptions& o,
                                                         double F_F, double F_B) const = 0;
  [[nodiscard]] virtual analysis::IdentificationResult identify(
      const std::vector<analysis::SteadyTrial>& trials, const std::vector<std::string>& names,
      const analysis::IdentificationOptions& o) const = 0;
  // bindings_control.cpp
  [[nodiscard]] virtual SimOut simulate_sampled(const SampledArgs& args) const = 0;
  [[nodiscard]] virtual SimOut autopilot(const AutopilotArgs& args) const = 0;
  // bindings_multimode.cpp
  [[nodiscard]] virtual TransitionOut transition(const TransitionArgs& args) const = 0;
  // bindings_realtime.cpp
  [[nodiscard]] virtual std::unique_ptr<AnyRealtime> realtime(const Eigen::VectorXd& x0, double t0,
                                                              const RealtimeOptions& o) const = 0;
};

/// The model M of the registry behind AnyModel. The concept members are defined in their own
/// sources and explicitly instantiated there.
template <class M>
class ModelImpl final : public AnyModel {
 public:
  using state_type = typename M::state_type;
  ModelImpl(const VehicleD& v, const Current<double>& c) : model_(v, c) {}

  [[nodiscard]] const M& model() const { return model_; }
  [[nodiscard]] std::string name() const override { return std::string(model_name<M>()); }
  [[nodiscard]] int state_size() const override { return M::state_size; }
  [[nodiscard]] std::vector<std::string> state_names() const override {
    return state_names_of<M>();
  }
  [[nodiscard]] std::vector<std::string> dof_names() const override {
    static constexpr const char* names[6] = {"u", "v", "w", "p", "q", "r"};
    std::vector<std::string> n;
    for (int i : M::dofs::index) n.emplace_back(names[i]);
    return n;
  }
  [[nodiscard]] const VehicleD& vehicle() const override { return model_.vehicle(); }
  [[nodiscard]] Eigen::Vector3d current() const override { return model_.current().velocity; }
  [[nodiscard]] Eigen::VectorXd make_state(const Vector6<double>& eta,
                                           const Vector6<double>& nu) const override {
    return M::make_state(eta, nu);
  }
  /// The model state of a vector from Python; invalid_parameter naming `what` for a wrong size.
  [[nodiscard]] static state_type to_state(const Eigen::VectorXd& x, const char* what = "state") {
    if (x.size() != M::state_size)
      throw invalid_parameter(what, "must have " + std::to_string(M::state_size) +
                                        " components for the " + std::string(model_name<M>()) +
                                        " model (got " + std::to_string(x.size()) + ")");
    return x;
  }
  [[nodiscard]] Vector6<double> pose(const Eigen::VectorXd& x) const override {
    return M::pose(to_state(x));
  }
  [[nodiscard]] Vector6<double> velocity(const Eigen::VectorXd& x) const override {
    return M::velocity(to_state(x));
  }
  [[nodiscard]] Eigen::VectorXd derivative(const Eigen::VectorXd& x,
                                           const Eigen::Vector4d& f) const override {
    state_type d;
    model_.derivative(to_state(x), f, d);
    return d;
  }
  void check(const Eigen::VectorXd& x, double t) const override { M::check(to_state(x), t); }

  [[nodiscard]] SimOut simulate(const SimArgs& args) const override;
  [[nodiscard]] TrimOut trim(const Eigen::Vector4d& f,
                             const analysis::TrimOptions& o) const override;
  [[nodiscard]] std::vector<TrimOut> trim_sweep(const std::vector<Eigen::Vector4d>& forces,
                                                const analysis::SweepOptions& o) const override;
  [[nodiscard]] analysis::TurningMap turning_map(std::vector<double> F_L, std::vector<double> F_R,
                                                 const analysis::SweepOptions& o, double F_F,
                                                 double F_B) const override;
  [[nodiscard]] analysis::IdentificationResult identify(
      const std::vector<analysis::SteadyTrial>& trials, const std::vector<std::string>& names,
      const analysis::IdentificationOptions& o) const override;
  [[nodiscard]] SimOut simulate_sampled(const SampledArgs& args) const override;
  [[nodiscard]] SimOut autopilot(const AutopilotArgs& args) const override;
  [[nodiscard]] TransitionOut transition(const TransitionArgs& args) const override;
  [[nodiscard]] std::unique_ptr<AnyRealtime> realtime(const Eigen::VectorXd& x0, double t0,
                                                      const RealtimeOptions& o) const override;

 private:
  M model_;
};

/// The model named `name` (lumbricus::model_names) on a vehicle in a current;
/// invalid_parameter("model") for an unknown name.
std::shared_ptr<AnyModel> make_model(const std::string& name, const VehicleD& vehicle,
                                     const Current<double>& current);

/// Calls f(stepper) with a fresh rk4 or dopri5 (dense output, atol, rtol) stepper for Model:
/// the steppers of the actuated runs (as the maneuver tool's actuated runs: fewer
/// instantiations than every stepper); invalid_parameter("stepper") starting with `why`
/// otherwise.
template <class Model, class F>
void with_rk4_or_dopri5(const std::string& name, double atol, double rtol, const char* why, F&& f) {
  if (name == "rk4") {
    steppers::rk4<Model> s;
    f(s);
  } else if (name == "dopri5") {
    auto s = steppers::make_dense<steppers::dopri5<Model>>(atol, rtol);
    f(s);
  } else {
    throw invalid_parameter("stepper",
                            std::string(why) + " one of rk4|dopri5 (got '" + name + "')");
  }
}

/// A SimOut as the dict lumbricus.Result reads (numpy arrays; with the GIL).
py::dict sim_dict(const SimOut& out);

/// A ThrustSpec from a Python object: 4 numbers, an (m, 4) array with `times` (None: t0 + k dt),
/// or a callable f(t, x). invalid_parameter("thrust"/"thrust_times") for anything else.
ThrustSpec thrust_from_python(const py::object& thrust, const py::object& times, double t0,
                              double dt);

/// The forces of a callable thrust at (t, x), with the GIL; checks size 4 and finiteness.
Eigen::Vector4d call_thrust(const py::object& fn, double t, const double* x, int n);

// The registration of each concept in the module (one per source).
void bind_errors(py::module_& m);
void bind_vehicle(py::module_& m);
void bind_model(py::module_& m);
void bind_simulate(py::module_& m);
void bind_analysis(py::module_& m);
void bind_gait(py::module_& m);
void bind_control(py::module_& m);
void bind_multimode(py::module_& m);
void bind_realtime(py::module_& m);

}  // namespace lumbricus::python
