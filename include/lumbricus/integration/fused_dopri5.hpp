#pragma once
/// @file
/// @brief A fused Dormand-Prince 5(4) error stepper for fixed-size Eigen states: the stage sums
/// and the error estimate as plain loops over the state, the system call inlined, no algebra
/// dispatch. It is an odeint error stepper with the FSAL property (odeint's
/// explicit_error_stepper_fsal_base gives it every do_step form), so odeint's
/// controlled_runge_kutta and dense_output_runge_kutta wrap it unchanged, and
/// `steppers::dopri5` is this stepper. make_controlled and make_dense (integration/odeint.hpp)
/// wrap it in fused_controlled_dopri5 below: odeint's controlled_runge_kutta written out with
/// the whole trial inlined into the caller (the same steps, bit for bit).
///
/// Results are those of odeint's `runge_kutta_dopri5` bit for bit (for finite states): the
/// coefficients are the same rationals rounded the same way, every stage sum, the error
/// estimate and the dense output run in odeint's order.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <type_traits>

#include <Eigen/Core>
#include <boost/numeric/odeint/algebra/algebra_dispatcher.hpp>
#include <boost/numeric/odeint/algebra/operations_dispatcher.hpp>
#include <boost/numeric/odeint/stepper/base/explicit_error_stepper_fsal_base.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/make_controlled.hpp>
#include <boost/numeric/odeint/stepper/generation/make_dense_output.hpp>
#include <boost/numeric/odeint/util/detail/less_with_sign.hpp>
#include <boost/numeric/odeint/util/resizer.hpp>
#include <boost/numeric/odeint/util/unwrap_reference.hpp>

#include <lumbricus/integration/fused_rk.hpp>

namespace lumbricus {
namespace steppers {

/// @brief The fused Dormand-Prince 5(4) error stepper (FSAL; odeint's ErrorStepper concept),
/// bit for bit odeint's runge_kutta_dopri5; see the file comment. Allocation-free; the last
/// step's stages are kept for the dense output.
/// @tparam State a fixed-size Eigen vector (the model's state_type)
/// @tparam Value the scalar type (double, float or an autodiff scalar)
/// @tparam Deriv the derivative type (State)
/// @tparam Time the time type (Value)
template <class State, class Value = double, class Deriv = State, class Time = Value>
class fused_dopri5
    : public boost::numeric::odeint::explicit_error_stepper_fsal_base<
          fused_dopri5<State, Value, Deriv, Time>, 5, 5, 4, State, Value, Deriv, Time,
          typename boost::numeric::odeint::algebra_dispatcher<State>::algebra_type,
          typename boost::numeric::odeint::operations_dispatcher<State>::operations_type,
          boost::numeric::odeint::initially_resizer> {
  static_assert(std::is_base_of_v<Eigen::MatrixBase<State>, State> &&
                    int(State::SizeAtCompileTime) != int(Eigen::Dynamic),
                "fused_dopri5 needs a fixed-size Eigen state (a model's state_type); use "
                "odeint's runge_kutta_dopri5 for other state types");

 public:
  /// @brief The odeint base (every do_step form, algebra, orders).
  using stepper_base_type = boost::numeric::odeint::explicit_error_stepper_fsal_base<
      fused_dopri5<State, Value, Deriv, Time>, 5, 5, 4, State, Value, Deriv, Time,
      typename boost::numeric::odeint::algebra_dispatcher<State>::algebra_type,
      typename boost::numeric::odeint::operations_dispatcher<State>::operations_type,
      boost::numeric::odeint::initially_resizer>;
  /// @brief odeint: the state type.
  using state_type = State;
  /// @brief odeint: the scalar type.
  using value_type = Value;
  /// @brief odeint: the derivative type.
  using deriv_type = Deriv;
  /// @brief odeint: the time type.
  using time_type = Time;

  /// @brief One step of dt [s] from (t, in) with dxdt_in = f(t, in) into out, and dxdt_out =
  /// f(t + dt, out) (FSAL); in and out, dxdt_in and dxdt_out may be the same objects.
  template <class System, class StateIn, class DerivIn, class StateOut, class DerivOut>
  [[gnu::always_inline]] inline void do_step_impl(System system, const StateIn& in,
                                                  const DerivIn& dxdt_in, time_type t,
                                                  StateOut& out, DerivOut& dxdt_out, time_type dt) {
    const deriv_type k1 = dxdt_in;
    stages(system, in, k1, t, out, dt);
    fused_detail::call_system(system, out, dxdt_out, t + dt);
  }

  /// @brief do_step_impl with the error estimate xerr (the difference of the 5th and 4th
  /// order solutions).
  template <class System, class StateIn, class DerivIn, class StateOut, class DerivOut, class Err>
  [[gnu::always_inline]] inline void do_step_impl(System system, const StateIn& in,
                                                  const DerivIn& dxdt_in, time_type t,
                                                  StateOut& out, DerivOut& dxdt_out, time_type dt,
                                                  Err& xerr) {
    const deriv_type k1 = dxdt_in;
    stages(system, in, k1, t, out, dt);
    fused_detail::call_system(system, out, dxdt_out, t + dt);
    const Value c1 = q(35, 384), c3 = q(500, 1113), c4 = q(125, 192), c5 = q(-2187, 6784),
                c6 = q(11, 84);
    const Value e1 = dt * (c1 - q(5179, 57600)), e3 = dt * (c3 - q(7571, 16695)),
                e4 = dt * (c4 - q(393, 640)), e5 = dt * (c5 - q(-92097, 339200)),
                e6 = dt * (c6 - q(187, 2100)), e7 = dt * q(-1, 40);
    for (int e = 0; e < n; ++e)
      xerr(e) =
          e1 * k1(e) + e3 * k3_(e) + e4 * k4_(e) + e5 * k5_(e) + e6 * k6_(e) + e7 * dxdt_out(e);
  }

  /// @brief Dense output at t in [t_old, t_new] of the last step (Hairer, Norsett, Wanner,
  /// Solving ODEs I, p. 191-192), from its start (x_old, deriv_old) and its end derivative.
  template <class StateOut, class StateIn1, class DerivIn1, class StateIn2, class DerivIn2>
  void calc_state(time_type t, StateOut& x, const StateIn1& x_old, const DerivIn1& deriv_old,
                  time_type t_old, const StateIn2& /*x_new*/, const DerivIn2& deriv_new,
                  time_type t_new) const {
    const Value b1 = q(35, 384), b3 = q(500, 1113), b4 = q(125, 192), b5 = q(-2187, 6784),
                b6 = q(11, 84);
    const time_type dt = (t_new - t_old);
    const Value theta = (t - t_old) / dt;
    const Value X1 =
        Value(5) * (Value(2558722523LL) - Value(31403016) * theta) / Value(11282082432LL);
    const Value X3 =
        Value(100) * (Value(882725551) - Value(15701508) * theta) / Value(32700410799LL);
    const Value X4 = Value(25) * (Value(443332067) - Value(31403016) * theta) / Value(1880347072LL);
    const Value X5 =
        Value(32805) * (Value(23143187) - Value(3489224) * theta) / Value(199316789632LL);
    const Value X6 = Value(55) * (Value(29972135) - Value(7076736) * theta) / Value(822651844);
    const Value X7 = Value(10) * (Value(7414447) - Value(829305) * theta) / Value(29380423);
    const Value theta_m_1 = theta - Value(1);
    const Value theta_sq = theta * theta;
    const Value A = theta_sq * (Value(3) - Value(2) * theta);
    const Value B = theta_sq * theta_m_1;
    const Value C = theta_sq * theta_m_1 * theta_m_1;
    const Value D = theta * theta_m_1 * theta_m_1;
    const Value w1 = dt * (A * b1 - C * X1 + D), w3 = dt * (A * b3 + C * X3),
                w4 = dt * (A * b4 - C * X4), w5 = dt * (A * b5 + C * X5),
                w6 = dt * (A * b6 - C * X6), w7 = dt * (B + C * X7);
    for (int e = 0; e < n; ++e)
      x(e) = x_old(e) + w1 * deriv_old(e) + w3 * k3_(e) + w4 * k4_(e) + w5 * k5_(e) + w6 * k6_(e) +
             w7 * deriv_new(e);
  }

 private:
  static constexpr int n = int(State::SizeAtCompileTime);

  static Value q(long long num, long long den) { return Value(num) / Value(den); }

  // The six stages and the 5th-order solution into out (out may be in: read element-wise
  // before it is written).
  template <class System, class StateIn, class StateOut>
  [[gnu::always_inline]] inline void stages(System& system, const StateIn& in, const deriv_type& k1,
                                            const time_type& t, StateOut& out,
                                            const time_type& dt) {
    const Value a21 = dt * q(1, 5);
    const Value a31 = dt * q(3, 40), a32 = dt * q(9, 40);
    const Value a41 = dt * q(44, 45), a42 = dt * q(-56, 15), a43 = dt * q(32, 9);
    const Value a51 = dt * q(19372, 6561), a52 = dt * q(-25360, 2187), a53 = dt * q(64448, 6561),
                a54 = dt * q(-212, 729);
    const Value a61 = dt * q(9017, 3168), a62 = dt * q(-355, 33), a63 = dt * q(46732, 5247),
                a64 = dt * q(49, 176), a65 = dt * q(-5103, 18656);
    const Value c1 = dt * q(35, 384), c3 = dt * q(500, 1113), c4 = dt * q(125, 192),
                c5 = dt * q(-2187, 6784), c6 = dt * q(11, 84);
    state_type y;
    // k2 is a local, not a member: neither the 5th-order solution, the error estimate nor the
    // dense output takes it (b2 = e2 = 0), so the stepper need not keep it.
    deriv_type k2;
    for (int e = 0; e < n; ++e) y(e) = in(e) + a21 * k1(e);
    fused_detail::call_system(system, y, k2, t + dt * q(1, 5));
    for (int e = 0; e < n; ++e) y(e) = in(e) + a31 * k1(e) + a32 * k2(e);
    fused_detail::call_system(system, y, k3_, t + dt * q(3, 10));
    for (int e = 0; e < n; ++e) y(e) = in(e) + a41 * k1(e) + a42 * k2(e) + a43 * k3_(e);
    fused_detail::call_system(system, y, k4_, t + dt * q(4, 5));
    for (int e = 0; e < n; ++e)
      y(e) = in(e) + a51 * k1(e) + a52 * k2(e) + a53 * k3_(e) + a54 * k4_(e);
    fused_detail::call_system(system, y, k5_, t + dt * q(8, 9));
    for (int e = 0; e < n; ++e)
      y(e) = in(e) + a61 * k1(e) + a62 * k2(e) + a63 * k3_(e) + a64 * k4_(e) + a65 * k5_(e);
    fused_detail::call_system(system, y, k6_, t + dt);
    for (int e = 0; e < n; ++e)
      out(e) = in(e) + c1 * k1(e) + c3 * k3_(e) + c4 * k4_(e) + c5 * k5_(e) + c6 * k6_(e);
  }

  deriv_type k3_ = deriv_type::Zero(), k4_ = deriv_type::Zero(), k5_ = deriv_type::Zero(),
             k6_ = deriv_type::Zero();
};

/// @brief The controlled fused dopri5 (odeint's ControlledStepper concept, FSAL category):
/// odeint's `controlled_runge_kutta` for an FSAL error stepper, written out with the trial step
/// inlined into the caller, so that the caller's loop holds the whole trial (the six stages, the
/// end derivative, the error norm and the step control) as it holds a fused rk4 step. It takes
/// the same steps as `controlled_runge_kutta<runge_kutta_dopri5>` with odeint's default error
/// checker and step adjuster, bit for bit for finite states: the error is
/// max_i |err_i| / (eps_abs + eps_rel (a_x |x_i| + a_dxdt |dt| |dxdt_i|)), a rejected trial
/// (error > 1) shrinks dt by max(0.9 err^(-1/3), 0.2), an accepted one with error < 0.5 grows
/// it by 0.9 max(err, 5^-5)^(-1/5), and a max_dt (if not 0) bounds both; a trial longer than
/// max_dt fails at once with dt = max_dt. Allocation-free. `make_controlled<dopri5<Model>>`
/// and `make_dense<dopri5<Model>>` build on it. The try_step forms are odeint's (sys, x, t,
/// dt), (sys, x, dxdt, t, dt) and (sys, in, dxdt_in, t, out, dxdt_out, dt) for the model's
/// state_type (odeint's (sys, in, t, out, dt) form for an FSAL stepper does not compile in
/// odeint 1.x and is not offered); it is constructed from the tolerances, not from odeint's
/// error checker and step adjuster objects.
/// @tparam State a fixed-size Eigen vector (the model's state_type)
/// @tparam Value the scalar type; @tparam Deriv the derivative type; @tparam Time the time type
template <class State, class Value = double, class Deriv = State, class Time = Value>
class fused_controlled_dopri5 {
 public:
  /// @brief The error stepper.
  using stepper_type = fused_dopri5<State, Value, Deriv, Time>;
  /// @brief odeint: the state type.
  using state_type = State;
  /// @brief odeint: the scalar type.
  using value_type = Value;
  /// @brief odeint: the derivative type.
  using deriv_type = Deriv;
  /// @brief odeint: the time type.
  using time_type = Time;
  /// @brief odeint: the algebra type (of the error stepper).
  using algebra_type = typename stepper_type::algebra_type;
  /// @brief odeint: the operations type (of the error stepper).
  using operations_type = typename stepper_type::operations_type;
  /// @brief odeint: the resizer type (fixed-size states never resize).
  using resizer_type = typename stepper_type::resizer_type;
  /// @brief odeint: the state as the dense-output stepper holds it.
  using wrapped_state_type = typename stepper_type::wrapped_state_type;
  /// @brief odeint: the derivative as the dense-output stepper holds it.
  using wrapped_deriv_type = typename stepper_type::wrapped_deriv_type;
  /// @brief odeint: a controlled stepper with the FSAL property.
  using stepper_category = boost::numeric::odeint::explicit_controlled_stepper_fsal_tag;

  /// @brief From the tolerances: eps_abs (state units), eps_rel [-], the weights a_x and
  /// a_dxdt [-] of the state and of the derivative times |dt| in the error's denominator
  /// (odeint's defaults 1e-6, 1e-6, 1, 1), and the largest step max_dt [s] (0: none).
  explicit fused_controlled_dopri5(Value eps_abs = Value(1e-6), Value eps_rel = Value(1e-6),
                                   Value a_x = Value(1), Value a_dxdt = Value(1),
                                   Time max_dt = Time(0), const stepper_type& stepper = {})
      : stepper_(stepper),
        eps_abs_(eps_abs),
        eps_rel_(eps_rel),
        a_x_(a_x),
        a_dxdt_(a_dxdt),
        max_dt_(max_dt) {}

  /// @brief One trial of dt [s] from (t, x), in place: on success x, t advance and dt is the
  /// next trial; on failure dt shrinks. The derivative at x is kept between calls (FSAL; the
  /// first call, or the first after reset(), evaluates it).
  template <class System>
  [[gnu::always_inline]] inline boost::numeric::odeint::controlled_step_result try_step(
      System system, state_type& x, time_type& t, time_type& dt) {
    if (first_call_) initialize(system, x, t);
    return try_step(system, x, dxdt_, t, dt);
  }
  /// @brief One trial of dt [s] from (t, x) with its derivative dxdt, both in place (advanced
  /// on success).
  template <class System>
  [[gnu::always_inline]] inline boost::numeric::odeint::controlled_step_result try_step(
      System system, state_type& x, deriv_type& dxdt, time_type& t, time_type& dt) {
    const auto res = try_step(system, x, dxdt, t, xnew_, dxdtnew_, dt);
    if (res == boost::numeric::odeint::success) {
      x = xnew_;
      dxdt = dxdtnew_;
    }
    return res;
  }
  /// @brief One trial of dt [s] from (t, in) with its derivative dxdt_in into out and
  /// dxdt_out (the trial's result, to be used only on success; t advances on success).
  template <class System>
  [[gnu::always_inline]] inline boost::numeric::odeint::controlled_step_result try_step(
      System system, const state_type& in, const deriv_type& dxdt_in, time_type& t, state_type& out,
      deriv_type& dxdt_out, time_type& dt) {
    using boost::numeric::odeint::fail;
    using boost::numeric::odeint::success;
    namespace od = boost::numeric::odeint::detail;
    if (max_dt_ != Time(0) && !od::less_eq_with_sign(dt, max_dt_, dt)) {
      dt = max_dt_;
      return fail;
    }
    // A system with a fast path (a swimming model on its lean kernel) steps with it: the kernel
    // test once per trial instead of once per stage, and no stage joins two paths. It doubles
    // the trial's code; measured (docs/performance.md), that pays for states of up to six
    // elements (every reduced model) and not for the six-DOF ones (Euler slower, quaternion
    // unchanged), which keep the one path.
    stepper_.reset();  // as odeint's do_step: the error stepper's own kept derivative is stale
    using U = typename boost::numeric::odeint::unwrap_reference<System>::type;
    if constexpr (n <= 6 && requires(const U& u) {
                    { u.has_fast_path() } -> std::convertible_to<bool>;
                    u.fast_path();
                  }) {
      const U& u = system;
      if (u.has_fast_path()) {
        stepper_.do_step_impl(u.fast_path(), in, dxdt_in, t, out, dxdt_out, dt, xerr_);
      } else {
        stepper_.do_step_impl(system, in, dxdt_in, t, out, dxdt_out, dt, xerr_);
      }
    } else {
      stepper_.do_step_impl(system, in, dxdt_in, t, out, dxdt_out, dt, xerr_);
    }
    const Value err = error(in, dxdt_in, dt);
    using std::max;
    using std::pow;
    if (err > Value(1)) {
      dt *= max(static_cast<Value>(Value(9) / Value(10) * pow(err, Value(-1) / Value(4 - 1))),
                static_cast<Value>(Value(1) / Value(5)));
      if (max_dt_ != Time(0)) dt = od::min_abs(dt, max_dt_);
      return fail;
    }
    t += dt;
    if (err < Value(0.5)) {
      const Value e = max(static_cast<Value>(pow(Value(5), -Value(5))), err);
      dt *= Value(9) / Value(10) * pow(e, Value(-1) / Value(5));
      if (max_dt_ != Time(0)) dt = od::min_abs(dt, max_dt_);
    }
    return success;
  }

  /// @brief Forgets the kept derivative: the next try_step(system, x, t, dt) evaluates it.
  void reset() { first_call_ = true; }
  /// @brief Keeps dxdt as the derivative at the next try_step's state.
  template <class DerivIn>
  void initialize(const DerivIn& dxdt) {
    dxdt_ = dxdt;
    first_call_ = false;
  }
  /// @brief Evaluates and keeps the derivative at (t, x).
  template <class System>
  [[gnu::always_inline]] inline void initialize(System system, const state_type& x, time_type t) {
    fused_detail::call_system(system, x, dxdt_, t);
    first_call_ = false;
  }
  /// @brief Whether a derivative is kept.
  [[nodiscard]] bool is_initialized() const { return !first_call_; }
  /// @brief odeint: nothing to resize (fixed-size state).
  template <class StateType>
  void adjust_size(const StateType& /*x*/) {}
  /// @brief The error stepper (its last step's stages serve the dense output).
  stepper_type& stepper() { return stepper_; }
  /// @brief The error stepper.
  const stepper_type& stepper() const { return stepper_; }
  /// @brief The largest step [s] (0: none).
  [[nodiscard]] Time max_dt() const { return max_dt_; }

 private:
  static constexpr int n = int(State::SizeAtCompileTime);

  // odeint's default_error_checker: the same quotients in the same order, their maximum. A NaN
  // quotient makes the error NaN (NaN > 1 is false: the trial is accepted, and simulate()'s
  // state check stops the run); odeint's Eigen maximum leaves that case unspecified.
  [[gnu::always_inline]] inline Value error(const state_type& x_old, const deriv_type& dxdt_old,
                                            const time_type& dt) const {
    using std::abs;
    const Value a_dxdt = a_dxdt_ * abs(dt);
    Value m(0);
    for (int e = 0; e < n; ++e) {
      const Value q = abs(xerr_(e)) /
                      (eps_abs_ + eps_rel_ * (a_x_ * abs(x_old(e)) + a_dxdt * abs(dxdt_old(e))));
      if (m == m && !(q <= m)) m = q;  // once NaN, NaN
    }
    return m;
  }

  stepper_type stepper_;
  Value eps_abs_, eps_rel_, a_x_, a_dxdt_;
  Time max_dt_;
  deriv_type dxdt_ = deriv_type::Zero(), dxdtnew_ = deriv_type::Zero();
  state_type xnew_ = state_type::Zero(), xerr_ = state_type::Zero();
  bool first_call_ = true;
};

}  // namespace steppers
}  // namespace lumbricus

namespace boost::numeric::odeint {
/// @brief odeint's make_controlled for the fused dopri5: fused_controlled_dopri5.
template <class State, class Value, class Deriv, class Time>
struct get_controller<lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>> {
  /// @brief The controlled stepper type.
  using type = lumbricus::steppers::fused_controlled_dopri5<State, Value, Deriv, Time>;
};
/// @brief odeint's factory of the controlled fused dopri5 (what make_controlled calls).
template <class State, class Value, class Deriv, class Time>
struct controller_factory<lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>,
                          lumbricus::steppers::fused_controlled_dopri5<State, Value, Deriv, Time>> {
  /// @brief The error stepper.
  using stepper_type = lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>;
  /// @brief The controlled stepper.
  using controller_type = lumbricus::steppers::fused_controlled_dopri5<State, Value, Deriv, Time>;
  /// @brief From the absolute and relative tolerances.
  controller_type operator()(Value abs_error, Value rel_error, const stepper_type& stepper) {
    return controller_type(abs_error, rel_error, Value(1), Value(1), Time(0), stepper);
  }
  /// @brief From the tolerances and the largest step max_dt [s].
  controller_type operator()(Value abs_error, Value rel_error, Time max_dt,
                             const stepper_type& stepper) {
    return controller_type(abs_error, rel_error, Value(1), Value(1), max_dt, stepper);
  }
};
/// @brief odeint's make_dense_output for the fused dopri5: dense_output_runge_kutta of
/// fused_controlled_dopri5.
template <class State, class Value, class Deriv, class Time>
struct get_dense_output<lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>> {
  /// @brief The dense-output stepper type.
  using type = dense_output_runge_kutta<
      lumbricus::steppers::fused_controlled_dopri5<State, Value, Deriv, Time>>;
};
/// @brief odeint's factory of the dense-output fused dopri5 (what make_dense_output calls).
template <class State, class Value, class Deriv, class Time>
struct dense_output_factory<lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>,
                            dense_output_runge_kutta<lumbricus::steppers::fused_controlled_dopri5<
                                State, Value, Deriv, Time>>> {
  /// @brief The error stepper.
  using stepper_type = lumbricus::steppers::fused_dopri5<State, Value, Deriv, Time>;
  /// @brief The dense-output stepper.
  using dense_output_type = dense_output_runge_kutta<
      lumbricus::steppers::fused_controlled_dopri5<State, Value, Deriv, Time>>;
  /// @brief From the absolute and relative tolerances.
  dense_output_type operator()(Value abs_error, Value rel_error, const stepper_type& stepper) {
    return dense_output_type(
        controller_factory<stepper_type, typename dense_output_type::controlled_stepper_type>()(
            abs_error, rel_error, stepper));
  }
  /// @brief From the tolerances and the largest step max_dt [s].
  dense_output_type operator()(Value abs_error, Value rel_error, Time max_dt,
                               const stepper_type& stepper) {
    return dense_output_type(
        controller_factory<stepper_type, typename dense_output_type::controlled_stepper_type>()(
            abs_error, rel_error, max_dt, stepper));
  }
};
}  // namespace boost::numeric::odeint
