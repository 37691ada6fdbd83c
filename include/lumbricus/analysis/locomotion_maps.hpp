#pragma once
/// @file
/// @brief The paper's Fig. 13 locomotion maps: (a) steady speed against coupled force for
/// straight horizontal and vertical motion, (b) tangential speed and (c) log10 turning
/// diameter over a grid of left/right propeller forces. Sweeps run on all cores and are
/// deterministic.

#include <string>
#include <vector>

#include <lumbricus/analysis/parallel.hpp>
#include <lumbricus/analysis/trim.hpp>
#include <lumbricus/core/error.hpp>

namespace lumbricus::analysis {

/// @brief Options of a sweep.
struct SweepOptions {
  unsigned threads = 0;  ///< worker threads (0: std::thread::hardware_concurrency())
  TrimOptions trim;      ///< options of every cell's trim
};

/// @brief n equally spaced values from a to b inclusive (a single value a when n == 1),
/// computed as a + i (b - a) / (n - 1) so that symmetric ranges hit 0 and +-x exactly.
/// @throws invalid_parameter when n == 0 or a bound is not finite
[[nodiscard]] inline std::vector<double> linspace(double a, double b, std::size_t n) {
  lumbricus::detail::require_finite(a, "a");
  lumbricus::detail::require_finite(b, "b");
  if (n == 0) throw invalid_parameter("n", "must be at least 1");
  std::vector<double> v(n);
  // b - a, or i (b - a), overflows for bounds near the largest double: then blend instead.
  const bool blend = !std::isfinite((b - a) * static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
    v[i] = n == 1  ? a
           : blend ? a * (1.0 - t) + b * t
                   : a + static_cast<double>(i) * (b - a) / static_cast<double>(n - 1);
  }
  // Exact symmetric values: a grid from -x to x gets exactly 0 and exactly -v[i] = v[n-1-i].
  if (n > 1 && a == -b)
    for (std::size_t i = 0; i < n / 2; ++i) v[n - 1 - i] = -v[i];
  if (n % 2 == 1 && a == -b) v[n / 2] = 0.0;
  return v;
}

/// @brief Trims a model at every force vector of a list, on `options.threads` threads.
/// Each cell is solved independently from the same closed-form start and written to its own
/// slot: the results are bit-identical whatever the thread count. Allocates the result
/// vector once.
/// @param model a swimming model; @param forces the propeller forces of each cell [N]
/// @param options thread count and the trim options of every cell
template <class Model>
[[nodiscard]] std::vector<TrimResult<Model>> trim_sweep(
    const Model& model, const std::vector<typename Model::force_type>& forces,
    const SweepOptions& options = {}) {
  std::vector<TrimResult<Model>> out(forces.size());
  parallel_for(forces.size(), options.threads,
               [&](std::size_t i) { out[i] = trim(model, forces[i], options.trim); });
  return out;
}

/// @brief One point of Fig. 13(a).
struct CoupledForceSpeed {
  double coupled_force = 0;     ///< F_L + F_R = F (horizontal) and F_F + F_B = F (vertical) [N]
  double horizontal_speed = 0;  ///< |(u, v, w)| with F_L = F_R = F/2 [m/s]
  double vertical_speed = 0;    ///< |(u, v, w)| with F_F = F_B = F/2 [m/s]
  TrimStatus horizontal_status = TrimStatus::not_converged;  ///< trim outcome, horizontal
  TrimStatus vertical_status = TrimStatus::not_converged;    ///< trim outcome, vertical
};

/// @brief Fig. 13(a): steady straight-line speed against the coupled force, for equal
/// left/right forces (horizontal, the surge of Eq. 6) and equal front/back forces (vertical,
/// the heave of Eq. 9/10), each on its own model (e.g. Surge or SurgeYaw, and Heave or
/// Vertical). With pure quadratic damping the ratio of the two speeds is
/// sqrt(Z_w|w| / X_uu) at every force (2.92 for the fang2021 preset): horizontal always faster.
/// @param horizontal model trimmed with (F/2, F/2, 0, 0); @param vertical model trimmed with
/// (0, 0, F/2, F/2); @param coupled_forces the values of F [N]
/// @param options thread count and the trim options of every point
/// @note Fig. 13(a) of the paper.
template <class HorizontalModel, class VerticalModel>
[[nodiscard]] std::vector<CoupledForceSpeed> coupled_force_speeds(
    const HorizontalModel& horizontal, const VerticalModel& vertical,
    const std::vector<double>& coupled_forces, const SweepOptions& options = {}) {
  static_assert(HorizontalModel::force_type::RowsAtCompileTime == 4 &&
                    VerticalModel::force_type::RowsAtCompileTime == 4,
                "Fig. 13 needs the four-propeller robot (F_L, F_R, F_F, F_B)");
  std::vector<CoupledForceSpeed> out(coupled_forces.size());
  parallel_for(coupled_forces.size(), options.threads, [&](std::size_t i) {
    const double F = coupled_forces[i];
    CoupledForceSpeed& c = out[i];
    c.coupled_force = F;
    using FH = typename HorizontalModel::force_type;
    using FV = typename VerticalModel::force_type;
    using SH = typename HorizontalModel::scalar_type;
    using SV = typename VerticalModel::scalar_type;
    const auto h = trim(horizontal, FH(SH(F / 2), SH(F / 2), SH(0), SH(0)), options.trim);
    const auto v = trim(vertical, FV(SV(0), SV(0), SV(F / 2), SV(F / 2)), options.trim);
    c.horizontal_status = h.status;
    c.vertical_status = v.status;
    c.horizontal_speed = h.nu.template head<3>().norm();
    c.vertical_speed = v.nu.template head<3>().norm();
  });
  return out;
}

/// @brief One cell of the Fig. 13(b)/(c) maps.
struct TurningMapCell {
  double F_L = 0;                                 ///< left propeller force [N]
  double F_R = 0;                                 ///< right propeller force [N]
  TrimStatus status = TrimStatus::not_converged;  ///< trim outcome of the cell
  double u = 0;                                   ///< steady surge [m/s]
  double v = 0;                                   ///< steady sway [m/s]
  double r = 0;                                   ///< steady yaw rate [rad/s]
  TurningState turning;  ///< speed, diameter, log10 diameter, category, direction
  Stability stability = Stability::unknown;  ///< linear stability of the cell's steady state
};

/// @brief The Fig. 13(b)/(c) maps over a grid F_L x F_R.
///
/// Cell (iL, iR) is cells[iR * F_L.size() + iL] (F_L varies fastest).
struct TurningMap {
  std::vector<double> F_L;            ///< grid of left forces [N]
  std::vector<double> F_R;            ///< grid of right forces [N]
  std::vector<TurningMapCell> cells;  ///< F_L.size() * F_R.size() cells

  /// @brief The cell at F_L[iL], F_R[iR]. @throws invalid_parameter when out of range
  [[nodiscard]] const TurningMapCell& at(std::size_t iL, std::size_t iR) const {
    if (iL >= F_L.size()) throw invalid_parameter("iL", "must be < F_L.size()");
    if (iR >= F_R.size()) throw invalid_parameter("iR", "must be < F_R.size()");
    return cells[iR * F_L.size() + iL];
  }
};

/// @brief Fig. 13(b)/(c): the steady turning state at every (F_L, F_R) of a grid, with the
/// vertical propellers at (F_F, F_B), on `options.threads` threads.
///
/// Model: any swimming model with a yaw DOF; the paper's Fig. 13 uses its circle model,
/// Eq. (4)/(5), i.e. SurgeYaw (Planar adds sway and the Munk moment and gives other
/// diameters). Each cell is trimmed independently from its own closed-form start, so the map
/// is bit-identical whatever the thread count. F_L = -F_R gives zero thrust: speed 0, a
/// `spinning` cell (LD = -inf, the paper's infinitesimal region); F_L = F_R gives zero yaw
/// moment (with L_L = L_R): a `straight` cell (LD = +inf, the infinite region).
/// @param model the model; @param F_L, F_R grid values [N]; @param F_F, F_B vertical forces [N]
/// @param options thread count and the trim options of every cell
/// @note Fig. 13(b) and (c) of the paper.
template <class Model>
[[nodiscard]] TurningMap turning_map(const Model& model, std::vector<double> F_L,
                                     std::vector<double> F_R, const SweepOptions& options = {},
                                     double F_F = 0.0, double F_B = 0.0) {
  static_assert(Model::force_type::RowsAtCompileTime == 4,
                "Fig. 13 needs the four-propeller robot (F_L, F_R, F_F, F_B)");
  static_assert(Model::dofs::has(Dof::r), "a turning map needs a model with the yaw DOF r");
  if (F_L.empty()) throw invalid_parameter("F_L", "must not be empty");
  if (F_R.empty()) throw invalid_parameter("F_R", "must not be empty");
  for (double f : F_L) lumbricus::detail::require_finite(f, "F_L");
  for (double f : F_R) lumbricus::detail::require_finite(f, "F_R");
  TurningMap map;
  map.F_L = std::move(F_L);
  map.F_R = std::move(F_R);
  const std::size_t nL = map.F_L.size();
  map.cells.resize(nL * map.F_R.size());
  using S = typename Model::scalar_type;
  parallel_for(map.cells.size(), options.threads, [&](std::size_t k) {
    TurningMapCell& c = map.cells[k];
    c.F_L = map.F_L[k % nL];
    c.F_R = map.F_R[k / nL];
    const typename Model::force_type f(S(c.F_L), S(c.F_R), S(F_F), S(F_B));
    const TrimResult<Model> t = trim(model, f, options.trim);
    c.status = t.status;
    c.u = t.nu(0);
    c.v = t.nu(1);
    c.r = t.nu(5);
    c.turning = t.turning;
    c.stability = t.stability;
  });
  return map;
}

}  // namespace lumbricus::analysis
