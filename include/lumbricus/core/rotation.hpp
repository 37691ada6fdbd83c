#pragma once
/// @file
/// @brief Attitude kinematics: ZYX Euler angles and unit quaternions (body -> global).
///
/// Conventions (SNAME/Fossen): the global frame E-xi eta zeta is north-east-down (zeta down),
/// the body frame G-xyz has x forward, y starboard, z down. R maps body-frame vectors to the
/// global frame: v_global = R * v_body.

#include <lumbricus/core/types.hpp>

namespace lumbricus {

namespace detail {
/// @brief The sine and cosine of an angle a [rad] into s and c, each left in a register.
///
/// For double and float on x86 with GCC or clang, an empty `asm` that the optimiser cannot see
/// through holds each result (it emits no instruction). Without it, GCC combines sin(a) and
/// cos(a) into one `sincos` call, which stores the two results to memory one by one, and its
/// SLP vectoriser may then load them back as one 16-byte packet (e.g. for u cos(psi) and
/// u sin(psi)). A load spanning two earlier stores cannot be forwarded from them: the load
/// waits for the stores to retire, a stall on the dependency chain of every stage (measured:
/// a SurgeYaw rk4 step 1.32x the hand-written one with the packet load, 0.99x without;
/// docs/performance.md, "What the library does to be fast"). The values are unchanged bit for
/// bit. Other scalars (autodiff) and compilers take sin and cos plainly.
template <class Scalar>
[[gnu::always_inline]] inline void sin_cos(const Scalar& a, Scalar& s, Scalar& c) {
  using std::cos;
  using std::sin;
  s = sin(a);
  c = cos(a);
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__)) && \
    defined(__SSE2__)
  if constexpr (std::is_same_v<Scalar, double> || std::is_same_v<Scalar, float>) {
    asm("" : "+x"(s));
    asm("" : "+x"(c));
  }
#endif
}

/// @brief The ZYX rotation matrix R = Rz(psi) Ry(theta) Rx(phi) (body -> global) from the
/// cosines and sines of roll phi (cf, sf), pitch theta (ct, st) and yaw psi (cp, sp): the one
/// element-by-element form that rotation_zyx() and the Euler attitude's rotation_and_rates()
/// (which builds T from the same sines and cosines) share.
template <class Scalar>
[[gnu::always_inline]] inline Matrix3<Scalar> rotation_zyx_from(const Scalar& cf, const Scalar& sf,
                                                                const Scalar& ct, const Scalar& st,
                                                                const Scalar& cp,
                                                                const Scalar& sp) {
  Matrix3<Scalar> R;  // element by element: Eigen's comma initializer is not always inlined
  R(0, 0) = cp * ct;
  R(0, 1) = -sp * cf + cp * st * sf;
  R(0, 2) = sp * sf + cp * cf * st;
  R(1, 0) = sp * ct;
  R(1, 1) = cp * cf + sf * st * sp;
  R(1, 2) = -cp * sf + st * sp * cf;
  R(2, 0) = -st;
  R(2, 1) = ct * sf;
  R(2, 2) = ct * cf;
  return R;
}
}  // namespace detail

/// @brief Rotation matrix R = Rz(psi) Ry(theta) Rx(phi), body -> global.
/// @param phi roll [rad], @param theta pitch (nose up positive) [rad], @param psi yaw [rad]
template <class Scalar>
Matrix3<Scalar> rotation_zyx(const Scalar& phi, const Scalar& theta, const Scalar& psi) {
  Scalar cf, sf, ct, st, cp, sp;
  detail::sin_cos(phi, sf, cf);
  detail::sin_cos(theta, st, ct);
  detail::sin_cos(psi, sp, cp);
  return detail::rotation_zyx_from(cf, sf, ct, st, cp, sp);
}

/// @brief Euler-rate matrix T(phi, theta): [phi_dot theta_dot psi_dot]^T = T * [p q r]^T.
/// Singular at theta = +-90 deg (cos(theta) = 0); callers check `cos(theta)` first.
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix(const Scalar& phi, const Scalar& theta) {
  using std::cos;
  using std::sin;
  using std::tan;
  const Scalar cf = cos(phi), sf = sin(phi), ct = cos(theta), tt = tan(theta);
  Matrix3<Scalar> T;
  T << Scalar(1), sf * tt, cf * tt,  //
      Scalar(0), cf, -sf,            //
      Scalar(0), sf / ct, cf / ct;
  return T;
}

/// @brief Rotation matrix (body -> global) of the unit quaternion q = [qw qx qy qz].
/// Class invariant expected from callers: |q| = 1 (the matrix is computed from q / |q|).
template <class Scalar>
[[gnu::always_inline]] inline Matrix3<Scalar> rotation_quaternion(const Scalar& qw,
                                                                  const Scalar& qx,
                                                                  const Scalar& qy,
                                                                  const Scalar& qz) {
  using std::sqrt;
  const Scalar n = sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  const Scalar w = qw / n, x = qx / n, y = qy / n, z = qz / n;
  Matrix3<Scalar> R;  // element by element: Eigen's comma initializer is not always inlined
  R(0, 0) = 1 - 2 * (y * y + z * z);
  R(0, 1) = 2 * (x * y - z * w);
  R(0, 2) = 2 * (x * z + y * w);
  R(1, 0) = 2 * (x * y + z * w);
  R(1, 1) = 1 - 2 * (x * x + z * z);
  R(1, 2) = 2 * (y * z - x * w);
  R(2, 0) = 2 * (x * z - y * w);
  R(2, 1) = 2 * (y * z + x * w);
  R(2, 2) = 1 - 2 * (x * x + y * y);
  return R;
}
/// @brief Rotation matrix (body -> global) of the unit quaternion q = [qw qx qy qz] as a vector
/// (the four-scalar form above).
template <class Scalar>
[[gnu::always_inline]] inline Matrix3<Scalar> rotation_quaternion(const Vector4<Scalar>& q) {
  return rotation_quaternion<Scalar>(q(0), q(1), q(2), q(3));
}

/// @brief Quaternion rate q_dot = 1/2 q (x) [0, omega] for body angular velocity omega [rad/s].
template <class Scalar>
[[gnu::always_inline]] inline Vector4<Scalar> quaternion_rate(const Vector4<Scalar>& q,
                                                              const Vector3<Scalar>& omega) {
  const Scalar h(0.5);
  Vector4<Scalar> d;
  d(0) = -h * (q(1) * omega(0) + q(2) * omega(1) + q(3) * omega(2));
  d(1) = h * (q(0) * omega(0) + q(2) * omega(2) - q(3) * omega(1));
  d(2) = h * (q(0) * omega(1) + q(3) * omega(0) - q(1) * omega(2));
  d(3) = h * (q(0) * omega(2) + q(1) * omega(1) - q(2) * omega(0));
  return d;
}

/// @brief Unit quaternion [qw qx qy qz] of the ZYX Euler angles (phi, theta, psi) [rad].
template <class Scalar>
Vector4<Scalar> quaternion_from_euler(const Scalar& phi, const Scalar& theta, const Scalar& psi) {
  using std::cos;
  using std::sin;
  const Scalar h(0.5);
  const Scalar cf = cos(h * phi), sf = sin(h * phi), ct = cos(h * theta), st = sin(h * theta),
               cp = cos(h * psi), sp = sin(h * psi);
  Vector4<Scalar> q;
  q << cf * ct * cp + sf * st * sp, sf * ct * cp - cf * st * sp, cf * st * cp + sf * ct * sp,
      cf * ct * sp - sf * st * cp;
  return q;
}

/// @brief ZYX Euler angles [phi theta psi] [rad] of a unit quaternion [qw qx qy qz].
template <class Scalar>
Vector3<Scalar> euler_from_quaternion(const Vector4<Scalar>& q) {
  using std::asin;
  using std::atan2;
  using std::sqrt;
  const Matrix3<Scalar> R = rotation_quaternion(q);
  Scalar s = -R(2, 0);
  if (s > Scalar(1)) s = Scalar(1);
  if (s < Scalar(-1)) s = Scalar(-1);
  Vector3<Scalar> e;
  e << atan2(R(2, 1), R(2, 2)), asin(s), atan2(R(1, 0), R(0, 0));
  return e;
}

}  // namespace lumbricus
