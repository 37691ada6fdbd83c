#pragma once
/// @file
/// @brief CSV output of a transition trajectory.
///
/// Format: one header line, then one line per sample, comma separated, '.' decimal point,
/// 12 significant digits:
///
///     t,mode,x,y,z,psi,u,speed,deployment,module_x
///
/// | column | meaning | unit, frame |
/// |---|---|---|
/// | t | mission time | s |
/// | mode | `crawling`, `expanding` or `swimming` | - |
/// | x, y, z | body-frame origin of the swimming model | m, global NED (pipe axis = x) |
/// | psi | heading (yaw) | rad |
/// | u | surge velocity (crawl: dX/dt) | m/s, body frame |
/// | speed | norm of (u, v, w) | m/s |
/// | deployment | left/right propeller deployment s (0 contracted, 1 expanded) | - |
/// | module_x | propeller module's station | m, global x |

#include <lumbricus/core/error.hpp>
#include <lumbricus/multimode/mode.hpp>
#include <lumbricus/multimode/transition.hpp>

#include <fstream>
#include <ios>
#include <locale>
#include <ostream>
#include <string>

namespace lumbricus {

/// @brief The CSV header line written by `write_csv` (without the newline).
inline constexpr const char* transition_csv_header = "t,mode,x,y,z,psi,u,speed,deployment,module_x";

/// @brief Writes a trajectory as CSV (header `transition_csv_header`, then one line per
/// sample) to a stream; the stream's format flags are restored afterwards.
/// @param os output stream @param trajectory the samples
template <class Scalar>
void write_csv(std::ostream& os, const TransitionTrajectory<Scalar>& trajectory) {
  const std::ios_base::fmtflags flags = os.flags();
  const std::streamsize precision = os.precision();
  const std::locale locale = os.imbue(std::locale::classic());
  os.unsetf(std::ios_base::floatfield);
  os.precision(12);
  os << transition_csv_header << '\n';
  for (const TransitionSample<Scalar>& s : trajectory.samples) {
    os << s.t << ',' << to_string(s.mode) << ',' << s.position(0) << ',' << s.position(1) << ','
       << s.position(2) << ',' << s.heading << ',' << s.u << ',' << s.speed << ',' << s.deployment
       << ',' << s.module_x << '\n';
  }
  os.imbue(locale);
  os.precision(precision);
  os.flags(flags);
}

/// @brief Writes a trajectory as CSV to a file (created or truncated).
/// @param path file name @param trajectory the samples
/// @throws invalid_parameter naming "path" when the file cannot be written
template <class Scalar>
void write_csv(const std::string& path, const TransitionTrajectory<Scalar>& trajectory) {
  std::ofstream file(path);
  if (!file) throw invalid_parameter("path", "cannot open '" + path + "' for writing");
  write_csv(static_cast<std::ostream&>(file), trajectory);
  file.flush();
  if (!file) throw invalid_parameter("path", "could not write '" + path + "'");
}

}  // namespace lumbricus
