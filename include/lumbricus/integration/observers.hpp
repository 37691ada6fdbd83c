#pragma once
/// @file
/// @brief The in-memory trajectory observer of simulate() (the CSV observer, CsvObserver, is in
/// the CSV module, <lumbricus/io/csv.hpp>).

#include <vector>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief Records every observed (t, x) in memory. It grows as it goes (allocates: not for hot
/// loops); reserve() only what a run will really write: memory is proportional to the number
/// of observations, so long runs stream to a CsvObserver or a bounded observer instead.
template <class Model>
struct Trajectory {
  using state_type = typename Model::state_type;    ///< the model's state
  using scalar_type = typename Model::scalar_type;  ///< time type
  std::vector<scalar_type> times;                   ///< observation times [s]
  std::vector<state_type> states;                   ///< observed states
  /// The model, for velocities over ground in a current (null: the state's nu_r, which is the
  /// velocity over ground only without a current). Must outlive the trajectory.
  const Model* model = nullptr;

  /// @brief An empty trajectory (velocities: the state's nu_r).
  Trajectory() = default;
  /// @brief An empty trajectory reporting the velocity over ground of `m` (held by pointer).
  explicit Trajectory(const Model& m) : model(&m) {}

  /// @brief Observer call.
  void operator()(const state_type& x, const scalar_type& t) {
    times.push_back(t);
    states.push_back(x);
  }
  /// @brief Reserves room for n observations.
  void reserve(std::size_t n) {
    times.reserve(n);
    states.reserve(n);
  }
  /// @brief Number of observations.
  [[nodiscard]] std::size_t size() const { return times.size(); }
  /// @brief Full pose eta [x y z phi theta psi] of observation i.
  [[nodiscard]] Vector6<scalar_type> pose(std::size_t i) const { return Model::pose(states[i]); }
  /// @brief Full body velocity over ground nu [u v w p q r] of observation i (with a model;
  /// without one the state's nu_r).
  [[nodiscard]] Vector6<scalar_type> velocity(std::size_t i) const {
    return model ? model->velocity(states[i], times[i]) : Model::velocity(states[i]);
  }
};

}  // namespace lumbricus
