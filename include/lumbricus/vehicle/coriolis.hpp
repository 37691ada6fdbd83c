#pragma once
/// @file
/// @brief Coriolis-centripetal matrix of any symmetric 6x6 mass matrix (Kirchhoff form).

#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief C(nu) of a symmetric 6x6 mass matrix M (rigid body M_RB or added mass M_A).
///
/// With the blocks M11..M22 of M and nu = [v; omega] (body frame),
/// a1 = M11 v + M12 omega, a2 = M21 v + M22 omega and
/// @f[ C(\nu) = \begin{bmatrix} 0 & -S(a_1) \\ -S(a_1) & -S(a_2) \end{bmatrix}. @f]
/// C is skew-symmetric, so nu^T C(nu) nu = 0. The load on the body is -C(nu) nu; with M = M_A
/// it reproduces the paper's inertial terms X_I, Y_I, N_I (Eq. 3) and Z_I, M_I (Eq. 8),
/// including the destabilising Munk moment N = (lambda11 - lambda22) u v.
template <class Scalar>
Matrix6<Scalar> coriolis_matrix(const Matrix6<Scalar>& M, const Vector6<Scalar>& nu) {
  const Vector6<Scalar> a = M * nu;
  const Matrix3<Scalar> S1 = skew<Scalar>(a.template head<3>());
  const Matrix3<Scalar> S2 = skew<Scalar>(a.template tail<3>());
  Matrix6<Scalar> C;
  C.template topLeftCorner<3, 3>().setZero();
  C.template topRightCorner<3, 3>() = -S1;
  C.template bottomLeftCorner<3, 3>() = -S1;
  C.template bottomRightCorner<3, 3>() = -S2;
  return C;
}

/// @brief The Coriolis term C(nu) nu [N, N m] from the generalised momentum a = M nu, without
/// forming C: [omega x a1 ; v x a1 + omega x a2]. It stands on the left-hand side of Fossen's
/// equation; the load on the body is its negative. The models pass a = M(:, active) nu_active.
template <class Scalar>
Vector6<Scalar> coriolis_term_from_momentum(const Vector6<Scalar>& a, const Vector6<Scalar>& nu) {
  const Vector3<Scalar> v = nu.template head<3>(), w = nu.template tail<3>();
  const Vector3<Scalar> a1 = a.template head<3>(), a2 = a.template tail<3>();
  Vector6<Scalar> c;
  c.template head<3>() = w.cross(a1);
  c.template tail<3>() = v.cross(a1) + w.cross(a2);
  return c;
}

/// @brief The Coriolis term C(nu) nu of the mass matrix M without forming C [N, N m] (the load
/// on the body is -C(nu) nu).
template <class Scalar>
Vector6<Scalar> coriolis_term(const Matrix6<Scalar>& M, const Vector6<Scalar>& nu) {
  return coriolis_term_from_momentum<Scalar>(M * nu, nu);
}

/// @brief Deprecated name of coriolis_term_from_momentum(): the term C(nu) nu, not the load.
template <class Scalar>
[[deprecated(
    "coriolis_force_from_momentum is the Coriolis term C(nu) nu, not the load: use "
    "coriolis_term_from_momentum")]] Vector6<Scalar>
coriolis_force_from_momentum(const Vector6<Scalar>& a, const Vector6<Scalar>& nu) {
  return coriolis_term_from_momentum<Scalar>(a, nu);
}

/// @brief Deprecated name of coriolis_term(): the term C(nu) nu, not the load.
template <class Scalar>
[[deprecated(
    "coriolis_force is the Coriolis term C(nu) nu, not the load: use coriolis_term")]] Vector6<Scalar>
coriolis_force(const Matrix6<Scalar>& M, const Vector6<Scalar>& nu) {
  return coriolis_term<Scalar>(M, nu);
}

}  // namespace lumbricus
