#pragma once
/// @file
/// @brief The paper's robot with actuators: propellers and motors, thrust-level lags, and the
/// actuated swimming models built on presets::fang2021.
///
/// The paper (Fang, He & Xu) commands thrust forces directly (up to F_L = 10 N in the circle of
/// Fig. 12) and gives no propeller, motor or thrust-curve data. Every number below is therefore
/// an assumption, chosen and sourced as follows:
///
/// | quantity | value | source / reason |
/// |---|---|---|
/// | propeller diameter D | 0.07 m | assumption: two propellers on the 145 mm span of the expanded arms (§2.3) leave at most ~72 mm each |
/// | K_T(J) ahead | 0.46 - 0.27 J - 0.14 J^2 | quadratic fit to the Wageningen B4-70, P/D = 1.0 open-water chart (K_T ~ 0.46, 0.29, 0.05 at J = 0, 0.5, 1; Kuiper, The Wageningen Propeller Series, 1992): approximate |
/// | K_Q(J) ahead | 0.068 - 0.030 J - 0.020 J^2 | the same chart (10 K_Q ~ 0.68, 0.48, 0.18 at J = 0, 0.5, 1): approximate |
/// | K_T, K_Q astern | 0.28 + 0.10 J, 0.045 + 0.010 J | assumption: astern thrust about 60 % of ahead at J = 0, typical of a fixed-pitch propeller designed for ahead |
/// | J clamp J_max | 1.0 | the chart's range (K_T(1) > 0); beyond it the curves are held (clamped form) |
/// | water density rho | 1000 kg/m^3 | fresh water (the paper's tank) |
/// | n_max | 35 rev/s | assumption: max thrust ahead rho D^4 K_T(0) n_max^2 = 13.5 N >= the paper's largest command 10 N; astern 8.2 N >= its -5 N |
/// | motor time constant T_n | 0.1 s | assumption: the order of the spin-up time of small brushless underwater thrusters |
/// | motor dead band | 0.5 rev/s | assumption: an ESC's dead band around zero |
/// | handedness | left, front: right-handed; right, back: left-handed | assumption: counter-rotating pairs, so equal commands cancel the reaction torques |
/// | thrust-level lag T | 0.1 s (as the motor), |F| <= 13.5 N, no rate limit | the same assumptions, for users who know forces |
///
/// With the paper's zero metacentric height (r_g = r_b, W = B) nothing but the small linear roll
/// damping K_p resists a roll moment: in the six-DOF models the propellers' reaction torques
/// (unequal left/right commands, e.g. the circle's 10 N / -5 N) make the robot roll freely.
/// That follows from the preset's assumptions, not from the propeller model.
///
/// The retractable arms: a model built with `with_expansion(fang2021_propellers(), t0, T_e)`
/// has the left/right propellers deliver s(t) F while the four-bar unfolds
/// (`FourPropeller::at(s)`).

#include <lumbricus/control/allocation.hpp>
#include <lumbricus/models/actuated_model.hpp>
#include <lumbricus/presets/fang2021/vehicle.hpp>

namespace lumbricus::presets {

/// @brief The actuator assumptions of the table above [SI units, rev/s for rotor speeds].
struct Fang2021ActuatorData {
  static constexpr double diameter = 0.07;         ///< D [m]
  static constexpr double density = 1000.0;        ///< rho [kg/m^3]
  static constexpr double max_rate = 35.0;         ///< n_max [rev/s]
  static constexpr double time_constant = 0.1;     ///< T_n and the thrust lag's T [s]
  static constexpr double dead_band = 0.5;         ///< [rev/s]
  static constexpr double J_max = 1.0;             ///< [-]
  static constexpr double largest_command = 10.0;  ///< the paper's largest thrust command [N]
};

/// @brief One propeller of the robot (table above); `handedness` +1 or -1.
template <class Scalar = double>
OpenWaterPropeller<Scalar> fang2021_propeller(int handedness = 1) {
  using D = Fang2021ActuatorData;
  OpenWaterPropeller<Scalar> p;
  p.diameter = Scalar(D::diameter);
  p.density = Scalar(D::density);
  p.K_T = {Scalar(0.46), Scalar(-0.27), Scalar(-0.14)};
  p.K_Q = {Scalar(0.068), Scalar(-0.030), Scalar(-0.020)};
  p.K_T_reverse = {Scalar(0.28), Scalar(0.10), Scalar(0)};
  p.K_Q_reverse = {Scalar(0.045), Scalar(0.010), Scalar(0)};
  p.J_max = Scalar(D::J_max);
  p.handedness = handedness;
  p.validate();
  return p;
}

/// @brief The motor of each propeller (table above); `time_constant` T_n [s].
template <class Scalar = double>
Motor<Scalar> fang2021_motor(double time_constant = Fang2021ActuatorData::time_constant) {
  using D = Fang2021ActuatorData;
  Motor<Scalar> m;
  m.lag.time_constant = Scalar(time_constant);
  m.lag.limit = Scalar(D::max_rate);
  m.dead_band = Scalar(D::dead_band);
  m.validate("motor");
  return m;
}

/// @brief The largest thrust ahead of the robot's propellers at zero inflow [N] (13.5 N).
template <class Scalar = double>
Scalar fang2021_max_thrust() {
  return fang2021_propeller<Scalar>().thrust(Scalar(Fang2021ActuatorData::max_rate), Scalar(0));
}

/// @brief The largest thrust astern at zero inflow [N] (8.2 N, a positive number).
template <class Scalar = double>
Scalar fang2021_max_reverse_thrust() {
  return -fang2021_propeller<Scalar>().thrust(Scalar(-Fang2021ActuatorData::max_rate), Scalar(0));
}

/// @brief A thrust allocator for the robot at deployment s: limits [-8.2, 13.5] N per
/// propeller (astern / ahead at zero inflow), unit weights.
template <class Scalar = double>
control::ThrustAllocator<Scalar, 4> fang2021_allocator(const Scalar& s = Scalar(1)) {
  return control::ThrustAllocator<Scalar, 4>(
      fang2021_propellers<Scalar>().at(s),
      Eigen::Matrix<Scalar, 4, 1>::Constant(-fang2021_max_reverse_thrust<Scalar>()),
      Eigen::Matrix<Scalar, 4, 1>::Constant(fang2021_max_thrust<Scalar>()));
}

/// @brief The four propeller thrusters (F_L, F_R, F_F, F_B order), counter-rotating pairs.
/// @param time_constant the motors' T_n [s]
template <class Scalar = double>
PropellerThrusters<Scalar, 4> fang2021_propeller_thrusters(
    double time_constant = Fang2021ActuatorData::time_constant) {
  PropellerThrusters<Scalar, 4> t;
  const int hand[4] = {1, -1, 1, -1};
  for (std::size_t i = 0; i < 4; ++i) {
    t.propeller[i] = fang2021_propeller<Scalar>(hand[i]);
    t.motor[i] = fang2021_motor<Scalar>(time_constant);
  }
  t.validate();
  return t;
}

/// @brief Thrust-level actuators for the four propellers: lag T [s], |F| <= max_thrust [N].
template <class Scalar = double>
LaggedThrusters<Scalar, 4> fang2021_lagged_thrusters(
    double time_constant = Fang2021ActuatorData::time_constant,
    double max_thrust = fang2021_max_thrust<double>()) {
  FirstOrderLag<Scalar> l;
  l.time_constant = Scalar(time_constant);
  l.limit = Scalar(max_thrust);
  auto t = LaggedThrusters<Scalar, 4>::uniform(l);
  t.validate();
  return t;
}

/// @brief The actuated robot: swimming model `Model` (e.g. SurgeYaw<>) on presets::fang2021
/// with the given thruster actuators. @param thrusters the actuator set (ideal, lagged,
/// propeller) @param current an ocean current (default none)
template <class Model, class Thrusters>
ActuatedModel<Model, Thrusters> fang2021_actuated(
    const Thrusters& thrusters, const Current<typename Model::scalar_type>& current = {}) {
  return ActuatedModel<Model, Thrusters>(Model(fang2021<typename Model::scalar_type>(), current),
                                         thrusters);
}

}  // namespace lumbricus::presets
