#pragma once
/// @file
/// @brief Compile-time DOF sets and attitude policies: the traits every model derives from.

#include <array>
#include <cstddef>

#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief Attitude policy: ZYX Euler angles in the state (singular at theta = +-90 deg,
/// detected and reported by the models).
struct EulerAttitude {};
/// @brief Attitude policy: a unit quaternion [qw qx qy qz] in the state (13 states for six DOF,
/// no singularity; normalised by the integration loop). Six-DOF models only.
struct QuaternionAttitude {};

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
}  // namespace lumbricus
