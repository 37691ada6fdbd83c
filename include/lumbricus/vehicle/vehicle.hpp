#pragma once
/// @file
/// @brief The vehicle: one immutable value holding every physical parameter of the robot.

#include <lumbricus/vehicle/added_mass.hpp>
#include <lumbricus/vehicle/current.hpp>
#include <lumbricus/vehicle/damping.hpp>
#include <lumbricus/vehicle/restoring.hpp>
#include <lumbricus/vehicle/rigid_body.hpp>
#include <lumbricus/vehicle/thrusters.hpp>

namespace lumbricus {

/// @brief Every physical parameter of a swimming vehicle, the single source of truth that the
/// models read: M_RB, M_A, D, g and the thruster map (N thrusters, 4 for the paper's robot).
///
/// Class invariant (checked at construction): all parts valid, the total mass matrix
/// M = M_RB + M_A symmetric positive definite, and one centre of gravity: the restoring
/// forces act at the rigid body's r_g (a Restoring given with r_g = 0 takes the rigid body's;
/// a different non-zero one is refused, naming "restoring.r_g").
template <class Scalar, int NumThrusters = 4>
class Vehicle {
 public:
  /// Thrust forces [N] of the vehicle's thrusters.
  using force_type = typename ThrusterArray<Scalar, NumThrusters>::force_type;
  /// @brief Number of thrusters.
  static constexpr int num_thrusters = NumThrusters;

  /// @param rigid_body mass properties; @param added_mass M_A; @param damping viscous terms;
  /// @param restoring weight and buoyancy; @param thrusters the thruster map
  Vehicle(RigidBody<Scalar> rigid_body, AddedMass<Scalar> added_mass, Damping<Scalar> damping,
          Restoring<Scalar> restoring, ThrusterArray<Scalar, NumThrusters> thrusters)
      : rb_(std::move(rigid_body)),
        ma_(std::move(added_mass)),
        d_(std::move(damping)),
        g_(std::move(restoring)),
        t_(std::move(thrusters)) {
    d_.validate();
    g_.validate();
    if (g_.r_g != rb_.r_g()) {
      if (!g_.r_g.isZero(0))
        throw invalid_parameter(
            "restoring.r_g",
            "must equal the rigid body's centre of gravity r_g = [" +
                detail::to_string_value(rb_.r_g()(0)) + ", " +
                detail::to_string_value(rb_.r_g()(1)) + ", " +
                detail::to_string_value(rb_.r_g()(2)) +
                "] m (one centre of gravity; leave it zero to take the rigid body's)");
      g_.r_g = rb_.r_g();
    }
    M_ = rb_.mass_matrix() + ma_.matrix();
    detail::require_spd<Scalar, 6>(M_, "mass matrix M_RB + M_A");
  }

  /// @brief Rigid-body mass properties.
  [[nodiscard]] const RigidBody<Scalar>& rigid_body() const { return rb_; }
  /// @brief Added mass M_A.
  [[nodiscard]] const AddedMass<Scalar>& added_mass() const { return ma_; }
  /// @brief Damping coefficients.
  [[nodiscard]] const Damping<Scalar>& damping() const { return d_; }
  /// @brief Weight and buoyancy.
  [[nodiscard]] const Restoring<Scalar>& restoring() const { return g_; }
  /// @brief Thruster map tau = B f.
  [[nodiscard]] const ThrusterArray<Scalar, NumThrusters>& thrusters() const { return t_; }
  /// @brief Total mass matrix M = M_RB + M_A (constant, body frame).
  [[nodiscard]] const Matrix6<Scalar>& mass_matrix() const { return M_; }

  /// @brief A copy with other damping / thrusters (parameters are immutable values).
  [[nodiscard]] Vehicle with_damping(const Damping<Scalar>& d) const {
    return Vehicle(rb_, ma_, d, g_, t_);
  }
  /// @copydoc with_damping
  [[nodiscard]] Vehicle with_thrusters(const ThrusterArray<Scalar, NumThrusters>& t) const {
    return Vehicle(rb_, ma_, d_, g_, t);
  }
  /// @brief A copy with other added mass.
  [[nodiscard]] Vehicle with_added_mass(const AddedMass<Scalar>& a) const {
    return Vehicle(rb_, a, d_, g_, t_);
  }
  /// @brief A copy with other restoring forces.
  [[nodiscard]] Vehicle with_restoring(const Restoring<Scalar>& g) const {
    return Vehicle(rb_, ma_, d_, g, t_);
  }
  /// @brief A copy with other rigid-body mass properties. The restoring forces act at the new
  /// rigid body's centre of gravity r_g (one centre of gravity); their weight and buoyancy are
  /// kept (set them with with_restoring when the mass changes them).
  [[nodiscard]] Vehicle with_rigid_body(const RigidBody<Scalar>& rb) const {
    Restoring<Scalar> g = g_;
    g.r_g.setZero();  // taken from rb by the constructor
    return Vehicle(rb, ma_, d_, g, t_);
  }

  /// @brief Kinetic energy of the body and the fluid it entrains, T = 1/2 nu^T M nu [J], with
  /// M = M_RB + M_A (mass_matrix()) and nu = [u v w p q r] the body-frame velocity [m/s, rad/s]
  /// relative to the water (in still water, the model's velocity). Never negative (M is
  /// positive definite); without damping and forces it is conserved.
  [[nodiscard]] Scalar kinetic_energy(const Vector6<Scalar>& nu) const {
    return Scalar(0.5) * nu.dot(M_ * nu);
  }

  /// @brief The same vehicle in another scalar type (float, an autodiff scalar).
  template <class Other>
  [[nodiscard]] Vehicle<Other, NumThrusters> cast() const {
    return Vehicle<Other, NumThrusters>(rb_.template cast<Other>(), ma_.template cast<Other>(),
                                        d_.template cast<Other>(), g_.template cast<Other>(),
                                        t_.template cast<Other>());
  }

 private:
  RigidBody<Scalar> rb_;
  AddedMass<Scalar> ma_;
  Damping<Scalar> d_;
  Restoring<Scalar> g_;
  ThrusterArray<Scalar, NumThrusters> t_;
  Matrix6<Scalar> M_;
};

}  // namespace lumbricus
