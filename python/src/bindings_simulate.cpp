// simulate(): one run of a model from Python, every stepper of the registry, the thrust
// constant, tabulated over time or a Python callable. The run is in C++ with the GIL
// released (a callable takes it back for each call).
#include <algorithm>
#include <cmath>

#include <type_traits>

#include <lumbricus/integration/stepper_registry.hpp>
#include <lumbricus/integration/system.hpp>
#include <lumbricus/presets/fang2021_actuators.hpp>

#include "common.hpp"

namespace lumbricus::python {

namespace impl {

// The odeint input of a ThrustSpec: f(t, x) [N], clamped to |F_i| <= max_thrust when it is set
// (the maneuver tool's --max-thrust with ideal actuators). (Not in an anonymous namespace: it
// is part of the type of an exported template's lambda.)
template <class State>
struct SpecInput {
  const ThrustSpec* spec;
  double max_thrust = 0.0;  ///< [N], 0: no clamp
  Eigen::Vector4d operator()(double t, const State& x) const {
    Eigen::Vector4d f;
    switch (spec->kind) {
      case ThrustSpec::Kind::constant: f = spec->constant; break;
      case ThrustSpec::Kind::table: f = spec->at_time(t); break;
      case ThrustSpec::Kind::callable:
        f = call_thrust(spec->fn, t, x.data(), static_cast<int>(x.size()));
        break;
    }
    if (max_thrust > 0)
      for (int i = 0; i < 4; ++i) f(i) = std::clamp(f(i), -max_thrust, max_thrust);
    return f;
  }
};

// The rotor-speed commands [rev/s] of propeller thrusters for the thrust of a SpecInput [N]
// (the static curve at zero inflow, as maneuver --actuators propeller).
template <class State, class Thrusters>
struct RotorInput {
  SpecInput<State> thrust;
  const Thrusters* thrusters;
  Eigen::Vector4d operator()(double t, const State& x) const {
    return thrusters->commands_for(thrust(t, x));
  }
};

// One run of `model` (a swimming or actuated model) under `input` with the stepper `f` calls;
// the velocity columns over ground (model.velocity(x, t)) and, for an actuated model, the
// delivered thrust.
template <bool AllSteppers, class Model, class Input>
SimOut run(const Model& model, const Input& input, const SimArgs& a,
           const typename Model::state_type& x0) {
  using State = typename Model::state_type;
  constexpr bool actuated = requires(const Model& m, const State& x) {
    m.thrust(x, typename Model::command_type{}, 0.0);
  };
  const auto n_expected =
      static_cast<std::size_t>(std::ceil(a.duration / a.dt - 1e-9)) + 1;  // as simulate()
  SimOut out;
  out.state_names = state_names_of<Model>();
  out.t.reserve(n_expected);
  out.columns.reserve(n_expected * 12);
  out.states.reserve(n_expected * static_cast<std::size_t>(Model::state_size));
  if constexpr (actuated) out.thrust.reserve(n_expected * 4);
  auto observer = [&out, &model](const State& x, double t) {
    // u..r: the body velocity over ground (nu_r + nu_c), as the maneuver tool's CSV.
    record(out, t, Model::pose(x), model.velocity(x, t), x);
    if constexpr (actuated) {
      // The delivered thrust of the lag and propeller actuators is a function of their state
      // (and the inflow) alone, not of the command.
      const Eigen::Vector4d F = model.thrust(x, Model::command_type::Zero(), t);
      for (int i = 0; i < 4; ++i) out.thrust.push_back(F(i));
    }
  };
  auto system = make_system(model, input);
  auto go = [&](auto& stepper) {
    const auto r = lumbricus::simulate(stepper, system, x0, a.t0, a.t0 + a.duration, a.dt, observer,
                                       a.options);
    out.steps = r.steps;
    out.rejected = r.rejected;
    out.final_time = r.time;
  };
  if constexpr (AllSteppers)
    with_stepper<Model>(a.stepper, a.atol, a.rtol, go);
  else
    with_rk4_or_dopri5<Model>(a.stepper, a.atol, a.rtol, "with actuators lag or propeller:", go);
  return out;
}

// The actuated run of swimming model M (a.actuators "lag" or "propeller").
template <class M>
SimOut run_actuated(const M& swimming, const SimArgs& a) {
  using D = presets::Fang2021ActuatorData;
  const double T = a.time_constant > 0 ? a.time_constant : D::time_constant;
  auto actuated_state = [&](const auto& model) {
    using A = std::decay_t<decltype(model)>;
    typename A::state_type x = A::state_type::Zero();
    if (a.x0.size() == A::state_size) {
      x = a.x0;
    } else if (a.x0.size() == M::state_size) {
      x.template head<M::state_size>() = a.x0;  // actuators at rest
    } else {
      throw invalid_parameter("x0", "must have " + std::to_string(M::state_size) + " (" +
                                        std::string(model_name<M>()) + ") or " +
                                        std::to_string(A::state_size) +
                                        " (with the actuator states) components (got " +
                                        std::to_string(a.x0.size()) + ")");
    }
    return x;
  };
  if (a.actuators == "lag") {
    const double F = a.max_thrust > 0 ? a.max_thrust : presets::fang2021_max_thrust<double>();
    using A = ActuatedModel<M, LaggedThrusters<double, 4>>;
    const A model(swimming, presets::fang2021_lagged_thrusters<double>(T, F));
    return run<false>(model, SpecInput<typename A::state_type>{&a.thrust}, a,
                      actuated_state(model));
  }
  auto thrusters = presets::fang2021_propeller_thrusters<double>(T);
  if (a.max_thrust > 0)  // n_max from the static curve: T(n_max, 0) = max thrust ahead
    for (std::size_t i = 0; i < 4; ++i)
      thrusters.motor[i].lag.limit = thrusters.propeller[i].rate_for_thrust(a.max_thrust);
  using A = ActuatedModel<M, PropellerThrusters<double, 4>>;
  const A model(swimming, thrusters);
  return run<false>(model,
                    RotorInput<typename A::state_type, PropellerThrusters<double, 4>>{
                        {&a.thrust}, &model.thrusters()},
                    a, actuated_state(model));
}

}  // namespace impl

template <class M>
SimOut ModelImpl<M>::simulate(const SimArgs& a) const {
  for (int i = 0; i < a.x0.size(); ++i) detail::require_finite(a.x0(i), "x0");
  detail::require_finite(a.t0, "t0");
  detail::require_positive(a.duration, "duration");
  detail::require_positive(a.dt, "dt");
  if (a.dt > a.duration) throw invalid_parameter("dt", "must not exceed duration");
  if (a.duration / a.dt > 1e8)
    throw invalid_parameter("dt", "gives more than 1e8 observations for this duration");
  if (a.stepper != "rk4") {
    detail::require_positive(a.rtol, "rtol");
    detail::require_positive(a.atol, "atol");
  }
  if (!known_stepper(a.stepper))
    throw invalid_parameter("stepper", "must be one of " + std::string(stepper_names_joined) +
                                           " (got '" + a.stepper + "')");
  if (!(a.max_thrust >= 0) || !std::isfinite(a.max_thrust))
    throw invalid_parameter("max_thrust", "must be positive and finite [N] (0 or None: default)");
  if (!(a.time_constant >= 0) || !std::isfinite(a.time_constant))
    throw invalid_parameter("time_constant",
                            "must be positive and finite [s] (0 or None: the preset's 0.1 s)");
  if (a.actuators == "ideal") {
    if (a.time_constant > 0)
      throw invalid_parameter("time_constant", "does not apply with actuators 'ideal'");
    return impl::run<true>(model_, impl::SpecInput<state_type>{&a.thrust, a.max_thrust}, a,
                           to_state(a.x0, "x0"));
  }
  if (a.actuators != "lag" && a.actuators != "propeller")
    throw invalid_parameter("actuators",
                            "must be one of ideal|lag|propeller (got '" + a.actuators + "')");
  return impl::run_actuated(model_, a);
}

#define LUMBRICUS_PY_INSTANTIATE(M) template SimOut ModelImpl<M>::simulate(const SimArgs&) const;
LUMBRICUS_PY_MODELS(LUMBRICUS_PY_INSTANTIATE)
#undef LUMBRICUS_PY_INSTANTIATE

#ifdef LUMBRICUS_PY_BIND

Eigen::Vector4d ThrustSpec::at_time(double t) const {
  // np.interp: held at the ends, slope * (t - t_j) + f_j inside.
  if (!(t > times.front())) return forces.front();
  if (!(t < times.back())) return forces.back();
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const auto j = static_cast<std::size_t>(it - times.begin()) - 1;
  const double dt = times[j + 1] - times[j];
  Eigen::Vector4d f;
  for (int i = 0; i < 4; ++i) {
    const double slope = (forces[j + 1](i) - forces[j](i)) / dt;
    f(i) = slope * (t - times[j]) + forces[j](i);
  }
  return f;
}

Eigen::Vector4d call_thrust(const py::object& fn, double t, const double* x, int n) {
  py::gil_scoped_acquire gil;
  py::array_t<double> xs(n, x);  // a copy: the callee may keep it
  const py::object r = fn(t, xs);
  py::array_t<double, py::array::c_style | py::array::forcecast> f;
  try {
    f = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
  } catch (const py::error_already_set&) {
  }
  if (!f || f.size() != 4)
    throw invalid_parameter(
        "thrust", "the callable must return 4 forces F_L, F_R, F_F, F_B [N] (got " +
                      std::string(py::str(py::repr(r))) + " at t = " + detail::to_string_value(t) +
                      " s)");
  Eigen::Vector4d out;
  for (int i = 0; i < 4; ++i) {
    out(i) = f.data()[i];
    if (!std::isfinite(out(i)))
      throw invalid_parameter("thrust", "the callable returned a non-finite force at t = " +
                                            detail::to_string_value(t) + " s");
  }
  return out;
}

ThrustSpec thrust_from_python(const py::object& thrust, const py::object& times, double t0,
                              double dt) {
  ThrustSpec s;
  if (PyCallable_Check(thrust.ptr())) {
    if (!times.is_none())
      throw invalid_parameter("thrust_times", "applies only to a tabulated thrust");
    s.kind = ThrustSpec::Kind::callable;
    s.fn = thrust;
    return s;
  }
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(thrust);
  } catch (const py::error_already_set&) {
  }
  if (!a)
    throw invalid_parameter("thrust", "must be 4 forces, an (m, 4) array or a callable f(t, x)");
  auto finite = [](const double* p, py::ssize_t n, const char* what) {
    for (py::ssize_t i = 0; i < n; ++i) detail::require_finite(p[i], what);
  };
  if (a.ndim() == 1 && a.shape(0) == 4) {
    if (!times.is_none())
      throw invalid_parameter("thrust_times", "applies only to a tabulated thrust");
    finite(a.data(), 4, "thrust");
    s.constant = Eigen::Map<const Eigen::Vector4d>(a.data());
    return s;
  }
  if (a.ndim() != 2 || a.shape(1) != 4 || a.shape(0) < 1)
    throw invalid_parameter("thrust", "must be 4 forces, an (m, 4) array or a callable f(t, x)");
  const auto m = static_cast<std::size_t>(a.shape(0));
  finite(a.data(), a.size(), "thrust");
  s.kind = ThrustSpec::Kind::table;
  for (std::size_t k = 0; k < m; ++k)
    s.forces.emplace_back(Eigen::Map<const Eigen::Vector4d>(a.data() + 4 * k));
  if (times.is_none()) {
    for (std::size_t k = 0; k < m; ++k) s.times.push_back(t0 + static_cast<double>(k) * dt);
  } else {
    const auto ts = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
    if (!ts || ts.ndim() != 1 || static_cast<std::size_t>(ts.shape(0)) != m)
      throw invalid_parameter("thrust_times",
                              "must hold one time per thrust row (" + std::to_string(m) + ")");
    finite(ts.data(), ts.size(), "thrust_times");
    s.times.assign(ts.data(), ts.data() + m);
    for (std::size_t k = 1; k < m; ++k)
      if (!(s.times[k] > s.times[k - 1]))
        throw invalid_parameter("thrust_times", "must be strictly increasing");
  }
  return s;
}

py::dict sim_dict(const SimOut& out) {
  const auto n = static_cast<py::ssize_t>(out.t.size());
  const auto ns = static_cast<py::ssize_t>(out.state_names.size());
  py::dict d;
  d["t"] = py::array_t<double>(n, out.t.data());
  d["columns"] = py::array_t<double>({n, py::ssize_t(12)}, out.columns.data());
  d["states"] = py::array_t<double>({n, ns}, out.states.data());
  d["state_names"] = out.state_names;
  if (!out.thrust.empty())
    d["thrust"] = py::array_t<double>({n, py::ssize_t(4)}, out.thrust.data());
  if (!out.references.empty())
    d["references"] = py::array_t<double>({n, py::ssize_t(3)}, out.references.data());
  d["steps"] = out.steps;
  d["rejected"] = out.rejected;
  d["samples"] = out.samples;
  d["final_time"] = out.final_time;
  return d;
}

void bind_simulate(py::module_& m) {
  m.def(
      "_simulate",
      [](const AnyModel& model, const py::object& thrust, double duration, double dt,
         const std::string& stepper, double rtol, double atol, const Eigen::VectorXd& x0, double t0,
         const py::object& thrust_times, double initial_step, std::size_t max_rejections,
         double normalize_tolerance, const std::string& actuators, double time_constant,
         double max_thrust) {
        SimArgs a;
        a.thrust = thrust_from_python(thrust, thrust_times, t0, dt);
        a.t0 = t0;
        a.duration = duration;
        a.dt = dt;
        a.stepper = stepper;
        a.rtol = rtol;
        a.atol = atol;
        a.x0 = x0;
        a.options.initial_step = initial_step;
        a.options.max_rejections = max_rejections;
        a.options.normalize_tolerance = normalize_tolerance;
        a.actuators = actuators;
        a.time_constant = time_constant;
        a.max_thrust = max_thrust;
        SimOut out;
        {
          py::gil_scoped_release release;
          out = model.simulate(a);
        }
        return sim_dict(out);
      },
      py::arg("model"), py::arg("thrust"), py::arg("duration"), py::arg("dt"), py::arg("stepper"),
      py::arg("rtol"), py::arg("atol"), py::arg("x0"), py::arg("t0"), py::arg("thrust_times"),
      py::arg("initial_step"), py::arg("max_rejections"), py::arg("normalize_tolerance"),
      py::arg("actuators"), py::arg("time_constant"), py::arg("max_thrust"),
      "Core of lumbricus.simulate (use that): runs simulate() in C++ and returns a dict of "
      "numpy arrays.");
}

#endif  // LUMBRICUS_PY_BIND

}  // namespace lumbricus::python
