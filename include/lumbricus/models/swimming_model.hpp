#pragma once
/// @file
/// @brief The one equation of motion (Fossen's matrix form) restricted at compile time to a set
/// of active DOFs: Surge, Heave, SurgeYaw, Planar, Vertical and SixDof are all this class.

#include <Eigen/LU>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/model_concept.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/models/dofs.hpp>
#include <lumbricus/vehicle/vehicle.hpp>

namespace lumbricus {

template <class Model, class Input, class Load>
class System;  // integration/system.hpp: takes derivative_lean() on its fast path

/// @brief A swimming model: the vehicle's equation of motion restricted to the active DOFs.
///
/// The state holds the active velocities **relative to the water**, nu_r = nu - nu_c, with
/// nu_c = [R^T v_c(t) ; 0] the body-frame current (Current: irrotational, uniform in space,
/// constant or a function of time). The equations are
/// @f[ \dot\eta = J(\eta)(\nu_r + \nu_c), \qquad
///     M_{RB}\dot\nu + C_{RB}(\nu)\nu + M_A\dot\nu_r + C_A(\nu_r)\nu_r + D(\nu_r)\nu_r
///     + g(\eta) = \tau + \tau_{FK}, @f]
/// with nu = nu_r + nu_c, nu_dot = nu_r_dot + nu_c_dot, nu_c_dot = [R^T a_c - omega x R^T v_c ; 0]
/// (a_c = dv_c/dt, global frame) and tau_FK = rho V [R^T a_c ; r_b x R^T a_c] the pressure
/// gradient of an accelerating water mass on the displaced fluid (Froude-Krylov), rho V = B m / W.
/// C_RB(nu) nu and M_RB nu_c_dot are evaluated together, exactly as written (no
/// velocity-independent parametrisation of C_RB is assumed, so the form holds for any r_g).
/// For a constant current tau_FK = 0 and the equation is Fossen's relative-velocity form
/// M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g = tau: a uniform current only carries the body,
/// every trajectory is its still-water trajectory plus v_c t (Galilean invariance).
///
/// **Reduced models constrain the motion relative to the water**: the inactive components of
/// nu_r are zero (sway suppressed means the hull does not slip sideways through the water; the
/// current still carries it), and M_aa nu_r_a_dot = (right-hand side)_a on the active rows.
/// M_aa is inverted once, at construction. Without a current nu_r = nu and nothing changes: a
/// six-DOF run that stays in a plane reproduces the planar model, and the paper's Eq. (4) is
/// exactly SurgeYaw with sway held at zero. A current component along a global position that
/// the model does not hold (e.g. an east current for Surge, a vertical one for SurgeYaw) is
/// refused: the model could not carry the body along it.
///
/// Velocities: the state, `relative_velocity(x)` and `make_state(eta, nu_r)` hold nu_r; the
/// member `velocity(x, t)` reports the body-frame velocity over ground nu = nu_r + nu_c (what
/// the CSV columns u..r show; in a current its inactive components are the current's). The
/// static `velocity(x)` is kept for the still-water case: it is nu_r, equal to the velocity
/// over ground only when the model has no current.
///
/// The current can be changed between derivative evaluations (set_current(): e.g. between two
/// ticks of a RealtimeLoop, which holds the model by reference). Without a current the
/// derivative takes the still-water fast path (no current terms evaluated).
///
/// State layout (a fixed-size Eigen vector):
/// - EulerAttitude: [moved pose coordinates (in x y z phi theta psi order), active nu_r];
///   e.g. SurgeYaw: [x y psi u_r r]. The moved pose coordinates are derived from the DOF set.
/// - QuaternionAttitude (six DOF only): [x y z qw qx qy qz u_r v_r w_r p q r].
/// Positions are global (NED, metres), angles radians, velocities body frame (m/s, rad/s).
///
/// @tparam Scalar double, float, or an autodiff scalar
/// @tparam DofSet a `Dofs<...>` list of active body DOFs
/// @tparam Attitude EulerAttitude, QuaternionAttitude, or any type meeting AttitudeRepresentation
/// (models/dofs.hpp): everything that depends on how the attitude is stored is its
/// `policy<Scalar, DofSet>`'s (pose states, R and J(eta), normalisation, singularity check)
/// @tparam NumThrusters number of thrusters of the vehicle (4 for the paper's robot)
template <class Scalar, class DofSet, class Attitude = EulerAttitude, int NumThrusters = 4>
class SwimmingModel {
  static_assert(DofSet::size >= 1, "a swimming model needs at least one active DOF");
  static_assert(DofSet::ordered(),
                "list the active DOFs in SNAME order (u, v, w, p, q, r) without repeats");
  static_assert(AttitudeRepresentation<Attitude, Scalar, DofSet>,
                "Attitude must meet AttitudeRepresentation (models/dofs.hpp): EulerAttitude, "
                "QuaternionAttitude, or a type with a nested policy<Scalar, DofSet> holding "
                "pose_size, set_pose, pose, rotation, rotation_and_rates, kinematics, normalize "
                "and check");

 public:
  /// @brief The scalar type.
  using scalar_type = Scalar;
  /// @brief The active DOF set.
  using dofs = DofSet;
  /// @brief The attitude policy.
  using attitude = Attitude;
  /// @brief The attitude's static interface for this scalar and DOF set (AttitudeRepresentation).
  using attitude_policy = typename Attitude::template policy<Scalar, DofSet>;
  /// @brief The vehicle type.
  using vehicle_type = Vehicle<Scalar, NumThrusters>;
  /// @brief Thrust forces of the vehicle's thrusters [N] (F_L, F_R, F_F, F_B for the paper's).
  using force_type = typename vehicle_type::force_type;
  /// @brief True for the quaternion attitude.
  static constexpr bool is_quaternion = std::is_same_v<Attitude, QuaternionAttitude>;
  /// @brief Number of active body velocities.
  static constexpr int velocity_size = DofSet::size;
  /// @brief Number of pose states.
  static constexpr int pose_size = attitude_policy::pose_size;
  /// @brief Total state dimension.
  static constexpr int state_size = pose_size + velocity_size;
  /// @brief The odeint-facing state type (also the derivative type).
  using state_type = Eigen::Matrix<Scalar, state_size, 1>;
  /// @brief Global pose coordinates held in the state (Euler attitude), in x..psi order.
  static constexpr auto pose_index = detail::moved_pose_index<DofSet>();
  /// @brief Whether the roll angle phi can change in this model.
  static constexpr bool has_phi = DofSet::has(Dof::p);
  /// @brief Whether the pitch angle theta can change in this model.
  static constexpr bool has_theta = DofSet::has(Dof::q);
  /// @brief Whether the yaw angle psi can change in this model.
  static constexpr bool has_psi = DofSet::has(Dof::r);
  /// @brief Whether the attitude can become singular: the Euler-rate matrix with theta and phi
  /// or psi (never for the quaternion).
  static constexpr bool euler_can_be_singular = attitude_policy::can_be_singular;

  /// @param vehicle the robot's parameters; @param current an ocean current (default none)
  explicit SwimmingModel(vehicle_type vehicle, Current<Scalar> current = {})
      : vehicle_(std::move(vehicle)) {
    set_current(std::move(current));
    const Matrix6<Scalar>& M = vehicle_.mass_matrix();
    Eigen::Matrix<Scalar, velocity_size, velocity_size> Maa;
    for (int i = 0; i < velocity_size; ++i) {
      for (int j = 0; j < velocity_size; ++j) Maa(i, j) = M(idx(i), idx(j));
    }
    for (int j = 0; j < velocity_size; ++j) {
      M_RB_a_.col(j) = vehicle_.rigid_body().mass_matrix().col(idx(j));
      M_A_a_.col(j) = vehicle_.added_mass().matrix().col(idx(j));
    }
    // Without a current C_RB(nu) nu + C_A(nu) nu = C_M(nu) nu with M = M_RB + M_A (C is linear
    // in M): one Coriolis evaluation instead of two.
    M_a_ = M_RB_a_ + M_A_a_;
    M_RB_lin_ = vehicle_.rigid_body().mass_matrix().template leftCols<3>();
    if constexpr (std::is_floating_point_v<Scalar>)  // autodiff: keep every term's derivative
      extended_damping_ = vehicle_.damping().has_extended_terms();
    for (int i = 0; i < velocity_size; ++i) B_a_.row(i) = vehicle_.thrusters().matrix().row(idx(i));
    Minv_ = Maa.inverse();
    // A diagonal M_aa (the preset: r_g = 0, spheroid added mass) is solved elementwise.
    Minv_diagonal_ = true;
    for (int i = 0; i < velocity_size; ++i)
      for (int j = 0; j < velocity_size; ++j)
        if (i != j && detail::value_of(Maa(i, j)) != 0.0) Minv_diagonal_ = false;
    // g(eta) = 0 for every attitude when W = B and r_g W = r_b B (the paper's assumption 1).
    // Only skipped for plain floating-point scalars: an autodiff scalar keeps the derivatives
    // of g with respect to W, B, r_g, r_b.
    const Restoring<Scalar>& g = vehicle_.restoring();
    has_restoring_ = true;
    if constexpr (std::is_floating_point_v<Scalar>) {
      has_restoring_ = !(g.weight == g.buoyancy && g.r_g * g.weight == g.r_b * g.buoyancy);
      detect_kernel_structure();
    }
  }

  /// @brief The vehicle parameters.
  [[nodiscard]] const vehicle_type& vehicle() const { return vehicle_; }
  /// @brief The ocean current.
  [[nodiscard]] const Current<Scalar>& current() const { return current_; }
  /// @brief A copy of this model in another current.
  [[nodiscard]] SwimmingModel with_current(const Current<Scalar>& c) const {
    SwimmingModel m(*this);
    m.set_current(c);
    return m;
  }
  /// @brief Replaces the current (validated first; on a throw the model is unchanged). Not
  /// during a derivative evaluation: e.g. between two ticks of a RealtimeLoop. Does not allocate
  /// for a constant current.
  /// @throws invalid_parameter if the current is invalid, has a component along a global
  /// position this model does not hold ("current: has a component along y, which this model
  /// does not hold ..."), or varies in time while the vehicle has no weight (rho V = B m / W).
  void set_current(const Current<Scalar>& c) {
    c.validate();
    static constexpr const char* axis[3] = {"x (north)", "y (east)", "z (down)"};
    for (int k = 0; k < 3; ++k) {
      if (held_position(k)) continue;
      bool nonzero = detail::value_of(c.velocity(k)) != 0.0;
      for (const auto& s : c.profile) nonzero = nonzero || detail::value_of(s.velocity(k)) != 0.0;
      if (nonzero)
        throw invalid_parameter("current", std::string("has a component along ") + axis[k] +
                                               ", which this model does not hold in its pose "
                                               "(use a model that moves along it, e.g. SixDof)");
    }
    const Restoring<Scalar>& g = vehicle_.restoring();
    if (c.is_time_varying() && !(detail::value_of(g.weight) > 0.0))
      throw invalid_parameter("current",
                              "varies in time: the vehicle needs a positive weight W "
                              "(the displaced fluid mass is B m / W)");
    current_ = c;
    has_current_ = !current_.is_zero();
    time_varying_ = current_.is_time_varying();
    kernel_ = kernel_structure_ && !has_current_;
    kernel_lean_ = kernel_ && direct_damping_ && !has_restoring_;
    if (time_varying_) fluid_mass_ = g.buoyancy * vehicle_.rigid_body().mass() / g.weight;
  }
  /// @copydoc set_current
  void set_current(Current<Scalar>&& c) {
    const Current<Scalar>& ref = c;
    set_current(ref);
  }

  /// @brief The velocity relative to the water nu_r = [u v w p q r]_r stored in a state
  /// (inactive DOFs 0) [m/s, rad/s].
  static Vector6<Scalar> relative_velocity(const state_type& x) {
    Vector6<Scalar> nu = Vector6<Scalar>::Zero();
    for (int i = 0; i < velocity_size; ++i) nu(idx(i)) = x(pose_size + i);
    return nu;
  }
  /// @brief The velocity stored in a state, nu_r (inactive DOFs 0): the body velocity over
  /// ground when the model has no current. Kept for the still-water callers; in a current use
  /// the member velocity(x, t).
  static Vector6<Scalar> velocity(const state_type& x) { return relative_velocity(x); }
  /// @brief The body-frame velocity over ground nu = nu_r + nu_c(t) of a state at time t [s]
  /// [m/s, rad/s] (what the CSV columns u..r report; inactive components are the current's).
  [[nodiscard]] Vector6<Scalar> velocity(const state_type& x, const Scalar& t) const {
    Vector6<Scalar> nu = relative_velocity(x);
    if (has_current_) nu += current_.body(rotation(x), t);
    return nu;
  }
  /// @brief A state from a pose eta and a body velocity over ground nu at time t [s]: stores
  /// nu_r = nu - nu_c; the components this model does not hold are ignored.
  [[nodiscard]] state_type state_from_ground(const Vector6<Scalar>& eta, const Vector6<Scalar>& nu,
                                             const Scalar& t = Scalar(0)) const {
    state_type x = make_state(eta);
    const Vector6<Scalar> nu_r =
        has_current_ ? Vector6<Scalar>(nu - current_.body(rotation(x), t)) : nu;
    return make_state(eta, nu_r);
  }
  /// @brief Full pose eta = [x y z phi theta psi] of a state (held coordinates 0; for the
  /// quaternion attitude, the ZYX Euler angles of the quaternion).
  static Vector6<Scalar> pose(const state_type& x) { return attitude_policy::pose(x); }
  /// @brief Rotation body -> global of a state.
  static Matrix3<Scalar> rotation(const state_type& x) { return attitude_policy::rotation(x); }
  /// @brief Builds a state from a full pose eta and the velocity relative to the water nu_r
  /// (the body velocity when there is no current; see state_from_ground() for a velocity over
  /// ground); the components this model does not hold are ignored.
  static state_type make_state(const Vector6<Scalar>& eta = Vector6<Scalar>::Zero(),
                               const Vector6<Scalar>& nu = Vector6<Scalar>::Zero()) {
    state_type x;
    attitude_policy::set_pose(x, eta);
    for (int i = 0; i < velocity_size; ++i) x(pose_size + i) = nu(idx(i));
    return x;
  }
  /// @brief A quaternion-attitude state from a global position p [m] (NED), an attitude
  /// quaternion q = [qw qx qy qz] (body -> NED, normalised here; a zero or non-finite q is
  /// refused) and the velocity relative to the water nu_r [m/s, rad/s] (body frame).
  /// Only for QuaternionAttitude.
  /// @throws invalid_parameter naming "quaternion" if q has no direction or is not finite
  static state_type make_quaternion_state(
      const Vector3<Scalar>& p, const Vector4<Scalar>& q,
      const Vector6<Scalar>& nu = Vector6<Scalar>::Zero()) requires is_quaternion {
    using std::sqrt;
    const Scalar n2 = q.squaredNorm();
    if (!(detail::value_of(n2) > 0.0) || !std::isfinite(detail::value_of(n2)))
      throw invalid_parameter("quaternion", "must be finite and non-zero (got norm^2 = " +
                                                detail::to_string_value(detail::value_of(n2)) +
                                                ")");
    state_type x;
    x.template head<3>() = p;
    x.template segment<4>(3) = q / sqrt(n2);
    x.template tail<6>() = nu;
    return x;
  }
  /// @brief The position [m] (NED) of a quaternion-attitude state. Only for QuaternionAttitude.
  static Vector3<Scalar> position(const state_type& x) requires is_quaternion {
    return x.template head<3>();
  }
  /// @brief The attitude quaternion [qw qx qy qz] (body -> NED) of a quaternion-attitude
  /// state, as stored (unit norm up to the normalisation tolerance). Only for
  /// QuaternionAttitude.
  static Vector4<Scalar> quaternion(const state_type& x) requires is_quaternion {
    return x.template segment<4>(3);
  }
  /// @brief Name of state component i, e.g. "psi" or "u" (for error messages and CSV).
  static std::string state_name(int i) {
    static constexpr const char* vel_names[6] = {"u", "v", "w", "p", "q", "r"};
    if (i < pose_size) return attitude_policy::pose_name(i);
    return vel_names[idx(i - pose_size)];
  }

  /// @brief The state derivative at time t [s] for thrust forces f [N]: dxdt = f(x, tau = B f, t).
  ///
  /// Takes the structured kernel when uses_kernel() (see there), else the general path;
  /// both give the same result to round-off.
  [[gnu::always_inline]] inline void derivative(const state_type& x, const force_type& f,
                                                state_type& dxdt, const Scalar& t) const {
    derivative_active(x, active_load(f), dxdt, t);  // only the active rows of B f
  }
  /// @brief The state derivative at time t [s] for thrust forces f [N] by the general path
  /// (dense mass-matrix products, every damping term of the active rows), never the kernel:
  /// the reference the kernel is tested against. Same arguments and units as derivative().
  void derivative_general(const state_type& x, const force_type& f, state_type& dxdt,
                          const Scalar& t) const {
    derivative_active<false>(x, active_load(f), dxdt, t);
  }
  /// @brief Whether derivative() takes the structured scalar kernel: a floating-point scalar,
  /// no current, and a mass matrix M = M_RB + M_A whose active columns are diagonal (no
  /// inertial coupling into or out of the active rows: r_g = 0 and diagonal added mass, as for
  /// the paper's robot). The kernel evaluates only the active rows, drops at compile time every
  /// Coriolis and kinematic term of a held velocity, and, when the damping holds only the
  /// direct terms (X_u, X_u|u|, ..., N_r, N_r|r|), every other damping term; restoring and
  /// lift-type terms are kept. With direct damping only and no restoring term (the paper's
  /// robot) the kernel is inlined into the stepper; otherwise it is one out-of-line call, as
  /// the general path is. Changes with set_current().
  [[nodiscard]] bool uses_kernel() const { return kernel_; }
  /// @brief Whether derivative() takes the lean kernel, the one inlined into the stepper:
  /// uses_kernel(), the damping of the active rows holds only the direct terms, and the
  /// restoring term is zero for every attitude (W = B, r_g W = r_b B; the paper's robot).
  /// Changes with set_current().
  [[nodiscard]] bool uses_lean_kernel() const { return kernel_lean_; }

 private:
  template <class, class, class>
  friend class System;
  // derivative() on the lean kernel without testing kernel_lean_: for a caller that tested
  // uses_lean_kernel() once for a whole step (System's fast path), so that the step's stages
  // carry no branch and no join of the lean and the other paths. Only valid when
  // uses_lean_kernel() is true (floating-point scalars).
  [[gnu::always_inline]] inline void derivative_lean(const state_type& x, const force_type& f,
                                                     state_type& dxdt) const {
    kernel_derivative<true>(x, active_load(f), dxdt);
  }

 public:
  /// @brief The state derivative without a time: for a model whose current does not vary in
  /// time (none, or constant). @throws simulation_error if the current varies in time.
  void derivative(const state_type& x, const force_type& f, state_type& dxdt) const {
    require_time_invariant();
    derivative_active(x, active_load(f), dxdt, Scalar(0));
  }

  /// @brief The state derivative at time t [s] for a generalised body load tau = [X Y Z K M N]
  /// [N, N m]. Never allocates; the mass matrix is not factored here (M_aa^-1 is a member).
  void derivative_tau(const state_type& x, const Vector6<Scalar>& tau, state_type& dxdt,
                      const Scalar& t) const {
    velocity_vector tau_a;
    for (int i = 0; i < velocity_size; ++i) tau_a(i) = tau(idx(i));
    derivative_active(x, tau_a, dxdt, t);
  }
  /// @brief derivative_tau without a time (current none or constant).
  /// @throws simulation_error if the current varies in time.
  void derivative_tau(const state_type& x, const Vector6<Scalar>& tau, state_type& dxdt) const {
    require_time_invariant();
    derivative_tau(x, tau, dxdt, Scalar(0));
  }

 private:
  using velocity_vector = Eigen::Matrix<Scalar, velocity_size, 1>;

  // The active rows of the thrusters' load, tau_a = B_a f [N, N m], as plain scalar loops,
  // column j added after column j - 1 (the order of Eigen's vectorised product; where Eigen
  // sums a row pairwise the two differ by round-off). Inlined: Eigen's product was an
  // out-of-line call on every stage of the six-DOF, planar and vertical steps, its result
  // returned through memory.
  [[gnu::always_inline]] inline velocity_vector active_load(const force_type& f) const {
    velocity_vector tau_a;
    for (int i = 0; i < velocity_size; ++i) {
      Scalar s = B_a_(i, 0) * f(0);
      for (int j = 1; j < NumThrusters; ++j) s += B_a_(i, j) * f(j);
      tau_a(i) = s;
    }
    return tau_a;
  }

  void require_time_invariant() const {
    if (time_varying_)
      throw simulation_error(
          "the current varies in time: call derivative(x, f, dxdt, t) with the time", 0.0);
  }

  // The derivative at time t for the active rows tau_a of the body load; AllowKernel = false
  // forces the general path. The lean kernel (direct damping only, no restoring: the paper's
  // robot) is inlined into the stepper; the full kernel and the general path are one call.
  template <bool AllowKernel = true>
  [[gnu::always_inline]] inline void derivative_active(const state_type& x,
                                                       const velocity_vector& tau_a,
                                                       state_type& dxdt, const Scalar& t) const {
    if constexpr (AllowKernel && std::is_floating_point_v<Scalar>) {
      // Small and inlined. Nothing on this path calls out: a call, even on a branch not taken,
      // made the compiler keep the stage's values in memory around it (1.05-1.15x slower
      // steps; docs/performance.md, "What the library does to be fast").
      // [[likely]]: laid out as the fall-through (GCC took the early return for the rare case
      // and jumped to the kernel on every stage).
      if (kernel_lean_) [[likely]] {
        kernel_derivative<true>(x, tau_a, dxdt);
        return;
      }
    }
    // By value: the addresses of the stepper's stage buffers do not escape into the out-of-line
    // call, so the compiler may keep them in registers on the kernel path.
    dxdt = derivative_out_of_line(x, tau_a, t, AllowKernel);
  }

  // The kernel (see uses_kernel()). Lean: direct damping only and no restoring (kernel_lean_),
  // nothing else compiled in; else the full kernel: the damping in the direct form or every
  // term of the active rows, and the restoring term where it is not zero.
  template <bool Lean>
  [[gnu::always_inline]] inline void kernel_derivative(const state_type& x,
                                                       const velocity_vector& tau_a,
                                                       state_type& dxdt) const {
    const Vector6<Scalar> nu = velocity(x);
    Matrix3<Scalar> R;
    typename attitude_policy::rates_type T;
    attitude_policy::rotation_and_rates(x, R, T);
    velocity_vector nu_dot;
    kernel_kinetics<Lean>(nu, R, tau_a, nu_dot);
    // eta_dot = J(eta) nu, the positions from the pruned R nu (kernel_position_rates), into a
    // local that holds the pose rows only
    state_type pose_dot;
    attitude_policy::kinematics(x, kernel_position_rates(nu, R), nu, T, pose_dot);
    kernel_store(pose_dot, nu_dot, dxdt, std::make_integer_sequence<int, state_size>{});
  }

  // dxdt = [pose rates, velocity rates], written once, element by element in index order. The
  // stepper's stage sums read dxdt in packets of two from element 0; written in one run like
  // this the compiler pairs the stores the same way, and each packet load is forwarded from one
  // packet store. Written block by block, the velocity block (at an odd offset in every model
  // but the six-DOF Euler one) could be stored in packets that straddle the stepper's loads; a
  // load that spans two stores waits for both to reach the cache (a store-forwarding stall).
  // The quaternion rk4 step had 22 of them and took 1.6x the hand-written one with the same
  // instruction count (docs/performance.md).
  template <int... E>
  [[gnu::always_inline]] static inline void kernel_store(const state_type& pose_dot,
                                                         const velocity_vector& nu_dot,
                                                         state_type& dxdt,
                                                         std::integer_sequence<int, E...>) {
    ((dxdt(E) = kernel_rate<E>(pose_dot, nu_dot)), ...);
  }
  template <int E>
  [[gnu::always_inline]] static inline Scalar kernel_rate(const state_type& pose_dot,
                                                          const velocity_vector& nu_dot) {
    if constexpr (E < pose_size)
      return pose_dot(E);
    else
      return nu_dot(E - pose_size);
  }

  // The out-of-line derivative: the full kernel where the kernel is allowed and taken but not
  // lean, else the general path.
  [[gnu::noinline]] state_type derivative_out_of_line(const state_type x,
                                                      const velocity_vector tau_a, const Scalar t,
                                                      bool allow_kernel) const {
    state_type dxdt;
    if constexpr (std::is_floating_point_v<Scalar>) {
      if (allow_kernel && kernel_) {
        kernel_derivative<false>(x, tau_a, dxdt);
        return dxdt;
      }
    }
    return derivative_general_path(x, tau_a, t);
  }

  // The general path: dense products, every damping term of the active rows, the current.
  state_type derivative_general_path(const state_type& x, const velocity_vector& tau_a,
                                     const Scalar& t) const {
    state_type dxdt;
    Eigen::Matrix<Scalar, velocity_size, 1> nu_a = x.template tail<velocity_size>();
    const Vector6<Scalar> nu = velocity(x);
    Matrix3<Scalar> R;
    typename attitude_policy::rates_type T;  // e.g. Euler: T, from the same sines and cosines as R
    attitude_policy::rotation_and_rates(x, R, T);
    // Right-hand side: tau - C_RB(nu) nu - C_A(nu_r) nu_r - d(nu_r) - g(eta) + M_A nu_c_dot,
    // gathered to the active rows before it is summed (the inactive rows are then dead code).
    Eigen::Matrix<Scalar, velocity_size, 1> rhs_a;
    Vector3<Scalar> v_c = Vector3<Scalar>::Zero();  // v_c(t), global frame (current path only)
    if (has_current_) {
      // nu = nu_r + nu_c: the state holds nu_r (inactive components 0).
      v_c = time_varying_ ? current_.at(t) : current_.velocity;
      const Vector3<Scalar> v_cb = R.transpose() * v_c;  // linear part of nu_c
      Vector6<Scalar> nu_g = nu;
      nu_g.template head<3>() += v_cb;
      // M_RB nu_c_dot, nu_c_dot = [R^T a_c - omega x R^T v_c ; 0]
      Vector3<Scalar> nu_c_dot = -nu.template tail<3>().cross(v_cb);
      Vector3<Scalar> a_cb = Vector3<Scalar>::Zero();
      if (time_varying_) {
        a_cb = R.transpose() * current_.rate(t);
        nu_c_dot += a_cb;
      }
      Vector6<Scalar> rhs = -coriolis_term_from_momentum<Scalar>(M_RB_a_ * nu_a + M_RB_lin_ * v_cb,
                                                                 nu_g);  // C_RB(nu) nu
      rhs -= M_RB_lin_ * nu_c_dot;
      rhs -= coriolis_term_from_momentum<Scalar>(M_A_a_ * nu_a, nu);  // C_A(nu_r) nu_r
      if (time_varying_) {  // Froude-Krylov: the water's pressure gradient on the displaced fluid
        const Vector3<Scalar> f = fluid_mass_ * a_cb;
        rhs.template head<3>() += f;
        rhs.template tail<3>() += vehicle_.restoring().r_b.cross(f);
      }
      if (has_restoring_) rhs -= vehicle_.restoring().term(R);
      // inactive nu_r are zero: the compile-time pruned damping rows hold
      const velocity_vector d =
          active_damping(nu, std::make_integer_sequence<int, velocity_size>{});
      for (int i = 0; i < velocity_size; ++i) rhs_a(i) = tau_a(i) + rhs(idx(i)) - d(i);
    } else {
      const Vector6<Scalar> c = coriolis_term_from_momentum<Scalar>(M_a_ * nu_a, nu);
      const velocity_vector d =
          active_damping(nu, std::make_integer_sequence<int, velocity_size>{});
      for (int i = 0; i < velocity_size; ++i) rhs_a(i) = tau_a(i) - c(idx(i)) - d(i);
      if (has_restoring_) {
        const Vector6<Scalar> g = vehicle_.restoring().term(R);
        for (int i = 0; i < velocity_size; ++i) rhs_a(i) -= g(idx(i));
      }
    }
    if (Minv_diagonal_) {
      dxdt.template tail<velocity_size>() = Minv_.diagonal().cwiseProduct(rhs_a);
    } else {
      dxdt.template tail<velocity_size>() = Minv_ * rhs_a;
    }
    // Kinematics eta_dot = J(eta)(nu_r + nu_c): R (v_r + R^T v_c) = R v_r + v_c.
    Vector3<Scalar> p_dot = R * nu.template head<3>();
    if (has_current_) p_dot += v_c;
    attitude_policy::kinematics(x, p_dot, nu, T, dxdt);
    return dxdt;
  }

 public:
  /// @brief Renormalises the quaternion of a state when it drifted by more than `tolerance`
  /// from unit norm; returns true if the state was changed. No-op (false) for Euler attitude.
  static bool normalize(state_type& x, double tolerance = 1e-12) {
    return attitude_policy::normalize(x, tolerance);
  }

  /// @brief Cosine of pitch below which the Euler attitude is reported singular [-].
  static constexpr double euler_singularity_threshold = EulerAttitude::singularity_threshold;

  /// @brief Throws simulation_error if a state is unusable: a non-finite component (naming it
  /// and the time t [s]) or, for Euler attitude with pitch and roll/yaw, theta within
  /// acos(1e-6) of +-90 deg or beyond (the ZYX convention needs |theta| < 90 deg).
  static void check(const state_type& x, double t) {
    for (int i = 0; i < state_size; ++i) {
      if (!std::isfinite(detail::value_of(x(i))))
        throw simulation_error("non-finite state at t = " + detail::to_string_value(t) +
                                   " s: " + state_name(i) + " = " +
                                   detail::to_string_value(detail::value_of(x(i))),
                               t);
    }
    attitude_policy::check(x, t);  // e.g. the Euler singularity
  }

 private:
  static constexpr int idx(int i) { return DofSet::index[static_cast<std::size_t>(i)]; }

  // ---- The structured kernel (floating-point scalars; see uses_kernel()) ----
  // Damping row k (X..N) may hold only its direct terms c_lin nu_k + c_quad nu_k|nu_k|
  // (direct_damping_): then the kernel evaluates those two products and nothing else.
  void detect_kernel_structure() {
    const Matrix6<Scalar>& M = vehicle_.mass_matrix();
    bool diagonal = true;
    for (int j = 0; j < velocity_size; ++j)
      for (int i = 0; i < 6; ++i)
        if (i != idx(j) && M(i, idx(j)) != Scalar(0)) diagonal = false;
    for (int k = 0; k < 6; ++k) mass_diag_[k] = M(k, k);
    for (int i = 0; i < velocity_size; ++i) minv_diag_[i] = Minv_(i, i);
    const Damping<Scalar>& d = vehicle_.damping();
    const Scalar* lin[6] = {&d.X_u, &d.Y_v, &d.Z_w, &d.K_p, &d.M_q, &d.N_r};
    const Scalar* quad[6] = {&d.X_uu,     &d.Y_v_absv, &d.Z_w_absw,
                             &d.K_p_absp, &d.M_q_absq, &d.N_r_absr};
    Damping<Scalar> rest = d;  // the terms the direct form does not hold
    for (int k = 0; k < 6; ++k) {
      damp_lin_[k] = *lin[k];
      damp_quad_[k] = *quad[k];
    }
    rest.X_u = rest.Y_v = rest.Z_w = rest.K_p = rest.M_q = rest.N_r = Scalar(0);
    rest.X_uu = rest.Y_v_absv = rest.Z_w_absw = rest.K_p_absp = rest.M_q_absq = rest.N_r_absr =
        Scalar(0);
    direct_damping_ = true;
    for (const auto& e : Damping<Scalar>::table())
      if (rest.*(e.member) != Scalar(0)) direct_damping_ = false;
    kernel_structure_ = diagonal;
    kernel_ = kernel_structure_ && !has_current_;
    kernel_lean_ = kernel_ && direct_damping_ && !has_restoring_;
  }

  static constexpr bool active(int k) { return ((active_mask() >> k) & 1u) != 0u; }
  static constexpr bool both(int i, int j) { return active(i) && active(j); }

  // n_I a_J - n_K a_L with the products of a held velocity dropped (a_j = M_jj n_j is zero
  // exactly when n_j is held). Only called when at least one product is present.
  template <int I, int J, int K, int L>
  [[gnu::always_inline]] static inline Scalar kernel_diff(const Scalar* n, const Scalar* a) {
    if constexpr (both(I, J) && both(K, L))
      return n[I] * a[J] - n[K] * a[L];
    else if constexpr (both(I, J))
      return n[I] * a[J];
    else
      return -(n[K] * a[L]);
  }
  template <int I, int J, int K, int L>
  static constexpr bool kernel_has() {
    return both(I, J) || both(K, L);
  }
  // Row k of C(nu) nu = [w x a1 ; v x a1 + w x a2], a = M nu (diagonal M), pruned; a row with
  // no term left is the constant 0, folded away where it is subtracted.
  template <int K>
  [[gnu::always_inline]] static inline Scalar kernel_coriolis(const Scalar* n, const Scalar* a) {
    if constexpr (K < 3) {
      constexpr int i1 = K == 0 ? 4 : K == 1 ? 5 : 3, j1 = K == 0 ? 2 : K == 1 ? 0 : 1;
      constexpr int i2 = K == 0 ? 5 : K == 1 ? 3 : 4, j2 = K == 0 ? 1 : K == 1 ? 2 : 0;
      if constexpr (kernel_has<i1, j1, i2, j2>())
        return kernel_diff<i1, j1, i2, j2>(n, a);
      else
        return Scalar(0);
    } else {
      // (v x a1)_k + (w x a2)_k, k = K - 3
      constexpr int k = K - 3;
      constexpr int p = (k + 1) % 3, q = (k + 2) % 3;
      constexpr bool first = kernel_has<p, q, q, p>(),
                     second = kernel_has<3 + p, 3 + q, 3 + q, 3 + p>();
      if constexpr (first && second)
        return kernel_diff<p, q, q, p>(n, a) + kernel_diff<3 + p, 3 + q, 3 + q, 3 + p>(n, a);
      else if constexpr (first)
        return kernel_diff<p, q, q, p>(n, a);
      else if constexpr (second)
        return kernel_diff<3 + p, 3 + q, 3 + q, 3 + p>(n, a);
      else
        return Scalar(0);
    }
  }

  template <bool Lean, int... I>
  [[gnu::always_inline]] inline void kernel_rows(const Scalar* n, const Scalar* a,
                                                 const Vector6<Scalar>& nu,
                                                 const velocity_vector& tau_a, velocity_vector& rhs,
                                                 std::integer_sequence<int, I...>) const {
    if (Lean || direct_damping_) {
      // (tau - c_lin v) first: it does not wait for the velocity's quadratic term, so the
      // dependency chain of a stage is v -> c_quad v|v| -> rhs (the hand-written order).
      using std::abs;
      ((rhs(I) = (tau_a(I) - damp_lin_[idx(I)] * n[idx(I)]) - kernel_coriolis<idx(I)>(n, a) -
                 damp_quad_[idx(I)] * n[idx(I)] * abs(n[idx(I)])),
       ...);
    } else {
      const velocity_vector d =
          active_damping(nu, std::make_integer_sequence<int, velocity_size>{});
      ((rhs(I) = tau_a(I) - kernel_coriolis<idx(I)>(n, a) - d(I)), ...);
    }
  }

  // M_aa nu_dot = tau - C(nu) nu - d(nu) - g(eta), M diagonal on the active columns.
  template <bool Lean>
  [[gnu::always_inline]] inline void kernel_kinetics(const Vector6<Scalar>& nu,
                                                     const Matrix3<Scalar>& R,
                                                     const velocity_vector& tau_a,
                                                     velocity_vector& nu_dot) const {
    const Scalar* n = nu.data();  // the active velocities (the held ones are never read)
    Scalar a[6];
    for (int i = 0; i < velocity_size; ++i) a[idx(i)] = mass_diag_[idx(i)] * n[idx(i)];
    velocity_vector rhs;
    kernel_rows<Lean>(n, a, nu, tau_a, rhs, std::make_integer_sequence<int, velocity_size>{});
    if (!Lean && has_restoring_)
      kernel_restoring(R, rhs, std::make_integer_sequence<int, velocity_size>{});
    for (int i = 0; i < velocity_size; ++i) nu_dot(i) = minv_diag_[i] * rhs(i);
  }

  // rhs -= g(eta) on the active rows, inlined (a call here would make the compiler save the
  // stage's live values around it even when has_restoring_ is false).
  template <int... I>
  [[gnu::always_inline]] inline void kernel_restoring(const Matrix3<Scalar>& R,
                                                      velocity_vector& rhs,
                                                      std::integer_sequence<int, I...>) const {
    ((rhs(I) -= vehicle_.restoring().template term_component<idx(I)>(R)), ...);
  }

  // The NED velocity R nu of the kernel, with the products of held linear velocities dropped:
  // all three active, Eigen's product as on the general path; else component k (x, y, z) is the
  // sum over the active linear velocities j of R(k, j) nu_j (a component of a position the
  // model does not hold is dead code). This pruning depends on which linear DOFs are active,
  // not on the attitude, so it stays here; the attitude policy takes the result.
  [[gnu::always_inline]] static inline Vector3<Scalar> kernel_position_rates(
      const Vector6<Scalar>& nu, const Matrix3<Scalar>& R) {
    if constexpr (active(0) && active(1) && active(2)) {
      return R * nu.template head<3>();
    } else {
      Vector3<Scalar> p_dot;
      p_dot(0) = kernel_position_rate<0>(nu, R);
      p_dot(1) = kernel_position_rate<1>(nu, R);
      p_dot(2) = kernel_position_rate<2>(nu, R);
      return p_dot;
    }
  }
  template <int K>
  [[gnu::always_inline]] static inline Scalar kernel_position_rate(const Vector6<Scalar>& nu,
                                                                   const Matrix3<Scalar>& R) {
    if constexpr (active(0) && active(1)) {
      return R(K, 0) * nu(0) + R(K, 1) * nu(1);
    } else if constexpr (active(0) && active(2)) {
      return R(K, 0) * nu(0) + R(K, 2) * nu(2);
    } else if constexpr (active(1) && active(2)) {
      return R(K, 1) * nu(1) + R(K, 2) * nu(2);
    } else if constexpr (active(0)) {
      return R(K, 0) * nu(0);
    } else if constexpr (active(1)) {
      return R(K, 1) * nu(1);
    } else if constexpr (active(2)) {
      return R(K, 2) * nu(2);
    } else {
      return Scalar(0);
    }
  }

  // True if the global position k (x, y, z) is one of the pose states.
  static constexpr bool held_position(int k) { return attitude_policy::holds_position(k); }

  // Bit i set: body velocity i is active (may be non-zero); the others are held at zero.
  static constexpr unsigned active_mask() {
    unsigned m = 0;
    for (int i : DofSet::index) m |= 1u << i;
    return m;
  }

  // The damping rows of the active DOFs, with the terms of held velocities dropped at compile
  // time (valid when nu is the body velocity itself, i.e. without a current).
  // Without lift-type terms (the paper's vehicle) their rows are compiled out as well.
  template <int... I>
  velocity_vector active_damping(const Vector6<Scalar>& nu,
                                 std::integer_sequence<int, I...>) const {
    velocity_vector d;
    if (extended_damping_)
      ((d(I) = vehicle_.damping().template term_row<active_mask(), idx(I), true>(nu)), ...);
    else
      ((d(I) = vehicle_.damping().template term_row<active_mask(), idx(I), false>(nu)), ...);
    return d;
  }

  vehicle_type vehicle_;
  Current<Scalar> current_;
  bool has_current_ = false;
  bool time_varying_ = false;
  bool extended_damping_ = true;  // any lift-type / cross damping term non-zero
  Scalar fluid_mass_{0};  // rho V = B m / W, for the Froude-Krylov load of a time-varying current
  bool has_restoring_ = true;
  bool Minv_diagonal_ = false;
  bool kernel_structure_ = false;  // diagonal active mass columns (floating-point scalars only)
  bool kernel_ = false;            // kernel_structure_ and no current: derivative() uses the kernel
  bool kernel_lean_ = false;       // kernel_, direct_damping_, no restoring: inlined in the stepper
  bool direct_damping_ = false;    // damping holds only the direct terms (lin, quadratic |.|)
  Scalar damp_lin_[6] = {}, damp_quad_[6] = {};  // X_u..N_r and X_uu..N_r|r|
  Scalar mass_diag_[6] = {};                     // M(k, k), M = M_RB + M_A
  Scalar minv_diag_[velocity_size] = {};         // 1 / M_aa(i, i)
  Eigen::Matrix<Scalar, 6, velocity_size> M_RB_a_, M_A_a_, M_a_;
  Eigen::Matrix<Scalar, 6, 3> M_RB_lin_;  // M_RB(:, u v w): the rigid-body momentum of nu_c
  Eigen::Matrix<Scalar, velocity_size, NumThrusters> B_a_;  // active rows of the thruster map
  Eigen::Matrix<Scalar, velocity_size, velocity_size> Minv_;
};

// Every alias takes the vehicle's thruster count last, default 4 (the paper's robot): e.g.
// `SixDof<double, EulerAttitude, 3>` or `Planar<double, 2>` for a Vehicle<double, 3> / <double, 2>.

/// @brief Surge only (Eq. 6): (m + lambda11) u_dot = -X_uu u|u| + F_L + F_R. State [x u].
/// @tparam N number of thrusters of the vehicle (default 4)
template <class Scalar = double, int N = 4>
using Surge = SwimmingModel<Scalar, Dofs<Dof::u>, EulerAttitude, N>;
/// @brief Heave only (Eq. 9, 10): (m + lambda33) w_dot = -(Z_w w + Z_w|w| w|w|) + F_F + F_B.
/// State [z w] (z down). @tparam N number of thrusters (default 4)
template <class Scalar = double, int N = 4>
using Heave = SwimmingModel<Scalar, Dofs<Dof::w>, EulerAttitude, N>;
/// @brief Surge-yaw with sway suppressed relative to the water (Eq. 4, the paper's circle
/// model). State [x y psi u r]. @tparam N number of thrusters (default 4)
template <class Scalar = double, int N = 4>
using SurgeYaw = SwimmingModel<Scalar, Dofs<Dof::u, Dof::r>, EulerAttitude, N>;
/// @brief Coupled planar surge-sway-yaw (Eq. 2-3). State [x y psi u v r].
/// @tparam N number of thrusters (default 4)
template <class Scalar = double, int N = 4>
using Planar = SwimmingModel<Scalar, Dofs<Dof::u, Dof::v, Dof::r>, EulerAttitude, N>;
/// @brief Coupled vertical surge-heave-pitch (Eq. 7-8). State [x z theta u w q].
/// @tparam N number of thrusters (default 4)
template <class Scalar = double, int N = 4>
using Vertical = SwimmingModel<Scalar, Dofs<Dof::u, Dof::w, Dof::q>, EulerAttitude, N>;
/// @brief Full six DOF (Eq. 1), Euler (12 states) or quaternion (13 states) attitude.
/// @tparam N number of thrusters (default 4)
template <class Scalar = double, class Attitude = EulerAttitude, int N = 4>
using SixDof =
    SwimmingModel<Scalar, Dofs<Dof::u, Dof::v, Dof::w, Dof::p, Dof::q, Dof::r>, Attitude, N>;

// Every swimming model meets the contract that trim() and Transition require.
static_assert(VehicleModel<SurgeYaw<double>> && VehicleModel<SixDof<double, QuaternionAttitude>>,
              "SwimmingModel must satisfy VehicleModel (core/model_concept.hpp)");

}  // namespace lumbricus
