#pragma once
/// @file
/// @brief A swimming model with its actuators inside the state: thrusters (ideal, thrust-level
/// lag, or propeller + motor) and fins, an ordinary odeint system whose state is the swimming
/// state followed by the actuator states.

#include <array>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/servo_profile.hpp>
#include <lumbricus/models/swimming_model.hpp>
#include <lumbricus/vehicle/fin.hpp>
#include <lumbricus/vehicle/lag.hpp>
#include <lumbricus/vehicle/propeller.hpp>
#include <lumbricus/vehicle/thrusters.hpp>

namespace lumbricus {

/// @brief Ideal thrusters: delivered thrust = commanded thrust [N], instantly, clamped to
/// |F_i| <= limit_i (infinity by default: exactly today's model). No state.
template <class Scalar, int N>
struct IdealThrusters {
  /// @brief Number of thrusters.
  static constexpr int size = N;
  /// @brief Number of actuator states (none).
  static constexpr int state_size = 0;
  /// @brief Whether the delivered thrust depends on the inflow / the reaction torque acts.
  static constexpr bool uses_inflow = false;
  /// Per-thruster magnitude limit [N] (> 0; infinity: none).
  Eigen::Matrix<Scalar, N, 1> limit =
      Eigen::Matrix<Scalar, N, 1>::Constant(Scalar(std::numeric_limits<double>::infinity()));

  /// @brief Throws invalid_parameter naming "limit[i]" unless every limit is positive.
  void validate() const {
    for (int i = 0; i < N; ++i)
      if (!(detail::value_of(limit(i)) > 0.0))
        throw invalid_parameter("limit[" + std::to_string(i) + "]",
                                "must be positive (infinity: no limit)");
  }
  /// @brief Name prefix of the actuator states (none).
  static constexpr const char* state_prefix = "";
  /// @brief No internal dynamics.
  template <class X, class C, class DX>
  void rates(const X& /*x*/, const C& /*c*/, DX& /*dx*/) const {}
  /// @brief F_i = clamp(c_i, -limit_i, limit_i) [N]; no reaction moment.
  template <class X, class C, class U, class F>
  void output(const X& /*x*/, const C& c, const U& /*u_a*/, F& thrust, F& moment) const {
    for (int i = 0; i < N; ++i) thrust(i) = FirstOrderLag<Scalar>::clamp(c(i), limit(i));
    moment.setZero();
  }
  /// @brief The same thrusters in another scalar type.
  template <class Other>
  [[nodiscard]] IdealThrusters<Other, N> cast() const {
    return {limit.template cast<Other>()};
  }
};

/// @brief Thrust-level actuators, for users who know forces (as the paper does): each delivered
/// thrust F_i [N] is a state, F_i_dot = FirstOrderLag::rate(F_i, F_c,i) (time constant, magnitude
/// and rate limits). Command: the thrust F_c [N].
template <class Scalar, int N>
struct LaggedThrusters {
  /// @brief Number of thrusters.
  static constexpr int size = N;
  /// @brief Number of actuator states (one thrust level each).
  static constexpr int state_size = N;
  /// @brief The thrust does not depend on the inflow; no reaction torque.
  static constexpr bool uses_inflow = false;
  /// The lag of each thruster (T [s], |F| limit [N], rate limit [N/s]).
  std::array<FirstOrderLag<Scalar>, static_cast<std::size_t>(N)> lag{};

  /// @brief Throws invalid_parameter naming "lag[i].time_constant", ...
  void validate() const {
    for (int i = 0; i < N; ++i) lag[std::size_t(i)].validate("lag[" + std::to_string(i) + "]");
  }
  /// @brief Name prefix of the states (F_0, F_1, ...).
  static constexpr const char* state_prefix = "F_";
  /// @brief F_dot [N/s].
  template <class X, class C, class DX>
  void rates(const X& x, const C& c, DX& dx) const {
    for (int i = 0; i < N; ++i) dx(i) = lag[std::size_t(i)].rate(x(i), c(i));
  }
  /// @brief Delivered thrust = the state [N]; no reaction moment.
  template <class X, class C, class U, class F>
  void output(const X& x, const C& /*c*/, const U& /*u_a*/, F& thrust, F& moment) const {
    thrust = x;
    moment.setZero();
  }
  /// @brief Every thruster with the same lag.
  static LaggedThrusters uniform(const FirstOrderLag<Scalar>& l) {
    LaggedThrusters t;
    t.lag.fill(l);
    return t;
  }
  /// @brief The same thrusters in another scalar type.
  template <class Other>
  [[nodiscard]] LaggedThrusters<Other, N> cast() const {
    LaggedThrusters<Other, N> t;
    for (std::size_t i = 0; i < std::size_t(N); ++i) t.lag[i] = lag[i].template cast<Other>();
    return t;
  }
};

/// @brief Propeller thrusters: each rotor speed n_i [rev/s] is a state driven by its Motor;
/// the thrust T(n, u_a) and shaft torque Q(n, u_a) follow the OpenWaterPropeller curves with the
/// axial inflow u_a relative to the water. Command: the rotor speed n_c [rev/s].
template <class Scalar, int N>
struct PropellerThrusters {
  /// @brief Number of thrusters.
  static constexpr int size = N;
  /// @brief Number of actuator states (one rotor speed each).
  static constexpr int state_size = N;
  /// @brief The thrust depends on the inflow; the reaction torque acts on the body.
  static constexpr bool uses_inflow = true;
  std::array<OpenWaterPropeller<Scalar>, static_cast<std::size_t>(N)>
      propeller{};                                                 ///< curves, size
  std::array<Motor<Scalar>, static_cast<std::size_t>(N)> motor{};  ///< rotor dynamics

  /// @brief Throws invalid_parameter naming "propeller[i].diameter", "motor[i].lag...", ...
  void validate() const {
    for (int i = 0; i < N; ++i) {
      propeller[std::size_t(i)].validate("propeller[" + std::to_string(i) + "]");
      motor[std::size_t(i)].validate("motor[" + std::to_string(i) + "]");
    }
  }
  /// @brief Name prefix of the states (n_0, n_1, ...).
  static constexpr const char* state_prefix = "n_";
  /// @brief n_dot [rev/s^2].
  template <class X, class C, class DX>
  void rates(const X& x, const C& c, DX& dx) const {
    for (int i = 0; i < N; ++i) dx(i) = motor[std::size_t(i)].rate(x(i), c(i));
  }
  /// @brief Thrust T_i(n_i, u_a,i) [N] and the reaction moment about the thrust axis
  /// -h_i Q_i(n_i, u_a,i) [N m].
  template <class X, class C, class U, class F>
  void output(const X& x, const C& /*c*/, const U& u_a, F& thrust, F& moment) const {
    for (int i = 0; i < N; ++i) {
      const OpenWaterPropeller<Scalar>& p = propeller[std::size_t(i)];
      thrust(i) = p.thrust(x(i), u_a(i));
      moment(i) = Scalar(-p.handedness) * p.torque(x(i), u_a(i));
    }
  }
  /// @brief The rotor-speed commands [rev/s] for thrusts F [N] from each static curve (zero
  /// inflow), clamped to the motors' limits.
  [[nodiscard]] Eigen::Matrix<Scalar, N, 1> commands_for(
      const Eigen::Matrix<Scalar, N, 1>& F) const {
    Eigen::Matrix<Scalar, N, 1> n;
    for (int i = 0; i < N; ++i)
      n(i) = motor[std::size_t(i)].lag.saturate(propeller[std::size_t(i)].rate_for_thrust(F(i)));
    return n;
  }
  /// @brief The same thrusters in another scalar type.
  template <class Other>
  [[nodiscard]] PropellerThrusters<Other, N> cast() const {
    PropellerThrusters<Other, N> t;
    for (std::size_t i = 0; i < std::size_t(N); ++i) {
      t.propeller[i] = propeller[i].template cast<Other>();
      t.motor[i] = motor[i].template cast<Other>();
    }
    return t;
  }
};

/// @brief K fins, each with its servo angle delta_j [rad] as a state. Command: the fin angles
/// delta_c [rad]. `FinSet<Scalar, 0>` is "no fins".
template <class Scalar, int K>
struct FinSet {
  /// @brief Number of fins (= actuator states and commands).
  static constexpr int size = K;
  std::array<Fin<Scalar>, static_cast<std::size_t>(K)> fins{};  ///< the fins

  /// @brief Throws invalid_parameter naming "fin[j].area", ...
  void validate() const {
    for (int j = 0; j < K; ++j) fins[std::size_t(j)].validate("fin[" + std::to_string(j) + "]");
  }
  /// @brief The same fins in another scalar type.
  template <class Other>
  [[nodiscard]] FinSet<Other, K> cast() const {
    FinSet<Other, K> f;
    for (std::size_t j = 0; j < std::size_t(K); ++j) f.fins[j] = fins[j].template cast<Other>();
    return f;
  }
};

/// @brief A swimming model with actuator states appended.
///
/// State: [swimming state (Model's layout), thruster states (rotor speeds n [rev/s] or thrust
/// levels F [N]; none for ideal thrusters), fin angles delta [rad]]. Command (the model's
/// `force_type`, what make_system and RealtimeLoop feed it): [thruster commands (F_c [N] or
/// n_c [rev/s]), fin angle commands [rad]].
///
/// @f[ \dot x_s = f_{swim}(x_s, \tau), \quad
///     \tau = \sum_i \begin{bmatrix} b_i F_i \\ m_i F_i + M_i \hat d_i \end{bmatrix}
///     + \sum_j \tau_{fin,j}(\delta_j, \nu_r) + \tau_{ext}(t, x), @f]
/// with [b_i; m_i] the column i of the thruster map B (the vehicle's, or `FourPropeller::at(s(t))`
/// during an expansion, see with_expansion), d_i = b_i (unit when the thruster is fully
/// available, scaled by s while a propeller unfolds), F_i the delivered thrust, M_i the
/// propeller's reaction moment -h Q about its axis. The axial inflow of propeller i is the
/// velocity relative to the water along its axis,
/// u_a,i = d_i . (v_r + omega_r x r_i) = [b_i; m_i] . nu_r / |b_i| (m_i = r_i x d_i, so no
/// position needs to be stored), nu_r as the swimming state holds it.
///
/// With ideal thrusters, no fins, no expansion and no external load the derivative is the
/// swimming model's own derivative(x, f) (bit for bit). The state is fixed-size, every method
/// on the derivative path is allocation-free, and any odeint stepper, RealtimeLoop, simulate()
/// and autodiff scalars work with it.
///
/// @tparam Model a SwimmingModel
/// @tparam Thrusters IdealThrusters, LaggedThrusters or PropellerThrusters (as many as the
/// vehicle's thrusters)
/// @tparam Fins a FinSet (none by default)
template <class Model, class Thrusters, class Fins = FinSet<typename Model::scalar_type, 0>>
class ActuatedModel {
  static_assert(Thrusters::size == Model::vehicle_type::num_thrusters,
                "the thruster actuators must match the vehicle's thrusters in number");

 public:
  /// @brief The scalar type.
  using scalar_type = typename Model::scalar_type;
  /// @brief The swimming model.
  using swimming_model_type = Model;
  /// @brief The vehicle type.
  using vehicle_type = typename Model::vehicle_type;
  /// @brief Number of thrusters.
  static constexpr int num_thrusters = Thrusters::size;
  /// @brief Number of fins.
  static constexpr int num_fins = Fins::size;
  /// @brief Size of the swimming state (the first entries of the state).
  static constexpr int swimming_size = Model::state_size;
  /// @brief Size of the actuator states (thrusters, then fin angles) that follow it.
  static constexpr int actuator_size = Thrusters::state_size + Fins::size;
  /// @brief Total state dimension.
  static constexpr int state_size = swimming_size + actuator_size;
  /// @brief Number of pose states (as the swimming model).
  static constexpr int pose_size = Model::pose_size;
  /// @brief True for the quaternion attitude.
  static constexpr bool is_quaternion = Model::is_quaternion;
  /// @brief The odeint-facing state type (also the derivative type).
  using state_type = Eigen::Matrix<scalar_type, state_size, 1>;
  /// @brief The command vector: thruster commands then fin angles.
  using command_type = Eigen::Matrix<scalar_type, num_thrusters + num_fins, 1>;
  /// @brief What make_system / RealtimeLoop feed the model: the command.
  using force_type = command_type;
  /// @brief Thrust of each thruster [N].
  using thrust_type = Eigen::Matrix<scalar_type, num_thrusters, 1>;

  /// @param model the swimming model (copied; models are immutable values)
  /// @param thrusters the thruster actuators; @param fins the fins (none by default)
  /// @throws invalid_parameter from the actuators' validate()
  ActuatedModel(Model model, Thrusters thrusters, Fins fins = {})
      : model_(std::move(model)), thrusters_(std::move(thrusters)), fins_(std::move(fins)) {
    thrusters_.validate();
    fins_.validate();
    B_ = model_.vehicle().thrusters().matrix();
  }

  /// @brief A copy whose left/right propellers unfold during [t_start, t_start + duration]: the
  /// thruster map is `propellers.at(s(t))` with the servo's cosine ramp s (as Transition's
  /// expansion), so the left/right propellers deliver s F (inflow and reaction torque scaled
  /// alike). Four thrusters only. @param propellers the deployable layout (arms folded at
  /// s = 0) @param t_start [s] @param duration [s], > 0
  [[nodiscard]] ActuatedModel with_expansion(const FourPropeller<scalar_type>& propellers,
                                             const scalar_type& t_start,
                                             const scalar_type& duration) const {
    static_assert(num_thrusters == 4, "an expansion needs the four-propeller layout");
    detail::require_finite(t_start, "t_start");
    detail::require_positive(duration, "duration");
    ActuatedModel m = *this;
    m.expanding_ = true;
    m.propellers_ = propellers;
    (void)propellers.at(scalar_type(0));  // validates the layout now, not inside the ODE
    m.t_start_ = t_start;
    m.duration_ = duration;
    return m;
  }
  /// @brief The deployment s(t) in [0, 1] (1 when no expansion is set). @param t [s]
  [[nodiscard]] scalar_type deployment(const scalar_type& t) const {
    if (!expanding_) return scalar_type(1);
    return CosineRamp::value<scalar_type>(scalar_type((t - t_start_) / duration_));
  }
  /// @brief The thruster map B in effect at time t [-, m] (body frame).
  [[nodiscard]] Eigen::Matrix<scalar_type, 6, num_thrusters> thruster_matrix(
      const scalar_type& t = scalar_type(0)) const {
    if constexpr (num_thrusters == 4) {
      if (expanding_) return propellers_.at(deployment(t)).matrix();
    }
    return B_;
  }

  /// @brief The swimming model.
  [[nodiscard]] const Model& swimming_model() const { return model_; }
  /// @brief The vehicle parameters.
  [[nodiscard]] const vehicle_type& vehicle() const { return model_.vehicle(); }
  /// @brief The ocean current.
  [[nodiscard]] const Current<scalar_type>& current() const { return model_.current(); }
  /// @brief The thruster actuators.
  [[nodiscard]] const Thrusters& thrusters() const { return thrusters_; }
  /// @brief The fins.
  [[nodiscard]] const Fins& fins() const { return fins_; }

  /// @brief The swimming part of a state.
  static typename Model::state_type swimming_state(const state_type& x) {
    return x.template head<swimming_size>();
  }
  /// @brief Builds a state from a pose eta and body velocity nu, actuators at rest (0).
  static state_type make_state(const Vector6<scalar_type>& eta = Vector6<scalar_type>::Zero(),
                               const Vector6<scalar_type>& nu = Vector6<scalar_type>::Zero()) {
    state_type x = state_type::Zero();
    x.template head<swimming_size>() = Model::make_state(eta, nu);
    return x;
  }
  /// @brief The velocity stored in the swimming state, nu_r [u v w p q r] (as the swimming
  /// model: the velocity over ground only without a current; in a current use velocity(x, t)).
  static Vector6<scalar_type> velocity(const state_type& x) {
    return Model::velocity(swimming_state(x));
  }
  /// @brief The body-frame velocity over ground nu = nu_r + nu_c(t) at time t [s] [m/s, rad/s].
  [[nodiscard]] Vector6<scalar_type> velocity(const state_type& x, const scalar_type& t) const {
    return model_.velocity(swimming_state(x), t);
  }
  /// @brief Full pose eta = [x y z phi theta psi] (as the swimming model).
  static Vector6<scalar_type> pose(const state_type& x) { return Model::pose(swimming_state(x)); }
  /// @brief Rotation body -> global.
  static Matrix3<scalar_type> rotation(const state_type& x) {
    return Model::rotation(swimming_state(x));
  }
  /// @brief Name of state component i ("u", "n_2", "F_0", "delta_1", ...).
  static std::string state_name(int i) {
    if (i < swimming_size) return Model::state_name(i);
    i -= swimming_size;
    if (i < Thrusters::state_size) return Thrusters::state_prefix + std::to_string(i);
    return "delta_" + std::to_string(i - Thrusters::state_size);
  }
  /// @brief Quaternion renormalisation (as the swimming model); true if changed.
  static bool normalize(state_type& x, double tolerance = 1e-12) {
    if constexpr (is_quaternion) {
      typename Model::state_type xs = swimming_state(x);
      if (Model::normalize(xs, tolerance)) {
        x.template head<swimming_size>() = xs;
        return true;
      }
    }
    (void)x;
    (void)tolerance;
    return false;
  }
  /// @brief Throws simulation_error for an unusable state (the swimming model's checks, and a
  /// non-finite actuator state, named).
  static void check(const state_type& x, double t) {
    Model::check(swimming_state(x), t);
    for (int i = swimming_size; i < state_size; ++i)
      if (!std::isfinite(detail::value_of(x(i))))
        throw simulation_error("non-finite state at t = " + detail::to_string_value(t) +
                                   " s: " + state_name(i) + " = " +
                                   detail::to_string_value(detail::value_of(x(i))),
                               t);
  }

  /// @brief Body velocity relative to the water nu_r [m/s, rad/s], body frame: what the
  /// swimming state holds (the swimming model's state is relative to the water).
  [[nodiscard]] Vector6<scalar_type> relative_velocity(const state_type& x) const {
    return Model::relative_velocity(swimming_state(x));
  }
  /// @brief Delivered thrust of each thruster [N] in state x under command c at time t.
  [[nodiscard]] thrust_type thrust(const state_type& x, const command_type& c,
                                   const scalar_type& t = scalar_type(0)) const {
    thrust_type F, M;
    outputs(x, c, thruster_matrix(t), F, M);
    return F;
  }
  /// @brief The actuators' body load [X Y Z K M N] [N, N m]: thrust, reaction torques, fins.
  [[nodiscard]] Vector6<scalar_type> actuator_load(const state_type& x, const command_type& c,
                                                   const scalar_type& t = scalar_type(0)) const {
    return load_of(x, c, thruster_matrix(t));
  }

  /// @brief dxdt = f(x, c) at t = 0 (see derivative(x, c, dxdt, t)).
  void derivative(const state_type& x, const command_type& c, state_type& dxdt) const {
    derivative(x, c, dxdt, scalar_type(0));
  }
  /// @brief The state derivative under command c at time t [s] (t matters only during an
  /// expansion). Never allocates.
  void derivative(const state_type& x, const command_type& c, state_type& dxdt,
                  const scalar_type& t) const {
    if constexpr (std::is_same_v<Thrusters, IdealThrusters<scalar_type, num_thrusters>> &&
                  num_fins == 0) {
      if (!expanding_) {  // exactly the swimming model's derivative(x, f)
        const typename Model::state_type xs = swimming_state(x);
        typename Model::state_type ds;
        thrust_type F, M;
        const thrust_type no_inflow = thrust_type::Zero();
        thrusters_.output(x, c.template head<num_thrusters>(), no_inflow, F, M);
        model_.derivative(xs, F, ds, t);
        dxdt.template head<swimming_size>() = ds;
        return;
      }
    }
    derivative(x, c, dxdt, t, Vector6<scalar_type>::Zero());
  }
  /// @brief The state derivative with an external body-frame load tau_ext [N, N m]
  /// (disturbances, tethers, contact) added beside the actuators. Never allocates.
  void derivative(const state_type& x, const command_type& c, state_type& dxdt,
                  const scalar_type& t, const Vector6<scalar_type>& tau_ext) const {
    const typename Model::state_type xs = swimming_state(x);
    typename Model::state_type ds;
    model_.derivative_tau(xs, Vector6<scalar_type>(load_of(x, c, thruster_matrix(t)) + tau_ext), ds,
                          t);
    dxdt.template head<swimming_size>() = ds;
    if constexpr (Thrusters::state_size > 0) {
      Eigen::Matrix<scalar_type, Thrusters::state_size, 1> xa =
          x.template segment<Thrusters::state_size>(swimming_size);
      Eigen::Matrix<scalar_type, Thrusters::state_size, 1> da;
      thrusters_.rates(xa, c.template head<num_thrusters>(), da);
      dxdt.template segment<Thrusters::state_size>(swimming_size) = da;
    }
    for (int j = 0; j < num_fins; ++j) {
      const int k = swimming_size + Thrusters::state_size + j;
      dxdt(k) = fins_.fins[std::size_t(j)].servo.rate(x(k), c(num_thrusters + j));
    }
  }

 private:
  using matrix_type = Eigen::Matrix<scalar_type, 6, num_thrusters>;

  // Delivered thrust F and reaction moments M (about each axis) for the map B.
  void outputs(const state_type& x, const command_type& c, const matrix_type& B, thrust_type& F,
               thrust_type& M) const {
    const Eigen::Matrix<scalar_type, Thrusters::state_size, 1> xa =
        x.template segment<Thrusters::state_size>(swimming_size);
    thrust_type u_a = thrust_type::Zero();
    if constexpr (Thrusters::uses_inflow) {
      using std::sqrt;
      const Vector6<scalar_type> nu_r = relative_velocity(x);
      for (int i = 0; i < num_thrusters; ++i) {
        const scalar_type d2 = B.col(i).template head<3>().squaredNorm();
        if (detail::value_of(d2) > 0.0) u_a(i) = B.col(i).dot(nu_r) / sqrt(d2);
      }
    }
    thrusters_.output(xa, c.template head<num_thrusters>(), u_a, F, M);
  }

  Vector6<scalar_type> load_of(const state_type& x, const command_type& c,
                               const matrix_type& B) const {
    thrust_type F, M;
    outputs(x, c, B, F, M);
    Vector6<scalar_type> tau = B * F;
    if constexpr (Thrusters::uses_inflow) {
      for (int i = 0; i < num_thrusters; ++i)
        tau.template tail<3>() += M(i) * B.col(i).template head<3>();
    }
    if constexpr (num_fins > 0) {
      const Vector6<scalar_type> nu_r = relative_velocity(x);
      for (int j = 0; j < num_fins; ++j)
        tau += fins_.fins[std::size_t(j)].load(x(swimming_size + Thrusters::state_size + j), nu_r);
    }
    return tau;
  }

  Model model_;
  Thrusters thrusters_;
  Fins fins_;
  matrix_type B_;
  bool expanding_ = false;
  FourPropeller<scalar_type> propellers_{};
  scalar_type t_start_{0}, duration_{1};
};

}  // namespace lumbricus
