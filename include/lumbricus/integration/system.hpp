#pragma once
/// @file
/// @brief Inputs (constant, scheduled, feedback) and the odeint system that binds them to a
/// model.

#include <functional>
#include <string>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

namespace detail {
/// Throws invalid_parameter("input") unless a run-time sized force vector has one force per
/// thruster (a fixed-size one is checked at compile time).
template <class Force, class V>
void check_force_size(const V& v) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<V>, V>) {
    if constexpr (int(V::RowsAtCompileTime) == int(Eigen::Dynamic) ||
                  int(V::ColsAtCompileTime) == int(Eigen::Dynamic)) {
      if (v.rows() != Force::RowsAtCompileTime || v.cols() != 1)
        throw invalid_parameter(
            "input", "needs one force per thruster: " + std::to_string(Force::RowsAtCompileTime) +
                         " (got a " + std::to_string(v.rows()) + " x " + std::to_string(v.cols()) +
                         " force vector)");
    }
  }
}
}  // namespace detail

/// @brief Constant thrust forces [N], held for the whole run.
template <class Force>
struct ConstantInput {
  Force force;  ///< forces (F_L, F_R, F_F, F_B for the paper's robot) [N]
  /// @brief The forces at any (t [s], x).
  template <class Scalar, class State>
  const Force& operator()(const Scalar& /*t*/, const State& /*x*/) const {
    return force;
  }
};

/// @brief Forces as a function of time only: f(t) [N].
template <class Fn>
struct ScheduledInput {
  Fn fn;  ///< callable (Scalar t) -> forces
  /// @brief fn(t) [N] at time t [s], whatever the state.
  template <class Scalar, class State>
  decltype(auto) operator()(const Scalar& t, const State& /*x*/) const {
    return fn(t);
  }
};

/// @brief Feedback: forces from a continuous control law of the time and the state,
/// f(t, x) [N].
///
/// The integrator calls it at every stage of every step (4 calls per rk4 step, at trial
/// states that are not on the trajectory, and again for rejected steps), so it must be a pure
/// function of (t, x): no integrator, filter or counter inside. A controller with a state,
/// called once per sample period with its output held, is simulate_sampled()
/// (integration/sampled.hpp) or RealtimeLoop.
template <class Fn>
struct FeedbackInput {
  Fn fn;  ///< callable (Scalar t, const state_type& x) -> forces
  /// @brief fn(t, x) [N] at time t [s] and state x (called at every stage: must be pure).
  template <class Scalar, class State>
  decltype(auto) operator()(const Scalar& t, const State& x) const {
    return fn(t, x);
  }
};

/// @brief No external load (the default of System and RealtimeLoop).
struct NoLoad {};

/// @brief A constant external body-frame load tau_ext = [X Y Z K M N] [N, N m].
template <class Scalar>
struct ConstantLoad {
  Vector6<Scalar> load;  ///< tau_ext, body frame [N, N m]
  /// @brief The load at any (t [s], x) [N, N m].
  template <class T, class State>
  const Vector6<Scalar>& operator()(const T& /*t*/, const State& /*x*/) const {
    return load;
  }
};

namespace detail {
// dxdt = f(x, input) + the external load, for a model with a derivative that takes one
// (ActuatedModel) or else through the swimming model's derivative_tau(x, B f + tau_ext).
template <class Model, class F, class S>
void derivative_with_load(const Model& m, const typename Model::state_type& x, const F& f,
                          const Vector6<S>& tau_ext, const S& t, typename Model::state_type& dxdt) {
  if constexpr (requires { m.derivative(x, f, dxdt, t, tau_ext); }) {
    m.derivative(x, f, dxdt, t, tau_ext);
  } else {
    m.derivative_tau(x, Vector6<S>(m.vehicle().thrusters().load(f) + tau_ext), dxdt);
  }
}
}  // namespace detail

/// @brief The odeint system of a model under an input and an optional external load:
/// dxdt = f(x, input(t, x)) with tau_ext = load(t, x) [N, N m] (body frame) added to the
/// thrusters' load. Holds the model by reference (models are immutable; odeint copies systems
/// freely). A model whose derivative takes the time (ActuatedModel during an expansion) gets it.
template <class Model, class Input, class Load = NoLoad>
class System {
 public:
  /// odeint's state type.
  using state_type = typename Model::state_type;
  /// The scalar (value and time) type.
  using scalar_type = typename Model::scalar_type;

  /// @param model the swimming model (must outlive the system); @param input the input policy
  /// @param load the external load policy, callable (t, x) -> Vector6 [N, N m], body frame
  System(const Model& model, Input input, Load load = {})
      : model_(&model), input_(std::move(input)), load_(std::move(load)) {}

  /// @brief odeint's system signature.
  /// @throws invalid_parameter("input") when a run-time sized force vector has the wrong size
  [[gnu::always_inline]] inline void operator()(const state_type& x, state_type& dxdt,
                                                const scalar_type& t) const {
    decltype(auto) f = input_(t, x);
    using R = std::decay_t<decltype(f)>;
    if constexpr (std::is_base_of_v<Eigen::MatrixBase<R>, R> &&
                  (int(R::RowsAtCompileTime) == int(Eigen::Dynamic) ||
                   int(R::ColsAtCompileTime) == int(Eigen::Dynamic))) {
      detail::check_force_size<typename Model::force_type>(f);
    }
    if constexpr (std::is_same_v<Load, NoLoad>) {
      if constexpr (requires { model_->derivative(x, f, dxdt, t); }) {
        model_->derivative(x, f, dxdt, t);
      } else {
        model_->derivative(x, f, dxdt);
      }
    } else {
      detail::derivative_with_load(*model_, x, f, Vector6<scalar_type>(load_(t, x)), t, dxdt);
    }
  }

 private:
  // Whether this system type can have a fast path at all: a model with uses_lean_kernel() (a
  // SwimmingModel), a floating-point scalar, an input that returns the model's force_type, no
  // external load.
  static constexpr bool fast_path_possible() {
    if constexpr (!std::is_same_v<Load, NoLoad> || !std::is_floating_point_v<scalar_type>) {
      return false;
    } else if constexpr (requires(const Model& m) { m.uses_lean_kernel(); }) {
      using F = std::decay_t<std::invoke_result_t<const Input&, scalar_type, const state_type&>>;
      return std::is_same_v<F, typename Model::force_type>;
    } else {
      return false;
    }
  }

 public:
  /// @brief Whether fast_path() may stand in for this system now: a swimming model on its lean
  /// kernel (SwimmingModel::uses_lean_kernel(), which set_current() can change: test it again
  /// for every step) under an input that returns the model's force_type, without an external
  /// load. Always false where fast_path() does not exist.
  [[nodiscard]] bool has_fast_path() const {
    if constexpr (fast_path_possible()) {
      return model_->uses_lean_kernel();
    } else {
      return false;
    }
  }
  /// @brief A system that computes the same derivative as this one, on the lean kernel without
  /// testing at every call whether the model takes it: the fused controlled dopri5 tests
  /// has_fast_path() once per trial and then steps with this, so that no stage joins the lean
  /// and the other paths. Only valid when has_fast_path() is true.
  struct FastPath {
    const System* system;  ///< the system (must outlive this)
    /// @brief odeint's system signature.
    [[gnu::always_inline]] inline void operator()(const state_type& x, state_type& dxdt,
                                                  const scalar_type& t) const {
      system->model_->derivative_lean(x, system->input_(t, x), dxdt);
    }
  };
  /// @brief This system's fast path (see FastPath; only valid when has_fast_path()). Declared
  /// only for a system type that can have one (a SwimmingModel with a floating-point scalar, an
  /// input that returns its force_type, no external load).
  [[nodiscard]] FastPath fast_path() const requires(fast_path_possible()) { return FastPath{this}; }
  /// @brief The model.
  [[nodiscard]] const Model& model() const { return *model_; }
  /// @brief The input policy.
  [[nodiscard]] const Input& input() const { return input_; }
  /// @brief The external load policy.
  [[nodiscard]] const Load& load() const { return load_; }

 private:
  const Model* model_;
  Input input_;
  Load load_;
};

namespace detail {
template <class Model, class In>
auto to_input(In&& in) {
  using F = typename Model::force_type;
  using S = typename Model::scalar_type;
  using X = typename Model::state_type;
  using D = std::decay_t<In>;
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<D>, D>) {  // Eigen's operator() indexes
    static_assert(int(D::RowsAtCompileTime) == int(F::RowsAtCompileTime) ||
                      int(D::RowsAtCompileTime) == int(Eigen::Dynamic),
                  "a constant input needs one force per thruster");
    check_force_size<F>(in);
    return ConstantInput<F>{F(std::forward<In>(in))};
  } else if constexpr (std::is_invocable_v<D, S, const X&>) {
    return FeedbackInput<D>{std::forward<In>(in)};
  } else if constexpr (std::is_invocable_v<D, S>) {
    return ScheduledInput<D>{std::forward<In>(in)};
  } else {
    static_assert(std::is_invocable_v<D, S>,
                  "an input must be a force vector, a callable f(t) or a callable f(t, state)");
  }
}
}  // namespace detail

/// @brief Binds a model to an input: a constant force vector, a schedule f(t) or a controller
/// f(t, x), each returning the model's force_type [N].
/// @throws invalid_parameter("input") when a run-time sized force vector (Eigen::VectorXd)
/// has not one force per thruster (checked here for a constant input, at every evaluation
/// for a callable that returns one)
template <class Model, class In>
auto make_system(const Model& model, In&& input) {
  auto in = detail::to_input<Model>(std::forward<In>(input));
  return System<Model, decltype(in)>(model, std::move(in));
}

/// @brief Refused: the system holds the model by reference, and a temporary model would be
/// destroyed at the end of the full expression (a dangling reference). Keep the model in a
/// variable that outlives the system.
template <class Model, class In>
auto make_system(const Model&& model, In&& input) = delete;

/// @brief Binds a model to an input and an external body-frame load tau_ext: a constant
/// Vector6 [N, N m] or a callable (t, x) -> Vector6 (disturbance, tether, contact).
template <class Model, class In, class L>
auto make_system(const Model& model, In&& input, L&& load) {
  auto in = detail::to_input<Model>(std::forward<In>(input));
  using D = std::decay_t<L>;
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<D>, D>) {
    using S = typename Model::scalar_type;
    return System<Model, decltype(in), ConstantLoad<S>>(model, std::move(in),
                                                        ConstantLoad<S>{Vector6<S>(load)});
  } else {
    static_assert(
        std::is_invocable_v<D, typename Model::scalar_type, const typename Model::state_type&>,
        "an external load must be a Vector6 or a callable tau_ext(t, state)");
    return System<Model, decltype(in), D>(model, std::move(in), std::forward<L>(load));
  }
}

/// @brief Refused: a temporary model would dangle (see make_system(const Model&&, In&&)).
template <class Model, class In, class L>
auto make_system(const Model&& model, In&& input, L&& load) = delete;

}  // namespace lumbricus
