#pragma once
/// @file
/// @brief Linear stability of a steady state: the eigenvalues of its Jacobian and their class
/// (stable, marginal, unstable).

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <string_view>

#include <lumbricus/core/types.hpp>

namespace lumbricus::analysis {

/// @brief Linear stability of a steady state from the eigenvalues of the velocity Jacobian.
enum class Stability {
  stable,    ///< every eigenvalue has Re < -margin (asymptotically stable)
  marginal,  ///< the largest Re is within +-margin of 0: the linearisation decides nothing
             ///< (e.g. pure quadratic damping at a zero velocity has a zero eigenvalue)
  unstable,  ///< some eigenvalue has Re > margin
  unknown,   ///< not computed (no steady state)
};

/// @brief Name of a stability class, spelled like the enumerator ("stable", "marginal",
/// "unstable", "unknown"; "invalid" for a value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(Stability s) noexcept {
  switch (s) {
    case Stability::stable: return "stable";
    case Stability::marginal: return "marginal";
    case Stability::unstable: return "unstable";
    case Stability::unknown: return "unknown";
  }
  return "invalid";
}
namespace detail {

/// Eigenvalues of J and the stability class with margin margin_rel * max(1, rho).
template <class Mat, class CVec>
Stability classify(const Mat& J, CVec& eig, double margin_rel) {
  if constexpr (Mat::RowsAtCompileTime == 1) {
    eig(0) = std::complex<double>(J(0, 0), 0.0);
  } else {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(J),
                                                 false);  // see detail::solve_small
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

}  // namespace lumbricus::analysis
