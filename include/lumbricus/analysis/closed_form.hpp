#pragma once
/// @file
/// @brief Closed-form steady states of the decoupled swimming models (Eq. 4, 6, 9/10): the
/// oracles that the Newton trim of trim.hpp is checked against, and its start guesses.

#include <cmath>
#include <limits>
#include <optional>

#include <lumbricus/core/types.hpp>
#include <lumbricus/vehicle/damping.hpp>

namespace lumbricus::analysis {

/// @brief Steady velocity x of one DOF whose damping is linear plus quadratic on each side:
/// for x >= 0 it solves @f$ a_+ x + b_+ x^2 = F @f$, for x < 0 with s = -x it solves
/// @f$ a_- s + b_- s^2 = -F @f$ (a: linear [N s/m or N m s/rad], b: quadratic
/// [N s^2/m^2 or N m s^2/rad^2], F: the net generalised force [N or N m]).
///
/// This covers every direct damping term of the paper: X_u u + X_uu u|u| (a_+ = a_- = X_u,
/// b_+ = b_- = X_uu), and the heave row of Eq. (8) Z_w w + Z_|w| |w| + Z_w|w| w|w| + Z_ww w^2
/// (a_+- = Z_w +- Z_|w|, b_+- = Z_w|w| +- Z_ww).
/// @return the root, or std::nullopt when no non-negative (a, b) pair of the needed side
/// opposes F (e.g. F != 0 with a = b = 0: nothing damps that DOF, no steady state exists).
/// F = 0 always gives x = 0; a non-finite F or coefficient gives std::nullopt (never NaN).
[[nodiscard]] inline std::optional<double> one_dof_steady_velocity(double a_pos, double b_pos,
                                                                   double a_neg, double b_neg,
                                                                   double F) {
  if (!std::isfinite(F)) return std::nullopt;
  if (F == 0.0) return 0.0;
  const double a = F > 0 ? a_pos : a_neg, b = F > 0 ? b_pos : b_neg, f = std::abs(F);
  if (!(a >= 0.0) || !(b >= 0.0) || (a == 0.0 && b == 0.0)) return std::nullopt;
  // Positive root of b s^2 + a s - f = 0, in the cancellation-free form 2f / (a + sqrt(a^2 + 4bf)).
  const double s = 2.0 * f / (a + std::sqrt(a * a + 4.0 * b * f));
  if (!std::isfinite(s)) return std::nullopt;
  return F > 0 ? s : -s;
}

/// @brief Steady surge speed u [m/s] of the surge-only model, Eq. (6):
/// @f$ X_u u + X_{uu} u|u| = X_T @f$, so @f$ u = \mathrm{sign}(X_T)\sqrt{|X_T| / X_{uu}} @f$
/// with pure quadratic damping.
/// @param d damping (X_u, X_uu used); @param X_T surge thrust F_L + F_R [N]
/// @return std::nullopt when X_T != 0 and X_u = X_uu = 0 (no steady state)
/// @note Eq. (6) of the paper (which writes X_uu u^2; the library's u|u| damps reverse too).
[[nodiscard]] inline std::optional<double> surge_steady_speed(const Damping<double>& d,
                                                              double X_T) {
  return one_dof_steady_velocity(d.X_u, d.X_uu, d.X_u, d.X_uu, X_T);
}

/// @brief Steady heave speed w [m/s] (z down, positive sinking) of the heave-only model,
/// Eq. (9)/(10): @f$ Z_w w + Z_{|w|}|w| + Z_{w|w|} w|w| + Z_{ww} w^2 = Z_T @f$, so
/// @f$ w = \mathrm{sign}(Z_T)\sqrt{|Z_T| / Z_{w|w|}} @f$ with pure quadratic damping.
/// @param d damping (Z_w, Z_|w|, Z_w|w|, Z_ww used); @param Z_T heave thrust F_F + F_B [N]
/// @return std::nullopt when no damping opposes Z_T
/// @note Eq. (9) and (10) of the paper.
[[nodiscard]] inline std::optional<double> heave_steady_speed(const Damping<double>& d,
                                                              double Z_T) {
  return one_dof_steady_velocity(d.Z_w + d.Z_absw, d.Z_w_absw + d.Z_ww, d.Z_w - d.Z_absw,
                                 d.Z_w_absw - d.Z_ww, Z_T);
}

/// @brief Steady yaw rate r [rad/s] with sway suppressed, the yaw row of Eq. (4):
/// @f$ N_r r + N_{r|r|} r|r| = N_T @f$.
/// @param d damping (N_r, N_r|r| used); @param N_T yaw moment F_L L_L - F_R L_R [N m]
/// @return std::nullopt when N_T != 0 and N_r = N_r|r| = 0
/// @note Eq. (4) of the paper.
[[nodiscard]] inline std::optional<double> yaw_steady_rate(const Damping<double>& d, double N_T) {
  return one_dof_steady_velocity(d.N_r, d.N_r_absr, d.N_r, d.N_r_absr, N_T);
}

/// @brief Steady state (u [m/s], r [rad/s]) of the paper's circle model, Eq. (4):
/// @f$ X_u u + X_{uu} u|u| + X_{rr} r^2 = X_T, \quad N_r r + N_{r|r|} r|r| = N_T @f$.
/// The yaw row is solved first, then the surge row with the thrust less X_rr r^2.
/// Valid for a diagonal active mass block (no lambda_16/lambda_26 cross terms), as the
/// paper's Eq. (4) and the fang2021 preset have.
/// @param d damping; @param X_T = F_L + F_R [N]; @param N_T = F_L L_L - F_R L_R [N m]
/// @return [u, r], or std::nullopt when one of the rows has no steady state
/// @note Eq. (4) of the paper.
[[nodiscard]] inline std::optional<Eigen::Vector2d> surge_yaw_steady_state(const Damping<double>& d,
                                                                           double X_T, double N_T) {
  const std::optional<double> r = yaw_steady_rate(d, N_T);
  if (!r) return std::nullopt;
  const std::optional<double> u = surge_steady_speed(d, X_T - d.X_rr * (*r) * (*r));
  if (!u) return std::nullopt;
  return Eigen::Vector2d(*u, *r);
}

/// @brief The transient of a quadratically damped DOF started from rest, the closed-form
/// solution of @f$ m_{tot}\dot u = F - X_{uu} u|u| @f$ with u(0) = 0:
/// @f$ u(t) = V \tanh(t X_{uu} V / m_{tot}), \; V = \mathrm{sign}(F)\sqrt{|F|/X_{uu}} @f$.
/// @param quad X_uu (or Z_w|w|, N_r|r|) > 0; @param force F [N or N m]
/// @param total_mass m_tot = m + lambda11 (or m + lambda33, I_z + lambda66) [kg or kg m^2]
/// @param t time since rest [s]
/// @note The oracle of Eq. (6), (9) and (4)'s yaw row with pure quadratic damping.
[[nodiscard]] inline double quadratic_damping_transient(double quad, double force,
                                                        double total_mass, double t) {
  if (force == 0.0) return 0.0;
  const double V = std::copysign(std::sqrt(std::abs(force) / quad), force);
  return V * std::tanh(t * quad * std::abs(V) / total_mass);
}

}  // namespace lumbricus::analysis
