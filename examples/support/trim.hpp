#pragma once
// The maneuver tool's --trim: the steady state of a model of the fang2021 robot, as printable
// lines (lumbricus::analysis::trim and format_trim). Not part of the library.

#include <string>
#include <vector>

#include <lumbricus/analysis.hpp>

#include "swim.hpp"

namespace swim {

/// The steady state (trim) of a model for the options' thrust and current, as printable lines.
template <class Model>
std::vector<std::string> trim_lines(const Options& o) {
  using namespace lumbricus;
  const Current<double> current{Vector3<double>(o.current[0], o.current[1], o.current[2])};
  const Model model(presets::fang2021<double>(), current);
  const auto r = analysis::trim(model, Vector4<double>(o.thrust[0], o.thrust[1], o.thrust[2], o.thrust[3]));
  return analysis::format_trim(r);
}

/// trim_lines() for the model named as the maneuver tool spells it.
inline std::vector<std::string> trim_named(const std::string& model, const Options& o) {
  using namespace lumbricus;
  if (model == "surge") return trim_lines<Surge<>>(o);
  if (model == "heave") return trim_lines<Heave<>>(o);
  if (model == "surge-yaw") return trim_lines<SurgeYaw<>>(o);
  if (model == "planar") return trim_lines<Planar<>>(o);
  if (model == "vertical") return trim_lines<Vertical<>>(o);
  if (model == "six-dof") return trim_lines<SixDof<>>(o);
  return trim_lines<SixDof<double, QuaternionAttitude>>(o);
}

}  // namespace swim
