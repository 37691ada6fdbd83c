#pragma once
/// @file
/// @brief Thruster configurations: any number of fixed thrusters, and the paper's four-propeller
/// layout with left/right propellers that contract and expand.

#include <array>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief One fixed thruster: position and unit thrust direction in the body frame.
template <class Scalar>
struct Thruster {
  Vector3<Scalar> position = Vector3<Scalar>::Zero();    ///< r_i, body frame [m]
  Vector3<Scalar> direction = Vector3<Scalar>::UnitX();  ///< d_i, unit vector, body frame [-]
};

/// @brief N thrusters mapping thrust forces f [N] to the body load tau = B f [N, N m],
/// @f[ \tau = \sum_i \begin{bmatrix} d_i \\ r_i \times d_i \end{bmatrix} f_i . @f]
template <class Scalar, int N>
class ThrusterArray {
  static_assert(N >= 1, "ThrusterArray needs at least one thruster");

 public:
  /// Thrust forces of the N thrusters [N].
  using force_type = Eigen::Matrix<Scalar, N, 1>;
  /// The 6xN configuration matrix B.
  using matrix_type = Eigen::Matrix<Scalar, 6, N>;
  /// @brief Number of thrusters.
  static constexpr int size = N;

  /// @param thrusters positions and directions (directions are normalised; a zero direction or
  /// a non-finite value throws invalid_parameter naming "thruster[i]")
  explicit ThrusterArray(const std::array<Thruster<Scalar>, N>& thrusters) {
    for (int i = 0; i < N; ++i) {
      const auto& t = thrusters[static_cast<std::size_t>(i)];
      // Names are built only on failure: constructing a thruster map never allocates.
      auto name = [i](const char* field) { return "thruster[" + std::to_string(i) + "]." + field; };
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(detail::value_of(t.position(k))))
          detail::require_finite(t.position(k), name("position"));
        if (!std::isfinite(detail::value_of(t.direction(k))))
          detail::require_finite(t.direction(k), name("direction"));
      }
      if (!(detail::value_of(t.direction.norm()) > 0.0))
        throw invalid_parameter(name("direction"), "must be a non-zero vector");
      const Vector3<Scalar> d = t.direction / t.direction.norm();
      B_.col(i).template head<3>() = d;
      B_.col(i).template tail<3>() = t.position.cross(d);
    }
  }
  /// @brief From a configuration matrix directly.
  explicit ThrusterArray(const matrix_type& B) : B_(B) {}

  /// @brief The thrust load on the body tau = B f [N, N m], body frame: a load in the library's
  /// sense (it enters M nu_dot = sum of loads with a plus sign; docs/theory.md section 1).
  /// @param f thrust forces [N]
  [[nodiscard]] Vector6<Scalar> load(const force_type& f) const { return B_ * f; }
  /// @brief The configuration matrix B.
  [[nodiscard]] const matrix_type& matrix() const { return B_; }
  /// @brief The same thrusters in another scalar type.
  template <class Other>
  [[nodiscard]] ThrusterArray<Other, N> cast() const {
    return ThrusterArray<Other, N>(B_.template cast<Other>());
  }

 private:
  matrix_type B_;
};

/// @brief Index of each propeller in the four-propeller force vector (F_L, F_R, F_F, F_B).
enum class Propeller : int { left = 0, right = 1, front = 2, back = 3 };

/// @brief The paper's four propellers: left/right horizontal at y = -L_L / +L_R pushing along
/// +x, front/back vertical at x = +L_F / -L_B pushing along +z (down). Hence
/// X_T = F_L + F_R, N_T = F_L L_L - F_R L_R, Z_T = F_F + F_B, M_T = -F_F L_F + F_B L_B.
/// @note Eq. (3) and Eq. (8) of the paper (X_T, N_T, Z_T, M_T).
/// @param L_L, L_R arms of the left and right propellers from the centre line [m]
/// @param L_F, L_B arms of the front and back propellers from the centre of mass [m]
template <class Scalar>
ThrusterArray<Scalar, 4> four_propeller_layout(const Scalar& L_L, const Scalar& L_R,
                                               const Scalar& L_F, const Scalar& L_B) {
  detail::require_non_negative(L_L, "L_L");
  detail::require_non_negative(L_R, "L_R");
  detail::require_non_negative(L_F, "L_F");
  detail::require_non_negative(L_B, "L_B");
  const Scalar z(0);
  return ThrusterArray<Scalar, 4>(std::array<Thruster<Scalar>, 4>{{
      {Vector3<Scalar>(z, -L_L, z), Vector3<Scalar>::UnitX()},
      {Vector3<Scalar>(z, L_R, z), Vector3<Scalar>::UnitX()},
      {Vector3<Scalar>(L_F, z, z), Vector3<Scalar>::UnitZ()},
      {Vector3<Scalar>(-L_B, z, z), Vector3<Scalar>::UnitZ()},
  }});
}

/// @brief The four-propeller layout with the left/right propellers on a servo-driven parallel
/// four-bar that contracts them (to enter a pipe) and expands them (to swim).
///
/// The deployment s in [0, 1] goes from contracted (0) to expanded (1). The horizontal arms
/// move linearly from their contracted to their expanded values, and the left/right thrust
/// available is scaled by s: no thrust while contracted (the propellers are folded against
/// the hull), full thrust once expanded. The vertical propellers are unaffected.
template <class Scalar>
struct FourPropeller {
  Scalar L_L{0};           ///< expanded arm of the left propeller [m]
  Scalar L_R{0};           ///< expanded arm of the right propeller [m]
  Scalar L_F{0};           ///< arm of the front propeller [m]
  Scalar L_B{0};           ///< arm of the back propeller [m]
  Scalar L_contracted{0};  ///< arm of the left/right propellers when contracted [m]

  /// @brief The thruster map at deployment s in [0, 1] (1 = expanded, the swimming layout).
  /// @throws invalid_parameter if s is outside [0, 1].
  [[nodiscard]] ThrusterArray<Scalar, 4> at(const Scalar& s = Scalar(1)) const {
    detail::require_finite(s, "deployment");
    if (detail::value_of(s) < 0.0 || detail::value_of(s) > 1.0)
      throw invalid_parameter("deployment", "must be in [0, 1] (0 contracted, 1 expanded)");
    const Scalar l = L_contracted + s * (L_L - L_contracted);
    const Scalar r = L_contracted + s * (L_R - L_contracted);
    ThrusterArray<Scalar, 4> full = four_propeller_layout(l, r, L_F, L_B);
    auto B = full.matrix();
    B.col(0) *= s;
    B.col(1) *= s;
    return ThrusterArray<Scalar, 4>(B);
  }
};

}  // namespace lumbricus
