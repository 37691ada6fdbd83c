#pragma once
// The maneuver tool's --trim: the steady state of a model of the fang2021 robot, as printable
// lines (lumbricus::analysis::trim and format_trim of trim_report.hpp), compiled once in
// trim.cpp. Not part of the library.

#include <string>
#include <vector>

#include "swim.hpp"

namespace swim {

/// The steady state (trim) of the model named as the maneuver tool spells it, for the options'
/// thrust and current, as printable lines; invalid_parameter("model") for an unknown name.
std::vector<std::string> trim_named(const std::string& model, const Options& o);

}  // namespace swim
