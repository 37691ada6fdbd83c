// The vehicle from Python: the fang2021 preset, a vehicle from a dict (the C++ parts as nested
// dicts, the paper's damping names as keys) and back, its matrices as numpy arrays.
#include <lumbricus/presets/fang2021.hpp>
#ifdef LUMBRICUS_PY_JSON
#include <lumbricus/external/json/vehicle_file.hpp>
#endif

#include "common.hpp"

namespace lumbricus::python {

namespace {

using Mat = Eigen::MatrixXd;

// The keys a dict may hold; anything else is an error naming the key.
void require_keys(const py::dict& d, const char* where, std::initializer_list<const char*> keys) {
  for (const auto& item : d) {
    const std::string k = py::str(item.first);
    bool ok = false;
    std::string known;
    for (const char* key : keys) {
      ok = ok || k == key;
      known += (known.empty() ? "" : ", ") + std::string(key);
    }
    if (!ok)
      throw invalid_parameter(
          std::string(where) + k,
          "is not a field of the vehicle dict (" + std::string(where) + " holds " + known + ")");
  }
}

py::dict section(const py::dict& d, const char* key) {
  if (!d.contains(key)) return py::dict();
  const py::object o = d[key];
  if (!py::isinstance<py::dict>(o)) throw invalid_parameter(key, "must be a dict");
  return o.cast<py::dict>();
}

double number(const py::handle& o, const std::string& name) {
  try {
    return o.cast<double>();
  } catch (const py::cast_error&) {
    throw invalid_parameter(name, "must be a number");
  }
}

// A matrix of rows x cols from a nested list / array, or its diagonal from a vector of `rows`.
Mat matrix(const py::handle& o, int rows, int cols, const std::string& name, bool diagonal) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a) throw invalid_parameter(name, "must be an array of numbers");
  if (diagonal && a.ndim() == 1 && a.shape(0) == rows) {
    Mat m = Mat::Zero(rows, rows);
    for (int i = 0; i < rows; ++i) m(i, i) = a.data()[i];
    return m;
  }
  if (a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols)
    return Eigen::Map<const RowMatrix>(a.data(), rows, cols);
  if (cols == 1 && a.ndim() == 1 && a.shape(0) == rows)
    return Eigen::Map<const Eigen::VectorXd>(a.data(), rows);
  throw invalid_parameter(
      name, "must be " + std::to_string(rows) + " x " + std::to_string(cols) +
                (diagonal ? " (or its " + std::to_string(rows) + " diagonal values)" : ""));
}

Eigen::Vector3d vec3(const py::dict& d, const char* key, const std::string& name) {
  if (!d.contains(key)) return Eigen::Vector3d::Zero();
  return matrix(d[key], 3, 1, name, false);
}

py::dict damping_dict(const Damping<double>& d) {
  py::dict out;
  for (const auto& e : Damping<double>::table()) out[py::str(std::string(e.name))] = d.*(e.member);
  return out;
}

Damping<double> damping_with(Damping<double> d, const py::dict& values) {
  for (const auto& item : values) {
    const std::string k = py::str(item.first);
    d.set(k, number(item.second, k));
  }
  return d;
}

VehicleD from_dict(const py::dict& d) {
  require_keys(d, "", {"rigid_body", "added_mass", "damping", "restoring", "thrusters"});
  if (!d.contains("rigid_body")) throw invalid_parameter("rigid_body", "is required");
  if (!d.contains("thrusters")) throw invalid_parameter("thrusters", "is required");
  const py::dict rb = section(d, "rigid_body");
  require_keys(rb, "rigid_body.", {"mass", "inertia", "r_g"});
  if (!rb.contains("mass")) throw invalid_parameter("rigid_body.mass", "is required");
  if (!rb.contains("inertia")) throw invalid_parameter("rigid_body.inertia", "is required");
  const Matrix3<double> I = matrix(rb["inertia"], 3, 3, "rigid_body.inertia", true);
  const RigidBody<double> body(number(rb["mass"], "rigid_body.mass"), I,
                               vec3(rb, "r_g", "rigid_body.r_g"));
  const AddedMass<double> ma =
      d.contains("added_mass")
          ? AddedMass<double>(Matrix6<double>(matrix(d["added_mass"], 6, 6, "added_mass", true)))
          : AddedMass<double>();
  const Damping<double> damping = damping_with(Damping<double>{}, section(d, "damping"));
  const py::dict rs = section(d, "restoring");
  require_keys(rs, "restoring.", {"weight", "buoyancy", "r_g", "r_b"});
  Restoring<double> g;
  if (rs.contains("weight")) g.weight = number(rs["weight"], "restoring.weight");
  if (rs.contains("buoyancy")) g.buoyancy = number(rs["buoyancy"], "restoring.buoyancy");
  g.r_g = vec3(rs, "r_g", "restoring.r_g");
  g.r_b = vec3(rs, "r_b", "restoring.r_b");
  const py::object t = d["thrusters"];
  if (py::isinstance<py::dict>(t)) {
    const py::dict td = t.cast<py::dict>();
    require_keys(td, "thrusters.", {"L_L", "L_R", "L_F", "L_B"});
    auto arm = [&](const char* k) {
      if (!td.contains(k)) throw invalid_parameter(std::string("thrusters.") + k, "is required");
      return number(td[k], std::string("thrusters.") + k);
    };
    return VehicleD(body, ma, damping, g,
                    four_propeller_layout(arm("L_L"), arm("L_R"), arm("L_F"), arm("L_B")));
  }
  const Eigen::Matrix<double, 6, 4> B = matrix(t, 6, 4, "thrusters", false);
  for (int i = 0; i < B.size(); ++i) detail::require_finite(B.data()[i], "thrusters");
  return VehicleD(body, ma, damping, g, ThrusterArray<double, 4>(B));
}

py::dict to_dict(const VehicleD& v) {
  py::dict rb, rs, d;
  rb["mass"] = v.rigid_body().mass();
  rb["inertia"] = py::cast(Mat(v.rigid_body().inertia_cg())).attr("tolist")();
  rb["r_g"] = py::cast(Eigen::VectorXd(v.rigid_body().r_g())).attr("tolist")();
  rs["weight"] = v.restoring().weight;
  rs["buoyancy"] = v.restoring().buoyancy;
  rs["r_g"] = py::cast(Eigen::VectorXd(v.restoring().r_g)).attr("tolist")();
  rs["r_b"] = py::cast(Eigen::VectorXd(v.restoring().r_b)).attr("tolist")();
  d["rigid_body"] = rb;
  d["added_mass"] = py::cast(Mat(v.added_mass().matrix())).attr("tolist")();
  d["damping"] = damping_dict(v.damping());
  d["restoring"] = rs;
  d["thrusters"] = py::cast(Mat(v.thrusters().matrix())).attr("tolist")();
  return d;
}

}  // namespace

void bind_vehicle(py::module_& m) {
  py::class_<VehicleD>(m, "Vehicle", R"(Every physical parameter of the robot (immutable):
rigid body M_RB (mass [kg], inertia about the CG in body axes [kg m^2], CG r_g [m]), added
mass M_A (6x6, the paper's positive lambda_ij), damping (the paper's coefficient names),
restoring forces (weight W, buoyancy B [N], their points r_g, r_b [m], body frame x forward,
y starboard, z down) and the thruster map tau = B f (6x4, f = F_L, F_R, F_F, F_B [N]).

Vehicle(d) / Vehicle.from_dict(d) builds one from a dict of the form to_dict() writes:
  {"rigid_body": {"mass": m, "inertia": 3x3 or [Ix, Iy, Iz], "r_g": [x, y, z]},
   "added_mass": 6x6 or its 6 diagonal values (default none),
   "damping": {"X_uu": ..., "N_r|r|": ...} (missing coefficients 0),
   "restoring": {"weight": W, "buoyancy": B, "r_g": [...], "r_b": [...]} (default 0),
   "thrusters": 6x4 matrix B, or {"L_L": .., "L_R": .., "L_F": .., "L_B": ..} (the paper's
                four-propeller layout, arms [m])}
Every value is validated as in C++ (ValueError naming the field and the rule).
Vehicle.from_json_file(path) / to_json_file(path) read and write the vehicle files of
data/vehicles/ (lumbricus::json).)")
      .def(py::init(&from_dict), py::arg("d"))
      .def_static("from_dict", &from_dict, py::arg("d"), "A vehicle from a dict (see Vehicle).")
      .def("to_dict", &to_dict,
           "The vehicle as a dict (full matrices; Vehicle.from_dict(v.to_dict()) is v).")
      .def_property_readonly(
          "damping", [](const VehicleD& v) { return damping_dict(v.damping()); },
          "the 31 damping coefficients by the paper's names (a copy; see with_damping)")
      .def(
          "with_damping",
          [](const VehicleD& v, const py::dict& values) {
            return v.with_damping(damping_with(v.damping(), values));
          },
          py::arg("values"),
          "A copy with the named damping coefficients changed, e.g. {\"X_uu\": 4.5, "
          "\"N_r|r|\": 0.3}; ValueError for an unknown name or a negative direct coefficient.")
      .def_property_readonly(
          "mass", [](const VehicleD& v) { return v.rigid_body().mass(); }, "m [kg]")
      .def_property_readonly(
          "mass_matrix", [](const VehicleD& v) { return Mat(v.mass_matrix()); },
          "M = M_RB + M_A (6x6, body frame) [kg, kg m, kg m^2]")
      .def_property_readonly(
          "rigid_body_mass_matrix",
          [](const VehicleD& v) { return Mat(v.rigid_body().mass_matrix()); }, "M_RB (6x6)")
      .def_property_readonly(
          "added_mass", [](const VehicleD& v) { return Mat(v.added_mass().matrix()); },
          "M_A (6x6), lambda_ij = -(hydrodynamic derivative)")
      .def_property_readonly(
          "thruster_matrix", [](const VehicleD& v) { return Mat(v.thrusters().matrix()); },
          "B (6x4): tau = B f [N, N m] for f = F_L, F_R, F_F, F_B [N]")
#ifdef LUMBRICUS_PY_JSON
      .def_static("from_json_file", &json::read_vehicle_file<4>, py::arg("path"),
                  R"doc(A vehicle from a vehicle file (data/vehicles/*.json; the format of
include/lumbricus/external/json/vehicle_file.hpp and docs/vehicles.md: SI units, body frame
x forward, y starboard, z down, "convention" "paper" or "fossen"), read by the C++
lumbricus::json::read_vehicle_file. Four thrusters (F_L, F_R, F_F, F_B order). Raises
InvalidParameter (a ValueError) whose .parameter is "<path>: <JSON path>", e.g.
"fang.json: damping.Y_v|v|: must be non-negative (got -3)".)doc")
      .def_static(
          "from_json",
          [](const std::string& text) { return json::read_vehicle<4>(json::parse(text)); },
          py::arg("text"),
          "A vehicle from the text of a vehicle file (see from_json_file); InvalidParameter "
          "naming the JSON path (\"(document)\" for malformed JSON, with line and column).")
      .def(
          "to_json",
          [](const VehicleD& v, const std::string& name) {
            return json::write_vehicle(v, name).dump(2) + "\n";
          },
          py::arg("name") = "",
          "The vehicle file text (lumbricus::json::write_vehicle: paper convention, matrix "
          "forms, 17 significant digits): Vehicle.from_json(v.to_json()) is v exactly.")
      .def(
          "to_json_file",
          [](const VehicleD& v, const std::string& path, const std::string& name) {
            json::write_vehicle_file(path, v, name);
          },
          py::arg("path"), py::arg("name") = "",
          "Writes the vehicle file (lumbricus::json::write_vehicle_file; the text of to_json); "
          "InvalidParameter if the file cannot be written.")
#endif
      .def("__repr__", [](const VehicleD& v) {
        return "Vehicle(mass=" + detail::to_string_value(v.rigid_body().mass()) + " kg)";
      });

  py::module_ p = m.def_submodule("_presets", "The paper's robot (Fang, He & Xu).");
  p.def("fang2021", &presets::fang2021<double>,
        "The paper's robot: rigid body, Lamb added mass, identified damping, neutral buoyancy, "
        "four propellers expanded (presets/fang2021.hpp documents every value).");
  p.def(
      "fang2021_damping", [] { return damping_dict(presets::fang2021_damping<double>()); },
      "The identified damping of the paper's robot, by paper name.");
  p.def(
      "fang2021_data",
      [] {
        using D = presets::Fang2021Data;
        py::dict d;
        d["mass"] = D::mass;
        d["Ix"] = D::Ix;
        d["Iy"] = D::Iy;
        d["Iz"] = D::Iz;
        d["gravity"] = D::gravity;
        d["length"] = D::length;
        d["diameter"] = D::diameter;
        d["propeller_span"] = D::propeller_span;
        d["vertical_arm"] = D::vertical_arm;
        d["roll_damping"] = D::roll_damping;
        d["forward_force"] = D::forward_force;
        d["forward_speed"] = D::forward_speed;
        d["sinking_force"] = D::sinking_force;
        d["sinking_speed"] = D::sinking_speed;
        d["circle_F_L"] = D::circle_F_L;
        d["circle_F_R"] = D::circle_F_R;
        d["circle_speed"] = D::circle_speed;
        d["circle_diameter"] = D::circle_diameter;
        d["cfd_circle_diameter"] = D::cfd_circle_diameter;
        d["cfd_circle_speed"] = D::cfd_circle_speed;
        d["cfd_sinking_speed"] = D::cfd_sinking_speed;
        return d;
      },
      "The paper's published numbers used by the preset [SI units].");
}

}  // namespace lumbricus::python
