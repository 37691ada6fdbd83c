#pragma once
/// @file
/// @brief A fused explicit Runge-Kutta stepper for fixed-size Eigen states: the Butcher tableau
/// at compile time (zero entries cost nothing), the stage sums as plain loops, the system call
/// inlined. It satisfies odeint's Stepper concept, so everything that takes an odeint stepper
/// (simulate(), RealtimeLoop, odeint's integrate functions) takes it; the library's
/// `steppers::rk4` and `steppers::euler` are this stepper.
///
/// The step is inlined into its caller (always_inline), so that the caller's loop holds the
/// whole step: the compiler can then test the model's kernel choice once per loop rather than
/// once per stage, and keep the stages in registers. Left to its inliner, GCC kept the step out
/// of line in a translation unit with many models (the benchmark suite), and the Planar and
/// Vertical rk4 steps took 1.35x the hand-written ones instead of 1.05x (docs/performance.md).
///
/// Results are those of odeint's `runge_kutta4` / `euler` bit for bit (for finite states): the
/// coefficients are the same rationals rounded the same way (Value(num) / Value(den)), each
/// stage sum runs in the same order, and odeint's zero entries add exact zeros.

#include <cstddef>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <boost/numeric/odeint/stepper/stepper_categories.hpp>
#include <boost/numeric/odeint/util/unwrap_reference.hpp>

namespace lumbricus {
namespace steppers {

namespace fused_detail {
/// @brief dxdt = f(x, t) for an odeint system (a callable or a std::reference_wrapper to one),
/// inlined: the one system call of the fused steppers.
template <class System, class X, class D, class T>
[[gnu::always_inline]] inline void call_system(System& system, const X& x, D& dxdt, const T& t) {
  typename boost::numeric::odeint::unwrap_reference<System>::type& sys = system;
  sys(x, dxdt, t);
}
}  // namespace fused_detail

/// @brief A tableau entry num / den, rounded as Value(num) / Value(den) in the stepper's scalar.
struct Rational {
  long long num = 0;  ///< numerator (0: the entry is absent and costs nothing)
  long long den = 1;  ///< denominator (> 0)
};

/// @brief The classical fourth-order Runge-Kutta tableau (odeint's runge_kutta4).
struct Rk4Tableau {
  /// @brief Number of stages.
  static constexpr int stages = 4;
  /// @brief Order of the method.
  static constexpr unsigned short order = 4;
  /// @brief Stage coefficients a[i][j], j < i.
  static constexpr Rational a[4][4] = {{}, {{1, 2}}, {{0, 1}, {1, 2}}, {{0, 1}, {0, 1}, {1, 1}}};
  /// @brief Weights of the stage derivatives in the step.
  static constexpr Rational b[4] = {{1, 6}, {1, 3}, {1, 3}, {1, 6}};
  /// @brief Stage times as fractions of the step.
  static constexpr Rational c[4] = {{0, 1}, {1, 2}, {1, 2}, {1, 1}};
};

/// @brief The explicit Euler tableau (odeint's euler).
struct EulerTableau {
  /// @brief Number of stages.
  static constexpr int stages = 1;
  /// @brief Order of the method.
  static constexpr unsigned short order = 1;
  /// @brief Stage coefficients (none).
  static constexpr Rational a[1][1] = {{}};
  /// @brief Weight of the one stage.
  static constexpr Rational b[1] = {{1, 1}};
  /// @brief Stage time.
  static constexpr Rational c[1] = {{0, 1}};
};

/// @brief A fused explicit Runge-Kutta stepper (odeint Stepper concept) for a fixed-size Eigen
/// state; see the file comment. Stateless (no member buffers), allocation-free.
/// @tparam Tableau a tableau type like Rk4Tableau
/// @tparam State a fixed-size Eigen vector (the model's state_type)
/// @tparam Value the scalar type (double, float or an autodiff scalar)
/// @tparam Deriv the derivative type (State)
/// @tparam Time the time type (Value)
template <class Tableau, class State, class Value = double, class Deriv = State, class Time = Value>
class fused_explicit_rk {
  static_assert(std::is_base_of_v<Eigen::MatrixBase<State>, State> &&
                    int(State::SizeAtCompileTime) != int(Eigen::Dynamic),
                "fused_explicit_rk needs a fixed-size Eigen state (a model's state_type); use a "
                "stock odeint stepper for other state types");

 public:
  /// @brief odeint: the state type.
  using state_type = State;
  /// @brief odeint: the scalar type.
  using value_type = Value;
  /// @brief odeint: the derivative type.
  using deriv_type = Deriv;
  /// @brief odeint: the time type.
  using time_type = Time;
  /// @brief odeint: the order type.
  using order_type = unsigned short;
  /// @brief odeint: a basic (non-controlled) stepper.
  using stepper_category = boost::numeric::odeint::stepper_tag;
  /// @brief The tableau.
  using tableau_type = Tableau;
  /// @brief Order of the method.
  static constexpr order_type order_value = Tableau::order;

  /// @brief Order of the method (odeint).
  [[nodiscard]] order_type order() const { return order_value; }

  /// @brief One step of dt [s] from (t, x), in place.
  template <class System>
  [[gnu::always_inline]] inline void do_step(System system, state_type& x, time_type t,
                                             time_type dt) {
    deriv_type k[Tableau::stages];
    fused_detail::call_system(system, x, k[0], t);
    steps(system, x, t, x, dt, k, std::make_integer_sequence<int, Tableau::stages>{});
  }
  /// @brief One step of dt [s] from (t, x) with the derivative dxdt at (t, x) given, in place.
  template <class System>
  [[gnu::always_inline]] inline void do_step(System system, state_type& x, const deriv_type& dxdt,
                                             time_type t, time_type dt) {
    deriv_type k[Tableau::stages];
    k[0] = dxdt;
    steps(system, x, t, x, dt, k, std::make_integer_sequence<int, Tableau::stages>{});
  }
  /// @brief One step of dt [s] from (t, in) into out.
  template <class System>
  [[gnu::always_inline]] inline void do_step(System system, const state_type& in, time_type t,
                                             state_type& out, time_type dt) {
    deriv_type k[Tableau::stages];
    fused_detail::call_system(system, in, k[0], t);
    steps(system, in, t, out, dt, k, std::make_integer_sequence<int, Tableau::stages>{});
  }
  /// @brief One step of dt [s] from (t, in) with its derivative dxdt given, into out.
  template <class System>
  [[gnu::always_inline]] inline void do_step(System system, const state_type& in,
                                             const deriv_type& dxdt, time_type t, state_type& out,
                                             time_type dt) {
    deriv_type k[Tableau::stages];
    k[0] = dxdt;
    steps(system, in, t, out, dt, k, std::make_integer_sequence<int, Tableau::stages>{});
  }
  /// @brief odeint: nothing to resize (fixed-size state).
  template <class StateType>
  void adjust_size(const StateType& /*x*/) {}

 private:
  static constexpr int n = int(State::SizeAtCompileTime);

  static Value coef(Rational r) { return Value(r.num) / Value(r.den); }

  // y = in + sum_j (a[I][j] dt) k[j] over the non-zero entries, in j order.
  template <int I, int... J>
  [[gnu::always_inline]] static inline void stage_sum(const state_type& in, const deriv_type* k,
                                                      const time_type& dt, state_type& y,
                                                      std::integer_sequence<int, J...>) {
    const Value c[] = {Value(0),
                       (Tableau::a[I][J].num != 0 ? coef(Tableau::a[I][J]) * dt : Value(0))...};
    for (int e = 0; e < n; ++e) {
      Value s = in(e);
      ((Tableau::a[I][J].num != 0 ? (void)(s += c[J + 1] * k[J](e)) : (void)0), ...);
      y(e) = s;
    }
  }
  // out = in + sum_j (b[j] dt) k[j].
  template <int... J>
  [[gnu::always_inline]] static inline void final_sum(const state_type& in, const deriv_type* k,
                                                      const time_type& dt, state_type& out,
                                                      std::integer_sequence<int, J...>) {
    const Value c[] = {(Tableau::b[J].num != 0 ? coef(Tableau::b[J]) * dt : Value(0))...};
    for (int e = 0; e < n; ++e) {
      Value s = in(e);
      ((Tableau::b[J].num != 0 ? (void)(s += c[J] * k[J](e)) : (void)0), ...);
      out(e) = s;
    }
  }
  template <int I, class System>
  [[gnu::always_inline]] static inline void stage(System& system, const state_type& in,
                                                  const time_type& t, const time_type& dt,
                                                  deriv_type* k) {
    if constexpr (I > 0) {
      state_type y;
      stage_sum<I>(in, k, dt, y, std::make_integer_sequence<int, I>{});
      fused_detail::call_system(system, y, k[I], t + coef(Tableau::c[I]) * dt);
    }
  }
  template <class System, int... I>
  [[gnu::always_inline]] static inline void steps(System& system, const state_type& in,
                                                  const time_type& t, state_type& out,
                                                  const time_type& dt, deriv_type* k,
                                                  std::integer_sequence<int, I...>) {
    (stage<I>(system, in, t, dt, k), ...);
    final_sum(in, k, dt, out, std::make_integer_sequence<int, Tableau::stages>{});
  }
};

/// @brief The fused classical Runge-Kutta 4 (bit for bit odeint's runge_kutta4).
template <class State, class Value = double, class Deriv = State, class Time = Value>
using fused_rk4 = fused_explicit_rk<Rk4Tableau, State, Value, Deriv, Time>;
/// @brief The fused explicit Euler (bit for bit odeint's euler).
template <class State, class Value = double, class Deriv = State, class Time = Value>
using fused_euler = fused_explicit_rk<EulerTableau, State, Value, Deriv, Time>;

/// @brief Classical fourth-order Runge-Kutta (fixed step) for a model type `Model` (anything
/// with `state_type` and `scalar_type`): the fused stepper above, bit for bit odeint's
/// runge_kutta4 (which plugs in as `odeint_rk4<Model>`, integration/odeint.hpp). This header
/// needs no odeint stepper header: with a model and make_system it is the light include path
/// (docs/performance.md, "Compile cost").
template <class Model>
using rk4 = fused_rk4<typename Model::state_type, typename Model::scalar_type>;
/// @brief Explicit Euler (fixed step, first order) for a model type `Model`: the fused
/// stepper, bit for bit odeint's euler.
template <class Model>
using euler = fused_euler<typename Model::state_type, typename Model::scalar_type>;

}  // namespace steppers
}  // namespace lumbricus
