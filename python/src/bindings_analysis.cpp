// The analysis module from Python: trim (steady states), trim sweeps, the Fig. 13 turning map
// (2-D numpy arrays) and damping identification, all in C++ with the GIL released.
#include <cstdint>

#include "../../examples/support/trim_report.hpp"
#include "common.hpp"

namespace lumbricus::python {

namespace {

template <class M>
TrimOut to_trim_out(const analysis::TrimResult<M>& r) {
  TrimOut o;
  o.status = analysis::to_string(r.status);
  o.message = r.message;
  o.stability = analysis::to_string(r.stability);
  o.velocity = r.velocity;
  o.residual = r.residual;
  o.state = r.state;
  o.nu = r.nu;
  o.jacobian = r.jacobian;
  o.eigenvalues = r.eigenvalues;
  o.residual_norm = r.residual_norm;
  o.tolerance = r.tolerance;
  o.iterations = r.iterations;
  o.turning = r.turning;
  o.pose_independent = r.pose_independent;
  o.lines = swim::format_trim(r);
  return o;
}

}  // namespace

template <class M>
TrimOut ModelImpl<M>::trim(const Eigen::Vector4d& f, const analysis::TrimOptions& o) const {
  return to_trim_out(analysis::trim(model_, f, o));
}

template <class M>
std::vector<TrimOut> ModelImpl<M>::trim_sweep(const std::vector<Eigen::Vector4d>& forces,
                                              const analysis::SweepOptions& o) const {
  const std::vector<typename M::force_type> f(forces.begin(), forces.end());
  const auto results = analysis::trim_sweep(model_, f, o);
  std::vector<TrimOut> out;
  out.reserve(results.size());
  for (const auto& r : results) out.push_back(to_trim_out(r));
  return out;
}

template <class M>
analysis::TurningMap ModelImpl<M>::turning_map(std::vector<double> F_L, std::vector<double> F_R,
                                               const analysis::SweepOptions& o, double F_F,
                                               double F_B) const {
  if constexpr (M::dofs::has(Dof::r)) {
    return analysis::turning_map(model_, std::move(F_L), std::move(F_R), o, F_F, F_B);
  } else {
    throw invalid_parameter("model", "a turning map needs a model with the yaw DOF r (got '" +
                                         name() + "': use surge-yaw, planar or six-dof)");
  }
}

template <class M>
analysis::IdentificationResult ModelImpl<M>::identify(
    const std::vector<analysis::SteadyTrial>& trials, const std::vector<std::string>& names,
    const analysis::IdentificationOptions& o) const {
  return analysis::identify_damping(model_, trials, names, o);
}

#define LUMBRICUS_PY_INSTANTIATE(M)                                                                \
  template TrimOut ModelImpl<M>::trim(const Eigen::Vector4d&, const analysis::TrimOptions&) const; \
  template std::vector<TrimOut> ModelImpl<M>::trim_sweep(const std::vector<Eigen::Vector4d>&,      \
                                                         const analysis::SweepOptions&) const;     \
  template analysis::TurningMap ModelImpl<M>::turning_map(                                         \
      std::vector<double>, std::vector<double>, const analysis::SweepOptions&, double, double)     \
      const;                                                                                       \
  template analysis::IdentificationResult ModelImpl<M>::identify(                                  \
      const std::vector<analysis::SteadyTrial>&, const std::vector<std::string>&,                  \
      const analysis::IdentificationOptions&) const;
LUMBRICUS_PY_MODELS(LUMBRICUS_PY_INSTANTIATE)
#undef LUMBRICUS_PY_INSTANTIATE

#ifdef LUMBRICUS_PY_BIND

namespace {

analysis::TrimOptions trim_options(const py::object& eta, int max_iterations,
                                   double residual_tolerance, double jacobian_step,
                                   double divergence_limit, double stability_margin,
                                   double zero_speed, double zero_rate) {
  analysis::TrimOptions o;
  if (!eta.is_none()) o.eta = eta.cast<Vector6<double>>();
  o.max_iterations = max_iterations;
  o.residual_tolerance = residual_tolerance;
  o.jacobian_step = jacobian_step;
  o.divergence_limit = divergence_limit;
  o.stability_margin = stability_margin;
  o.zero_speed = zero_speed;
  o.zero_rate = zero_rate;
  return o;
}

py::dict turning_dict(const analysis::TurningState& t) {
  py::dict d;
  d["category"] = analysis::to_string(t.category);
  d["direction"] = analysis::to_string(t.direction);
  d["speed"] = t.speed;
  d["yaw_rate"] = t.yaw_rate;
  d["diameter"] = t.diameter;
  d["log10_diameter"] = t.log10_diameter;
  return d;
}

Eigen::Vector4d forces4(const py::object& f, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(f);
  if (!a || a.ndim() != 1 || a.shape(0) != 4)
    throw invalid_parameter(what, "must be 4 forces F_L, F_R, F_F, F_B [N]");
  return Eigen::Map<const Eigen::Vector4d>(a.data());
}

#define LUMBRICUS_PY_TRIM_ARGS                                           \
  py::arg("eta") = py::none(), py::arg("max_iterations") = 100,          \
  py::arg("residual_tolerance") = -1.0, py::arg("jacobian_step") = -1.0, \
  py::arg("divergence_limit") = 1e4, py::arg("stability_margin") = -1.0, \
  py::arg("zero_speed") = 1e-9, py::arg("zero_rate") = 1e-9

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("linspace", &analysis::linspace, py::arg("a"), py::arg("b"), py::arg("n"),
        "n equally spaced values from a to b inclusive, a + i (b - a) / (n - 1), with exact 0 "
        "and exact -v[i] = v[n-1-i] on symmetric ranges (the grids of the C++ sweeps).");
  py::class_<TrimOut>(m, "TrimResult",
                      "The steady state of a model under constant propeller forces, or why "
                      "there is none. Velocities body frame [m/s, rad/s]; the Jacobian "
                      "d(nu_a_dot)/d(nu_a) [1/s] of the active velocity equations.")
      .def_readonly("status", &TrimOut::status,
                    "'converged', 'no_steady_state', 'not_converged' or 'not_stationary'")
      .def_property_readonly(
          "converged", [](const TrimOut& t) { return t.status == "converged"; },
          "True for a usable steady state")
      .def_readonly("message", &TrimOut::message, "why there is none; or a note")
      .def_readonly("stability", &TrimOut::stability,
                    "'stable', 'marginal', 'unstable' or 'unknown' (eigenvalues of the Jacobian)")
      .def_readonly("velocity", &TrimOut::velocity,
                    "active steady velocities in the model's DOF order [m/s, rad/s]")
      .def_readonly("nu", &TrimOut::nu, "full body velocity [u v w p q r] [m/s, rad/s], (6,)")
      .def_readonly("state", &TrimOut::state, "model state: reference pose + steady velocities")
      .def_readonly("residual", &TrimOut::residual, "nu_a_dot at the solution [m/s^2, rad/s^2]")
      .def_readonly("residual_norm", &TrimOut::residual_norm, "|residual|_inf")
      .def_readonly("tolerance", &TrimOut::tolerance, "absolute residual tolerance used")
      .def_readonly("iterations", &TrimOut::iterations, "Newton iterations, all starts")
      .def_readonly("jacobian", &TrimOut::jacobian, "velocity Jacobian [1/s], (n, n)")
      .def_readonly("eigenvalues", &TrimOut::eigenvalues,
                    "eigenvalues of the Jacobian [1/s], complex (n,)")
      .def_property_readonly(
          "turning", [](const TrimOut& t) { return turning_dict(t.turning); },
          "horizontal turning circle: category, direction, speed V = sqrt(u^2+v^2) [m/s], "
          "yaw_rate r [rad/s], diameter D = 2V/|r| [m] (inf straight, 0 spinning), "
          "log10_diameter")
      .def_readonly("pose_independent", &TrimOut::pose_independent,
                    "velocity equations independent of the pose (g = 0, no current)")
      .def_readonly("lines", &TrimOut::lines, "printable lines, the maneuver --trim output")
      .def("__repr__", [](const TrimOut& t) {
        std::string s = "TrimResult(";
        for (std::size_t i = 0; i < t.lines.size(); ++i) s += (i ? "; " : "") + t.lines[i];
        return s + ")";
      });

  m.def(
      "trim",
      [](const AnyModel& model, const py::object& thrust, const py::object& eta, int max_it,
         double rtol, double h, double lim, double margin, double zs, double zr) {
        const Eigen::Vector4d f = forces4(thrust, "thrust");
        const auto o = trim_options(eta, max_it, rtol, h, lim, margin, zs, zr);
        py::gil_scoped_release release;
        return model.trim(f, o);
      },
      py::arg("model"), py::arg("thrust"), LUMBRICUS_PY_TRIM_ARGS,
      R"(The steady state of a swimming model under constant propeller forces (analysis::trim).

Solves 0 = nu_a_dot = M_aa^-1 (tau(f) - C(nu) nu - D(nu_r) nu_r - g(eta))_a for the active
velocities by globalised Newton (line search, Levenberg-Marquardt fallback, pseudo-transient
continuation towards a stable state) at the reference pose eta (global, m and rad; only the
attitude matters, and only with restoring forces or a current).

thrust: F_L, F_R, F_F, F_B [N]. Tolerances left negative are chosen from the scalar type.
Returns a TrimResult; raises ValueError for non-finite forces or bad options.)");

  m.def(
      "trim_sweep",
      [](const AnyModel& model,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& forces,
         unsigned threads, const py::object& eta, int max_it, double rtol, double h, double lim,
         double margin, double zs, double zr) {
        if (forces.ndim() != 2 || forces.shape(1) != 4)
          throw invalid_parameter("forces", "must be an (n, 4) array of F_L, F_R, F_F, F_B [N]");
        std::vector<Eigen::Vector4d> f;
        for (py::ssize_t k = 0; k < forces.shape(0); ++k)
          f.emplace_back(Eigen::Map<const Eigen::Vector4d>(forces.data() + 4 * k));
        analysis::SweepOptions o;
        o.threads = threads;
        o.trim = trim_options(eta, max_it, rtol, h, lim, margin, zs, zr);
        py::gil_scoped_release release;
        return model.trim_sweep(f, o);
      },
      py::arg("model"), py::arg("forces"), py::arg("threads") = 0u, LUMBRICUS_PY_TRIM_ARGS,
      "trim() at every row of an (n, 4) force array, on `threads` threads (0: all cores); "
      "bit-identical whatever the thread count. Returns a list of TrimResult.");

  m.def(
      "_turning_map",
      [](const AnyModel& model, std::vector<double> F_L, std::vector<double> F_R, double F_F,
         double F_B, unsigned threads, const py::object& eta, int max_it, double rtol, double h,
         double lim, double margin, double zs, double zr) {
        analysis::SweepOptions o;
        o.threads = threads;
        o.trim = trim_options(eta, max_it, rtol, h, lim, margin, zs, zr);
        analysis::TurningMap map;
        {
          py::gil_scoped_release release;
          map = model.turning_map(std::move(F_L), std::move(F_R), o, F_F, F_B);
        }
        const auto nL = static_cast<py::ssize_t>(map.F_L.size());
        const auto nR = static_cast<py::ssize_t>(map.F_R.size());
        auto grid = [&](auto get) {
          py::array_t<double> a({nR, nL});
          double* p = a.mutable_data();
          for (std::size_t k = 0; k < map.cells.size(); ++k) p[k] = get(map.cells[k]);
          return a;
        };
        // Categories as int8 codes with their names (numpy builds str arrays from them).
        auto codes = [&](auto get, int count, auto name_of) {
          py::array_t<std::int8_t> a({nR, nL});
          std::int8_t* p = a.mutable_data();
          for (std::size_t k = 0; k < map.cells.size(); ++k)
            p[k] = static_cast<std::int8_t>(get(map.cells[k]));
          py::list names;
          for (int i = 0; i < count; ++i) names.append(name_of(i));
          return py::make_tuple(a, py::tuple(names));
        };
        using C = analysis::TurningMapCell;
        namespace a = analysis;
        py::dict d;
        d["F_L"] = py::array_t<double>(nL, map.F_L.data());
        d["F_R"] = py::array_t<double>(nR, map.F_R.data());
        d["u"] = grid([](const C& c) { return c.u; });
        d["v"] = grid([](const C& c) { return c.v; });
        d["r"] = grid([](const C& c) { return c.r; });
        d["speed"] = grid([](const C& c) { return c.turning.speed; });
        d["diameter"] = grid([](const C& c) { return c.turning.diameter; });
        d["log10_diameter"] = grid([](const C& c) { return c.turning.log10_diameter; });
        d["status"] = codes([](const C& c) { return static_cast<int>(c.status); }, 4,
                            [](int i) { return a::to_string(static_cast<a::TrimStatus>(i)); });
        d["category"] = codes([](const C& c) { return static_cast<int>(c.turning.category); }, 5,
                              [](int i) { return a::to_string(static_cast<a::TurnCategory>(i)); });
        d["direction"] =
            codes([](const C& c) { return static_cast<int>(c.turning.direction); }, 3,
                  [](int i) { return a::to_string(static_cast<a::TurnDirection>(i)); });
        d["stability"] = codes([](const C& c) { return static_cast<int>(c.stability); }, 4,
                               [](int i) { return a::to_string(static_cast<a::Stability>(i)); });
        return d;
      },
      py::arg("model"), py::arg("F_L"), py::arg("F_R"), py::arg("F_F"), py::arg("F_B"),
      py::arg("threads"), LUMBRICUS_PY_TRIM_ARGS, "Core of lumbricus.turning_map (use that).");

  py::class_<analysis::SteadyTrial>(
      m, "SteadyTrial",
      "One steady-state trial: constant propeller forces in [N], the steady body velocity out "
      "[m/s, rad/s], and which DOF equations (u v w p q r) it informs.")
      .def(py::init([](const Eigen::Vector4d& forces, const Vector6<double>& nu,
                       const std::vector<bool>& equations, double weight, std::string label) {
             analysis::SteadyTrial t;
             t.forces = forces;
             t.nu = nu;
             if (equations.size() != 6)
               throw invalid_parameter("equations", "must be 6 flags, one per DOF u v w p q r");
             for (std::size_t i = 0; i < 6; ++i) t.equations[i] = equations[i];
             t.weight = weight;
             t.label = std::move(label);
             return t;
           }),
           py::arg("forces"), py::arg("nu"), py::arg("equations"), py::arg("weight") = 1.0,
           py::arg("label") = "trial")
      .def_readwrite("forces", &analysis::SteadyTrial::forces, "F_L, F_R, F_F, F_B [N]")
      .def_readwrite("nu", &analysis::SteadyTrial::nu, "steady body velocity [m/s, rad/s]")
      .def_readwrite("equations", &analysis::SteadyTrial::equations,
                     "DOF equations (u v w p q r) this trial contributes")
      .def_readwrite("weight", &analysis::SteadyTrial::weight, "weight of its equations (> 0)")
      .def_readwrite("label", &analysis::SteadyTrial::label, "name in reports");
  m.def("forward_trial", &analysis::forward_trial, py::arg("X_T"), py::arg("u"),
        py::arg("label") = "forward",
        "A straight forward run: F_L = F_R = X_T / 2 [N], steady surge u [m/s]; informs the X "
        "equation (Fig. 12c: 0.6 N -> 0.374 m/s).");
  m.def("sinking_trial", &analysis::sinking_trial, py::arg("Z_T"), py::arg("w"),
        py::arg("label") = "sinking",
        "A straight sinking run: F_F = F_B = Z_T / 2 [N], steady heave w [m/s] (z down); informs "
        "the Z equation (Fig. 12d: 2 N -> 0.234 m/s).");
  m.def("circle_trial", &analysis::circle_trial, py::arg("F_L"), py::arg("F_R"), py::arg("speed"),
        py::arg("diameter"), py::arg("use_surge") = true, py::arg("label") = "circle",
        "A steady circle from its tangential speed V [m/s] and diameter D [m] (sway suppressed): "
        "u = V, r = +-2V/D; informs N (and X if use_surge). Fig. 12a/b: 10 N, -5 N -> 1.079 m/s, "
        "1.733 m.");
  m.def("circle_trial_rate", &analysis::circle_trial_rate, py::arg("F_L"), py::arg("F_R"),
        py::arg("u"), py::arg("r"), py::arg("use_surge") = true, py::arg("label") = "circle",
        "A steady circle from surge u [m/s] and yaw rate r [rad/s] (sway suppressed).");

  using IR = analysis::IdentificationResult;
  py::class_<IR>(m, "IdentificationResult",
                 "Fitted damping coefficients with the fit's residuals and conditioning, or why "
                 "the trials do not determine them.")
      .def_property_readonly(
          "status", [](const IR& r) { return analysis::to_string(r.status); },
          "'ok', 'underdetermined', 'rank_deficient' or 'not_finite'")
      .def_property_readonly("ok", &IR::ok, "True when the coefficients were determined")
      .def_readonly("message", &IR::message, "the reason when not ok")
      .def_readonly("names", &IR::names, "fitted coefficients, paper names")
      .def_readonly("values", &IR::values, "their fitted values")
      .def_readonly("standard_errors", &IR::standard_errors,
                    "sqrt(diag(s^2 (A^T A)^-1)), s^2 = |r|^2 / dof (0 when dof = 0)")
      .def_readonly("design", &IR::design, "weighted design matrix A (rows: equations)")
      .def_readonly("rhs", &IR::rhs, "weighted right-hand side b")
      .def_readonly("residuals", &IR::residuals, "A x - b per equation")
      .def_readonly("relative_residuals", &IR::relative_residuals, "residual / |b| per equation")
      .def_readonly("equation_labels", &IR::equation_labels, "'label: X' per row")
      .def_readonly("rms_residual", &IR::rms_residual, "sqrt(mean(residuals^2))")
      .def_readonly("condition_number", &IR::condition_number, "sigma_max / sigma_min of A")
      .def_readonly("scaled_condition_number", &IR::scaled_condition_number,
                    "the same with unit-norm columns (identifiability)")
      .def_readonly("rank", &IR::rank, "numerical rank of the scaled design matrix")
      .def_readonly("degrees_of_freedom", &IR::degrees_of_freedom, "equations - coefficients")
      .def_readonly("physical", &IR::physical, "every fitted direct coefficient >= 0")
      .def_property_readonly(
          "damping",
          [](const IR& r) {
            py::dict d;
            for (const auto& e : Damping<double>::table())
              d[py::str(std::string(e.name))] = r.damping.*(e.member);
            return d;
          },
          "the prior damping with the fitted values in place, by paper name")
      .def("value", &IR::value, py::arg("name"), "the fitted value of a coefficient by name")
      .def(
          "as_dict",
          [](const IR& r) {
            py::dict d;
            if (r.ok())
              for (std::size_t i = 0; i < r.names.size(); ++i)
                d[py::str(r.names[i])] = r.values(static_cast<Eigen::Index>(i));
            return d;
          },
          "the fitted coefficients {name: value} (empty when not ok)");

  m.def(
      "identify_damping",
      [](const AnyModel& prior, const std::vector<analysis::SteadyTrial>& trials,
         const std::vector<std::string>& coefficients, double rank_tolerance,
         const py::object& eta) {
        analysis::IdentificationOptions o;
        o.rank_tolerance = rank_tolerance;
        if (!eta.is_none()) o.eta = eta.cast<Vector6<double>>();
        py::gil_scoped_release release;
        return prior.identify(trials, coefficients, o);
      },
      py::arg("prior"), py::arg("trials"), py::arg("coefficients"),
      py::arg("rank_tolerance") = 1e-10, py::arg("eta") = py::none(),
      R"(Fits damping coefficients (paper names, e.g. "X_uu", "Z_w|w|", "N_r|r|") by weighted
linear least squares from steady trials (analysis::identify_damping).

prior: the model whose other physics (mass, added mass, thrusters, other damping) holds.
Refused (status, message) when the trials do not determine the coefficients; ValueError for an
unknown or repeated name, no trial, a bad weight or an equation of a DOF the model lacks.)");
}

#endif  // LUMBRICUS_PY_BIND

}  // namespace lumbricus::python
