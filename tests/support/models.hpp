#pragma once
// Test support (namespace lumbricus::test, like every tests/support header): helpers shared
// by the swimming-model tests (test_models*.cpp).
#include <lumbricus/lumbricus.hpp>

namespace lumbricus::test {

/// The paper's robot.
inline const Vehicle<double, 4> kVehicle = presets::fang2021<double>();
/// Its rigid-body mass [kg].
inline constexpr double kM = 5.542;

/// The state after T seconds of rk4 with step dt from x0 under `input`.
template <class Model, class In>
typename Model::state_type run_rk4(const Model& m, In input, typename Model::state_type x0,
                                   double T, double dt) {
  auto sys = make_system(m, input);
  return simulate(steppers::rk4<Model>{}, sys, x0, 0.0, T, dt, NullObserver{}).state;
}

/// Kinetic energy 1/2 nu^T (M_RB + M_A) nu of the state [J].
template <class Model>
double kinetic_energy(const Model& m, const typename Model::state_type& x) {
  const Vector6<double> nu = Model::velocity(x);
  return 0.5 * nu.dot(m.vehicle().mass_matrix() * nu);
}

}  // namespace lumbricus::test
