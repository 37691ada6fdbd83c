#pragma once
/// @file
/// @brief Compile-time DOF sets and attitude policies: the traits every model derives from.
///
/// An attitude policy (EulerAttitude, QuaternionAttitude, or a user's type meeting
/// AttitudeRepresentation) holds everything a SwimmingModel does that depends on how the
/// attitude is stored: the pose part of the state, the rotation R and the kinematics
/// eta_dot = J(eta) nu, the renormalisation and the singularity check.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief A compile-time set of active body DOFs, e.g. `Dofs<Dof::u, Dof::r>` (surge-yaw).
/// List them in SNAME order u v w p q r, without repeats.
template <Dof... Ds>
struct Dofs {
  /// @brief Number of active DOFs.
  static constexpr int size = static_cast<int>(sizeof...(Ds));
  /// @brief Indices (into nu) of the active DOFs, increasing.
  static constexpr std::array<int, sizeof...(Ds)> index{static_cast<int>(Ds)...};
  /// @brief True if the DOF is active.
  static constexpr bool has(Dof d) {
    for (int i : index)
      if (i == static_cast<int>(d)) return true;
    return false;
  }
  /// @brief True if listed in increasing SNAME order without repeats.
  static constexpr bool ordered() {
    for (std::size_t i = 1; i < index.size(); ++i)
      if (index[i] <= index[i - 1]) return false;
    return true;
  }
};

namespace detail {

/// Which global pose coordinates a DOF set moves (Euler attitude): the angles of the active
/// rates (phi <- p, theta <- q, psi <- r) and every position coordinate reached from an active
/// linear velocity through the rotations of the active angles.
template <class D>
constexpr std::array<bool, 6> moved_pose() {
  std::array<bool, 6> pose{};
  const bool ang[3] = {D::has(Dof::p), D::has(Dof::q), D::has(Dof::r)};
  for (int i = 0; i < 3; ++i) pose[static_cast<std::size_t>(3 + i)] = ang[i];
  // reach[i][j]: global position i can depend on body velocity j.
  bool reach[3][3] = {{true, false, false}, {false, true, false}, {false, false, true}};
  // The rotation about axis a mixes the two other axes; compose for every active angle.
  for (int pass = 0; pass < 3; ++pass)
    for (int a = 0; a < 3; ++a) {
      if (!ang[a]) continue;
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int j = 0; j < 3; ++j) {
        const bool m = reach[b][j] || reach[c][j];
        reach[b][j] = m;
        reach[c][j] = m;
      }
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (reach[i][j] && D::has(static_cast<Dof>(j))) pose[static_cast<std::size_t>(i)] = true;
  return pose;
}

template <class D>
constexpr int moved_pose_count() {
  int n = 0;
  for (bool b : moved_pose<D>()) n += b ? 1 : 0;
  return n;
}

template <class D>
constexpr std::array<int, moved_pose_count<D>()> moved_pose_index() {
  std::array<int, moved_pose_count<D>()> idx{};
  std::size_t k = 0;
  const auto m = moved_pose<D>();
  for (int i = 0; i < 6; ++i)
    if (m[static_cast<std::size_t>(i)]) idx[k++] = i;
  return idx;
}

}  // namespace detail

/// @brief Attitude policy: ZYX Euler angles in the state (singular at theta = +-90 deg,
/// detected by check()). Serves every DOF set.
///
/// Pose states: the global pose coordinates the DOF set moves (detail::moved_pose), in
/// x y z phi theta psi order, e.g. [x y psi] for surge-yaw, [x y z phi theta psi] for six DOF.
/// Positions are NED [m], angles [rad].
struct EulerAttitude {
  /// @brief cos(theta) below which check() reports the attitude singular [-].
  static constexpr double singularity_threshold = 1e-6;

  /// @brief The Euler attitude of a model with scalar Scalar and active DOFs DofSet (the static
  /// interface AttitudeRepresentation describes). States are the model's state vectors: the
  /// pose_size pose states first.
  template <class Scalar, class DofSet>
  struct policy {
    /// @brief Whether roll phi can change (p active).
    static constexpr bool has_phi = DofSet::has(Dof::p);
    /// @brief Whether pitch theta can change (q active).
    static constexpr bool has_theta = DofSet::has(Dof::q);
    /// @brief Whether yaw psi can change (r active).
    static constexpr bool has_psi = DofSet::has(Dof::r);
    /// @brief Whether the Euler-rate matrix T can become singular (theta with phi or psi; with
    /// one angle alone T is the identity on it).
    static constexpr bool can_be_singular = has_theta && (has_phi || has_psi);
    /// @brief Number of pose states.
    static constexpr int pose_size = detail::moved_pose_count<DofSet>();
    /// @brief The global pose coordinate (0..5: x y z phi theta psi) of each pose state.
    static constexpr auto pose_index = detail::moved_pose_index<DofSet>();
    /// @brief The angular block of J(eta): the Euler-rate matrix T(phi, theta),
    /// [phi_dot theta_dot psi_dot]^T = T [p q r]^T (set only where can_be_singular; the
    /// identity on the moving angle otherwise).
    using rates_type = Matrix3<Scalar>;

    /// @brief True if global position k (0: x, 1: y, 2: z) is a pose state.
    static constexpr bool holds_position(int k) {
      for (int i : pose_index)
        if (i == k) return true;
      return false;
    }
    /// @brief Name of pose state i ("x" .. "psi").
    static const char* pose_name(int i) {
      static constexpr const char* names[6] = {"x", "y", "z", "phi", "theta", "psi"};
      return names[pose_index[static_cast<std::size_t>(i)]];
    }
    /// @brief Writes the pose states of x from a full pose eta = [x y z phi theta psi] [m, rad]
    /// (the coordinates the model does not move are ignored).
    template <class State>
    static void set_pose(State& x, const Vector6<Scalar>& eta) {
      for (int i = 0; i < pose_size; ++i) x(i) = eta(pose_index[static_cast<std::size_t>(i)]);
    }
    /// @brief The full pose eta = [x y z phi theta psi] [m, rad] of x (held coordinates 0).
    template <class State>
    static Vector6<Scalar> pose(const State& x) {
      Vector6<Scalar> eta = Vector6<Scalar>::Zero();
      for (int i = 0; i < pose_size; ++i) eta(pose_index[static_cast<std::size_t>(i)]) = x(i);
      return eta;
    }
    /// @brief The Euler angles [phi theta psi] [rad] of x (the held ones 0).
    // Inlined: an out-of-line call here, on every stage, returned the angles through memory.
    template <class State>
    [[gnu::always_inline]] static inline Vector3<Scalar> angles(const State& x) {
      Vector3<Scalar> a = Vector3<Scalar>::Zero();
      for (int i = 0; i < pose_size; ++i) {
        const int k = pose_index[static_cast<std::size_t>(i)];
        if (k >= 3) a(k - 3) = x(i);
      }
      return a;
    }
    /// @brief The rotation R (body -> NED) of Euler angles a = [phi theta psi] [rad], from the
    /// angles that can move only (the trigonometry of the others, identically 0, is skipped).
    static Matrix3<Scalar> rotation_of(const Vector3<Scalar>& a) {
      if constexpr (has_phi && has_theta && has_psi) {
        return rotation_zyx<Scalar>(a(0), a(1), a(2));
      } else if constexpr (!has_phi && !has_theta && !has_psi) {
        return Matrix3<Scalar>::Identity();
      } else if constexpr (has_psi && !has_phi && !has_theta) {
        Scalar c, s;
        detail::sin_cos(a(2), s, c);
        Matrix3<Scalar> R = Matrix3<Scalar>::Identity();
        R(0, 0) = c;
        R(0, 1) = -s;
        R(1, 0) = s;
        R(1, 1) = c;
        return R;
      } else if constexpr (has_theta && !has_phi && !has_psi) {
        Scalar c, s;
        detail::sin_cos(a(1), s, c);
        Matrix3<Scalar> R = Matrix3<Scalar>::Identity();
        R(0, 0) = c;
        R(0, 2) = s;
        R(2, 0) = -s;
        R(2, 2) = c;
        return R;
      } else {
        return rotation_zyx<Scalar>(a(0), a(1), a(2));
      }
    }
    /// @brief The rotation R (body -> NED) of x.
    template <class State>
    static Matrix3<Scalar> rotation(const State& x) {
      return rotation_of(angles(x));
    }
    /// @brief R (body -> NED) of x and, where can_be_singular, the Euler-rate matrix T from the
    /// same sines and cosines (T is left unset otherwise).
    template <class State>
    [[gnu::always_inline]] static inline void rotation_and_rates(const State& x, Matrix3<Scalar>& R,
                                                                 rates_type& T) {
      if constexpr (can_be_singular) {
        const Vector3<Scalar> a = angles(x);
        Scalar cf, sf, ct, st, cp, sp;
        detail::sin_cos(a(0), sf, cf);
        detail::sin_cos(a(1), st, ct);
        detail::sin_cos(a(2), sp, cp);
        R = detail::rotation_zyx_from(cf, sf, ct, st, cp, sp);
        const Scalar tt = st / ct;
        T(0, 0) = Scalar(1);
        T(0, 1) = sf * tt;
        T(0, 2) = cf * tt;
        T(1, 0) = Scalar(0);
        T(1, 1) = cf;
        T(1, 2) = -sf;
        T(2, 0) = Scalar(0);
        T(2, 1) = sf / ct;
        T(2, 2) = cf / ct;
      } else {
        R = rotation_of(angles(x));
        (void)T;
      }
    }
    /// @brief The pose rates of eta_dot = J(eta) nu into dxdt: the position states from the
    /// global velocity p_dot (NED [m/s]: R times the linear body velocity, plus the current),
    /// the angle states from T [p q r]^T (nu: body velocity [m/s, rad/s]; T from
    /// rotation_and_rates()).
    template <class State>
    [[gnu::always_inline]] static inline void kinematics(const State& x,
                                                         const Vector3<Scalar>& p_dot,
                                                         const Vector6<Scalar>& nu,
                                                         const rates_type& T, State& dxdt) {
      (void)x;
      Vector3<Scalar> ang_dot;
      if constexpr (can_be_singular) {
        ang_dot = T * nu.template tail<3>();
      } else {
        (void)T;
        ang_dot = nu.template tail<3>();  // T = identity when only one angle can move
      }
      scatter_rates(p_dot, ang_dot, dxdt, std::make_integer_sequence<int, pose_size>{});
    }
    /// @brief No-op (false): Euler angles need no renormalisation.
    template <class State>
    static bool normalize(State& /*x*/, double /*tolerance*/) {
      return false;
    }
    /// @brief Throws simulation_error when can_be_singular and theta is within
    /// acos(singularity_threshold) of +-90 deg or beyond (the ZYX convention needs
    /// |theta| < 90 deg; a step that jumps over the singular band leaves cos(theta) <= 0).
    /// @param x the state @param t its time [s] (for the message)
    template <class State>
    static void check(const State& x, double t) {
      if constexpr (can_be_singular) {
        const double th = detail::value_of(angles(x)(1));
        // |theta| <= 1.57 rad: cos(theta) >= cos(1.57) = 7.96e-4 > singularity_threshold, so the
        // cosine (a call, on every tick of a RealtimeLoop) is taken only outside that band.
        static_assert(singularity_threshold < 7.9e-4, "the fast band of check() needs it");
        if (!(std::abs(th) <= 1.57) && std::cos(th) < singularity_threshold)
          throw simulation_error("Euler attitude singular at t = " + detail::to_string_value(t) +
                                     " s: theta = " + detail::to_string_value(th) +
                                     " rad is at +-90 deg; use QuaternionAttitude",
                                 t);
      } else {
        (void)x;
        (void)t;
      }
    }

   private:
    static constexpr int coord(int i) { return pose_index[static_cast<std::size_t>(i)]; }
    template <class State, int... I>
    [[gnu::always_inline]] static inline void scatter_rates(const Vector3<Scalar>& p_dot,
                                                            const Vector3<Scalar>& ang_dot,
                                                            State& dxdt,
                                                            std::integer_sequence<int, I...>) {
      ((dxdt(I) = coord(I) < 3 ? p_dot(coord(I)) : ang_dot(coord(I) - 3)), ...);
    }
  };
};

/// @brief Attitude policy: a unit quaternion [qw qx qy qz] (body -> NED) in the state (13 states
/// for six DOF, no singularity; renormalised by the integration loop through normalize()).
/// Six-DOF models only. Pose states [x y z qw qx qy qz] (NED [m], quaternion [-]).
struct QuaternionAttitude {
  /// @brief The quaternion attitude of a six-DOF model with scalar Scalar (the static interface
  /// AttitudeRepresentation describes).
  template <class Scalar, class DofSet>
  struct policy {
    static_assert(DofSet::size == 6,
                  "QuaternionAttitude needs all six DOFs: a reduced model has at most one rotation "
                  "angle per axis and no singularity, use EulerAttitude");
    /// @brief The quaternion attitude has no singularity.
    static constexpr bool can_be_singular = false;
    /// @brief Number of pose states: [x y z qw qx qy qz].
    static constexpr int pose_size = 7;
    /// @brief The angular block of J(eta) needs nothing precomputed: q_dot is formed from q.
    struct rates_type {};

    /// @brief True if global position k (0: x, 1: y, 2: z) is a pose state: all three are.
    static constexpr bool holds_position(int k) { return k >= 0 && k < 3; }
    /// @brief Name of pose state i ("x" "y" "z" "qw" "qx" "qy" "qz").
    static const char* pose_name(int i) {
      static constexpr const char* names[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
      return names[i];
    }
    /// @brief Writes the pose states of x from a full pose eta = [x y z phi theta psi]
    /// [m, rad]: the position and the unit quaternion of the ZYX Euler angles.
    template <class State>
    static void set_pose(State& x, const Vector6<Scalar>& eta) {
      x.template head<3>() = eta.template head<3>();
      x.template segment<4>(3) = quaternion_from_euler<Scalar>(eta(3), eta(4), eta(5));
    }
    /// @brief The full pose eta = [x y z phi theta psi] [m, rad] of x (the ZYX Euler angles of
    /// its quaternion).
    template <class State>
    static Vector6<Scalar> pose(const State& x) {
      Vector6<Scalar> eta = Vector6<Scalar>::Zero();
      eta.template head<3>() = x.template head<3>();
      eta.template tail<3>() = euler_from_quaternion<Scalar>(x.template segment<4>(3));
      return eta;
    }
    /// @brief The rotation R (body -> NED) of x (from q / |q|).
    template <class State>
    static Matrix3<Scalar> rotation(const State& x) {
      return rotation_quaternion<Scalar>(x.template segment<4>(3));
    }
    /// @brief R (body -> NED) of x; nothing else is needed for the rates.
    template <class State>
    [[gnu::always_inline]] static inline void rotation_and_rates(const State& x, Matrix3<Scalar>& R,
                                                                 rates_type& /*T*/) {
      R = rotation_quaternion<Scalar>(x(3), x(4), x(5), x(6));
    }
    /// @brief The pose rates of eta_dot = J(eta) nu into dxdt: the position from the global
    /// velocity p_dot (NED [m/s]: R times the linear body velocity, plus the current), the
    /// quaternion from q_dot = 1/2 q (x) [0, omega] (omega = [p q r] of nu [rad/s]).
    template <class State>
    [[gnu::always_inline]] static inline void kinematics(const State& x,
                                                         const Vector3<Scalar>& p_dot,
                                                         const Vector6<Scalar>& nu,
                                                         const rates_type& /*T*/, State& dxdt) {
      // Element by element from scalars (no Vector4 of the state's odd-offset segment: packet
      // copies of it straddle the stepper's packet stores and cannot be forwarded).
      const Vector4<Scalar> q_dot = quaternion_rate<Scalar>(Vector4<Scalar>(x(3), x(4), x(5), x(6)),
                                                            Vector3<Scalar>(nu(3), nu(4), nu(5)));
      for (int i = 0; i < 3; ++i) dxdt(i) = p_dot(i);
      for (int i = 0; i < 4; ++i) dxdt(3 + i) = q_dot(i);
    }
    /// @brief Renormalises the quaternion of x when |q|^2 drifted from 1 by more than
    /// `tolerance` [-]; returns true if x was changed.
    template <class State>
    static bool normalize(State& x, double tolerance) {
      using std::sqrt;
      const Scalar n2 = x.template segment<4>(3).squaredNorm();
      if (std::abs(detail::value_of(n2) - 1.0) > tolerance) {
        x.template segment<4>(3) /= sqrt(n2);
        return true;
      }
      return false;
    }
    /// @brief No-op: a quaternion attitude has no singularity.
    template <class State>
    static void check(const State& /*x*/, double /*t*/) {}
  };
};

namespace detail {
/// The static interface of one attitude policy P (see AttitudeRepresentation), for the state
/// type State of its model.
template <class P, class Scalar, class State>
concept attitude_policy_of = requires(State& x, const State& cx, const Vector6<Scalar>& v6,
                                      const Vector3<Scalar>& v3, Matrix3<Scalar>& R,
                                      typename P::rates_type& T, double d, int i) {
  { P::pose_size } -> std::convertible_to<int>;
  { P::can_be_singular } -> std::convertible_to<bool>;
  { P::holds_position(i) } -> std::convertible_to<bool>;
  { P::pose_name(i) } -> std::convertible_to<const char*>;
  P::set_pose(x, v6);
  { P::pose(cx) } -> std::same_as<Vector6<Scalar>>;
  { P::rotation(cx) } -> std::same_as<Matrix3<Scalar>>;
  P::rotation_and_rates(cx, R, T);
  P::kinematics(cx, v3, v6, std::as_const(T), x);
  { P::normalize(x, d) } -> std::convertible_to<bool>;
  P::check(cx, d);
};
}  // namespace detail

/// @brief What SwimmingModel<Scalar, DofSet, Attitude> needs of its Attitude: a nested
/// `template <class Scalar, class DofSet> struct policy` (EulerAttitude::policy and
/// QuaternionAttitude::policy are the two shipped) with, for the model's state vectors x
/// (the pose_size pose states first, then the active velocities):
/// - `static constexpr int pose_size`: number of pose states;
/// - `static constexpr bool can_be_singular`: whether check() can report a singularity;
/// - `using rates_type`: the angular block of J(eta) that rotation_and_rates() computes with R
///   (Euler: the Euler-rate matrix T; an empty struct when there is none);
/// - `holds_position(k)`: whether NED position k (0..2) is a pose state (a current along one
///   it does not hold is refused); `pose_name(i)`: the name of pose state i;
/// - `set_pose(x, eta)` / `pose(x)`: the pose states from / to eta = [x y z phi theta psi]
///   [m, rad] (ZYX Euler angles);
/// - `rotation(x)`: R (body -> NED); `rotation_and_rates(x, R, T)`: R and T together;
/// - `kinematics(x, p_dot, nu, T, dxdt)`: the pose rates of eta_dot = J(eta) nu, given the NED
///   velocity p_dot [m/s] and the body velocity nu [m/s, rad/s]: it must write every pose row
///   of dxdt and nothing else, and must not read dxdt (the structured kernel hands it a scratch
///   vector whose other rows are unset);
/// - `normalize(x, tolerance)`: restore the representation's invariant, true if x changed;
/// - `check(x, t)`: throw simulation_error if the attitude of x at time t [s] is unusable.
///
/// A user-defined attitude with this interface gives a working model (pose(), rotation(),
/// make_state(), the derivative, check/normalize); the typed state access of
/// core/state_access.hpp knows the Euler and quaternion layouts only.
template <class Attitude, class Scalar, class DofSet>
concept AttitudeRepresentation = requires {
  typename Attitude::template policy<Scalar, DofSet>;
}
&&detail::attitude_policy_of<
    typename Attitude::template policy<Scalar, DofSet>, Scalar,
    Eigen::Matrix<Scalar, Attitude::template policy<Scalar, DofSet>::pose_size + DofSet::size, 1>>;

}  // namespace lumbricus
