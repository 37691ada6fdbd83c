#pragma once
/// @file
/// @brief Steady states (trim) of any swimming model under constant propeller forces: a
/// globalised Newton solve on the velocity equations (detail/nonlinear_solver.hpp), with the
/// turning circle (turning.hpp) and the linear stability (stability.hpp) of the solution.

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <lumbricus/analysis/closed_form.hpp>
#include <lumbricus/analysis/detail/nonlinear_solver.hpp>
#include <lumbricus/analysis/detail/text.hpp>
#include <lumbricus/analysis/detail/velocity_equations.hpp>
#include <lumbricus/analysis/stability.hpp>
#include <lumbricus/analysis/turning.hpp>
#include <lumbricus/core/error.hpp>
#include <lumbricus/core/model_concept.hpp>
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

/// @brief Name of a status, spelled like the enumerator ("converged", "no_steady_state",
/// "not_converged", "not_stationary"; "invalid" for a value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(TrimStatus s) noexcept {
  switch (s) {
    case TrimStatus::converged: return "converged";
    case TrimStatus::no_steady_state: return "no_steady_state";
    case TrimStatus::not_converged: return "not_converged";
    case TrimStatus::not_stationary: return "not_stationary";
  }
  return "invalid";
}
namespace detail {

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
      model.vehicle().thrusters().load(f) + model.vehicle().restoring().load(R);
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
/// @param model any SwimmingModel (a VehicleModel, double or float scalar); @param f propeller
/// forces [N]
/// @param options tolerances, iteration limits, Jacobian step and the reference pose
/// @note Steady states of Eq. (4), (6), (9/10), (2-3), (7-8) and (1) of the paper.
template <VehicleModel Model>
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
        // Appended piece by piece: GCC 12's -Warray-bounds misfires on a chain of temporary
        // strings here, depending on what else the translation unit inlines.
        why += "DOF ";
        why += detail::velocity_name(k);
        why += ": a net load (";
        why += detail::load_name(k);
        why += " row, ";
        why += detail::velocity_name(k);
        why += "_dot = ";
        why += detail::fmt(F0(i));
        why +=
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
template <VehicleModel Model>
[[nodiscard]] TrimResult<Model> trim(const Model& model, const typename Model::force_type& f,
                                     const TrimOptions& options) {
  TrimResult<Model> res = detail::trim_at_pose(model, f, options);
  if constexpr (detail::trim_angle_count<Model>() > 0) {
    if (!res.pose_independent && res.status != TrimStatus::no_steady_state)
      detail::trim_attitude(model, f, options, res);
  }
  return res;
}

}  // namespace lumbricus::analysis
