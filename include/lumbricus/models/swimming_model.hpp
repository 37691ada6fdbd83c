#pragma once
/// @file
/// @brief The one equation of motion (Fossen's matrix form) restricted at compile time to a set
/// of active DOFs: Surge, Heave, SurgeYaw, Planar, Vertical and SixDof are all this class.

#include <Eigen/LU>
#include <string>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/models/dofs.hpp>
#include <lumbricus/vehicle/vehicle.hpp>

namespace lumbricus {

/// @brief A swimming model: the vehicle's equation of motion restricted to the active DOFs.
///
/// @f[ \dot\eta = J(\eta)\nu, \qquad
///     M_{RB}\dot\nu + C_{RB}(\nu)\nu + M_A\dot\nu_r + C_A(\nu_r)\nu_r + D(\nu_r)\nu_r
///     + g(\eta) = \tau, @f]
/// with nu_r = nu - nu_c the velocity relative to an irrotational current (constant in the
/// global frame, nu_c_dot = [-omega x R^T v_c; 0]). Written with the constant M = M_RB + M_A:
/// M nu_dot = tau - C_RB(nu) nu - C_A(nu_r) nu_r - d(nu_r) - g(eta) + M_A nu_c_dot.
///
/// The inactive DOFs are held at zero by constraint: M_aa nu_a_dot = (right-hand side)_a with
/// the inactive body velocities zero (the current keeps all its components in nu_r). M_aa is
/// inverted once, at construction. A six-DOF run that stays in a plane therefore reproduces
/// the planar model, and the paper's Eq. (4) is exactly SurgeYaw with sway held at zero.
///
/// State layout (a fixed-size Eigen vector):
/// - EulerAttitude: [moved pose coordinates (in x y z phi theta psi order), active velocities];
///   e.g. SurgeYaw: [x y psi u r]. The moved pose coordinates are derived from the DOF set.
/// - QuaternionAttitude (six DOF only): [x y z qw qx qy qz u v w p q r].
/// Positions are global (NED, metres), angles radians, velocities body frame (m/s, rad/s).
///
/// @tparam Scalar double, float, or an autodiff scalar
/// @tparam DofSet a `Dofs<...>` list of active body DOFs
/// @tparam Attitude EulerAttitude or QuaternionAttitude
/// @tparam NumThrusters number of thrusters of the vehicle (4 for the paper's robot)
template <class Scalar, class DofSet, class Attitude = EulerAttitude, int NumThrusters = 4>
class SwimmingModel {
  static_assert(DofSet::size >= 1, "a swimming model needs at least one active DOF");
  static_assert(DofSet::ordered(),
                "list the active DOFs in SNAME order (u, v, w, p, q, r) without repeats");
  static_assert(std::is_same_v<Attitude, EulerAttitude> ||
                    std::is_same_v<Attitude, QuaternionAttitude>,
                "Attitude must be EulerAttitude or QuaternionAttitude");
  static_assert(!std::is_same_v<Attitude, QuaternionAttitude> || DofSet::size == 6,
                "QuaternionAttitude needs all six DOFs: a reduced model has at most one rotation "
                "angle per axis and no singularity, use EulerAttitude");

 public:
  /// @brief The scalar type.
  using scalar_type = Scalar;
  /// @brief The active DOF set.
  using dofs = DofSet;
  /// @brief The attitude policy.
  using attitude = Attitude;
  /// @brief The vehicle type.
  using vehicle_type = Vehicle<Scalar, NumThrusters>;
  /// @brief Thrust forces of the vehicle's thrusters [N] (F_L, F_R, F_F, F_B for the paper's).
  using force_type = typename vehicle_type::force_type;
  /// @brief True for the quaternion attitude.
  static constexpr bool is_quaternion = std::is_same_v<Attitude, QuaternionAttitude>;
  /// @brief Number of active body velocities.
  static constexpr int velocity_size = DofSet::size;
  /// @brief Number of pose states.
  static constexpr int pose_size = is_quaternion ? 7 : detail::moved_pose_count<DofSet>();
  /// @brief Total state dimension.
  static constexpr int state_size = pose_size + velocity_size;
  /// @brief The odeint-facing state type (also the derivative type).
  using state_type = Eigen::Matrix<Scalar, state_size, 1>;
  /// @brief Global pose coordinates held in the state (Euler attitude), in x..psi order.
  static constexpr auto pose_index = detail::moved_pose_index<DofSet>();
  /// @brief Whether each angle phi, theta, psi can change in this model.
  static constexpr bool has_phi = DofSet::has(Dof::p), has_theta = DofSet::has(Dof::q),
                        has_psi = DofSet::has(Dof::r);
  /// @brief Whether the Euler-rate matrix can become singular (theta with phi or psi).
  static constexpr bool euler_can_be_singular = !is_quaternion && has_theta && (has_phi || has_psi);

  /// @param vehicle the robot's parameters; @param current an ocean current (default none)
  explicit SwimmingModel(vehicle_type vehicle, Current<Scalar> current = {})
      : vehicle_(std::move(vehicle)), current_(std::move(current)) {
    current_.validate();
    has_current_ = !current_.is_zero();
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
    }
  }

  /// @brief The vehicle parameters.
  [[nodiscard]] const vehicle_type& vehicle() const { return vehicle_; }
  /// @brief The ocean current.
  [[nodiscard]] const Current<Scalar>& current() const { return current_; }
  /// @brief A copy of this model in another current.
  [[nodiscard]] SwimmingModel with_current(const Current<Scalar>& c) const {
    return SwimmingModel(vehicle_, c);
  }

  /// @brief Full body velocity nu = [u v w p q r] of a state (inactive DOFs 0).
  static Vector6<Scalar> velocity(const state_type& x) {
    Vector6<Scalar> nu = Vector6<Scalar>::Zero();
    for (int i = 0; i < velocity_size; ++i) nu(idx(i)) = x(pose_size + i);
    return nu;
  }
  /// @brief Full pose eta = [x y z phi theta psi] of a state (held coordinates 0; for the
  /// quaternion attitude, the ZYX Euler angles of the quaternion).
  static Vector6<Scalar> pose(const state_type& x) {
    Vector6<Scalar> eta = Vector6<Scalar>::Zero();
    if constexpr (is_quaternion) {
      eta.template head<3>() = x.template head<3>();
      eta.template tail<3>() = euler_from_quaternion<Scalar>(x.template segment<4>(3));
    } else {
      for (int i = 0; i < pose_size; ++i) eta(pose_index[static_cast<std::size_t>(i)]) = x(i);
    }
    return eta;
  }
  /// @brief Rotation body -> global of a state.
  static Matrix3<Scalar> rotation(const state_type& x) {
    if constexpr (is_quaternion) {
      return rotation_quaternion<Scalar>(x.template segment<4>(3));
    } else {
      return rotation_of(pose_angles(x));
    }
  }
  /// @brief Builds a state from a full pose eta and body velocity nu; the components this
  /// model does not hold are ignored.
  static state_type make_state(const Vector6<Scalar>& eta = Vector6<Scalar>::Zero(),
                               const Vector6<Scalar>& nu = Vector6<Scalar>::Zero()) {
    state_type x;
    if constexpr (is_quaternion) {
      x.template head<3>() = eta.template head<3>();
      x.template segment<4>(3) = quaternion_from_euler<Scalar>(eta(3), eta(4), eta(5));
    } else {
      for (int i = 0; i < pose_size; ++i) x(i) = eta(pose_index[static_cast<std::size_t>(i)]);
    }
    for (int i = 0; i < velocity_size; ++i) x(pose_size + i) = nu(idx(i));
    return x;
  }
  /// @brief Name of state component i, e.g. "psi" or "u" (for error messages and CSV).
  static std::string state_name(int i) {
    static constexpr const char* pose_names[6] = {"x", "y", "z", "phi", "theta", "psi"};
    static constexpr const char* quat_names[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    static constexpr const char* vel_names[6] = {"u", "v", "w", "p", "q", "r"};
    if (i < pose_size) {
      if constexpr (is_quaternion)
        return quat_names[i];
      else
        return pose_names[pose_index[static_cast<std::size_t>(i)]];
    }
    return vel_names[idx(i - pose_size)];
  }

  /// @brief The state derivative for thrust forces f [N]: dxdt = f(x, tau = B f).
  void derivative(const state_type& x, const force_type& f, state_type& dxdt) const {
    derivative_active(x, velocity_vector(B_a_ * f), dxdt);  // only the active rows of B f
  }

  /// @brief The state derivative for a generalised body load tau = [X Y Z K M N] [N, N m].
  /// Never allocates; the mass matrix is not factored here (M_aa^-1 is a member).
  void derivative_tau(const state_type& x, const Vector6<Scalar>& tau, state_type& dxdt) const {
    velocity_vector tau_a;
    for (int i = 0; i < velocity_size; ++i) tau_a(i) = tau(idx(i));
    derivative_active(x, tau_a, dxdt);
  }

 private:
  using velocity_vector = Eigen::Matrix<Scalar, velocity_size, 1>;

  // The derivative for the active rows tau_a of the body load.
  void derivative_active(const state_type& x, const velocity_vector& tau_a,
                         state_type& dxdt) const {
    Eigen::Matrix<Scalar, velocity_size, 1> nu_a = x.template tail<velocity_size>();
    const Vector6<Scalar> nu = velocity(x);
    Matrix3<Scalar> R;
    Matrix3<Scalar> T;  // Euler-rate matrix, from the same sines and cosines as R
    if constexpr (is_quaternion) {
      R = rotation_quaternion<Scalar>(x.template segment<4>(3));
    } else if constexpr (has_theta && (has_phi || has_psi)) {
      using std::cos;
      using std::sin;
      const Vector3<Scalar> a = pose_angles(x);
      const Scalar cf = cos(a(0)), sf = sin(a(0)), ct = cos(a(1)), st = sin(a(1)), cp = cos(a(2)),
                   sp = sin(a(2));
      R << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
          sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
          -st, ct * sf, ct * cf;
      const Scalar tt = st / ct;
      T << Scalar(1), sf * tt, cf * tt,  //
          Scalar(0), cf, -sf,            //
          Scalar(0), sf / ct, cf / ct;
    } else {
      R = rotation_of(pose_angles(x));
    }
    // Right-hand side: tau - C_RB(nu) nu - C_A(nu_r) nu_r - d(nu_r) - g(eta) + M_A nu_c_dot,
    // gathered to the active rows before it is summed (the inactive rows are then dead code).
    Eigen::Matrix<Scalar, velocity_size, 1> rhs_a;
    if (has_current_) {
      const Vector6<Scalar> nu_c = current_.body(R);
      const Vector6<Scalar> nu_r = nu - nu_c;
      Vector6<Scalar> rhs = -coriolis_force_from_momentum<Scalar>(M_RB_a_ * nu_a, nu);
      rhs -= coriolis_force_from_momentum<Scalar>(vehicle_.added_mass().matrix() * nu_r, nu_r);
      rhs -= vehicle_.damping().force(nu_r);
      rhs += vehicle_.added_mass().matrix() *
             current_.body_rate(R, Vector3<Scalar>(nu.template tail<3>()));
      if (has_restoring_) rhs -= vehicle_.restoring().vector(R);
      for (int i = 0; i < velocity_size; ++i) rhs_a(i) = tau_a(i) + rhs(idx(i));
    } else {
      const Vector6<Scalar> c = coriolis_force_from_momentum<Scalar>(M_a_ * nu_a, nu);
      const velocity_vector d =
          active_damping(nu, std::make_integer_sequence<int, velocity_size>{});
      for (int i = 0; i < velocity_size; ++i) rhs_a(i) = tau_a(i) - c(idx(i)) - d(i);
      if (has_restoring_) {
        const Vector6<Scalar> g = vehicle_.restoring().vector(R);
        for (int i = 0; i < velocity_size; ++i) rhs_a(i) -= g(idx(i));
      }
    }
    if (Minv_diagonal_) {
      dxdt.template tail<velocity_size>() = Minv_.diagonal().cwiseProduct(rhs_a);
    } else {
      dxdt.template tail<velocity_size>() = Minv_ * rhs_a;
    }
    // Kinematics eta_dot = J(eta) nu.
    const Vector3<Scalar> p_dot = R * nu.template head<3>();
    if constexpr (is_quaternion) {
      dxdt.template head<3>() = p_dot;
      dxdt.template segment<4>(3) =
          quaternion_rate<Scalar>(x.template segment<4>(3), nu.template tail<3>());
    } else {
      Vector3<Scalar> ang_dot;
      if constexpr (has_theta && (has_phi || has_psi)) {
        ang_dot = T * nu.template tail<3>();
      } else {
        ang_dot = nu.template tail<3>();  // T = identity when only one angle can move
      }
      for (int i = 0; i < pose_size; ++i) {
        const int k = pose_index[static_cast<std::size_t>(i)];
        dxdt(i) = k < 3 ? p_dot(k) : ang_dot(k - 3);
      }
    }
  }

 public:
  /// @brief Renormalises the quaternion of a state when it drifted by more than `tolerance`
  /// from unit norm; returns true if the state was changed. No-op (false) for Euler attitude.
  static bool normalize(state_type& x, double tolerance = 1e-12) {
    if constexpr (is_quaternion) {
      using std::sqrt;
      const Scalar n2 = x.template segment<4>(3).squaredNorm();
      if (std::abs(detail::value_of(n2) - 1.0) > tolerance) {
        x.template segment<4>(3) /= sqrt(n2);
        return true;
      }
    }
    (void)x;
    (void)tolerance;
    return false;
  }

  /// @brief Cosine of pitch below which the Euler attitude is reported singular.
  static constexpr double euler_singularity_threshold = 1e-6;

  /// @brief Throws simulation_error if a state is unusable: a non-finite component (naming it
  /// and the time t [s]) or, for Euler attitude with pitch and roll/yaw, theta within
  /// acos(1e-6) of +-90 deg or beyond (the ZYX convention needs |theta| < 90 deg).
  static void check(const state_type& x, double t) {
    using std::cos;
    for (int i = 0; i < state_size; ++i) {
      if (!std::isfinite(detail::value_of(x(i))))
        throw simulation_error("non-finite state at t = " + detail::to_string_value(t) +
                                   " s: " + state_name(i) + " = " +
                                   detail::to_string_value(detail::value_of(x(i))),
                               t);
    }
    if constexpr (euler_can_be_singular) {
      // ZYX Euler angles need -90 < theta < 90 deg; a step that jumps over the singular band
      // leaves cos(theta) <= 0, which is caught as well.
      const double th = detail::value_of(pose_angles(x)(1));
      if (std::cos(th) < euler_singularity_threshold)
        throw simulation_error("Euler attitude singular at t = " + detail::to_string_value(t) +
                                   " s: theta = " + detail::to_string_value(th) +
                                   " rad is at +-90 deg; use QuaternionAttitude",
                               t);
    }
  }

 private:
  static constexpr int idx(int i) { return DofSet::index[static_cast<std::size_t>(i)]; }

  // Bit i set: body velocity i is active (may be non-zero); the others are held at zero.
  static constexpr unsigned active_mask() {
    unsigned m = 0;
    for (int i : DofSet::index) m |= 1u << i;
    return m;
  }

  // The damping rows of the active DOFs, with the terms of held velocities dropped at compile
  // time (valid when nu is the body velocity itself, i.e. without a current).
  template <int... I>
  velocity_vector active_damping(const Vector6<Scalar>& nu,
                                 std::integer_sequence<int, I...>) const {
    velocity_vector d;
    ((d(I) = vehicle_.damping().template force_row<active_mask(), idx(I)>(nu)), ...);
    return d;
  }

  // Euler angles [phi theta psi] of a state (the held ones 0).
  static Vector3<Scalar> pose_angles(const state_type& x) {
    if constexpr (is_quaternion) {
      return euler_from_quaternion<Scalar>(x.template segment<4>(3));
    } else {
      Vector3<Scalar> a = Vector3<Scalar>::Zero();
      for (int i = 0; i < pose_size; ++i) {
        const int k = pose_index[static_cast<std::size_t>(i)];
        if (k >= 3) a(k - 3) = x(i);
      }
      return a;
    }
  }

  // Rotation from the angles that can move in this model only (saves the trigonometry of
  // the others, which are identically zero).
  static Matrix3<Scalar> rotation_of(const Vector3<Scalar>& a) {
    using std::cos;
    using std::sin;
    if constexpr (has_phi && has_theta && has_psi) {
      return rotation_zyx<Scalar>(a(0), a(1), a(2));
    } else if constexpr (!has_phi && !has_theta && !has_psi) {
      return Matrix3<Scalar>::Identity();
    } else if constexpr (has_psi && !has_phi && !has_theta) {
      const Scalar c = cos(a(2)), s = sin(a(2)), z(0), o(1);
      Matrix3<Scalar> R;
      R << c, -s, z, s, c, z, z, z, o;
      return R;
    } else if constexpr (has_theta && !has_phi && !has_psi) {
      const Scalar c = cos(a(1)), s = sin(a(1)), z(0), o(1);
      Matrix3<Scalar> R;
      R << c, z, s, z, o, z, -s, z, c;
      return R;
    } else {
      return rotation_zyx<Scalar>(a(0), a(1), a(2));
    }
  }

  vehicle_type vehicle_;
  Current<Scalar> current_;
  bool has_current_ = false;
  bool has_restoring_ = true;
  bool Minv_diagonal_ = false;
  Eigen::Matrix<Scalar, 6, velocity_size> M_RB_a_, M_A_a_, M_a_;
  Eigen::Matrix<Scalar, velocity_size, NumThrusters> B_a_;  // active rows of the thruster map
  Eigen::Matrix<Scalar, velocity_size, velocity_size> Minv_;
};

/// @brief Surge only (Eq. 6): (m + lambda11) u_dot = -X_uu u|u| + F_L + F_R. State [x u].
template <class Scalar = double>
using Surge = SwimmingModel<Scalar, Dofs<Dof::u>>;
/// @brief Heave only (Eq. 9, 10): (m + lambda33) w_dot = -(Z_w w + Z_w|w| w|w|) + F_F + F_B.
/// State [z w] (z down).
template <class Scalar = double>
using Heave = SwimmingModel<Scalar, Dofs<Dof::w>>;
/// @brief Surge-yaw with sway suppressed (Eq. 4, the paper's circle model). State [x y psi u r].
template <class Scalar = double>
using SurgeYaw = SwimmingModel<Scalar, Dofs<Dof::u, Dof::r>>;
/// @brief Coupled planar surge-sway-yaw (Eq. 2-3). State [x y psi u v r].
template <class Scalar = double>
using Planar = SwimmingModel<Scalar, Dofs<Dof::u, Dof::v, Dof::r>>;
/// @brief Coupled vertical surge-heave-pitch (Eq. 7-8). State [x z theta u w q].
template <class Scalar = double>
using Vertical = SwimmingModel<Scalar, Dofs<Dof::u, Dof::w, Dof::q>>;
/// @brief Full six DOF (Eq. 1), Euler (12 states) or quaternion (13 states) attitude.
template <class Scalar = double, class Attitude = EulerAttitude>
using SixDof =
    SwimmingModel<Scalar, Dofs<Dof::u, Dof::v, Dof::w, Dof::p, Dof::q, Dof::r>, Attitude>;

}  // namespace lumbricus
