#pragma once
/// @file
/// @brief Located events of the crawl: the exact time at which the crawling body has advanced a
/// given distance (found by root finding on the smooth displacement, not at the next fixed
/// step), and the crawl's instantaneous velocity.
///
/// The body displacement of `GaitKinematics` is X(t) = eta V dt (n + s(tau)), n = floor(t/dt),
/// tau = t/dt - n (kinematics.hpp): smooth inside each actuation, continuous and non-decreasing
/// across them. The crossing X(t) = D is bracketed in one actuation [n dt, (n+1) dt] straight
/// from D / (eta V dt) (no scan over the actuations before it), then located by the Illinois
/// variant of regula falsi, safeguarded by bisection, to a time tolerance (1e-12 s by default).

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/kinematics.hpp>
#include <lumbricus/gait/servo_profile.hpp>

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

namespace lumbricus {

namespace detail {

/// Rate ds/dtau of a servo profile at tau in [0, 1] (analytic for the library's profiles,
/// central differences for any other policy).
template <class Profile, class Scalar>
[[nodiscard]] Scalar profile_rate(Scalar tau) {
  using std::sin;
  if (!(tau >= Scalar(0)) || !(tau <= Scalar(1))) return Scalar(0);
  if constexpr (std::is_same_v<Profile, CosineRamp>) {
    constexpr double pi = 3.14159265358979323846;
    return Scalar(0.5 * pi) * sin(Scalar(pi) * tau);
  } else if constexpr (std::is_same_v<Profile, Smoothstep>) {
    return Scalar(6) * tau * (Scalar(1) - tau);
  } else if constexpr (std::is_same_v<Profile, LinearRamp>) {
    return Scalar(1);
  } else {
    const Scalar h(1e-5);
    const Scalar lo = tau - h < Scalar(0) ? Scalar(0) : tau - h;
    const Scalar hi = tau + h > Scalar(1) ? Scalar(1) : tau + h;
    return (Profile::template value<Scalar>(hi) - Profile::template value<Scalar>(lo)) / (hi - lo);
  }
}

/// First root of an increasing f in (a, b] with f(a) < 0 <= f(b): Illinois regula falsi with a
/// bisection safeguard; returns a time t with f(t) >= 0 within `tolerance` of the root.
template <class Scalar, class F>
[[nodiscard]] Scalar illinois_root(F&& f, Scalar a, Scalar b, Scalar fa, Scalar fb,
                                   Scalar tolerance) {
  int side = 0;  // which end the last step replaced: -1 b, +1 a
  Scalar width_before = b - a;
  for (int iteration = 0; iteration < 400 && b - a > tolerance; ++iteration) {
    Scalar c = (a * fb - b * fa) / (fb - fa);
    // Safeguard: every third step, bisect unless the bracket halved since the last check.
    if (iteration % 3 == 2) {
      if (b - a > Scalar(0.5) * width_before) c = Scalar(0.5) * (a + b);
      width_before = b - a;
    }
    if (!(c > a && c < b)) c = Scalar(0.5) * (a + b);
    if (!(c > a && c < b)) break;  // a and b are adjacent floating-point numbers
    const Scalar fc = f(c);
    if (fc == Scalar(0)) return c;
    if (fc > Scalar(0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= Scalar(0.5);
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= Scalar(0.5);
      side = +1;
    }
  }
  return b;
}

}  // namespace detail

/// @brief Instantaneous velocity of the crawling body (the mean of the segment midpoints),
/// @f[ \dot X(t) = \eta \bar V\, s'(\tau), \quad \tau = t/\Delta t - \lfloor t/\Delta t \rfloor @f]
/// [m/s], positive forward along the pipe axis; continuous for profiles that start and stop at
/// rest (`CosineRamp`, `Smoothstep`), constant eta V for `LinearRamp`.
/// @param crawl the gait kinematics
/// @param t time [s], >= 0
/// @throws invalid_parameter naming "t" when t is negative or not finite
/// @note Time derivative of the time-resolved Eq. (11) (gait/kinematics.hpp).
template <class Scalar, class Profile>
[[nodiscard]] Scalar crawl_velocity(const GaitKinematics<Scalar, Profile>& crawl, Scalar t) {
  using std::floor;
  detail::require_non_negative(t, "t");
  const Scalar x = t / crawl.dt();
  return crawl.average_speed() * detail::profile_rate<Profile>(x - floor(x));
}

/// @brief The first time at which the crawling body (the mean of the segment midpoints) has
/// advanced `distance`: the root of X(t) = distance, located inside its actuation.
/// @param crawl the gait kinematics
/// @param distance forward displacement to reach [m], > 0
/// @param tolerance time tolerance [s], > 0 (raised to a few ulps of the crossing time where the
///        scalar cannot resolve it, e.g. for float)
/// @return the crossing time [s]; std::nullopt when the crawl makes no progress (a gait that
///         does not anchor: `GaitKinematics::unanchored`, or a `PipeCrawler` whose segments do
///         not reach the wall), so the distance is never reached
/// @throws invalid_parameter naming "distance" or "tolerance"
template <class Scalar, class Profile>
[[nodiscard]] std::optional<Scalar> crossing_time(const GaitKinematics<Scalar, Profile>& crawl,
                                                  Scalar distance,
                                                  Scalar tolerance = Scalar(1e-12)) {
  using std::floor;
  detail::require_positive(distance, "distance");
  detail::require_positive(tolerance, "tolerance");
  const Scalar per_actuation = crawl.average_speed() * crawl.dt();
  if (!(per_actuation > Scalar(0))) return std::nullopt;
  const Scalar q = floor(distance / per_actuation);
  if (!(q < Scalar(1e15)))
    throw invalid_parameter("distance", "needs more than 1e15 actuations to crawl (got " +
                                            detail::to_string_value(distance) + " m)");
  // Bracket: X(n dt) < distance <= X((n+1) dt). X(n dt) = n eta V dt up to rounding, so the
  // estimate is off by at most one actuation.
  auto f = [&](Scalar t) -> Scalar { return crawl.mean_displacement(t) - distance; };
  auto n = static_cast<std::int64_t>(q);
  auto at = [&](std::int64_t i) -> Scalar { return static_cast<Scalar>(i) * crawl.dt(); };
  while (n > 0 && !(f(at(n)) < Scalar(0))) --n;
  while (!(f(at(n + 1)) >= Scalar(0))) ++n;
  const Scalar a = at(n), b = at(n + 1);
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar tol = tolerance > Scalar(4) * eps * b ? tolerance : Scalar(4) * eps * b;
  return detail::illinois_root(f, a, b, f(a), f(b), tol);
}

}  // namespace lumbricus
