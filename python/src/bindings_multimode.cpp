// The crawl -> expand -> swim transition of Fig. 10 from Python: the paper's scenario
// (fang2021_transition) with every number of its setup overridable, any swimming model with
// the surge DOF; the swimming phase with rk4 at the sample interval (as Transition::run).
#include <lumbricus/multimode/transition.hpp>
#include <lumbricus/presets/fang2021/transition.hpp>

#include "common.hpp"

namespace lumbricus::python {

template <class M>
TransitionOut ModelImpl<M>::transition(const TransitionArgs& a) const {
  if constexpr (!M::dofs::has(Dof::u)) {
    throw invalid_parameter("model",
                            "the transition leaves the pipe along its axis and needs the "
                            "surge DOF u (got '" +
                                name() + "')");
  } else {
    const Transition<M> mission(fang2021_gait::experiment_crawler<double>(), a.setup,
                                model_.vehicle(), presets::fang2021_propellers<double>(),
                                model_.current());
    const ThrustSpec& spec = a.thrust;
    auto input = [&spec](double t, const typename M::state_type& x) -> Eigen::Vector4d {
      switch (spec.kind) {
        case ThrustSpec::Kind::constant: return spec.constant;
        case ThrustSpec::Kind::table: return spec.at_time(t);
        case ThrustSpec::Kind::callable: break;
      }
      return call_thrust(spec.fn, t, x.data(), M::state_size);
    };
    const TransitionTrajectory<double> traj = mission.run(input);
    TransitionOut o;
    for (const auto& s : traj.samples) {
      o.t.push_back(s.t);
      o.x.push_back(s.position(0));
      o.y.push_back(s.position(1));
      o.z.push_back(s.position(2));
      o.heading.push_back(s.heading);
      o.u.push_back(s.u);
      o.speed.push_back(s.speed);
      o.deployment.push_back(s.deployment);
      o.module_x.push_back(s.module_x);
      o.mode.emplace_back(to_string(s.mode));
    }
    o.exit_time = traj.exit_time;
    o.expanded_time = traj.expanded_time;
    o.end_time = traj.end_time;
    o.exit_index = traj.exit_index;
    o.expanded_index = traj.expanded_index;
    o.crawl_speed = mission.crawl().average_speed();
    return o;
  }
}

#define LUMBRICUS_PY_INSTANTIATE(M) \
  template TransitionOut ModelImpl<M>::transition(const TransitionArgs&) const;
LUMBRICUS_PY_MODELS(LUMBRICUS_PY_INSTANTIATE)
#undef LUMBRICUS_PY_INSTANTIATE

#ifdef LUMBRICUS_PY_BIND

void bind_multimode(py::module_& m) {
  namespace ft = fang2021_transition;
  m.def(
      "_transition",
      [](const AnyModel& model, const py::object& thrust, double swim_duration,
         double sample_interval, double expansion_time, double pipe_mouth, double head_start,
         double station, double origin, double body_length) {
        TransitionArgs a;
        a.setup = ft::setup<double>(swim_duration, sample_interval);
        a.setup.expansion_time = expansion_time;
        a.setup.pipe_mouth = pipe_mouth;
        a.setup.head_start = head_start;
        a.setup.station = station;
        a.setup.origin = origin;
        a.setup.body_length = body_length;
        a.thrust = thrust_from_python(thrust, py::none(), 0.0, sample_interval);
        TransitionOut o;
        {
          py::gil_scoped_release release;
          o = model.transition(a);
        }
        auto arr = [](const std::vector<double>& v) {
          return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
        };
        py::dict d;
        d["t"] = arr(o.t);
        d["x"] = arr(o.x);
        d["y"] = arr(o.y);
        d["z"] = arr(o.z);
        d["heading"] = arr(o.heading);
        d["u"] = arr(o.u);
        d["speed"] = arr(o.speed);
        d["deployment"] = arr(o.deployment);
        d["module_x"] = arr(o.module_x);
        d["mode"] = o.mode;
        d["exit_time"] = o.exit_time;
        d["expanded_time"] = o.expanded_time;
        d["end_time"] = o.end_time;
        d["exit_index"] = o.exit_index;
        d["expanded_index"] = o.expanded_index;
        d["crawl_speed"] = o.crawl_speed;
        return d;
      },
      py::arg("model"), py::arg("thrust") = ft::forward_forces<double>(),
      py::arg("swim_duration") = ft::swim_duration,
      py::arg("sample_interval") = ft::sample_interval,
      py::arg("expansion_time") = ft::expansion_time, py::arg("pipe_mouth") = ft::pipe_mouth,
      py::arg("head_start") = ft::head_start, py::arg("station") = ft::station,
      py::arg("origin") = ft::origin, py::arg("body_length") = ft::body_length,
      "Core of lumbricus.transition (use that).");
}

#endif  // LUMBRICUS_PY_BIND

}  // namespace lumbricus::python
