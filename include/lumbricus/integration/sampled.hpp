#pragma once
/// @file
/// @brief Sampled-data (digital) control in simulate(): a controller called exactly once per
/// sample period with the state at the sample instant, its output held between samples
/// (zero-order hold), under any odeint stepper.

#include <cmath>
#include <cstddef>
#include <functional>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/integration/simulate.hpp>
#include <lumbricus/integration/system.hpp>

namespace lumbricus {

/// @brief A held input: the forces last written by a sampled controller [N], constant between
/// samples (the input policy of the System that simulate_sampled() and RealtimeLoop integrate).
template <class Force>
struct HeldInput {
  const Force* force;  ///< the held forces (owned by the driver)
  /// @brief The held forces, whatever (t, x): a pure function of neither, constant per sample.
  template <class Scalar, class State>
  const Force& operator()(const Scalar& /*t*/, const State& /*x*/) const noexcept {
    return *force;
  }
};

namespace detail {
/// Calls obs(x, t, u) if it takes three arguments, else obs(x, t).
template <class Obs, class State, class Scalar, class Force>
void observe_sample(Obs& obs, const State& x, const Scalar& t, const Force& u) {
  if constexpr (std::is_invocable_v<Obs&, const State&, const Scalar&, const Force&>) {
    obs(x, t, u);
  } else {
    obs(x, t);
  }
}
}  // namespace detail

/// @brief Options of simulate_sampled().
struct SampledOptions {
  /// Integration step inside a sample period [s]: the step of a plain stepper, the first
  /// trial step of an adaptive one (0: one step per period). A period that is not a multiple
  /// of it ends with a shorter step.
  double step = 0.0;
  /// Options of the underlying simulate() calls (one per sample period).
  SimulationOptions simulation = {};
};

/// @brief What a sampled-data simulation did.
template <class State, class Scalar>
struct SampledResult {
  State state;                   ///< final state
  Scalar time;                   ///< final time [s]
  std::size_t samples = 0;       ///< controller calls (= sample periods)
  std::size_t steps = 0;         ///< accepted integration steps (all periods)
  std::size_t rejected = 0;      ///< rejected trial steps (adaptive steppers)
  std::size_t observations = 0;  ///< observer calls
};

/// @brief Integrates a model from t0 to t1 under a sampled-data controller.
///
/// Sample k (t_k = t0 + k T, T = `period`, k = 0 .. N-1, N = ceil((t1 - t0) / T), the last
/// period shortened to end at t1):
///  1. u_k = controller(t_k, x(t_k)): called exactly once per period, in order, with the state
///     at the sample instant (wrap it in a sensor model for a measured state); a stateful
///     controller (an integrator, a filter, a reference model) is called by reference and may
///     keep its state from call to call;
///  2. observer(x(t_k), t_k, u_k);
///  3. x(t_{k+1}) from simulate() over [t_k, t_{k+1}] with u_k held (zero-order hold), with the
///     stepper's own steps: a plain stepper takes steps of `options.step` (the last one of a
///     period shortened), an adaptive one (controlled, dense output) chooses its steps and lands
///     exactly on t_{k+1}: no step straddles a sample instant, where the input jumps. A stepper
///     that carries a derivative from step to step (first-same-as-last) is reset at every
///     sample, so it never reuses a derivative of the previous input.
/// Finally observer(x(t1), t1, u_{N-1}). The result does not depend on the integration step
/// beyond the integration error (a PI loop gives the same trajectory under rk4 and dopri5).
///
/// The continuous feedback input of make_system (f(t, x)) is different: simulate() calls it
/// at every stage of every step, so it must be a pure function of (t, x); a controller with a
/// state belongs here.
///
/// Never allocates beyond what the controller, the observer and the stepper do.
///
/// @param model a swimming model (state_type, scalar_type, force_type, derivative, check,
/// normalize); held by reference
/// @param controller callable (Scalar t, const state_type& x) -> force_type [N], by reference
/// @param stepper any odeint stepper, by reference (its state persists between periods)
/// @param x0 initial state; @param t0 start [s]; @param t1 end [s] (>= t0)
/// @param period sample period T [s] (> 0, finite): the controller's own rate, independent of
/// the integration step
/// @param observer callable (x, t, u) or (x, t) at every sample instant and at t1
/// @param options the plain stepper's step and the simulation's work bounds
/// @throws invalid_parameter for a bad period or step; simulation_error from the state checks
template <class Model, class Controller, class Stepper, class Observer = NullObserver>
SampledResult<typename Model::state_type, typename Model::scalar_type> simulate_sampled(
    const Model& model, Controller&& controller, Stepper&& stepper,
    const typename Model::state_type& x0, typename Model::scalar_type t0,
    typename Model::scalar_type t1, typename Model::scalar_type period, Observer&& observer = {},
    const SampledOptions& options = {}) {
  using Scalar = typename Model::scalar_type;
  using State = typename Model::state_type;
  using Force = typename Model::force_type;
  const double T = detail::value_of(period);
  if (!(T > 0.0) || !std::isfinite(T))
    throw invalid_parameter("period",
                            "must be positive and finite (got " + detail::to_string_value(T) + ")");
  if (!(options.step >= 0.0) || !std::isfinite(options.step))
    throw invalid_parameter("step", "must be >= 0 and finite (0: one step per period)");
  if (!(detail::value_of(t1) >= detail::value_of(t0)))
    throw invalid_parameter("t1", "must not be before t0");
  Model::check(x0, detail::value_of(t0));
  Force held = Force::Zero();
  System<Model, HeldInput<Force>> sys(model, HeldInput<Force>{&held});
  auto& step_ref = static_cast<std::remove_reference_t<Stepper>&>(stepper);
  SampledResult<State, Scalar> res{x0, t0};
  const double span = detail::value_of(t1 - t0);
  const auto n = static_cast<long long>(std::ceil(span / T - 1e-9));
  const Scalar h = options.step > 0.0 ? Scalar(options.step) : period;
  for (long long k = 0; k < n; ++k) {
    const Scalar tk = res.time;
    const Scalar tn = k + 1 >= n ? t1 : Scalar(t0 + Scalar(static_cast<double>(k + 1)) * period);
    held = controller(tk, static_cast<const State&>(res.state));
    ++res.samples;
    detail::observe_sample(observer, static_cast<const State&>(res.state), tk,
                           static_cast<const Force&>(held));
    ++res.observations;
    if constexpr (requires { step_ref.reset(); }) step_ref.reset();
    const Scalar hk = detail::value_of(h) < detail::value_of(tn - tk) ? h : Scalar(tn - tk);
    const auto r =
        simulate(step_ref, sys, res.state, tk, tn, hk, NullObserver{}, options.simulation);
    res.state = r.state;
    res.time = tn;
    res.steps += r.steps;
    res.rejected += r.rejected;
  }
  detail::observe_sample(observer, static_cast<const State&>(res.state), res.time,
                         static_cast<const Force&>(held));
  ++res.observations;
  return res;
}

}  // namespace lumbricus
