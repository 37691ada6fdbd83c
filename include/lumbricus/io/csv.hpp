#pragma once
/// @file
/// @brief The CSV module: every CSV file lumbricus writes, in one number format (csv_number:
/// 10 significant digits, `inf`, `-inf`, `nan`, no negative zero) and one argument order,
/// the destination first: `write_csv(path or stream, data)`. Rows are written whole
/// (CsvFile: flushed at least once per wall-clock second, every failure reported).
///
/// | writer | header |
/// |---|---|
/// | CsvObserver (simulate() observer) | `t,x,y,z,phi,theta,psi,u,v,w,p,q,r` (+ extra columns) |
/// | write_csv(dest, TransitionTrajectory) | `t,mode,x,y,z,psi,u,speed,deployment,module_x` |
/// | write_csv(path, TurningMap) | `F_L,F_R,status,u,v,r,speed,diameter,log10_diameter,category,direction,stability` |
/// | write_csv(path, vector<CoupledForceSpeed>) | `coupled_force,horizontal_speed,vertical_speed,horizontal_status,vertical_status` |
///
/// Transition columns:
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

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <lumbricus/analysis/locomotion_maps.hpp>
#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/io/csv_file.hpp>
#include <lumbricus/multimode/mode.hpp>
#include <lumbricus/multimode/transition.hpp>

namespace lumbricus {

/// @brief The CSV header of every swimming trajectory: t, pose (global), velocity (body).
inline constexpr const char* swimming_csv_header = "t,x,y,z,phi,theta,psi,u,v,w,p,q,r";

/// @brief Writes `t,x,y,z,phi,theta,psi,u,v,w,p,q,r` rows (DOFs a model does not have are 0;
/// positions global [m], angles [rad], velocities body frame over ground [m/s, rad/s]: give
/// the model, or in a current the columns u..r would be the state's nu_r), numbers in the
/// csv_number format. Rows are written whole (CsvFile): handed to the file at least once per
/// wall-clock second, so a killed run leaves every row but those of its last second; on flush(),
/// which simulate() calls on a failure, and on close(). A failed write throws io_error naming the
/// file from the observer call (simulate() lets it through: the run stops, nothing is lost
/// silently); call close() at the end to learn of a failure of the last rows.
template <class Model>
class CsvObserver {
 public:
  /// @param path output file; @throws invalid_parameter("csv") if it cannot be opened
  explicit CsvObserver(const std::string& path) : CsvObserver(path, nullptr, "") {}
  /// @param path output file; @param extra_columns appended to the header after today's
  /// columns, e.g. ",F_L,F_R,F_F,F_B" (rows then come from row(x, t, extra))
  /// @throws invalid_parameter("csv") if it cannot be opened
  CsvObserver(const std::string& path, const std::string& extra_columns)
      : CsvObserver(path, nullptr, extra_columns) {}
  /// @param path output file; @param model the model, for the velocity over ground in a current
  /// (held by pointer, must outlive the observer; null: the state's nu_r);
  /// @param extra_columns appended to the header (see above)
  /// @throws invalid_parameter("csv") if the file cannot be opened
  CsvObserver(const std::string& path, const Model* model, const std::string& extra_columns = "")
      : out_(path, std::string(swimming_csv_header) + extra_columns, "csv"), model_(model) {}
  /// @copydoc CsvObserver(const std::string&, const Model*, const std::string&)
  CsvObserver(const std::string& path, const Model& model, const std::string& extra_columns = "")
      : CsvObserver(path, &model, extra_columns) {}
  /// @brief Observer call: one row. @throws io_error when the file cannot be written
  void operator()(const typename Model::state_type& x, const typename Model::scalar_type& t) {
    row(x, t, static_cast<const double*>(nullptr), 0);
  }
  /// @brief One row with `n` (at most 16) extra values appended after the swimming columns.
  void row(const typename Model::state_type& x, const typename Model::scalar_type& t,
           const double* extra, int n_extra) {
    const auto eta = Model::pose(x);
    const auto nu = model_ ? model_->velocity(x, t) : Model::velocity(x);
    row_.clear();
    row_.number(detail::value_of(t));
    for (int i = 0; i < 6; ++i) row_.number(detail::value_of(eta(i)));
    for (int i = 0; i < 6; ++i) row_.number(detail::value_of(nu(i)));
    row_.numbers(extra, n_extra < 16 ? n_extra : 16);
    out_.row(row_.view());
  }
  /// @brief Hands the rows written so far to the file. @throws io_error on a write failure
  void flush() { out_.flush(); }
  /// @brief Flushes and closes the file. @throws io_error on a write or close failure
  void close() { out_.close(); }
  /// @brief Rows written (without the header).
  [[nodiscard]] std::size_t rows() const { return out_.rows(); }

 private:
  CsvFile out_;
  CsvRow row_;
  const Model* model_ = nullptr;
};

/// @brief The CSV header line of a transition trajectory (without the newline).
inline constexpr const char* transition_csv_header = "t,mode,x,y,z,psi,u,speed,deployment,module_x";

namespace detail {
/// One CSV row of a transition sample.
template <class Scalar>
void transition_row(CsvRow& row, const TransitionSample<Scalar>& s) {
  row.clear();
  row.number(value_of(s.t)).text(to_string(s.mode));
  row.number(value_of(s.position(0))).number(value_of(s.position(1)));
  row.number(value_of(s.position(2))).number(value_of(s.heading)).number(value_of(s.u));
  row.number(value_of(s.speed)).number(value_of(s.deployment)).number(value_of(s.module_x));
}
}  // namespace detail

/// @brief Writes a transition trajectory as CSV to a stream: the header
/// `transition_csv_header`, then one line per sample.
/// @param os output stream @param trajectory the samples
template <class Scalar>
void write_csv(std::ostream& os, const TransitionTrajectory<Scalar>& trajectory) {
  CsvRow row;
  os << transition_csv_header << '\n';
  for (const TransitionSample<Scalar>& s : trajectory.samples) {
    detail::transition_row(row, s);
    os << row.view() << '\n';
  }
}

/// @brief Writes a transition trajectory as CSV to a file (created or truncated), row by row
/// through CsvFile: whole rows, flushed at least once per wall-clock second.
/// @param path file name @param trajectory the samples
/// @throws invalid_parameter naming "path" when the file cannot be opened; io_error naming the
/// file when writing, flushing or closing it fails
template <class Scalar>
void write_csv(const std::string& path, const TransitionTrajectory<Scalar>& trajectory) {
  CsvFile file(path, transition_csv_header, "path");
  CsvRow row;
  for (const TransitionSample<Scalar>& s : trajectory.samples) {
    detail::transition_row(row, s);
    file.row(row.view());
  }
  file.close();
}

/// @brief Writes a Fig. 13(b)/(c) map as CSV, one line per cell, header
/// `F_L,F_R,status,u,v,r,speed,diameter,log10_diameter,category,direction,stability`:
/// forces [N], u and v [m/s], r [rad/s], speed = sqrt(u^2 + v^2) [m/s] (Fig. 13b), diameter
/// [m] and log10_diameter (Fig. 13c), `inf` / `-inf` in the straight (infinite) and spin
/// (infinitesimal) regions, category (circle, straight, spinning, at_rest, not_applicable),
/// direction (left, right, none), stability (stable, marginal, unstable, unknown), status
/// (converged, no_steady_state, not_converged, not_stationary): the to_string names.
/// @param path file name @param map the map
/// @throws invalid_parameter("path", ...) when the file cannot be opened; io_error naming the
/// file when writing or closing it fails
inline void write_csv(const std::string& path, const analysis::TurningMap& map) {
  CsvFile file(path,
               "F_L,F_R,status,u,v,r,speed,diameter,log10_diameter,category,direction,stability",
               "path");
  CsvRow row;
  for (const analysis::TurningMapCell& c : map.cells) {
    row.clear();
    row.number(c.F_L).number(c.F_R).text(to_string(c.status)).number(c.u).number(c.v);
    row.number(c.r).number(c.turning.speed).number(c.turning.diameter);
    row.number(c.turning.log10_diameter).text(to_string(c.turning.category));
    row.text(to_string(c.turning.direction)).text(to_string(c.stability));
    file.row(row.view());
  }
  file.close();
}

/// @brief Writes Fig. 13(a) as CSV with header
/// `coupled_force,horizontal_speed,vertical_speed,horizontal_status,vertical_status`
/// (force [N], speeds [m/s]).
/// @param path file name @param points the coupled-force speeds
/// @throws invalid_parameter("path", ...) when the file cannot be opened; io_error naming the
/// file when writing or closing it fails
inline void write_csv(const std::string& path,
                      const std::vector<analysis::CoupledForceSpeed>& points) {
  CsvFile file(path,
               "coupled_force,horizontal_speed,vertical_speed,horizontal_status,vertical_status",
               "path");
  CsvRow row;
  for (const analysis::CoupledForceSpeed& p : points) {
    row.clear();
    row.number(p.coupled_force).number(p.horizontal_speed).number(p.vertical_speed);
    row.text(to_string(p.horizontal_status)).text(to_string(p.vertical_status));
    file.row(row.view());
  }
  file.close();
}

namespace analysis {
/// @brief The 0.1 argument order of write_csv(path, points) (data first).
[[deprecated("use lumbricus::write_csv(path, points): the destination comes first")]] inline void
write_csv(const std::vector<CoupledForceSpeed>& points, const std::string& path) {
  lumbricus::write_csv(path, points);
}
}  // namespace analysis

}  // namespace lumbricus
