#pragma once
/// @file
/// @brief Typed state access: a state component by name (`get<Dof::u>(model, x)`,
/// `get<SurgeYaw<>, Pose::psi>(x)`) and the named parts of a pose (position, Euler angles,
/// quaternion, body velocity), for every model's state layout, so callers never index a state
/// vector by hand.
///
/// Works from a model's compile-time layout traits, so it sits on the ground floor and serves
/// every module: `dofs` (the active body DOFs, `Dofs<...>`), `pose_size`, `pose_index` (the
/// global pose coordinates held, Euler attitude) and `is_quaternion`. A SwimmingModel has
/// them; a model that appends states to one (ActuatedModel) is read through its
/// `swimming_model_type`, whose states come first. The layout:
/// - Euler attitude: [held pose coordinates in x y z phi theta psi order, active nu_r];
/// - quaternion attitude: [x y z qw qx qy qz, u v w p q r].

#include <array>
#include <cstddef>
#include <type_traits>

#include <lumbricus/core/rotation.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief The four quaternion components [qw qx qy qz] of a quaternion-attitude state.
enum class Quat : int { w = 0, x = 1, y = 2, z = 3 };

namespace detail {
/// The model whose layout a state starts with: the model itself, or the swimming model an
/// actuated model appends its states to.
template <class Model>
struct state_layout {
  using type = Model;
};
template <class Model>
requires requires {
  typename Model::swimming_model_type;
}
struct state_layout<Model> {
  using type = typename state_layout<typename Model::swimming_model_type>::type;
};
template <class Model>
using state_layout_t = typename state_layout<Model>::type;
}  // namespace detail

/// @brief Index of body velocity d (nu_r, body frame) in a state of Model, or -1 when the model
/// holds it at zero (an inactive DOF).
template <class Model>
[[nodiscard]] constexpr int state_index(Dof d) {
  using L = detail::state_layout_t<Model>;
  for (int i = 0; i < L::dofs::size; ++i)
    if (L::dofs::index[static_cast<std::size_t>(i)] == static_cast<int>(d)) return L::pose_size + i;
  return -1;
}
/// @brief Index of global pose coordinate p (NED position [m], ZYX Euler angle [rad]) in a
/// state of Model, or -1 when the state does not hold it (a coordinate a reduced model does
/// not move, or an Euler angle of a quaternion state: use euler_angles()).
template <class Model>
[[nodiscard]] constexpr int state_index(Pose p) {
  using L = detail::state_layout_t<Model>;
  if constexpr (L::is_quaternion) {
    return static_cast<int>(p) < 3 ? static_cast<int>(p) : -1;
  } else {
    for (int i = 0; i < L::pose_size; ++i)
      if (L::pose_index[static_cast<std::size_t>(i)] == static_cast<int>(p)) return i;
    return -1;
  }
}
/// @brief Index of quaternion component c in a quaternion-attitude state of Model, -1 for an
/// Euler attitude.
template <class Model>
[[nodiscard]] constexpr int state_index(Quat c) {
  return detail::state_layout_t<Model>::is_quaternion ? 3 + static_cast<int>(c) : -1;
}

/// @brief Whether a state of Model holds component C (a Dof, Pose or Quat).
template <class Model, auto C>
inline constexpr bool holds_v = state_index<Model>(C) >= 0;

/// @brief Component C (Dof::u .. Dof::r: nu_r [m/s, rad/s]; Pose::x .. Pose::psi: pose [m,
/// rad]; Quat::w .. Quat::z) of a state of Model, by reference. A component the state does not
/// hold is refused at compile time.
template <class Model, auto C, class State>
[[nodiscard]] constexpr decltype(auto) get(State& x) {
  static_assert(std::is_same_v<decltype(C), Dof> || std::is_same_v<decltype(C), Pose> ||
                    std::is_same_v<decltype(C), Quat>,
                "get<Model, C>(x): C must be a Dof (u..r), a Pose (x..psi) or a Quat (w..z)");
  static_assert(holds_v<Model, C>,
                "get<Model, C>(x): this model's state does not hold C (an inactive DOF, a pose "
                "coordinate it does not move, or an Euler angle of a quaternion state: use "
                "euler_angles(); see holds_v)");
  return x(state_index<Model>(C));
}
/// @brief get<Model, C>(x) with the model type taken from a model object: `get<Dof::u>(m, x)`.
template <auto C, class Model, class State>
[[nodiscard]] constexpr decltype(auto) get(const Model& /*model*/, State& x) {
  return get<Model, C>(x);
}

namespace detail {
/// The components `names` (Dof, Pose or Quat) of a state of Model; those it does not hold 0.
template <class Model, class State, class Name, std::size_t N>
Eigen::Matrix<typename Model::scalar_type, static_cast<int>(N), 1> gather(
    const State& x, const std::array<Name, N>& names) {
  using Scalar = typename Model::scalar_type;
  Eigen::Matrix<Scalar, static_cast<int>(N), 1> out;
  for (std::size_t k = 0; k < N; ++k) {
    const int i = state_index<Model>(names[k]);
    out(static_cast<Eigen::Index>(k)) = i >= 0 ? Scalar(x(i)) : Scalar(0);
  }
  return out;
}
}  // namespace detail

/// @brief The global position [x y z] [m] (NED) of a state; coordinates the model does not
/// hold are 0.
template <class Model, class State>
[[nodiscard]] Vector3<typename Model::scalar_type> position(const State& x) {
  return detail::gather<Model>(x, std::array{Pose::x, Pose::y, Pose::z});
}
/// @brief The ZYX Euler angles [phi theta psi] [rad] of a state (angles an Euler model does not
/// move are 0; a quaternion state's are computed from its quaternion).
template <class Model, class State>
[[nodiscard]] Vector3<typename Model::scalar_type> euler_angles(const State& x) {
  using Scalar = typename Model::scalar_type;
  if constexpr (detail::state_layout_t<Model>::is_quaternion)
    return euler_from_quaternion<Scalar>(Vector4<Scalar>(x.template segment<4>(3)));
  else
    return detail::gather<Model>(x, std::array{Pose::phi, Pose::theta, Pose::psi});
}
/// @brief The body velocity relative to the water nu_r = [u v w p q r]_r [m/s, rad/s] held in
/// a state (inactive DOFs 0).
template <class Model, class State>
[[nodiscard]] Vector6<typename Model::scalar_type> body_velocity(const State& x) {
  return detail::gather<Model>(x, std::array{Dof::u, Dof::v, Dof::w, Dof::p, Dof::q, Dof::r});
}

}  // namespace lumbricus
