#pragma once
/// @file
/// @brief Internals of trim(): small nonlinear systems F(x) = 0 solved by Newton's method
/// (Armijo line search, Levenberg-Marquardt fallback) and by pseudo-transient continuation.
/// F is any object with `Vec operator()(const Vec&)` and `Mat jacobian(const Vec&, double h)`.

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lumbricus::analysis::detail {

struct SolveStats {
  int iterations = 0;
  bool diverged = false;
};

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

}  // namespace lumbricus::analysis::detail
