#pragma once
/// @file
/// @brief Fused embedded Runge-Kutta error steppers (no FSAL) for fixed-size Eigen states: a
/// compile-time Butcher tableau with an embedded error estimate, the stage sums and the error
/// sum as plain loops over the state, the system call inlined, no algebra dispatch. Each is an
/// odeint error stepper (odeint's explicit_error_stepper_base gives it every do_step form), so
/// odeint's controlled_runge_kutta wraps it unchanged: make_controlled (integration/odeint.hpp)
/// takes it, and `steppers::cash_karp54` and `steppers::fehlberg78` are these steppers.
///
/// Results are those of odeint's `runge_kutta_cash_karp54` and `runge_kutta_fehlberg78` bit for
/// bit (for finite states): the coefficients are the same rationals rounded the same way (the
/// error weights as the same differences), and every sum runs in odeint's order. Entries that
/// are zero in the tableau cost nothing here (odeint multiplies them).
#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <boost/numeric/odeint/algebra/algebra_dispatcher.hpp>
#include <boost/numeric/odeint/algebra/operations_dispatcher.hpp>
#include <boost/numeric/odeint/stepper/base/explicit_error_stepper_base.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/make_controlled.hpp>
#include <boost/numeric/odeint/util/resizer.hpp>
#include <boost/numeric/odeint/util/unwrap_reference.hpp>

#include <lumbricus/integration/fused_rk.hpp>

namespace lumbricus {
namespace steppers {

/// @brief An error weight of an embedded pair, rounded as odeint writes it: Value(minuend) -
/// Value(subtrahend) when the subtrahend is non-zero, else Value(minuend) (each a rounded
/// Rational).
struct ErrorWeight {
  Rational minuend{};     ///< the higher-order weight (or the whole difference)
  Rational subtrahend{};  ///< the embedded lower-order weight (0: none)
};

/// @brief The Cash-Karp 5(4) tableau (Cash and Karp 1990; odeint's runge_kutta_cash_karp54):
/// six stages, the fifth-order solution advances, the error is its difference from the
/// embedded fourth-order one.
struct CashKarp54Tableau {
  /// @brief Number of stages.
  static constexpr int stages = 6;
  /// @brief Order of the method used as a plain stepper.
  static constexpr unsigned short order = 5;
  /// @brief Order of the solution that advances when stepping with an error estimate.
  static constexpr unsigned short stepper_order = 5;
  /// @brief Order of the error estimate.
  static constexpr unsigned short error_order = 4;
  /// @brief Stage coefficients a[i][j], j < i.
  static constexpr Rational a[6][6] = {
      {},
      {{1, 5}},
      {{3, 40}, {9, 40}},
      {{3, 10}, {-9, 10}, {6, 5}},
      {{-11, 54}, {5, 2}, {-70, 27}, {35, 27}},
      {{1631, 55296}, {175, 512}, {575, 13824}, {44275, 110592}, {253, 4096}}};
  /// @brief Weights of the fifth-order solution.
  static constexpr Rational b[6] = {{37, 378}, {0, 1}, {250, 621}, {125, 594}, {0, 1}, {512, 1771}};
  /// @brief Error weights: fifth- minus fourth-order weights.
  static constexpr ErrorWeight db[6] = {
      {{37, 378}, {2825, 27648}},   {{0, 1}},        {{250, 621}, {18575, 48384}},
      {{125, 594}, {13525, 55296}}, {{-277, 14336}}, {{512, 1771}, {1, 4}}};
  /// @brief Stage times as fractions of the step.
  static constexpr Rational c[6] = {{0, 1}, {1, 5}, {3, 10}, {3, 5}, {1, 1}, {7, 8}};
};

/// @brief The Runge-Kutta-Fehlberg 7(8) tableau (Fehlberg 1968, NASA TR R-287; odeint's
/// runge_kutta_fehlberg78): thirteen stages, the eighth-order solution advances, the error is
/// its difference from the embedded seventh-order one.
struct Fehlberg78Tableau {
  /// @brief Number of stages.
  static constexpr int stages = 13;
  /// @brief Order of the method used as a plain stepper.
  static constexpr unsigned short order = 8;
  /// @brief Order of the solution that advances when stepping with an error estimate.
  static constexpr unsigned short stepper_order = 8;
  /// @brief Order of the error estimate.
  static constexpr unsigned short error_order = 7;
  /// @brief Stage coefficients a[i][j], j < i.
  static constexpr Rational a[13][13] = {
      {},
      {{2, 27}},
      {{1, 36}, {1, 12}},
      {{1, 24}, {0, 1}, {1, 8}},
      {{5, 12}, {0, 1}, {-25, 16}, {25, 16}},
      {{1, 20}, {0, 1}, {0, 1}, {1, 4}, {1, 5}},
      {{-25, 108}, {0, 1}, {0, 1}, {125, 108}, {-65, 27}, {125, 54}},
      {{31, 300}, {0, 1}, {0, 1}, {0, 1}, {61, 225}, {-2, 9}, {13, 900}},
      {{2, 1}, {0, 1}, {0, 1}, {-53, 6}, {704, 45}, {-107, 9}, {67, 90}, {3, 1}},
      {{-91, 108}, {0, 1}, {0, 1}, {23, 108}, {-976, 135}, {311, 54}, {-19, 60}, {17, 6}, {-1, 12}},
      {{2383, 4100},
       {0, 1},
       {0, 1},
       {-341, 164},
       {4496, 1025},
       {-301, 82},
       {2133, 4100},
       {45, 82},
       {45, 164},
       {18, 41}},
      {{3, 205},
       {0, 1},
       {0, 1},
       {0, 1},
       {0, 1},
       {-6, 41},
       {-3, 205},
       {-3, 41},
       {3, 41},
       {6, 41},
       {0, 1}},
      {{-1777, 4100},
       {0, 1},
       {0, 1},
       {-341, 164},
       {4496, 1025},
       {-289, 82},
       {2193, 4100},
       {51, 82},
       {33, 164},
       {12, 41},
       {0, 1},
       {1, 1}}};
  /// @brief Weights of the eighth-order solution.
  static constexpr Rational b[13] = {{0, 1},    {0, 1},    {0, 1},   {0, 1},   {0, 1},
                                     {34, 105}, {9, 35},   {9, 35},  {9, 280}, {9, 280},
                                     {0, 1},    {41, 840}, {41, 840}};
  /// @brief Error weights: eighth- minus seventh-order weights.
  static constexpr ErrorWeight db[13] = {{{0, 1}, {41, 840}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}},
                                         {{0, 1}, {41, 840}},
                                         {{41, 840}},
                                         {{41, 840}}};
  /// @brief Stage times as fractions of the step.
  static constexpr Rational c[13] = {{0, 1}, {2, 27}, {1, 9}, {1, 6}, {5, 12}, {1, 2}, {5, 6},
                                     {1, 6}, {2, 3},  {1, 3}, {1, 1}, {0, 1},  {1, 1}};
};

/// @brief A fused embedded Runge-Kutta error stepper (odeint's ErrorStepper concept) for a
/// fixed-size Eigen state; see the file comment. Allocation-free: the stage derivatives are
/// fixed-size members.
/// @tparam Tableau a tableau type like CashKarp54Tableau
/// @tparam State a fixed-size Eigen vector (the model's state_type)
/// @tparam Value the scalar type (double, float or an autodiff scalar)
/// @tparam Deriv the derivative type (State)
/// @tparam Time the time type (Value)
template <class Tableau, class State, class Value = double, class Deriv = State, class Time = Value>
class fused_explicit_error_rk
    : public boost::numeric::odeint::explicit_error_stepper_base<
          fused_explicit_error_rk<Tableau, State, Value, Deriv, Time>, Tableau::order,
          Tableau::stepper_order, Tableau::error_order, State, Value, Deriv, Time,
          typename boost::numeric::odeint::algebra_dispatcher<State>::algebra_type,
          typename boost::numeric::odeint::operations_dispatcher<State>::operations_type,
          boost::numeric::odeint::initially_resizer> {
  static_assert(std::is_base_of_v<Eigen::MatrixBase<State>, State> &&
                    int(State::SizeAtCompileTime) != int(Eigen::Dynamic),
                "fused_explicit_error_rk needs a fixed-size Eigen state (a model's state_type); "
                "use odeint's own error steppers for other state types");
  static_assert(Tableau::stages >= 2, "an embedded pair needs at least two stages");

 public:
  /// @brief The odeint base (every do_step form, algebra, orders).
  using stepper_base_type = boost::numeric::odeint::explicit_error_stepper_base<
      fused_explicit_error_rk<Tableau, State, Value, Deriv, Time>, Tableau::order,
      Tableau::stepper_order, Tableau::error_order, State, Value, Deriv, Time,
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
  /// @brief The tableau.
  using tableau_type = Tableau;

  /// @brief One step of dt [s] from (t, in) with dxdt = f(t, in) into out (in and out may be
  /// the same object).
  template <class System, class StateIn, class DerivIn, class StateOut>
  void do_step_impl(System system, const StateIn& in, const DerivIn& dxdt, time_type t,
                    StateOut& out, time_type dt) {
    k0_ = dxdt;
    steps(system, in, t, out, dt, std::make_integer_sequence<int, Tableau::stages>{});
  }
  /// @brief do_step_impl with the error estimate xerr (the difference of the two embedded
  /// solutions, state units).
  template <class System, class StateIn, class DerivIn, class StateOut, class Err>
  void do_step_impl(System system, const StateIn& in, const DerivIn& dxdt, time_type t,
                    StateOut& out, time_type dt, Err& xerr) {
    do_step_impl(system, in, dxdt, t, out, dt);
    error_sum(dt, xerr, std::make_integer_sequence<int, Tableau::stages>{});
  }

 private:
  static constexpr int n = int(State::SizeAtCompileTime);
  static constexpr int S = Tableau::stages;

  static Value coef(Rational r) { return Value(r.num) / Value(r.den); }
  static Value coef(ErrorWeight w) {
    return w.subtrahend.num != 0 ? coef(w.minuend) - coef(w.subtrahend) : coef(w.minuend);
  }

  // The stage derivative K_j: k0_ (the given f(t, in)) or the stage j's.
  [[gnu::always_inline]] const deriv_type& K(int j) const { return j == 0 ? k0_ : k_[j - 1]; }

  // y = in + sum_j (a[I][j] dt) K_j over the non-zero entries, in j order.
  template <int I, class StateIn, int... J>
  void stage_sum(const StateIn& in, const time_type& dt, state_type& y,
                 std::integer_sequence<int, J...>) const {
    const Value c[] = {Value(0),
                       (Tableau::a[I][J].num != 0 ? coef(Tableau::a[I][J]) * dt : Value(0))...};
    for (int e = 0; e < n; ++e) {
      Value s = in(e);
      ((Tableau::a[I][J].num != 0 ? (void)(s += c[J + 1] * K(J)(e)) : (void)0), ...);
      y(e) = s;
    }
  }
  template <int I, class System, class StateIn>
  void stage(System& system, const StateIn& in, const time_type& t, const time_type& dt) {
    if constexpr (I > 0) {
      state_type y;
      stage_sum<I>(in, dt, y, std::make_integer_sequence<int, I>{});
      fused_detail::call_system(system, y, k_[I - 1], t + coef(Tableau::c[I]) * dt);
    }
  }
  // out = in + sum_j (b[j] dt) K_j (out may be in: read element-wise before it is written).
  template <class System, class StateIn, class StateOut, int... I>
  void steps(System& system, const StateIn& in, const time_type& t, StateOut& out,
             const time_type& dt, std::integer_sequence<int, I...>) {
    (stage<I>(system, in, t, dt), ...);
    const Value c[] = {(Tableau::b[I].num != 0 ? coef(Tableau::b[I]) * dt : Value(0))...};
    for (int e = 0; e < n; ++e) {
      Value s = in(e);
      ((Tableau::b[I].num != 0 ? (void)(s += c[I] * K(I)(e)) : (void)0), ...);
      out(e) = s;
    }
  }
  // xerr = sum_j (db[j] dt) K_j over the non-zero weights, in j order (from 0: adding to a
  // zero is exact, so this is odeint's sum of every term).
  template <int J>
  static constexpr bool has_error_weight =
      Tableau::db[J].minuend.num != 0 || Tableau::db[J].subtrahend.num != 0;
  template <class Err, int... I>
  void error_sum(const time_type& dt, Err& xerr, std::integer_sequence<int, I...>) const {
    const Value c[] = {(has_error_weight<I> ? coef(Tableau::db[I]) * dt : Value(0))...};
    for (int e = 0; e < n; ++e) {
      Value s(0);
      ((has_error_weight<I> ? (void)(s += c[I] * K(I)(e)) : (void)0), ...);
      xerr(e) = s;
    }
  }

  deriv_type k0_ = deriv_type::Zero();
  // The stage derivatives K_1 .. K_{S-1}, zeroed (each is written before it is read; zero so
  // that a copy of a fresh stepper copies defined values).
  static std::array<deriv_type, S - 1> zero_stages() {
    std::array<deriv_type, S - 1> k;
    for (deriv_type& e : k) e.setZero();
    return k;
  }
  std::array<deriv_type, S - 1> k_ = zero_stages();
};

/// @brief The fused Cash-Karp 5(4) error stepper (bit for bit odeint's
/// runge_kutta_cash_karp54).
template <class State, class Value = double, class Deriv = State, class Time = Value>
using fused_cash_karp54 = fused_explicit_error_rk<CashKarp54Tableau, State, Value, Deriv, Time>;
/// @brief The fused Runge-Kutta-Fehlberg 7(8) error stepper (bit for bit odeint's
/// runge_kutta_fehlberg78).
template <class State, class Value = double, class Deriv = State, class Time = Value>
using fused_fehlberg78 = fused_explicit_error_rk<Fehlberg78Tableau, State, Value, Deriv, Time>;

}  // namespace steppers
}  // namespace lumbricus

namespace boost::numeric::odeint {
/// @brief odeint's make_controlled for the fused embedded steppers: controlled_runge_kutta.
template <class Tableau, class State, class Value, class Deriv, class Time>
struct get_controller<
    lumbricus::steppers::fused_explicit_error_rk<Tableau, State, Value, Deriv, Time>> {
  /// @brief The controlled stepper type.
  using type = controlled_runge_kutta<
      lumbricus::steppers::fused_explicit_error_rk<Tableau, State, Value, Deriv, Time>>;
};
}  // namespace boost::numeric::odeint
