#pragma once
/// @file
/// @brief Steady states (trim) of any swimming model under constant propeller forces: a
/// globalised Newton solve on the velocity equations, the turning circle of a turning state,
/// and its linear stability.

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <lumbricus/analysis/closed_form.hpp>
#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/vehicle.hpp>

namespace lumbricus::analysis {

/// @brief Outcome of a trim.
enum class TrimStatus {
  converged,        ///< a steady state was found (residual below tolerance)
  no_steady_state,  ///< provably none: a net load in a DOF that nothing opposes
  not_converged,    ///< Newton failed from every start (diverged or stalled); see message
  not_stationary,   ///< the velocities balance at the reference pose, but the body rotates and
                    ///< the restoring forces or the current change with attitude: the state
                    ///< drifts (velocities are reported, they are not a steady state)
};

/// @brief Linear stability of a steady state from the eigenvalues of the velocity Jacobian.
enum class Stability {
  stable,    ///< every eigenvalue has Re < -margin (asymptotically stable)
  marginal,  ///< the largest Re is within +-margin of 0: the linearisation decides nothing
             ///< (e.g. pure quadratic damping at a zero velocity has a zero eigenvalue)
  unstable,  ///< some eigenvalue has Re > margin
  unknown,   ///< not computed (no steady state)
};

/// @brief What the horizontal-plane motion of a steady state is.
enum class TurnCategory {
  not_applicable,  ///< the model has no yaw DOF (Surge, Heave, Vertical)
  at_rest,         ///< speed and yaw rate both zero
  straight,        ///< yaw rate zero, speed > 0: diameter infinite (log10 = +inf)
  spinning,        ///< speed zero, yaw rate != 0: turning on the spot, diameter 0 (log10 = -inf)
  circle,          ///< a circle of finite, non-zero diameter
};

/// @brief Turning direction seen from above (z down): r > 0 turns right (starboard, clockwise).
enum class TurnDirection { none, left, right };

/// @brief The horizontal turning circle of a steady body velocity.
///
/// @f[ V = \sqrt{u^2 + v^2}, \qquad D = \frac{2V}{|r|} @f]
/// (speed V [m/s] tangential to the circle traced by the centre of mass, yaw rate r [rad/s],
/// diameter D [m]). Infinite and zero diameters are categories, never NaN: `straight` has
/// diameter = +inf and log10_diameter = +inf; `spinning` has 0 and -inf.
struct TurningState {
  TurnCategory category = TurnCategory::not_applicable;  ///< what the motion is
  TurnDirection direction = TurnDirection::none;         ///< sign of r
  double speed = 0;           ///< tangential speed V = sqrt(u^2 + v^2) [m/s]
  double yaw_rate = 0;        ///< r [rad/s] (body frame; = psi_dot at zero roll and pitch)
  double diameter = 0;        ///< D = 2 V / |r| [m] (+inf straight, 0 spinning)
  double log10_diameter = 0;  ///< LD = log10(D / 1 m), the paper's Fig. 13(c) [-]
};

/// @brief The turning circle of a full body velocity nu = [u v w p q r] (m/s, rad/s).
/// @param nu body velocity [m/s, rad/s]
/// @param zero_speed speeds V <= zero_speed count as zero [m/s]
/// @param zero_rate yaw rates |r| <= zero_rate count as zero [rad/s]
/// @note Fig. 13(b)/(c) of the paper; the circle of Fig. 12(a)/(b).
[[nodiscard]] inline TurningState turning_state(const Vector6<double>& nu, double zero_speed = 1e-9,
                                                double zero_rate = 1e-9) {
  TurningState t;
  t.speed = std::hypot(nu(0), nu(1));
  t.yaw_rate = nu(5);
  const bool moving = t.speed > zero_speed, turning = std::abs(t.yaw_rate) > zero_rate;
  t.direction = !turning ? TurnDirection::none
                         : (t.yaw_rate > 0 ? TurnDirection::right : TurnDirection::left);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!moving && !turning) {
    t.category = TurnCategory::at_rest;
    t.diameter = 0;
    t.log10_diameter = -inf;
  } else if (!turning) {
    t.category = TurnCategory::straight;
    t.diameter = inf;
    t.log10_diameter = inf;
  } else if (!moving) {
    t.category = TurnCategory::spinning;
    t.diameter = 0;
    t.log10_diameter = -inf;
  } else {
    t.category = TurnCategory::circle;
    t.diameter = 2.0 * t.speed / std::abs(t.yaw_rate);
    t.log10_diameter = std::log10(t.diameter);
  }
  return t;
}

/// @brief Options of trim(). Tolerances left negative are chosen from the model's scalar.
struct TrimOptions {
  /// Reference pose eta = [x y z phi theta psi] (global, m and rad) at which the velocity
  /// equations are solved. Only the attitude matters, and only when the restoring forces
  /// or a current depend on it (see trim()).
  Vector6<double> eta = Vector6<double>::Zero();
  /// Newton iterations per start point.
  int max_iterations = 100;
  /// Convergence: |nu_dot|_inf <= residual_tolerance * (acceleration scale); negative: 1e3 eps.
  double residual_tolerance = -1;
  /// Relative finite-difference step of the Newton Jacobian; negative: cbrt(eps).
  double jacobian_step = -1;
  /// Iterates with |nu|_inf beyond this are declared divergent [m/s, rad/s].
  double divergence_limit = 1e4;
  /// Stability margin relative to max(1, spectral radius) [-]; negative: 100 sqrt(eps).
  double stability_margin = -1;
  /// Speeds at or below this count as zero for the turning category [m/s].
  double zero_speed = 1e-9;
  /// Yaw rates at or below this count as zero for the turning category [rad/s].
  double zero_rate = 1e-9;
};

/// @brief The steady state of a model, or why there is none.
///
/// Velocities are body frame [m/s, rad/s]; the Jacobian is d(nu_a_dot)/d(nu_a) [1/s] of the
/// active velocity equations at the reference pose.
template <class Model>
struct TrimResult {
  /// Number of active velocities of the model.
  static constexpr int n = Model::velocity_size;
  /// Active velocities, in the model's DOF order.
  using velocity_type = Eigen::Matrix<double, n, 1>;
  /// The velocity Jacobian.
  using jacobian_type = Eigen::Matrix<double, n, n>;

  TrimStatus status = TrimStatus::not_converged;  ///< outcome
  std::string message;  ///< why there is no steady state; for a converged one empty or a note
                        ///< (e.g. unstable, or a stable state preferred to Newton's unstable one)
  velocity_type velocity = velocity_type::Zero();  ///< active steady velocities (relative, nu_r)
  Vector6<double> nu = Vector6<double>::Zero();    ///< full body velocity over ground [u v w p q r]
  typename Model::state_type state;  ///< model state: reference pose + steady velocities
  velocity_type residual = velocity_type::Zero();  ///< nu_a_dot at the solution [m/s^2, rad/s^2]
  double residual_norm = 0;                        ///< |residual|_inf
  double tolerance = 0;                            ///< the absolute residual tolerance used
  int iterations = 0;                              ///< Newton iterations (all starts together)
  jacobian_type jacobian = jacobian_type::Zero();  ///< velocity Jacobian at the solution [1/s]
  Eigen::Matrix<std::complex<double>, n, 1> eigenvalues =
      Eigen::Matrix<std::complex<double>, n, 1>::Zero();  ///< of the Jacobian [1/s]
  Stability stability = Stability::unknown;               ///< from the eigenvalues
  TurningState turning;  ///< horizontal turning circle relative to the water (models with yaw)
  /// The pose at which the solution holds: options.eta with the roll / pitch angles the
  /// hydrostatic trim solved for (when attitude_trimmed) [m, rad].
  Vector6<double> eta = Vector6<double>::Zero();
  /// True when the roll and/or pitch angles of the model were solved for (g depends on the
  /// attitude, e.g. BG != 0); the stability verdict then counts the pose stiffness.
  bool attitude_trimmed = false;
  /// Jacobian of [active nu_r ; trimmed angles (phi, theta)] at the solution (attitude_trimmed
  /// only) [1/s and rad/s per rad]; `stability` is classified from its eigenvalues.
  Eigen::MatrixXd pose_jacobian;
  /// Eigenvalues of pose_jacobian [1/s] (attitude_trimmed only).
  Eigen::VectorXcd pose_eigenvalues;
  bool pose_independent = true;  ///< velocity equations independent of the pose (g = 0)

  /// @brief True for a usable steady state.
  [[nodiscard]] bool converged() const { return status == TrimStatus::converged; }
};

/// @brief Name of a status ("converged", "no steady state", ...).
[[nodiscard]] inline const char* to_string(TrimStatus s) {
  switch (s) {
    case TrimStatus::converged: return "converged";
    case TrimStatus::no_steady_state: return "no steady state";
    case TrimStatus::not_converged: return "not converged";
    case TrimStatus::not_stationary: return "not stationary";
  }
  return "?";
}
/// @brief Name of a stability class.
[[nodiscard]] inline const char* to_string(Stability s) {
  switch (s) {
    case Stability::stable: return "stable";
    case Stability::marginal: return "marginal";
    case Stability::unstable: return "unstable";
    case Stability::unknown: return "unknown";
  }
  return "?";
}
/// @brief Name of a turning category ("circle", "straight", ...).
[[nodiscard]] inline const char* to_string(TurnCategory c) {
  switch (c) {
    case TurnCategory::not_applicable: return "n/a";
    case TurnCategory::at_rest: return "rest";
    case TurnCategory::straight: return "straight";
    case TurnCategory::spinning: return "spin";
    case TurnCategory::circle: return "circle";
  }
  return "?";
}
/// @brief Name of a turning direction ("left", "right", "none").
[[nodiscard]] inline const char* to_string(TurnDirection d) {
  switch (d) {
    case TurnDirection::none: return "none";
    case TurnDirection::left: return "left";
    case TurnDirection::right: return "right";
  }
  return "?";
}

namespace detail {

inline const char* velocity_name(int k) {
  static constexpr const char* names[6] = {"u", "v", "w", "p", "q", "r"};
  return names[k];
}
inline const char* load_name(int k) {
  static constexpr const char* names[6] = {"X", "Y", "Z", "K", "M", "N"};
  return names[k];
}

inline std::string fmt(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

/// Direct (own-DOF) linear / quadratic damping of DOF k, per side: {a+, b+, a-, b-}.
inline std::array<double, 4> direct_damping(const Damping<double>& d, int k) {
  switch (k) {
    case 0: return {d.X_u, d.X_uu, d.X_u, d.X_uu};
    case 1: return {d.Y_v, d.Y_v_absv, d.Y_v, d.Y_v_absv};
    case 2: return {d.Z_w + d.Z_absw, d.Z_w_absw + d.Z_ww, d.Z_w - d.Z_absw, d.Z_w_absw - d.Z_ww};
    case 3: return {d.K_p, d.K_p_absp, d.K_p, d.K_p_absp};
    case 4: return {d.M_q, d.M_q_absq, d.M_q, d.M_q_absq};
    default: return {d.N_r, d.N_r_absr, d.N_r, d.N_r_absr};
  }
}

/// Evaluates the active velocity equations nu_a_dot = f(nu_a) at a fixed pose, in double.
template <class Model>
class VelocityEquations {
 public:
  static constexpr int n = Model::velocity_size;
  using S = typename Model::scalar_type;
  using Vec = Eigen::Matrix<double, n, 1>;
  using Mat = Eigen::Matrix<double, n, n>;

  VelocityEquations(const Model& model, const typename Model::force_type& f,
                    const typename Model::state_type& x_ref)
      : model_(model), f_(f), x_(x_ref) {}

  Vec operator()(const Vec& nu_a) const {
    set(nu_a);
    typename Model::state_type dx;
    model_.derivative(x_, f_, dx);
    Vec out;
    for (int i = 0; i < n; ++i) out(i) = value_of(dx(Model::pose_size + i));
    return out;
  }
  /// Central-difference Jacobian with relative step h.
  Mat jacobian(const Vec& nu_a, double h) const {
    Mat J;
    for (int j = 0; j < n; ++j) {
      const double hj = h * std::max(1.0, std::abs(nu_a(j)));
      Vec xp = nu_a, xm = nu_a;
      xp(j) += hj;
      xm(j) -= hj;
      J.col(j) = ((*this)(xp) - (*this)(xm)) / (xp(j) - xm(j));
    }
    return J;
  }
  /// The full state at velocity nu_a (pose from the reference).
  typename Model::state_type state(const Vec& nu_a) const {
    set(nu_a);
    return x_;
  }
  /// Pose rate and velocity residual at nu_a, pose shifted by s * pose_rate.
  Vec shifted(const Vec& nu_a, const typename Model::state_type& pose_rate, double s) const {
    typename Model::state_type x = state(nu_a);
    for (int i = 0; i < Model::pose_size; ++i) x(i) += S(s) * pose_rate(i);
    typename Model::state_type dx;
    model_.derivative(x, f_, dx);
    Vec out;
    for (int i = 0; i < n; ++i) out(i) = value_of(dx(Model::pose_size + i));
    return out;
  }
  const Model& model() const { return model_; }
  const typename Model::force_type& force() const { return f_; }

 private:
  void set(const Vec& nu_a) const {
    for (int i = 0; i < n; ++i) x_(Model::pose_size + i) = S(nu_a(i));
  }
  static double value_of(const S& s) { return lumbricus::detail::value_of(s); }
  const Model& model_;
  const typename Model::force_type& f_;
  mutable typename Model::state_type x_;
};

struct SolveStats {
  int iterations = 0;
  bool diverged = false;
};

template <class Vec>
std::string fmt_vec(const Vec& v) {
  std::string s;
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v(i));
  return s;
}

/// Solves A x = b for a small fixed-size A; false when singular or non-finite. (A 1x1 system
/// is a division: GCC 12 warns falsely inside a 1x1 FullPivLU.)
template <class Mat, class Vec>
bool solve_small(const Mat& A, const Vec& b, Vec& x) {
  if constexpr (Mat::RowsAtCompileTime == 1) {
    if (!(A(0, 0) != 0.0)) return false;
    x(0) = b(0) / A(0, 0);
    return std::isfinite(x(0));
  } else {
    // Dynamic-size factorisation: one instantiation serves every model size (the fixed-size
    // ones cost minutes of compile time across the seven models; trim is not a hot path).
    const Eigen::FullPivLU<Eigen::MatrixXd> lu{Eigen::MatrixXd(A)};
    if (!lu.isInvertible()) return false;
    x = lu.solve(Eigen::VectorXd(b));
    return x.allFinite();
  }
}

/// Newton with an Armijo line search on 0.5 |F|^2 and a Levenberg-Marquardt fallback.
template <class Eq, class Vec>
bool newton_solve(const Eq& F, Vec& x, Vec& Fx, double tol, double h, int max_it, double div_limit,
                  SolveStats& st) {
  constexpr int n = Vec::RowsAtCompileTime;
  using Mat = Eigen::Matrix<double, n, n>;
  auto merit = [](const Vec& r) { return 0.5 * r.squaredNorm(); };
  for (int it = 0;; ++it) {
    if (Fx.cwiseAbs().maxCoeff() <= tol) return true;
    if (it == max_it) return false;
    ++st.iterations;
    const Mat J = F.jacobian(x, h);
    const double phi = merit(Fx);
    const double cap = 10.0 * (1.0 + x.cwiseAbs().maxCoeff());
    auto capped = [&](const Vec& dx) {
      const double m = dx.cwiseAbs().maxCoeff();
      return m > cap ? Vec(dx * (cap / m)) : dx;
    };
    bool stepped = false;
    Vec newton_dx;
    if (solve_small(J, Vec(-Fx), newton_dx)) {
      const Vec dx = capped(newton_dx);
      {
        for (double a = 1.0; a >= 1.0 / 1024.0; a *= 0.5) {
          const Vec xt = x + a * dx;
          const Vec Ft = F(xt);
          if (merit(Ft) <= (1.0 - 1e-4 * a) * phi) {
            x = xt;
            Fx = Ft;
            stepped = true;
            break;
          }
        }
      }
    }
    if (!stepped) {
      // Levenberg-Marquardt: (J^T J + mu (diag(J^T J) + I)) dx = -J^T F, mu increasing.
      const Mat JtJ = J.transpose() * J;
      const Vec g = J.transpose() * Fx;
      for (double mu = 1e-6; mu <= 1e10 && !stepped; mu *= 10.0) {
        Mat A = JtJ;
        A.diagonal() += mu * (JtJ.diagonal() + Vec::Ones());
        Vec lm_dx;
        if (!solve_small(A, Vec(-g), lm_dx)) continue;
        const Vec dx = capped(lm_dx);
        const Vec xt = x + dx;
        const Vec Ft = F(xt);
        if (merit(Ft) < phi) {
          x = xt;
          Fx = Ft;
          stepped = true;
        }
      }
    }
    if (!stepped) return false;  // stalled: no direction decreases the residual
    if (!(x.cwiseAbs().maxCoeff() <= div_limit)) {
      st.diverged = true;
      return false;
    }
  }
}

/// Pseudo-transient continuation: implicit Euler steps (I / tau - J) dx = F of the velocity
/// dynamics with the pseudo time step tau [s] grown by switched evolution relaxation
/// (tau_k+1 = tau_k |F_k-1| / |F_k|, at most doubling), ending in Newton steps.
template <class Eq, class Vec>
bool ptc_solve(const Eq& F, Vec& x, Vec& Fx, double tol, double h, int max_it, double div_limit,
               SolveStats& st) {
  constexpr int n = Vec::RowsAtCompileTime;
  using Mat = Eigen::Matrix<double, n, n>;
  double tau = 0.05;
  double prev = Fx.norm();
  for (int it = 0;; ++it) {
    if (Fx.cwiseAbs().maxCoeff() <= tol) return true;
    if (it == max_it) return false;
    ++st.iterations;
    Mat A = -F.jacobian(x, h);
    A.diagonal().array() += 1.0 / tau;
    Vec dx;
    if (!solve_small(A, Fx, dx)) {
      tau *= 0.25;
      if (tau < 1e-8) return false;
      continue;
    }
    const Vec xt = x + dx;
    const Vec Ft = F(xt);
    if (!Ft.allFinite()) {
      tau *= 0.25;
      if (tau < 1e-8) return false;
      continue;
    }
    x = xt;
    Fx = Ft;
    const double now = Fx.norm();
    tau = std::min(2.0 * tau, tau * prev / std::max(now, std::numeric_limits<double>::min()));
    tau = std::max(tau, 1e-3);
    prev = now;
    if (!(x.cwiseAbs().maxCoeff() <= div_limit)) {
      st.diverged = true;
      return false;
    }
  }
}

/// Eigenvalues of J and the stability class with margin margin_rel * max(1, rho).
template <class Mat, class CVec>
Stability classify(const Mat& J, CVec& eig, double margin_rel) {
  if constexpr (Mat::RowsAtCompileTime == 1) {
    eig(0) = std::complex<double>(J(0, 0), 0.0);
  } else {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(J), false);  // see solve_small
    eig = es.eigenvalues();
  }
  if (!eig.allFinite()) return Stability::unknown;  // never "marginal" for a NaN eigenvalue
  const double rho = eig.cwiseAbs().maxCoeff();
  const double margin = margin_rel * std::max(1.0, rho);
  const double max_re = eig.real().maxCoeff();
  return max_re < -margin  ? Stability::stable
         : max_re > margin ? Stability::unstable
                           : Stability::marginal;
}

}  // namespace detail

/// @brief The decoupled closed-form guess of a steady state: each active DOF k solves its own
/// direct damping against its generalised thrust, @f$ a_k \nu_k + b_k \nu_k|\nu_k| =
/// (B f - g(\eta))_k @f$ (one_dof_steady_velocity). Exact for Surge, Heave and SurgeYaw with
/// X_rr = 0; the Newton start of trim(). A DOF that nothing damps gets 0.
/// @return the active velocities relative to the water nu_r [m/s, rad/s] in the model's DOF
/// order (what the state holds; a constant current only carries the body)
template <class Model>
[[nodiscard]] Eigen::Matrix<double, Model::velocity_size, 1> decoupled_guess(
    const Model& model, const typename Model::force_type& f,
    const Vector6<double>& eta = Vector6<double>::Zero()) {
  using S = typename Model::scalar_type;
  constexpr int n = Model::velocity_size;
  const auto x = Model::make_state(eta.cast<S>());
  const Matrix3<S> R = Model::rotation(x);
  const Vector6<S> tau_s =
      model.vehicle().thrusters().load(f) - model.vehicle().restoring().vector(R);
  const Damping<double> d = model.vehicle().damping().template cast<double>();
  Eigen::Matrix<double, n, 1> g;
  for (int i = 0; i < n; ++i) {
    const int k = Model::dofs::index[static_cast<std::size_t>(i)];
    const auto c = detail::direct_damping(d, k);
    const std::optional<double> v =
        one_dof_steady_velocity(c[0], c[1], c[2], c[3], lumbricus::detail::value_of(tau_s(k)));
    g(i) = v ? *v : 0.0;
  }
  return g;
}

/// @brief The steady state of a swimming model under constant propeller forces f.
///
/// Solves the active velocity equations of the model for nu_a at a fixed reference pose,
/// @f[ 0 = \dot\nu_a = M_{aa}^{-1}\big(\tau(f) - C(\nu)\nu - D(\nu_r)\nu_r - g(\eta)\big)_a @f]
/// by Newton's method with a central-difference Jacobian, globalised by an Armijo backtracking
/// line search on 0.5 |nu_dot|^2 and a Levenberg-Marquardt fallback where the Newton step is
/// singular or does not descend; the iterates are capped at divergence_limit. Starts: the
/// decoupled closed-form guess (decoupled_guess), then rest.
///
/// Several steady states: when Newton fails or lands on an unstable one, pseudo-transient
/// continuation (implicit Euler on the velocity dynamics with a growing pseudo time step,
/// ending in Newton) is run from the guess and from rest, and the first stable (or marginal)
/// steady state it reaches is reported, with a note naming Newton's unstable one. This is
/// what the robot settles into: e.g. Planar at F_L = 10, F_R = -5 has an unstable left turn
/// near the guess and a stable right turn of 0.58 m diameter, which a simulation reaches.
/// If none is stable, the unstable state is reported (converged, stability `unstable`, a
/// note): preferably the end of the transient, else Newton's.
///
/// Pose: positions and the heading never enter the velocity equations, so a steady state is a
/// relative equilibrium (the robot moves on a line or a circle at constant body velocity).
/// Roll and pitch enter only through g(eta) (zero for the fang2021 preset: W = B,
/// r_g = r_b = 0); a constant current only carries the body (the velocities solved for are
/// relative to the water, nu_r; `nu` reports the velocity over ground). The equations are solved at
/// the attitude of options.eta (default level); if they depend on the pose (pose_independent ==
/// false) and the pose motion of the solution changes them, the result is `not_stationary`
/// (velocities reported, but the attitude would drift). Solving for a trimmed pitch/roll angle is
/// not attempted.
///
/// No steady state: when Newton fails, each DOF whose velocity equation does not change with
/// any velocity but carries a net load (e.g. thrust in an undamped, uncoupled DOF) is named
/// and the status is `no_steady_state`; otherwise `not_converged` with the reason.
///
/// Stability: eigenvalues of the velocity Jacobian (pose coordinates are neutral and left out).
/// Turning: the horizontal circle of the solution (TurningState) for models with a yaw DOF.
///
/// Deterministic: the result depends only on (model, f, options). Allocates only for a
/// non-empty message (failures).
/// @param model any SwimmingModel (double or float scalar); @param f propeller forces [N]
/// @param options tolerances, iteration limits, Jacobian step and the reference pose
/// @note Steady states of Eq. (4), (6), (9/10), (2-3), (7-8) and (1) of the paper.
template <class Model>
[[nodiscard]] TrimResult<Model> trim(const Model& model, const typename Model::force_type& f,
                                     const TrimOptions& options = {});

namespace detail {
// The steady velocities at the fixed reference pose options.eta (trim() without the
// hydrostatic attitude trim).
template <class Model>
[[nodiscard]] TrimResult<Model> trim_at_pose(const Model& model,
                                             const typename Model::force_type& f,
                                             const TrimOptions& options) {
  using S = typename Model::scalar_type;
  static_assert(std::is_floating_point_v<S>,
                "trim() works on double or float models; cast the vehicle to double first");
  constexpr int n = Model::velocity_size;
  using Vec = Eigen::Matrix<double, n, 1>;
  for (int i = 0; i < 6; ++i) lumbricus::detail::require_finite(options.eta(i), "options.eta");
  for (int i = 0; i < f.size(); ++i) lumbricus::detail::require_finite(f(i), "forces");
  if (options.max_iterations < 1)
    throw invalid_parameter("options.max_iterations", "must be at least 1");
  lumbricus::detail::require_positive(options.divergence_limit, "options.divergence_limit");
  lumbricus::detail::require_non_negative(options.zero_speed, "options.zero_speed");
  lumbricus::detail::require_non_negative(options.zero_rate, "options.zero_rate");
  if (model.current().is_time_varying())
    throw invalid_parameter("current", "varies in time: a steady state needs a constant current");

  const double eps = std::numeric_limits<S>::epsilon();
  const double rtol = options.residual_tolerance > 0 ? options.residual_tolerance : 1e3 * eps;
  const double h_newton = options.jacobian_step > 0 ? options.jacobian_step : std::cbrt(eps);
  const double h_stab = std::sqrt(eps);
  const double margin_rel =
      options.stability_margin >= 0 ? options.stability_margin : 100.0 * std::sqrt(eps);

  TrimResult<Model> res;
  res.eta = options.eta;
  const auto x_ref = Model::make_state(options.eta.cast<S>());
  detail::VelocityEquations<Model> F(model, f, x_ref);
  {
    const Restoring<double> g = model.vehicle().restoring().template cast<double>();
    const bool g_zero = g.weight == g.buoyancy && (g.weight * g.r_g - g.buoyancy * g.r_b).isZero(0);
    // A constant current only carries the body (the state holds nu_r): it never makes the
    // velocity equations depend on the pose.
    res.pose_independent = g_zero;
  }

  const Vec guess = decoupled_guess(model, f, options.eta);
  const Vec zero = Vec::Zero();
  const double scale = std::max({F(zero).cwiseAbs().maxCoeff(), F(guess).cwiseAbs().maxCoeff(),
                                 std::numeric_limits<double>::min()});
  const double tol = rtol * scale;
  res.tolerance = tol;
  if (!std::isfinite(scale)) {  // e.g. a current of 1e300 m/s: nothing to solve in this scalar
    res.status = TrimStatus::not_converged;
    res.message =
        "the velocity equations are not finite at rest or at the closed-form guess (forces, "
        "current or pose beyond what the scalar type holds): no steady state computed";
    res.state = x_ref;
    return res;
  }
  detail::SolveStats stats;
  const int max_it = options.max_iterations;
  const double lim = options.divergence_limit;
  Vec x = guess, Fx = F(x);
  bool ok = detail::newton_solve(F, x, Fx, tol, h_newton, max_it, lim, stats);
  if (!ok && !guess.isZero(0)) {
    x = zero;
    Fx = F(x);
    ok = detail::newton_solve(F, x, Fx, tol, h_newton, max_it, lim, stats);
  }
  const double margin_rel_v = margin_rel;
  auto stability_of = [&](const Vec& v) {
    Eigen::Matrix<std::complex<double>, n, 1> ev;
    return detail::classify(F.jacobian(v, h_stab), ev, margin_rel_v);
  };
  std::string note;
  if (!ok || stability_of(x) == Stability::unstable) {
    // Pseudo-transient continuation follows the (implicit Euler) transient from the guess and
    // from rest: it settles on the steady state the robot actually reaches, where Newton may
    // have found an unstable one (e.g. the Planar circle with the Munk moment).
    const Vec newton_x = x, newton_F = Fx;
    const bool newton_ok = ok;
    bool found = false, ptc_any = false;
    Vec ptc_x = x, ptc_F = Fx;
    for (const Vec& start : {guess, zero}) {
      Vec y = start, Fy = F(y);
      if (!detail::ptc_solve(F, y, Fy, tol, h_newton, 20 * max_it, lim, stats)) continue;
      if (stability_of(y) != Stability::unstable) {
        x = y;
        Fx = Fy;
        ok = found = true;
        break;
      }
      if (!ptc_any) {
        ptc_any = true;
        ptc_x = y;
        ptc_F = Fy;
      }
    }
    if (found && newton_ok)
      note = "Newton from the closed-form guess found an unstable steady state (nu_a = [" +
             detail::fmt_vec(newton_x) +
             "]); the stable one reached by the transient is "
             "reported";
    if (!found) {
      // No stable one: report the end of the transient (the state a run from the guess
      // would approach within its invariant subspace), else Newton's.
      x = ptc_any ? ptc_x : newton_x;
      Fx = ptc_any ? ptc_F : newton_F;
      ok = ptc_any || newton_ok;
      if (ok)
        note =
            "unstable steady state: the robot does not settle here, and no stable one "
            "was reached from the closed-form guess or from rest";
    }
  }
  const bool diverged = stats.diverged;
  res.iterations = stats.iterations;

  auto finish_failure = [&](TrimStatus st, std::string why) {
    res.status = st;
    res.message = std::move(why);
    res.velocity = x;
    res.residual = Fx;
    res.residual_norm = Fx.cwiseAbs().maxCoeff();
    res.state = F.state(x);
    res.nu = model.velocity(res.state, S(0)).template cast<double>();
    return res;
  };

  if (ok && !(x.allFinite() && Fx.allFinite()))
    return finish_failure(TrimStatus::not_converged,
                          "the solver ended on a non-finite velocity or residual: no steady state");
  if (!ok) {
    // Structural check: a DOF whose velocity equation is the same at every probe velocity
    // (nothing depends on any velocity) yet is non-zero has no steady state.
    const double sp = std::max(1.0, guess.cwiseAbs().maxCoeff());
    const Vec F0 = F(guess);
    std::string why;
    for (int i = 0; i < n; ++i) {
      if (!(std::abs(F0(i)) > tol)) continue;
      bool constant = true;
      for (int j = 0; j < n && constant; ++j) {
        for (double sg : {-1.0, 1.0}) {
          Vec p = guess;
          p(j) += sg * sp;
          if (std::abs(F(p)(i) - F0(i)) > 1e-12 * (std::abs(F0(i)) + scale)) constant = false;
        }
      }
      if (constant && std::abs(F(zero)(i) - F0(i)) > 1e-12 * (std::abs(F0(i)) + scale))
        constant = false;
      if (constant) {
        const int k = Model::dofs::index[static_cast<std::size_t>(i)];
        if (!why.empty()) why += "; ";
        why += std::string("DOF ") + detail::velocity_name(k) + ": a net load (" +
               detail::load_name(k) + " row, " + detail::velocity_name(k) +
               "_dot = " + detail::fmt(F0(i)) +
               ") that no damping or coupling opposes, at any velocity: it accelerates without "
               "bound";
      }
    }
    if (!why.empty()) return finish_failure(TrimStatus::no_steady_state, "no steady state: " + why);
    if (diverged)
      return finish_failure(
          TrimStatus::not_converged,
          "Newton iterates diverged beyond |nu| = " + detail::fmt(options.divergence_limit) +
              ": probably no steady state within reach");
    return finish_failure(
        TrimStatus::not_converged,
        "Newton stalled after " + std::to_string(res.iterations) + " iterations with |nu_dot| = " +
            detail::fmt(Fx.cwiseAbs().maxCoeff()) + " > tolerance " + detail::fmt(tol));
  }

  res.status = TrimStatus::converged;
  res.velocity = x;
  res.residual = Fx;
  res.residual_norm = Fx.cwiseAbs().maxCoeff();
  res.state = F.state(x);
  res.nu = model.velocity(res.state, S(0)).template cast<double>();
  res.jacobian = F.jacobian(x, h_stab);
  if (!res.jacobian.allFinite())
    return finish_failure(TrimStatus::not_converged,
                          "the velocity Jacobian at the solution is not finite: its stability "
                          "cannot be judged, not reported as a steady state");
  res.stability = detail::classify(res.jacobian, res.eigenvalues, margin_rel);
  res.message = note;
  if constexpr (Model::dofs::has(Dof::r))
    res.turning =
        turning_state(Vector6<double>(Model::relative_velocity(res.state).template cast<double>()),
                      options.zero_speed, options.zero_rate);

  if (!res.pose_independent) {
    // Does the pose motion of the solution change the velocity equations? Central difference
    // of nu_dot along the pose rate: d(nu_dot)/dt [1/s * acceleration].
    typename Model::state_type dx;
    model.derivative(res.state, f, dx);
    const double pr = std::max(
        1.0,
        lumbricus::detail::value_of(dx.template head<Model::pose_size>().cwiseAbs().maxCoeff()));
    const double ds = h_newton / pr;
    const Vec rate = (F.shifted(x, dx, ds) - F.shifted(x, dx, -ds)) / (2.0 * ds);
    if (rate.cwiseAbs().maxCoeff() > 1e-7 * scale) {
      res.status = TrimStatus::not_stationary;
      res.message =
          "the velocities balance at the reference attitude, but the body rotates and the "
          "restoring forces or the current change with attitude (|d nu_dot/dt| = " +
          detail::fmt(rate.cwiseAbs().maxCoeff()) + "): not a steady state";
    }
  }
  return res;
}

// Roll / pitch angles a model holds that g(eta) can depend on: 3 (phi), 4 (theta).
template <class Model>
constexpr int trim_angle_count() {
  return (Model::has_phi ? 1 : 0) + (Model::has_theta ? 1 : 0);
}

// [nu_a_dot ; (phi_dot, theta_dot)] at active relative velocities and trimmed angles z.
template <class Model>
Eigen::VectorXd attitude_rates(const Model& model, const typename Model::force_type& f,
                               const Vector6<double>& eta0, const Eigen::VectorXd& z) {
  using S = typename Model::scalar_type;
  constexpr int n = Model::velocity_size, k = trim_angle_count<Model>();
  Vector6<double> eta = eta0, nu = Vector6<double>::Zero();
  int a = n;
  if constexpr (Model::has_phi) eta(3) = z(a++);
  if constexpr (Model::has_theta) eta(4) = z(a++);
  for (int i = 0; i < n; ++i) nu(Model::dofs::index[static_cast<std::size_t>(i)]) = z(i);
  const auto x = Model::make_state(eta.cast<S>(), nu.cast<S>());
  typename Model::state_type dx;
  model.derivative(x, f, dx);
  Eigen::VectorXd out(n + k);
  for (int i = 0; i < n; ++i) out(i) = lumbricus::detail::value_of(dx(Model::pose_size + i));
  const Vector3<double> rates = euler_rate_matrix(eta(3), eta(4)) * nu.tail<3>();
  a = n;
  if constexpr (Model::has_phi) out(a++) = rates(0);
  if constexpr (Model::has_theta) out(a++) = rates(1);
  return out;
}

// Hydrostatic trim: Newton on [nu_a ; trimmed angles] together, with the equations
// [nu_a_dot = 0 ; phi_dot = theta_dot = 0] (smooth where a solve at fixed attitude is not: a
// roll torque against quadratic roll damping alone has a spinning solution p ~ sqrt(K), which
// the restoring moment removes). Starts: the velocities at the reference attitude with the
// roll and pitch rates zeroed, the same with them, and rest; the first stable (or marginal)
// solution is taken, else the first one found. Replaces res when one converges; otherwise
// res keeps its status and the message says so.
template <class Model>
void trim_attitude(const Model& model, const typename Model::force_type& f,
                   const TrimOptions& options, TrimResult<Model>& res) {
  using S = typename Model::scalar_type;
  constexpr int n = Model::velocity_size, k = trim_angle_count<Model>();
  const double eps = std::numeric_limits<S>::epsilon();
  const double h_newton = options.jacobian_step > 0 ? options.jacobian_step : std::cbrt(eps);
  const double h_stab = std::sqrt(eps);
  const Vector6<double> eta0 = options.eta;
  auto F = [&](const Eigen::VectorXd& z) { return attitude_rates(model, f, eta0, z); };
  auto jacobian = [&](const Eigen::VectorXd& z, double h) {
    Eigen::MatrixXd J(n + k, n + k);
    for (int j = 0; j < n + k; ++j) {
      const double hj = h * std::max(1.0, std::abs(z(j)));
      Eigen::VectorXd zp = z, zm = z;
      zp(j) += hj;
      zm(j) -= hj;
      J.col(j) = (F(zp) - F(zm)) / (zp(j) - zm(j));
    }
    return J;
  };
  Eigen::VectorXd z0(n + k);
  z0.head(n) = res.velocity;
  int a = n;
  if constexpr (Model::has_phi) z0(a++) = eta0(3);
  if constexpr (Model::has_theta) z0(a++) = eta0(4);
  Eigen::VectorXd z1 = z0;
  for (int i = 0; i < n; ++i) {
    const int dof = Model::dofs::index[static_cast<std::size_t>(i)];
    if (dof == 3 || dof == 4) z1(i) = 0.0;
  }
  std::vector<Eigen::VectorXd> starts{z1, z0};
  Eigen::VectorXd z2 = z0;
  z2.head(n).setZero();
  starts.push_back(z2);
  const double limit = 1.5;  // |angle| < 86 deg: the Euler attitude stays regular
  int iterations = 0;
  std::optional<TrimResult<Model>> first;
  for (Eigen::VectorXd z : starts) {
    Eigen::VectorXd Fz = F(z);
    const double scale = std::max(1.0, Fz.cwiseAbs().maxCoeff());
    const double tol = 1e3 * eps * scale;
    for (int it = 0; it < options.max_iterations && Fz.cwiseAbs().maxCoeff() > tol; ++it) {
      ++iterations;
      const Eigen::MatrixXd J = jacobian(z, h_newton);
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
      if (!lu.isInvertible()) break;
      const Eigen::VectorXd step = -lu.solve(Fz);
      double lambda = 1.0;
      bool accepted = false;
      for (int ls = 0; ls < 40; ++ls, lambda *= 0.5) {
        const Eigen::VectorXd zn = z + lambda * step;
        if (zn.tail(k).cwiseAbs().maxCoeff() > limit) continue;
        const Eigen::VectorXd Fn = F(zn);
        if (Fn.allFinite() && Fn.norm() < Fz.norm()) {
          z = zn;
          Fz = Fn;
          accepted = true;
          break;
        }
      }
      if (!accepted) break;
    }
    if (!(Fz.cwiseAbs().maxCoeff() <= tol)) continue;
    // Converged: the steady state at the trimmed attitude.
    TrimResult<Model> out;
    out.status = TrimStatus::converged;
    out.eta = eta0;
    a = n;
    if constexpr (Model::has_phi) out.eta(3) = z(a++);
    if constexpr (Model::has_theta) out.eta(4) = z(a++);
    Vector6<double> nu_r = Vector6<double>::Zero();
    for (int i = 0; i < n; ++i) nu_r(Model::dofs::index[static_cast<std::size_t>(i)]) = z(i);
    out.velocity = z.head(n);
    out.state = Model::make_state(out.eta.template cast<S>(), nu_r.template cast<S>());
    out.nu = model.velocity(out.state, S(0)).template cast<double>();
    out.residual = Fz.head(n);
    out.residual_norm = out.residual.cwiseAbs().maxCoeff();
    out.tolerance = tol;
    out.iterations = res.iterations + iterations;
    out.pose_independent = false;
    const Eigen::MatrixXd Jz = jacobian(z, h_stab);
    out.jacobian = Jz.topLeftCorner(n, n);
    const double margin_rel =
        options.stability_margin >= 0 ? options.stability_margin : 100.0 * std::sqrt(eps);
    (void)classify(out.jacobian, out.eigenvalues, margin_rel);
    out.stability = classify(Jz, out.pose_eigenvalues, margin_rel);
    out.pose_jacobian = Jz;
    out.attitude_trimmed = true;
    if constexpr (Model::dofs::has(Dof::r))
      out.turning = turning_state(nu_r, options.zero_speed, options.zero_rate);
    if (out.stability == Stability::stable || out.stability == Stability::marginal) {
      res = std::move(out);
      return;
    }
    if (!first) first = std::move(out);
  }
  if (first) {
    first->message =
        "unstable steady state (with the pose stiffness): no stable one was reached from the "
        "starts tried";
    res = std::move(*first);
    return;
  }
  if (res.status == TrimStatus::not_stationary)
    res.message += "; no roll/pitch trim angle found that stops the attitude from drifting";
}
}  // namespace detail

/// @brief The steady state of a swimming model under constant propeller forces f: trim at the
/// reference pose (detail::trim_at_pose, documented below), plus the hydrostatic trim.
///
/// Hydrostatic trim: when g(eta) depends on the attitude (W != B, or r_g W != r_b B: BG != 0)
/// the roll and pitch angles the model holds are solved for too: Newton on [nu_a ; phi, theta]
/// together, until the velocities and the angle rates (T(phi, theta) omega) all vanish (from
/// the solution at the reference attitude, the same without roll/pitch rates, and rest). E.g.
/// a propeller pushing below the CG of a bottom-heavy body pitches it to
/// sin(theta) = h F / (z_g W). The result's `eta` holds the angles (attitude_trimmed), and
/// `stability` is classified from the Jacobian of [nu_a ; phi, theta] (pose_jacobian), which
/// counts the restoring forces' pose stiffness: a top-heavy body (BG < 0) is unstable even
/// where its velocity Jacobian alone is stable. Without a trim angle that stops the attitude
/// from drifting the result stays `not_stationary`. The quaternion attitude is trimmed in its
/// ZYX Euler angles.
template <class Model>
[[nodiscard]] TrimResult<Model> trim(const Model& model, const typename Model::force_type& f,
                                     const TrimOptions& options) {
  TrimResult<Model> res = detail::trim_at_pose(model, f, options);
  if constexpr (detail::trim_angle_count<Model>() > 0) {
    if (!res.pose_independent && res.status != TrimStatus::no_steady_state)
      detail::trim_attitude(model, f, options, res);
  }
  return res;
}

/// @brief Printable lines of a trim result: u, v, w, p, q, r, and for turning states the
/// diameter, tangential speed, direction and stability; or the reason when there is none.
/// The `maneuver --trim` output.
/// @param r a trim result; @param digits significant digits
template <class Model>
[[nodiscard]] std::vector<std::string> format_trim(const TrimResult<Model>& r, int digits = 6) {
  using detail::fmt;
  std::vector<std::string> out;
  if (r.status == TrimStatus::no_steady_state || r.status == TrimStatus::not_converged) {
    out.push_back(std::string("no steady state found (") + to_string(r.status) + "): " + r.message);
    return out;
  }
  out.push_back(std::string("steady state: ") + to_string(r.status) + " after " +
                std::to_string(r.iterations) +
                " iterations, |nu_dot| = " + fmt(r.residual_norm, 3));
  if (r.status == TrimStatus::not_stationary)
    out.push_back("warning: " + r.message);
  else if (!r.message.empty())
    out.push_back("note: " + r.message);
  out.push_back("u = " + fmt(r.nu(0), digits) + " m/s, v = " + fmt(r.nu(1), digits) +
                " m/s, w = " + fmt(r.nu(2), digits) + " m/s");
  out.push_back("p = " + fmt(r.nu(3), digits) + " rad/s, q = " + fmt(r.nu(4), digits) +
                " rad/s, r = " + fmt(r.nu(5), digits) + " rad/s");
  const TurningState& t = r.turning;
  switch (t.category) {
    case TurnCategory::not_applicable: break;
    case TurnCategory::at_rest: out.push_back("turning: at rest"); break;
    case TurnCategory::straight:
      out.push_back("turning: straight line (diameter infinite), speed = " + fmt(t.speed, digits) +
                    " m/s");
      break;
    case TurnCategory::spinning:
      out.push_back("turning: spinning on the spot to the " + std::string(to_string(t.direction)) +
                    " (diameter 0), r = " + fmt(t.yaw_rate, digits) + " rad/s");
      break;
    case TurnCategory::circle:
      out.push_back("turning: circle to the " + std::string(to_string(t.direction)) +
                    ", diameter = " + fmt(t.diameter, digits) +
                    " m, tangential speed = " + fmt(t.speed, digits) + " m/s");
      break;
  }
  auto eigenvalues = [](const auto& eig) {
    std::string ev;
    for (int i = 0; i < eig.size(); ++i) {
      if (i) ev += ", ";
      const std::complex<double> l = eig(i);
      ev += fmt(l.real(), 4);
      if (l.imag() != 0.0) ev += (l.imag() > 0 ? "+" : "-") + fmt(std::abs(l.imag()), 4) + "i";
    }
    return ev;
  };
  const std::string ev = eigenvalues(r.eigenvalues);
  if (r.attitude_trimmed)
    out.push_back("hydrostatic trim: phi = " + fmt(r.eta(3), digits) +
                  " rad, theta = " + fmt(r.eta(4), digits) +
                  " rad; eigenvalues with the pose stiffness: " + eigenvalues(r.pose_eigenvalues) +
                  " 1/s");
  out.push_back(std::string("stable: ") +
                (r.stability == Stability::stable     ? "yes"
                 : r.stability == Stability::marginal ? "marginal"
                                                      : "no") +
                " (eigenvalues of the velocity Jacobian: " + ev + " 1/s)");
  return out;
}

}  // namespace lumbricus::analysis
