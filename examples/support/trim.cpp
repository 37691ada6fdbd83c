// swim::trim_named: analysis::trim for every model of the maneuver tool, compiled once.
#include "trim.hpp"

#include <lumbricus/analysis.hpp>

#include "trim_report.hpp"

namespace swim {
namespace {

template <class Model>
std::vector<std::string> trim_lines(const Options& o) {
  using namespace lumbricus;
  const Current<double> current{Vector3<double>(o.current[0], o.current[1], o.current[2])};
  const RunVehicle v = load_vehicle(o.vehicle);
  const Model model(v.body, current);
  const auto r = analysis::trim(model, thrust_load(v, o));
  return format_trim(r);
}

}  // namespace

std::vector<std::string> trim_named(const std::string& model, const Options& o) {
  const auto lines =
      with_model(model, [&]<class M>(std::type_identity<M>) { return trim_lines<M>(o); });
  if (!lines) throw lumbricus::invalid_parameter("model", "unknown model '" + model + "'");
  return *lines;
}

}  // namespace swim
