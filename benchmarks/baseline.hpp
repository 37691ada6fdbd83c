#pragma once
// Hand-written baseline: the fang2021 robot's equations for every model (Surge, Heave, SurgeYaw,
// Planar, Vertical, six DOF Euler and quaternion) in plain
// C++ (no Eigen, no odeint), stepped by a hand-written classical Runge-Kutta 4. It is what the
// library's generic code is measured against (benchmarks) and checked against (tests).
//
// Valid only for a vehicle like the preset: diagonal mass matrix (r_g = 0, diagonal added
// mass), W = B with r_g = r_b (restoring g = 0), and the preset's damping terms only:
//   X_uu u|u|, Y_v|v| v|v|, Z_w|w| w|w|, K_p p, M_q|q| q|q|, N_r|r| r|r|.
// from_vehicle() checks these assumptions and throws std::invalid_argument otherwise.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace lumbricus_baseline {

// Parameters, read from a lumbricus::Vehicle (so both codes use the same numbers at run time).
struct Params {
  double M[6];     // diagonal of M = M_RB + M_A: m + lambda11, ..., Iz + lambda66
  double invM[6];  // 1 / M[i]
  double X_uu, Y_vv, Z_ww, K_p, M_qq, N_rr;  // damping (positive)
  double L_L, L_R, L_F, L_B;                 // thruster arms [m]
};

// Extracts and validates the parameters of a lumbricus::Vehicle<double, 4>.
template <class Vehicle>
Params from_vehicle(const Vehicle& v) {
  Params p{};
  const auto& M = v.mass_matrix();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j && M(i, j) != 0.0)
        throw std::invalid_argument("baseline: mass matrix must be diagonal");
  for (int i = 0; i < 6; ++i) {
    p.M[i] = M(i, i);
    p.invM[i] = 1.0 / M(i, i);
  }
  const auto& g = v.restoring();
  if (g.weight != g.buoyancy || g.r_g != g.r_b)
    throw std::invalid_argument("baseline: needs W = B and r_g = r_b (g = 0)");
  const auto& d = v.damping();
  p.X_uu = d.X_uu;
  p.Y_vv = d.Y_v_absv;
  p.Z_ww = d.Z_w_absw;
  p.K_p = d.K_p;
  p.M_qq = d.M_q_absq;
  p.N_rr = d.N_r_absr;
  auto other = d;
  other.X_uu = other.Y_v_absv = other.Z_w_absw = other.K_p = other.M_q_absq = other.N_r_absr = 0;
  for (const auto& e : other.table())
    if (other.*(e.member) != 0.0)
      throw std::invalid_argument("baseline: damping term " + std::string(e.name) +
                                  " is not in the baseline");
  const auto& B = v.thrusters().matrix();
  p.L_L = B(5, 0);
  p.L_R = -B(5, 1);
  p.L_F = -B(4, 2);
  p.L_B = B(4, 3);
  return p;
}

// SurgeYaw, state [x y psi u r], forces [F_L F_R F_F F_B]:
//   x' = u cos psi, y' = u sin psi, psi' = r,
//   (m + lambda11) u' = F_L + F_R - X_uu u|u|,
//   (Iz + lambda66) r' = L_L F_L - L_R F_R - N_r|r| r|r|.
// (With sway held at zero the Coriolis terms of u and r vanish: -(m + lambda22) v r = 0 and
// (lambda11 - lambda22) u v = 0.)
struct SurgeYaw {
  static constexpr int n = 5;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double psi = x[2], u = x[3], r = x[4];
    dx[0] = u * std::cos(psi);
    dx[1] = u * std::sin(psi);
    dx[2] = r;
    dx[3] = (f[0] + f[1] - p->X_uu * u * std::fabs(u)) * p->invM[0];
    dx[4] = (p->L_L * f[0] - p->L_R * f[1] - p->N_rr * r * std::fabs(r)) * p->invM[5];
  }
};

// Surge, state [x u]: x' = u, (m + lambda11) u' = F_L + F_R - X_uu u|u|.
struct Surge {
  static constexpr int n = 2;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double u = x[1];
    dx[0] = u;
    dx[1] = (f[0] + f[1] - p->X_uu * u * std::fabs(u)) * p->invM[0];
  }
};

// Heave, state [z w] (z down): z' = w, (m + lambda33) w' = F_F + F_B - Z_w|w| w|w|.
struct Heave {
  static constexpr int n = 2;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double w = x[1];
    dx[0] = w;
    dx[1] = (f[2] + f[3] - p->Z_ww * w * std::fabs(w)) * p->invM[2];
  }
};

// Planar surge-sway-yaw, state [x y psi u v r], M = diag(M0, M1, M5) on (u, v, r):
//   x' = u cos psi - v sin psi, y' = u sin psi + v cos psi, psi' = r,
//   M0 u' = F_L + F_R + M1 v r - X_uu u|u|,
//   M1 v' = -M0 u r - Y_v|v| v|v|,
//   M5 r' = L_L F_L - L_R F_R - (M1 - M0) u v - N_r|r| r|r|  (the Munk moment).
struct Planar {
  static constexpr int n = 6;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double psi = x[2], u = x[3], v = x[4], r = x[5];
    const double* M = p->M;
    const double a0 = M[0] * u, a1 = M[1] * v;
    const double c0 = -(r * a1), c1 = r * a0, c5 = u * a1 - v * a0;
    const double cp = std::cos(psi), sp = std::sin(psi);
    dx[0] = cp * u - sp * v;
    dx[1] = sp * u + cp * v;
    dx[2] = r;
    dx[3] = (f[0] + f[1] - c0 - p->X_uu * u * std::fabs(u)) * p->invM[0];
    dx[4] = (-c1 - p->Y_vv * v * std::fabs(v)) * p->invM[1];
    dx[5] = (p->L_L * f[0] - p->L_R * f[1] - c5 - p->N_rr * r * std::fabs(r)) * p->invM[5];
  }
};

// Vertical surge-heave-pitch, state [x z theta u w q], M = diag(M0, M2, M4) on (u, w, q):
//   x' = u cos theta + w sin theta, z' = -u sin theta + w cos theta, theta' = q,
//   M0 u' = F_L + F_R - M2 w q - X_uu u|u|,
//   M2 w' = F_F + F_B + M0 u q - Z_w|w| w|w|,
//   M4 q' = -L_F F_F + L_B F_B - (M0 - M2) u w - M_q|q| q|q|.
struct Vertical {
  static constexpr int n = 6;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double theta = x[2], u = x[3], w = x[4], q = x[5];
    const double* M = p->M;
    const double a0 = M[0] * u, a2 = M[2] * w;
    const double c0 = q * a2, c2 = -(q * a0), c4 = w * a0 - u * a2;
    const double ct = std::cos(theta), st = std::sin(theta);
    dx[0] = ct * u + st * w;
    dx[1] = -st * u + ct * w;
    dx[2] = q;
    dx[3] = (f[0] + f[1] - c0 - p->X_uu * u * std::fabs(u)) * p->invM[0];
    dx[4] = (f[2] + f[3] - c2 - p->Z_ww * w * std::fabs(w)) * p->invM[2];
    dx[5] = (-p->L_F * f[2] + p->L_B * f[3] - c4 - p->M_qq * q * std::fabs(q)) * p->invM[4];
  }
};

// The six-DOF kinetics shared by both attitudes: nu' from nu = x[0..5] (body frame) into
// dnu[0..5]:  M nu' = tau - C(nu) nu - d(nu)  (g = 0),
//   C(nu) nu = [w x a1 ; v x a1 + w x a2], a1 = M_11 v, a2 = M_22 w (rigid body + added mass,
//   both diagonal here), v = [u v w], w = [p q r].
inline void six_dof_kinetics(const Params* p, const double* f, const double* nu, double* dnu) {
  const double u = nu[0], v = nu[1], w = nu[2], pp = nu[3], q = nu[4], r = nu[5];
  const double* M = p->M;
  const double a1x = M[0] * u, a1y = M[1] * v, a1z = M[2] * w;
  const double a2x = M[3] * pp, a2y = M[4] * q, a2z = M[5] * r;
  const double c0 = q * a1z - r * a1y;
  const double c1 = r * a1x - pp * a1z;
  const double c2 = pp * a1y - q * a1x;
  const double c3 = (v * a1z - w * a1y) + (q * a2z - r * a2y);
  const double c4 = (w * a1x - u * a1z) + (r * a2x - pp * a2z);
  const double c5 = (u * a1y - v * a1x) + (pp * a2y - q * a2x);
  // tau = B f (four propellers)
  const double X = f[0] + f[1], Z = f[2] + f[3];
  const double Mt = -p->L_F * f[2] + p->L_B * f[3], N = p->L_L * f[0] - p->L_R * f[1];
  dnu[0] = (X - c0 - p->X_uu * u * std::fabs(u)) * p->invM[0];
  dnu[1] = (-c1 - p->Y_vv * v * std::fabs(v)) * p->invM[1];
  dnu[2] = (Z - c2 - p->Z_ww * w * std::fabs(w)) * p->invM[2];
  dnu[3] = (-c3 - p->K_p * pp) * p->invM[3];
  dnu[4] = (Mt - c4 - p->M_qq * q * std::fabs(q)) * p->invM[4];
  dnu[5] = (N - c5 - p->N_rr * r * std::fabs(r)) * p->invM[5];
}

// Six DOF, Euler ZYX attitude, state [x y z phi theta psi u v w p q r]: eta' = J(eta) nu and
// the kinetics above.
struct SixDofEuler {
  static constexpr int n = 12;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double phi = x[3], theta = x[4], psi = x[5];
    const double u = x[6], v = x[7], w = x[8], pp = x[9], q = x[10], r = x[11];
    six_dof_kinetics(p, f, x + 6, dx + 6);
    // Kinematics
    const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                 cp = std::cos(psi), sp = std::sin(psi);
    dx[0] = cp * ct * u + (-sp * cf + cp * st * sf) * v + (sp * sf + cp * cf * st) * w;
    dx[1] = sp * ct * u + (cp * cf + sf * st * sp) * v + (-cp * sf + st * sp * cf) * w;
    dx[2] = -st * u + ct * sf * v + ct * cf * w;
    const double tt = st / ct;
    dx[3] = pp + sf * tt * q + cf * tt * r;
    dx[4] = cf * q - sf * r;
    dx[5] = (sf * q + cf * r) / ct;
  }
};

// Six DOF, unit-quaternion attitude, state [x y z qw qx qy qz u v w p q r]: the same kinetics
// as SixDofEuler; p' = R(q) [u v w] (R from the normalised quaternion), q' = 1/2 q (x) [0 p q r].
struct SixDofQuaternion {
  static constexpr int n = 13;
  const Params* p;
  const double* f;
  void operator()(const double* x, double* dx) const {
    const double u = x[7], v = x[8], w = x[9], pp = x[10], q = x[11], r = x[12];
    six_dof_kinetics(p, f, x + 7, dx + 7);
    const double q0 = x[3], q1 = x[4], q2 = x[5], q3 = x[6];
    const double nq = std::sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
    const double qw = q0 / nq, qx = q1 / nq, qy = q2 / nq, qz = q3 / nq;
    const double R00 = 1 - 2 * (qy * qy + qz * qz), R01 = 2 * (qx * qy - qz * qw),
                 R02 = 2 * (qx * qz + qy * qw);
    const double R10 = 2 * (qx * qy + qz * qw), R11 = 1 - 2 * (qx * qx + qz * qz),
                 R12 = 2 * (qy * qz - qx * qw);
    const double R20 = 2 * (qx * qz - qy * qw), R21 = 2 * (qy * qz + qx * qw),
                 R22 = 1 - 2 * (qx * qx + qy * qy);
    dx[0] = R00 * u + R01 * v + R02 * w;
    dx[1] = R10 * u + R11 * v + R12 * w;
    dx[2] = R20 * u + R21 * v + R22 * w;
    dx[3] = -0.5 * (q1 * pp + q2 * q + q3 * r);
    dx[4] = 0.5 * (q0 * pp + q2 * r - q3 * q);
    dx[5] = 0.5 * (q0 * q + q3 * pp - q1 * r);
    dx[6] = 0.5 * (q0 * r + q1 * q - q2 * pp);
  }
};

// Classical RK4 with odeint's arrangement of the sums, so both round alike:
//   x1 = x + h/2 k1, x2 = x + h/2 k2, x3 = x + h k3,
//   x <- x + h/6 k1 + h/3 k2 + h/3 k3 + h/6 k4.
template <class F>
void rk4_step(const F& f, double* x, double h) {
  constexpr int n = F::n;
  double k1[n], k2[n], k3[n], k4[n], y[n];
  const double h2 = 0.5 * h, h6 = h / 6.0, h3 = h / 3.0;
  f(x, k1);
  for (int i = 0; i < n; ++i) y[i] = x[i] + h2 * k1[i];
  f(y, k2);
  for (int i = 0; i < n; ++i) y[i] = x[i] + h2 * k2[i];
  f(y, k3);
  for (int i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
  f(y, k4);
  for (int i = 0; i < n; ++i) x[i] = x[i] + h6 * k1[i] + h3 * k2[i] + h3 * k3[i] + h6 * k4[i];
}

// Controlled Dormand-Prince 5(4) with odeint's step control, written out: FSAL (k1 is the last
// step's end derivative), the error estimate of the 5th against the 4th order solution, the
// error norm max_i |err_i| / (atol + rtol (|x_i| + |h| |k1_i|)), a rejected trial shrinks h by
// max(0.9 err^(-1/3), 0.2), an accepted one with err < 0.5 grows it by 0.9 err^(-1/5) (err at
// least 5^-5). The sums run in odeint's order, so the library's controlled dopri5 and this one
// take the same steps to round-off.
template <class F>
struct Dopri5 {
  static constexpr int n = F::n;
  double atol, rtol;
  double k1[n] = {};
  bool first = true;

  // One trial of h from (t, x); true (x, t advanced) when accepted. h is the next trial.
  bool try_step(const F& f, double* x, double& t, double& h) {
    if (first) {
      f(x, k1);
      first = false;
    }
    double k2[n], k3[n], k4[n], k5[n], k6[n], k7[n], y[n], xn[n];
    const double a21 = h * (1.0 / 5.0);
    const double a31 = h * (3.0 / 40.0), a32 = h * (9.0 / 40.0);
    const double a41 = h * (44.0 / 45.0), a42 = h * (-56.0 / 15.0), a43 = h * (32.0 / 9.0);
    const double a51 = h * (19372.0 / 6561.0), a52 = h * (-25360.0 / 2187.0),
                 a53 = h * (64448.0 / 6561.0), a54 = h * (-212.0 / 729.0);
    const double a61 = h * (9017.0 / 3168.0), a62 = h * (-355.0 / 33.0),
                 a63 = h * (46732.0 / 5247.0), a64 = h * (49.0 / 176.0),
                 a65 = h * (-5103.0 / 18656.0);
    const double c1 = 35.0 / 384.0, c3 = 500.0 / 1113.0, c4 = 125.0 / 192.0, c5 = -2187.0 / 6784.0,
                 c6 = 11.0 / 84.0;
    const double b1 = h * c1, b3 = h * c3, b4 = h * c4, b5 = h * c5, b6 = h * c6;
    const double e1 = h * (c1 - 5179.0 / 57600.0), e3 = h * (c3 - 7571.0 / 16695.0),
                 e4 = h * (c4 - 393.0 / 640.0), e5 = h * (c5 - -92097.0 / 339200.0),
                 e6 = h * (c6 - 187.0 / 2100.0), e7 = h * (-1.0 / 40.0);
    for (int i = 0; i < n; ++i) y[i] = x[i] + a21 * k1[i];
    f(y, k2);
    for (int i = 0; i < n; ++i) y[i] = x[i] + a31 * k1[i] + a32 * k2[i];
    f(y, k3);
    for (int i = 0; i < n; ++i) y[i] = x[i] + a41 * k1[i] + a42 * k2[i] + a43 * k3[i];
    f(y, k4);
    for (int i = 0; i < n; ++i) y[i] = x[i] + a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i];
    f(y, k5);
    for (int i = 0; i < n; ++i)
      y[i] = x[i] + a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i];
    f(y, k6);
    for (int i = 0; i < n; ++i)
      xn[i] = x[i] + b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i];
    f(xn, k7);
    double err = 0.0;
    const double ah = std::abs(h);
    for (int i = 0; i < n; ++i) {
      const double e = e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i];
      err = std::max(err, std::abs(e) / (atol + rtol * (std::abs(x[i]) + ah * std::abs(k1[i]))));
    }
    if (err > 1.0) {
      h *= std::max(0.9 * std::pow(err, -1.0 / 3.0), 0.2);
      return false;
    }
    for (int i = 0; i < n; ++i) {
      x[i] = xn[i];
      k1[i] = k7[i];
    }
    t += h;
    if (err < 0.5) {
      err = std::max(std::pow(5.0, -5.0), err);
      h *= 0.9 * std::pow(err, -1.0 / 5.0);
    }
    return true;
  }
  // Starts again from a new state (the next trial re-evaluates k1).
  void reset() { first = true; }
};

// What integrate_dopri5 did: accepted steps and rejected trials.
struct AdaptiveRun {
  std::size_t steps = 0, rejected = 0;
};

// An adaptive run of x from t = 0 to t1 with the controlled dopri5 above, as
// lumbricus::simulate() runs one observed only at t1: the first trial from the derivative's
// scale (ode45's rule: rh = max_i |f_i| / max(|x_i|, atol / rtol) / (0.8 rtol^(1/5)), h = 1 / rh
// when t1 rh > 1, else t1; not below 1e-11 t1), then trials of h, the last one clipped to land
// on t1 (a clipped step's proposal is kept only if it is longer).
template <class F>
AdaptiveRun integrate_dopri5(const F& f, double* x, double t1, double atol, double rtol) {
  constexpr int n = F::n;
  double f0[n];
  f(x, f0);
  const double threshold = atol / rtol;
  double rate = 0.0;
  for (int i = 0; i < n; ++i)
    rate = std::max(rate, std::abs(f0[i]) / std::max(std::abs(x[i]), threshold));
  const double rh = rate / (0.8 * std::pow(rtol, 1.0 / 5.0));
  double h = t1 * rh > 1.0 ? 1.0 / rh : t1;
  h = std::max(h, 1e-11 * t1);
  Dopri5<F> dp{atol, rtol};
  double t = 0.0;
  AdaptiveRun run;
  while (t < t1) {
    const double remaining = t1 - t;
    const bool clipped = h >= remaining;
    double htry = clipped ? remaining : h;
    if (dp.try_step(f, x, t, htry)) {
      ++run.steps;
      if (clipped) t = t1;
      if (!clipped || htry > h) h = htry;
    } else {
      ++run.rejected;
      h = htry;
    }
  }
  return run;
}

}  // namespace lumbricus_baseline
