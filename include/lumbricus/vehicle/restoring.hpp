#pragma once
/// @file
/// @brief Gravity and buoyancy: Fossen's restoring vector g(eta).

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief Weight W, buoyancy B and their points of action, body frame (z down).
///
/// The restoring term g(eta) (term()) stands on the left-hand side of Fossen's equation
/// (M nu_dot + ... + g(eta) = tau); the load on the body is load() = -g(eta) (docs/theory.md
/// section 1, "Loads and terms"). With W = B and r_g = r_b (the paper's assumption 1) g = 0.
template <class Scalar>
struct Restoring {
  Scalar weight{0};                               ///< W = m g [N]
  Scalar buoyancy{0};                             ///< B = rho g V [N]
  Vector3<Scalar> r_g = Vector3<Scalar>::Zero();  ///< centre of gravity, body frame [m]
  Vector3<Scalar> r_b = Vector3<Scalar>::Zero();  ///< centre of buoyancy, body frame [m]

  /// @brief Throws invalid_parameter for negative or non-finite values.
  void validate() const {
    detail::require_non_negative(weight, "weight");
    detail::require_non_negative(buoyancy, "buoyancy");
    for (int i = 0; i < 3; ++i) {
      detail::require_finite(r_g(i), "r_g");
      detail::require_finite(r_b(i), "r_b");
    }
  }

  /// @brief The restoring term g(eta) [N, N m], body frame, from the rotation matrix R (body ->
  /// global): with f_g = R^T [0 0 W] and f_b = -R^T [0 0 B], g = -[f_g + f_b ; r_g x f_g +
  /// r_b x f_b]. The load on the body is load(R) = -g.
  [[nodiscard]] Vector6<Scalar> term(const Matrix3<Scalar>& R) const {
    Vector6<Scalar> g;
    g(0) = term_component<0>(R);
    g(1) = term_component<1>(R);
    g(2) = term_component<2>(R);
    g(3) = term_component<3>(R);
    g(4) = term_component<4>(R);
    g(5) = term_component<5>(R);
    return g;
  }
  /// @brief Component K (0..5: X Y Z K M N) of term(R) [N or N m], the same arithmetic, inlined:
  /// a model's derivative kernel takes only the rows it holds, with no call on its stage chain.
  template <int K>
  [[nodiscard, gnu::always_inline]] inline Scalar term_component(const Matrix3<Scalar>& R) const {
    static_assert(K >= 0 && K < 6, "Restoring::term_component: K must be 0..5 (X Y Z K M N)");
    // down = R^T e_z (row 2 of R), f_g = W down, f_b = -B down
    if constexpr (K < 3) {
      return -(weight * R(2, K) + -buoyancy * R(2, K));
    } else {
      constexpr int p = (K - 3 + 1) % 3, q = (K - 3 + 2) % 3;  // (r x f)_k = r_p f_q - r_q f_p
      const Scalar fg_p = weight * R(2, p), fg_q = weight * R(2, q);
      const Scalar fb_p = -buoyancy * R(2, p), fb_q = -buoyancy * R(2, q);
      return -((r_g(p) * fg_q - r_g(q) * fg_p) + (r_b(p) * fb_q - r_b(q) * fb_p));
    }
  }
  /// @brief The restoring load on the body -g(eta) = [f_g + f_b ; r_g x f_g + r_b x f_b]
  /// [N, N m], body frame (gravity at r_g, buoyancy at r_b): it enters M nu_dot = sum of loads
  /// with a plus sign. @param R rotation body -> global
  [[nodiscard]] Vector6<Scalar> load(const Matrix3<Scalar>& R) const { return -term(R); }

  /// @brief The restoring term g(eta) in Fossen's Euler-angle form (Fossen 2011, Eq. 4.6)
  /// [N, N m]; equal to term(R) for R = R(phi, theta, psi) (it does not depend on psi).
  /// @param phi roll [rad]; @param theta pitch [rad]
  [[nodiscard]] Vector6<Scalar> term_euler(const Scalar& phi, const Scalar& theta) const {
    using std::cos;
    using std::sin;
    const Scalar W = weight, B = buoyancy;
    const Scalar sf = sin(phi), cf = cos(phi), st = sin(theta), ct = cos(theta);
    const Scalar xg = r_g(0), yg = r_g(1), zg = r_g(2), xb = r_b(0), yb = r_b(1), zb = r_b(2);
    Vector6<Scalar> g;
    g << (W - B) * st, -(W - B) * ct * sf, -(W - B) * ct * cf,
        -(yg * W - yb * B) * ct * cf + (zg * W - zb * B) * ct * sf,
        (zg * W - zb * B) * st + (xg * W - xb * B) * ct * cf,
        -(xg * W - xb * B) * ct * sf - (yg * W - yb * B) * st;
    return g;
  }

  /// @brief Deprecated name of term(): the restoring term g(eta), NOT the load on the body.
  [[deprecated(
      "Restoring::vector is the restoring term g(eta), not the load: use term(R) (or "
      "load(R) = -term(R))")]] [[nodiscard]] Vector6<Scalar>
  vector(const Matrix3<Scalar>& R) const {
    return term(R);
  }
  /// @brief Deprecated name of term_euler(): the restoring term g(eta) in Euler angles.
  [[deprecated(
      "Restoring::vector_euler is the restoring term g(eta): use "
      "term_euler")]] [[nodiscard]] Vector6<Scalar>
  vector_euler(const Scalar& phi, const Scalar& theta) const {
    return term_euler(phi, theta);
  }

  /// @brief The same values in another scalar type.
  template <class Other>
  [[nodiscard]] Restoring<Other> cast() const {
    return {Other(weight), Other(buoyancy), r_g.template cast<Other>(), r_b.template cast<Other>()};
  }
};

}  // namespace lumbricus
