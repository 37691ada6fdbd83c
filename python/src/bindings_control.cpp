// Sampled-data control from Python (integration/sampled.hpp, control/): a Python controller
// called once per sample period with its output held (simulate_sampled), and the built-in
// autopilots (sensors -> autopilots -> thrust allocation -> propellers, control/autopilot.hpp)
// running entirely in C++ with the GIL released, composed as the autopilot tool composes them.
#include <cmath>
#include <type_traits>

#include <lumbricus/control/autopilot.hpp>
#include <lumbricus/control/autopilot_setup.hpp>
#include <lumbricus/integration/sampled.hpp>

#include "common.hpp"

namespace lumbricus::python {

namespace impl {

// A Python controller f(t, x) -> 4 forces [N] (called with the GIL, checked by call_thrust).
// (Not in an anonymous namespace: it is part of the type of an exported template.)
template <class State>
struct PyController {
  const py::object* fn;
  Eigen::Vector4d operator()(double t, const State& x) const {
    return call_thrust(*fn, t, x.data(), static_cast<int>(x.size()));
  }
};

// The models the autopilot tool runs (autopilot --model).
template <class M>
inline constexpr bool autopilot_model =
    std::is_same_v<M, SixDof<>> || std::is_same_v<M, SixDofQuat> || std::is_same_v<M, Planar<>> ||
    std::is_same_v<M, Vertical<>>;

}  // namespace impl

template <class M>
SimOut ModelImpl<M>::simulate_sampled(const SampledArgs& a) const {
  const state_type x0 = to_state(a.x0, "x0");
  for (int i = 0; i < x0.size(); ++i) detail::require_finite(x0(i), "x0");
  detail::require_finite(a.t0, "t0");
  detail::require_positive(a.duration, "duration");
  detail::require_positive(a.period, "period");
  if (a.duration / a.period > 1e8)
    throw invalid_parameter("period", "gives more than 1e8 samples for this duration");
  SimOut out;
  out.state_names = state_names_of<M>();
  const auto n = static_cast<std::size_t>(std::ceil(a.duration / a.period - 1e-9)) + 1;
  out.t.reserve(n);
  out.columns.reserve(12 * n);
  out.states.reserve(n * static_cast<std::size_t>(M::state_size));
  out.thrust.reserve(4 * n);
  auto observer = [&](const state_type& x, double t, const Eigen::Vector4d& u) {
    record(out, t, M::pose(x), model_.velocity(x, t), x);  // u..r over ground
    for (int i = 0; i < 4; ++i) out.thrust.push_back(u(i));
  };
  SampledOptions so;
  so.step = a.step;
  so.simulation = a.options;
  impl::PyController<state_type> controller{&a.controller};
  // rk4 (the autopilot tool's integrator): the same stepper instantiation serves both.
  const auto r = lumbricus::simulate_sampled(model_, controller, steppers::rk4<M>{}, x0, a.t0,
                                             a.t0 + a.duration, a.period, observer, so);
  out.steps = r.steps;
  out.samples = r.samples;
  out.final_time = r.time;
  return out;
}

template <class M>
SimOut ModelImpl<M>::autopilot(const AutopilotArgs& a) const {
  if constexpr (!impl::autopilot_model<M>) {
    throw invalid_parameter("model",
                            "the autopilots run on six-dof|six-dof-quat|planar|vertical "
                            "(the autopilot tool's models; got '" +
                                name() + "')");
  } else {
    namespace ctl = lumbricus::control;
    detail::require_positive(a.duration, "duration");
    detail::require_positive(a.rate, "rate");
    detail::require_positive(a.step, "step");
    detail::require_positive(a.max_thrust, "max_thrust");
    if (!a.speed && !a.heading && !a.depth)
      throw invalid_parameter("speed", "at least one of speed, heading, depth is required");
    if (1.0 / a.rate > a.duration)
      throw invalid_parameter("rate", "gives no sample within duration");
    if (a.step > 1.0 / a.rate)
      throw invalid_parameter("step", "must not exceed the sample period 1 / rate");
    for (const auto& [v, what] : {std::pair{a.speed, "speed"}, std::pair{a.heading, "heading"},
                                  std::pair{a.depth, "depth"}})
      if (v) detail::require_finite(*v, what);
    const bool yaw = M::dofs::has(Dof::r), heave = M::dofs::has(Dof::w);
    if (a.heading && !yaw)
      throw invalid_parameter("heading", "the " + name() + " model has no yaw");
    if (a.depth && !heave)
      throw invalid_parameter("depth", "the " + name() + " model has no heave");
    // As the autopilot tool: every DOF the model can control is held at its start value unless
    // commanded, by the autopilots placed at the cruise speed on the vehicle in still water
    // (control::make_autopilot, the tool's set-up: the two runs agree to the last digit).
    const M& m = model_;
    const M still(m.vehicle());
    ctl::Setpoint sp;
    sp.speed = a.speed.value_or(0.0);
    sp.heading = a.heading.value_or(0.0);
    sp.depth = a.depth.value_or(0.0);
    const auto [alloc, ap] =
        ctl::make_autopilot(still, sp.speed, Eigen::Vector4d::Constant(-a.max_thrust),
                            Eigen::Vector4d::Constant(a.max_thrust));
    const ctl::Sensors sensors =
        a.seed ? ctl::Sensors(ctl::SensorSpec::typical(), *a.seed) : ctl::Sensors{};
    ctl::AutopilotLoop<M> loop(ap, alloc, sensors, 1.0 / a.rate, sp);
    SimOut out;
    out.state_names = state_names_of<M>();
    auto observe = [&](const state_type& x, double t, const Eigen::Vector4d& f) {
      // u..r as the autopilot tool's CSV: the velocity over ground, the values as they are.
      record(out, t, M::pose(x), m.velocity(x, t), x, false);
      for (int i = 0; i < 4; ++i) out.thrust.push_back(f(i));
      out.references.push_back(loop.setpoint().heading);
      out.references.push_back(loop.setpoint().depth);
      out.references.push_back(loop.setpoint().speed);
    };
    SampledOptions so;
    so.step = a.step;
    const auto r = lumbricus::simulate_sampled(m, loop, steppers::rk4<M>{}, M::make_state(), 0.0,
                                               a.duration, 1.0 / a.rate, observe, so);
    out.steps = r.steps;
    out.samples = r.samples;
    out.final_time = r.time;
    return out;
  }
}

#define LUMBRICUS_PY_INSTANTIATE(M)                                         \
  template SimOut ModelImpl<M>::simulate_sampled(const SampledArgs&) const; \
  template SimOut ModelImpl<M>::autopilot(const AutopilotArgs&) const;
LUMBRICUS_PY_MODELS(LUMBRICUS_PY_INSTANTIATE)
#undef LUMBRICUS_PY_INSTANTIATE

#ifdef LUMBRICUS_PY_BIND

void bind_control(py::module_& m) {
  m.def(
      "_simulate_sampled",
      [](const AnyModel& model, const py::object& controller, double duration, double period,
         double step, const Eigen::VectorXd& x0, double t0, double normalize_tolerance) {
        if (!PyCallable_Check(controller.ptr()))
          throw invalid_parameter("controller", "must be a callable f(t, x) -> 4 forces [N]");
        SampledArgs a;
        a.controller = controller;
        a.duration = duration;
        a.period = period;
        a.step = step;
        a.x0 = x0;
        a.t0 = t0;
        a.options.normalize_tolerance = normalize_tolerance;
        SimOut out;
        {
          py::gil_scoped_release release;  // the controller takes it back for each call
          out = model.simulate_sampled(a);
        }
        return sim_dict(out);
      },
      py::arg("model"), py::arg("controller"), py::arg("duration"), py::arg("period"),
      py::arg("step"), py::arg("x0"), py::arg("t0"), py::arg("normalize_tolerance"),
      "Core of lumbricus.simulate_sampled (use that): simulate_sampled() in C++.");

  m.def(
      "_autopilot",
      [](const AnyModel& model, std::optional<double> speed, std::optional<double> heading,
         std::optional<double> depth, double duration, double rate, double step, double max_thrust,
         std::optional<std::uint64_t> seed) {
        AutopilotArgs a;
        a.speed = speed;
        a.heading = heading;
        a.depth = depth;
        a.duration = duration;
        a.rate = rate;
        a.step = step;
        a.max_thrust = max_thrust;
        a.seed = seed;
        SimOut out;
        {
          py::gil_scoped_release release;
          out = model.autopilot(a);
        }
        return sim_dict(out);
      },
      py::arg("model"), py::arg("speed"), py::arg("heading"), py::arg("depth"), py::arg("duration"),
      py::arg("rate"), py::arg("step"), py::arg("max_thrust"), py::arg("seed"),
      "Core of lumbricus.autopilot (use that): the closed loop in C++.");
}

#endif  // LUMBRICUS_PY_BIND

}  // namespace lumbricus::python
