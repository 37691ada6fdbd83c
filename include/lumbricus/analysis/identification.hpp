#pragma once
/// @file
/// @brief Identification of damping coefficients from steady-state trials by linear least
/// squares: the steady equations of motion are linear in the damping coefficients.

#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <lumbricus/analysis/detail/text.hpp>
#include <lumbricus/core/error.hpp>
#include <lumbricus/vehicle/damping.hpp>

namespace lumbricus::analysis {

/// @brief One steady-state trial: constant propeller forces in, the steady body velocity out,
/// and which DOF equations of the model it informs.
///
/// At a steady state nu_dot = 0, so for every chosen DOF k of the model
/// @f[ d_k(\nu) = \big(\tau(f) - C(\nu)\nu - g(\eta)\big)_k, \qquad
///     d_k(\nu) = \sum_c c\,\phi_{c,k}(\nu) @f]
/// where the damping d is linear in its coefficients c (phi_{X_uu,X} = u|u|, ...).
/// @tparam NumThrusters number of thrusters of the vehicle (4: F_L, F_R, F_F, F_B)
template <int NumThrusters>
struct SteadyTrialN {
  Eigen::Matrix<double, NumThrusters, 1> forces =
      Eigen::Matrix<double, NumThrusters, 1>::Zero();  ///< propeller forces [N]
  Vector6<double> nu = Vector6<double>::Zero();  ///< measured steady body velocity [m/s, rad/s]
  std::array<bool, 6> equations{};  ///< DOF equations (u v w p q r) this trial contributes
  double weight = 1.0;              ///< weight of the trial's equations (> 0) [1/N or 1/(N m)]
  std::string label;                ///< name in reports
};
/// @brief A trial of the paper's four-propeller robot.
using SteadyTrial = SteadyTrialN<4>;

/// @brief A straight forward run: F_L = F_R = X_T / 2, steady surge u; informs the X equation.
/// @param X_T coupled force F_L + F_R [N]; @param u steady speed [m/s]
/// @param label name of the trial in reports
/// @note Fig. 12(c) of the paper (0.6 N -> 0.374 m/s with ODE45).
[[nodiscard]] inline SteadyTrial forward_trial(double X_T, double u,
                                               std::string label = "forward") {
  SteadyTrial t;
  t.forces << X_T / 2, X_T / 2, 0, 0;
  t.nu(0) = u;
  t.equations[0] = true;
  t.label = std::move(label);
  return t;
}

/// @brief A straight sinking run: F_F = F_B = Z_T / 2, steady heave w (z down); informs the Z
/// equation. @param Z_T coupled force F_F + F_B [N]; @param w steady speed [m/s]
/// @param label name of the trial in reports
/// @note Fig. 12(d) of the paper (2 N -> 0.234 m/s with ODE45).
[[nodiscard]] inline SteadyTrial sinking_trial(double Z_T, double w,
                                               std::string label = "sinking") {
  SteadyTrial t;
  t.forces << 0, 0, Z_T / 2, Z_T / 2;
  t.nu(2) = w;
  t.equations[2] = true;
  t.label = std::move(label);
  return t;
}

/// @brief A steady circle with sway suppressed (the paper's Eq. 4 model): forces F_L, F_R,
/// body velocity u and yaw rate r; informs the N equation, and the X equation if use_surge.
/// @param F_L, F_R propeller forces [N]; @param u surge [m/s]; @param r yaw rate [rad/s]
/// @param use_surge also use the X equation; @param label name of the trial in reports
[[nodiscard]] inline SteadyTrial circle_trial_rate(double F_L, double F_R, double u, double r,
                                                   bool use_surge = true,
                                                   std::string label = "circle") {
  SteadyTrial t;
  t.forces << F_L, F_R, 0, 0;
  t.nu(0) = u;
  t.nu(5) = r;
  t.equations[0] = use_surge;
  t.equations[5] = true;
  t.label = std::move(label);
  return t;
}

/// @brief A steady circle from its measured tangential speed V and diameter D: u = V (sway
/// suppressed) and r = +-2 V / D, turning right (r > 0) when F_L > F_R (the layout's
/// L_L = L_R), left otherwise.
/// @param F_L, F_R propeller forces [N]; @param speed V [m/s]; @param diameter D > 0 [m]
/// @param use_surge also use the X equation (its X_T = F_L + F_R against u)
/// @param label name of the trial in reports
/// @note Fig. 12(a)/(b) of the paper (F_L = 10 N, F_R = -5 N -> 1.079 m/s, 1.733 m, ODE45).
[[nodiscard]] inline SteadyTrial circle_trial(double F_L, double F_R, double speed, double diameter,
                                              bool use_surge = true, std::string label = "circle") {
  lumbricus::detail::require_positive(diameter, "diameter");
  const double r = std::copysign(2.0 * speed / diameter, F_L - F_R);
  return circle_trial_rate(F_L, F_R, speed, r, use_surge, std::move(label));
}

/// @brief Outcome of an identification.
enum class IdentificationStatus {
  ok,               ///< a unique least-squares solution
  underdetermined,  ///< fewer equations than coefficients
  rank_deficient,   ///< the design matrix does not determine every coefficient
  not_finite,       ///< the equations or the solution overflow the scalar (extreme trials)
};

/// @brief Name of an identification status, spelled like the enumerator ("ok",
/// "underdetermined", "rank_deficient", "not_finite"; "invalid" for a value outside the
/// enumeration).
[[nodiscard]] constexpr std::string_view to_string(IdentificationStatus s) noexcept {
  switch (s) {
    case IdentificationStatus::ok: return "ok";
    case IdentificationStatus::underdetermined: return "underdetermined";
    case IdentificationStatus::rank_deficient: return "rank_deficient";
    case IdentificationStatus::not_finite: return "not_finite";
  }
  return "invalid";
}

/// @brief Options of identify_damping().
struct IdentificationOptions {
  /// Singular values of the column-scaled design matrix below rank_tolerance * sigma_max
  /// count as zero.
  double rank_tolerance = 1e-10;
  /// Reference pose eta at which the trials' equations are evaluated (see TrimOptions::eta).
  Vector6<double> eta = Vector6<double>::Zero();
};

/// @brief The fitted coefficients, the fit's residuals and conditioning, or why the problem
/// does not determine them.
struct IdentificationResult {
  IdentificationStatus status = IdentificationStatus::ok;  ///< outcome
  std::string message;             ///< the reason when not ok; empty when ok
  std::vector<std::string> names;  ///< fitted coefficients, paper names
  Eigen::VectorXd values;          ///< their fitted values (empty when not ok)
  Eigen::VectorXd
      standard_errors;        ///< sqrt(diag(s^2 (A^T A)^-1)), s^2 = |r|^2 / dof (0 when dof = 0)
  Damping<double> damping;    ///< the prior damping with the fitted values in place
  Eigen::MatrixXd design;     ///< weighted design matrix A (rows: equations)
  Eigen::VectorXd rhs;        ///< weighted right-hand side b [N or N m, times weight]
  Eigen::VectorXd residuals;  ///< A x - b per equation (weighted units)
  Eigen::VectorXd relative_residuals;        ///< residual / |b| per equation (0 where b = 0)
  std::vector<std::string> equation_labels;  ///< "label: X" per row
  double rms_residual = 0;                   ///< sqrt(mean(residuals^2))
  double condition_number = 0;               ///< sigma_max / sigma_min of A (unit-dependent)
  double scaled_condition_number = 0;  ///< the same for A with unit-norm columns (identifiability)
  int rank = 0;                        ///< numerical rank of the scaled design matrix
  int degrees_of_freedom = 0;          ///< equations - coefficients
  bool physical = true;                ///< every fitted direct coefficient >= 0 (Damping sign rule)

  /// @brief True when the coefficients were determined.
  [[nodiscard]] bool ok() const { return status == IdentificationStatus::ok; }
  /// @brief The fitted value of a coefficient by paper name.
  /// @throws invalid_parameter when not fitted, or the fit was refused
  [[nodiscard]] double value(std::string_view name) const {
    if (!ok()) throw invalid_parameter(name, "was not identified: " + message);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return values(static_cast<Eigen::Index>(i));
    throw invalid_parameter(name, "is not one of the fitted coefficients");
  }
};

namespace detail {
inline std::string canonical_damping_name(std::string_view name) {
  if (name == "X_u|u|") return "X_uu";
  return std::string(name);
}
}  // namespace detail

/// @brief Fits damping coefficients by (weighted) linear least squares from steady trials.
///
/// For each trial and each chosen DOF k (which must be active in the model) one equation
/// @f[ \sum_c c\,\phi_{c,k}(\nu) = M_{aa}\,\dot\nu_a\big|_{k,\ \text{fitted } c = 0} @f]
/// where the right-hand side is the model's own steady residual with the fitted coefficients
/// set to zero (thrust, Coriolis and added-mass terms, restoring forces at options.eta, the
/// current, and every damping coefficient not fitted, held at the prior's value) and the
/// regressor phi_{c,k}(nu) is the damping vector of the unit coefficient c. The system
/// A x = b is solved by an SVD of A with unit-norm columns; the fit is refused (status and a
/// message naming the coefficients) when a coefficient appears in no equation, there are
/// fewer equations than coefficients, or the scaled design matrix is rank deficient (e.g.
/// X_u and X_uu from trials at a single speed).
///
/// @param prior the model whose physics (mass, added mass, thrusters, other damping) holds
/// @param trials steady trials; @param coefficients paper names ("X_uu", "Z_w|w|", "N_r|r|")
/// @param options pose of the trials (options.eta) and the SVD's rank tolerance
/// @throws invalid_parameter for an unknown or repeated name, no trial, a non-positive weight,
/// a non-finite trial value, or an equation of a DOF the model does not have
/// @note Identifies the paper's Eq. (3)/(8) coefficients from the steady states of Eq. (4),
/// (6) and (9); docs/theory.md section 5.
template <class Model, int NumThrusters>
[[nodiscard]] IdentificationResult identify_damping(
    const Model& prior, const std::vector<SteadyTrialN<NumThrusters>>& trials,
    const std::vector<std::string>& coefficients, const IdentificationOptions& options = {}) {
  using S = typename Model::scalar_type;
  static_assert(std::is_same_v<S, double>, "identify_damping() needs a double model");
  static_assert(Model::force_type::RowsAtCompileTime == NumThrusters,
                "the trials must have one force per thruster of the model");
  constexpr int n = Model::velocity_size;
  using DampingT = Damping<double>;
  if (coefficients.empty()) throw invalid_parameter("coefficients", "must name at least one");
  if (trials.empty()) throw invalid_parameter("trials", "must hold at least one trial");

  // Coefficients -> member pointers.
  std::vector<double DampingT::*> members;
  std::vector<std::string> names;
  for (const std::string& raw : coefficients) {
    const std::string name = detail::canonical_damping_name(raw);
    double DampingT::*m = nullptr;
    for (const auto& e : DampingT::table())
      if (e.name == name) m = e.member;
    if (!m)
      throw invalid_parameter("coefficients",
                              "'" + raw + "' is not a damping coefficient of Eq. (3)/(8)");
    for (const std::string& other : names)
      if (other == name) throw invalid_parameter("coefficients", "'" + raw + "' is named twice");
    members.push_back(m);
    names.push_back(name);
  }
  const Eigen::Index nc = static_cast<Eigen::Index>(members.size());

  // The known part of the model: the prior with the fitted coefficients zeroed.
  DampingT known = prior.vehicle().damping();
  for (auto m : members) known.*m = 0.0;
  const Model known_model(prior.vehicle().with_damping(known), prior.current());
  Eigen::Matrix<double, n, n> Maa;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      Maa(i, j) = prior.vehicle().mass_matrix()(Model::dofs::index[static_cast<std::size_t>(i)],
                                                Model::dofs::index[static_cast<std::size_t>(j)]);

  IdentificationResult res;
  res.names = names;
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const auto& tr = trials[t];
    const std::string where = "trials[" + std::to_string(t) + "]";
    lumbricus::detail::require_positive(tr.weight, where + ".weight");
    for (int k = 0; k < 6; ++k) lumbricus::detail::require_finite(tr.nu(k), where + ".nu");
    for (int k = 0; k < NumThrusters; ++k)
      lumbricus::detail::require_finite(tr.forces(k), where + ".forces");
    const auto x = Model::make_state(options.eta, tr.nu);
    for (int k = 0; k < 6; ++k) {
      if (!Model::dofs::has(static_cast<Dof>(k)) && tr.nu(k) != 0.0)
        throw invalid_parameter(where + ".nu", std::string("has ") + detail::velocity_name(k) +
                                                   " != 0 but the model holds that DOF at 0");
    }
    typename Model::state_type dx;
    known_model.derivative(x, tr.forces, dx);
    const Eigen::Matrix<double, n, 1> known_rhs = Maa * dx.template tail<n>();
    bool any = false;
    for (int k = 0; k < 6; ++k) {
      if (!tr.equations[static_cast<std::size_t>(k)]) continue;
      any = true;
      if (!Model::dofs::has(static_cast<Dof>(k)))
        throw invalid_parameter(where + ".equations", std::string("uses the ") +
                                                          detail::load_name(k) +
                                                          " equation but the model has no DOF " +
                                                          detail::velocity_name(k));
      int i = 0;
      while (Model::dofs::index[static_cast<std::size_t>(i)] != k) ++i;
      Eigen::RowVectorXd row(nc);
      for (Eigen::Index c = 0; c < nc; ++c) {
        DampingT unit;
        unit.*members[static_cast<std::size_t>(c)] = 1.0;
        row(c) = tr.weight * unit.term(tr.nu)(k);
      }
      rows.push_back(row);
      rhs.push_back(tr.weight * known_rhs(i));
      res.equation_labels.push_back((tr.label.empty() ? where : tr.label) + ": " +
                                    detail::load_name(k));
    }
    if (!any) throw invalid_parameter(where + ".equations", "selects no equation");
  }
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  res.design.resize(m, nc);
  res.rhs.resize(m);
  for (Eigen::Index r = 0; r < m; ++r) {
    res.design.row(r) = rows[static_cast<std::size_t>(r)];
    res.rhs(r) = rhs[static_cast<std::size_t>(r)];
  }
  res.degrees_of_freedom = static_cast<int>(m - nc);
  res.damping = prior.vehicle().damping();

  auto refuse = [&](IdentificationStatus st, std::string why) {
    res.status = st;
    res.message = std::move(why);
    return res;
  };
  if (!res.design.allFinite() || !res.rhs.allFinite())
    return refuse(IdentificationStatus::not_finite,
                  "the trials' equations are not finite (speeds or forces too large for the "
                  "scalar type): nothing identified");
  // A coefficient that appears in no equation.
  Eigen::VectorXd col_norm = res.design.colwise().norm().transpose();
  std::string unused;
  for (Eigen::Index c = 0; c < nc; ++c)
    if (!(col_norm(c) > 0.0))
      unused += (unused.empty() ? "" : ", ") + names[static_cast<std::size_t>(c)];
  if (!unused.empty())
    return refuse(IdentificationStatus::rank_deficient,
                  "not determined: " + unused +
                      " appear(s) in no equation (no trial moves the velocity it multiplies in "
                      "an equation that was selected)");
  if (m < nc)
    return refuse(IdentificationStatus::underdetermined,
                  "underdetermined: " + std::to_string(nc) + " coefficients but only " +
                      std::to_string(m) + " equation(s); add trials (e.g. at other forces)");

  const Eigen::MatrixXd As = res.design * col_norm.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_s(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv_s = svd_s.singularValues();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_raw(res.design);
  const Eigen::VectorXd sv = svd_raw.singularValues();
  res.condition_number =
      sv(nc - 1) > 0 ? sv(0) / sv(nc - 1) : std::numeric_limits<double>::infinity();
  res.scaled_condition_number =
      sv_s(nc - 1) > 0 ? sv_s(0) / sv_s(nc - 1) : std::numeric_limits<double>::infinity();
  res.rank = 0;
  for (Eigen::Index i = 0; i < nc; ++i)
    if (sv_s(i) > options.rank_tolerance * sv_s(0)) ++res.rank;
  if (res.rank < nc) {
    // Name the combination that the data cannot see: the null vector of the scaled matrix.
    const Eigen::VectorXd null = svd_s.matrixV().col(nc - 1);
    std::string combo;
    for (Eigen::Index c = 0; c < nc; ++c)
      if (std::abs(null(c)) > 1e-3)
        combo += (combo.empty() ? "" : ", ") + names[static_cast<std::size_t>(c)];
    return refuse(IdentificationStatus::rank_deficient,
                  "rank deficient: the trials do not separate " + combo + " (rank " +
                      std::to_string(res.rank) + " < " + std::to_string(nc) +
                      " coefficients, scaled condition number " +
                      detail::fmt(res.scaled_condition_number, 3) +
                      "); add trials at other speeds or rates");
  }
  const Eigen::VectorXd y = svd_s.solve(res.rhs);
  res.values = y.cwiseQuotient(col_norm);
  if (!res.values.allFinite())
    return refuse(IdentificationStatus::not_finite,
                  "the least-squares solution is not finite (trials too extreme for the scalar "
                  "type): nothing identified");
  res.residuals = res.design * res.values - res.rhs;
  res.relative_residuals.resize(m);
  for (Eigen::Index r = 0; r < m; ++r)
    res.relative_residuals(r) = res.rhs(r) != 0.0 ? res.residuals(r) / std::abs(res.rhs(r)) : 0.0;
  res.rms_residual = std::sqrt(res.residuals.squaredNorm() / static_cast<double>(m));
  res.standard_errors = Eigen::VectorXd::Zero(nc);
  if (res.degrees_of_freedom > 0) {
    const double s2 = res.residuals.squaredNorm() / res.degrees_of_freedom;
    const Eigen::MatrixXd V = svd_s.matrixV();
    for (Eigen::Index c = 0; c < nc; ++c) {
      double var = 0;
      for (Eigen::Index i = 0; i < nc; ++i) var += V(c, i) * V(c, i) / (sv_s(i) * sv_s(i));
      res.standard_errors(c) = std::sqrt(s2 * var) / col_norm(c);
    }
  }
  for (Eigen::Index c = 0; c < nc; ++c)
    res.damping.*members[static_cast<std::size_t>(c)] = res.values(c);
  for (const auto& e : DampingT::table())
    if (e.direct && res.damping.*(e.member) < 0.0) res.physical = false;
  return res;
}

}  // namespace lumbricus::analysis
