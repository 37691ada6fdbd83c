#pragma once
/// @file
/// @brief The first trial step of an adaptive run, from the derivative's scale (the rule of
/// MATLAB's ode45): a step that meets the relative tolerance when the solution changes on the
/// time scale of |x| / |f|, so the first trials are rarely rejected, and no evaluations are
/// spent shrinking a trial as long as the observation interval.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <lumbricus/core/error.hpp>

namespace lumbricus {

/// @brief A first trial step [s] for an adaptive stepper of error order `error_order` with the
/// tolerances abs_tol and rel_tol, at (t0, x0), not above h_max.
///
/// With the threshold c = abs_tol / rel_tol (below it a component counts as absolute):
/// rh = max_i |f_i(t0, x0)| / max(|x0_i|, c) / (0.8 rel_tol^(1 / (error_order + 1))), and the
/// step is h_max, or 1 / rh when h_max rh > 1 (MATLAB's ode45 chooses its first step so).
/// Costs one evaluation of the system.
/// @param system an odeint system sys(x, dxdt, t)
/// @param x0 the start state (any state odeint takes: Eigen vector, std::vector, std::array)
/// @param t0 the start time [s]
/// @param h_max the largest step to return [s] (> 0), e.g. the observation interval
/// @param abs_tol, rel_tol the stepper's absolute and relative error tolerances (> 0)
/// @param error_order the order of the stepper's error estimate (4 for dopri5 and cash-karp)
/// @return the first trial step [s], in (0, h_max]
template <class System, class State, class Time>
[[nodiscard]] Time starting_step(System& system, const State& x0, const Time& t0, const Time& h_max,
                                 double abs_tol, double rel_tol, unsigned error_order) {
  using detail::value_of;
  const std::size_t n = static_cast<std::size_t>(x0.size());
  const double hmax = value_of(h_max);
  if (n == 0 || !(hmax > 0.0) || !(rel_tol > 0.0) || !(abs_tol > 0.0)) return h_max;
  State f0 = x0;
  system(x0, f0, t0);
  const double threshold = abs_tol / rel_tol;
  double rate = 0.0;  // max_i |f_i| / max(|x_i|, threshold) [1/s]
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<decltype(x0.size())>(i);
    const double r = std::abs(value_of(f0[k])) / std::max(std::abs(value_of(x0[k])), threshold);
    if (!(r <= rate)) rate = r;  // a NaN wins: simulate's state checks report it
  }
  const double rh =
      rate / (0.8 * std::pow(rel_tol, 1.0 / (static_cast<double>(error_order) + 1.0)));
  if (!std::isfinite(rh)) return h_max;
  return hmax * rh > 1.0 ? Time(1.0 / rh) : h_max;
}

}  // namespace lumbricus
