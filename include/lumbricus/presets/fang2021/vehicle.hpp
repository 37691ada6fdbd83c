#pragma once
/// @file
/// @brief The paper's robot (Fang, He & Xu, "An Earthworm-Inspired Multi-Mode Underwater
/// Locomotion Robot: Design, Modeling, and Experiments"), as a ready-made Vehicle.
///
/// Where every number comes from:
///
/// | quantity | value | source |
/// |---|---|---|
/// | m | 5.542 kg | paper, §2.3 and §4.2 |
/// | Ix, Iy, Iz | 0.007239, 0.684939, 0.685918 kg m^2 | paper, §4.2 |
/// | r_g = r_b, W = B | 0, m g with g = 9.8 m/s^2 | paper, assumptions 1 and 3 |
/// | spheroid a, b | 0.67 m, 0.0525 m | half the length 1340 mm and diameter 105 mm (§2.3), assumption 2 |
/// | fluid mass rho V | m | neutral buoyancy (assumption 1) |
/// | lambda11, lambda22 = lambda33, lambda55 = lambda66 | k1 m, k2 m, k' m (a^2+b^2)/5 | Lamb's prolate-spheroid coefficients (k1 = 0.0140840, k2 = 0.972604, k' = 0.919223) |
/// | lambda44 | 0 | a spheroid of revolution displaces no fluid when it rolls |
/// | X_uu | 0.6 / 0.374^2 N s^2/m^2 | identified: forward run of Fig. 12c, 0.374 m/s steady at 0.6 N (ODE45) |
/// | Z_w\|w\| | 2 / 0.234^2 N s^2/m^2 | identified: sinking run of Fig. 12d, 0.234 m/s steady at 2 N (ODE45) |
/// | Y_v\|v\| | = Z_w\|w\| | axial symmetry of the body |
/// | N_r\|r\| | 15 * 0.0725 / r^2, r = 2 * 1.079 / 1.733 rad/s | identified: circle of Fig. 12a/b, F_L = 10 N, F_R = -5 N, 1.079 m/s on a 1.733 m diameter (ODE45) |
/// | M_q\|q\| | = N_r\|r\| | axial symmetry |
/// | K_p | 0.01 N m s | assumption: the paper has no roll data; small linear roll damping keeps roll passive |
/// | L_L = L_R | 0.0725 m | half of the 145 mm between the expanded horizontal propeller axes (§2.3) |
/// | L_F = L_B | 0.40 m | assumption: the paper does not give the vertical propellers' stations |
/// | L_contracted | 0.0525 m | assumption: contracted propellers lie at the hull radius |
///
/// All other damping coefficients are 0. With these values the paper's ODE45 steady states
/// (forward 0.374 m/s, sinking 0.234 m/s, circle 1.733 m / 1.079 m/s) are reproduced by
/// construction; the circle to 0.06 % (its surge speed is fixed by the forward run's X_uu).
/// The coupled Planar model does not give the 1.733 m circle: sway and the Munk moment change
/// the turn (that is the physics the paper's Eq. 4 leaves out, not a bug).

#include <lumbricus/vehicle/vehicle.hpp>

namespace lumbricus::presets {

/// @brief The paper's published numbers used by the preset and its tests [SI units].
struct Fang2021Data {
  static constexpr double mass = 5.542;            ///< m [kg]
  static constexpr double Ix = 0.007239;           ///< [kg m^2]
  static constexpr double Iy = 0.684939;           ///< [kg m^2]
  static constexpr double Iz = 0.685918;           ///< [kg m^2]
  static constexpr double gravity = 9.8;           ///< g [m/s^2], as in the paper
  static constexpr double length = 1.340;          ///< total length [m]
  static constexpr double diameter = 0.105;        ///< relaxed body diameter [m]
  static constexpr double propeller_span = 0.145;  ///< expanded horizontal propeller axes [m]
  static constexpr double vertical_arm = 0.40;     ///< L_F = L_B (assumption) [m]
  static constexpr double roll_damping = 0.01;     ///< K_p (assumption) [N m s]
  // ODE45 results of Fig. 12 used for identification:
  static constexpr double forward_force = 0.6;      ///< F_L + F_R [N]
  static constexpr double forward_speed = 0.374;    ///< [m/s]
  static constexpr double sinking_force = 2.0;      ///< F_F + F_B [N]
  static constexpr double sinking_speed = 0.234;    ///< [m/s]
  static constexpr double circle_F_L = 10.0;        ///< [N]
  static constexpr double circle_F_R = -5.0;        ///< [N]
  static constexpr double circle_speed = 1.079;     ///< tangential speed [m/s]
  static constexpr double circle_diameter = 1.733;  ///< [m]
  // CFD results of Fig. 12, for comparison only:
  static constexpr double cfd_circle_diameter = 1.756;  ///< [m]
  static constexpr double cfd_circle_speed = 0.855;     ///< [m/s]
  static constexpr double cfd_sinking_speed = 0.251;    ///< [m/s]
};

/// @brief The four propellers of the paper's robot, with contracted/expanded left/right arms.
template <class Scalar = double>
FourPropeller<Scalar> fang2021_propellers() {
  using D = Fang2021Data;
  return FourPropeller<Scalar>{Scalar(D::propeller_span / 2), Scalar(D::propeller_span / 2),
                               Scalar(D::vertical_arm), Scalar(D::vertical_arm),
                               Scalar(D::diameter / 2)};
}

/// @brief The identified damping of the paper's robot (see the file's table).
template <class Scalar = double>
Damping<Scalar> fang2021_damping() {
  using D = Fang2021Data;
  Damping<Scalar> d;
  d.X_uu = Scalar(D::forward_force / (D::forward_speed * D::forward_speed));
  d.Z_w_absw = Scalar(D::sinking_force / (D::sinking_speed * D::sinking_speed));
  d.Y_v_absv = d.Z_w_absw;
  const double r = 2.0 * D::circle_speed / D::circle_diameter;  // steady yaw rate [rad/s]
  const double N_T =
      D::circle_F_L * (D::propeller_span / 2) - D::circle_F_R * (D::propeller_span / 2);
  d.N_r_absr = Scalar(N_T / (r * r));
  d.M_q_absq = d.N_r_absr;
  d.K_p = Scalar(D::roll_damping);
  d.validate();
  return d;
}

/// @brief The paper's robot as a Vehicle: rigid body, Lamb added mass, identified damping,
/// neutral buoyancy, four propellers expanded. Every value is documented in this file's table.
template <class Scalar = double>
Vehicle<Scalar, 4> fang2021() {
  using D = Fang2021Data;
  const Scalar m(D::mass);
  auto rb = RigidBody<Scalar>::principal(m, Scalar(D::Ix), Scalar(D::Iy), Scalar(D::Iz));
  auto ma = AddedMass<Scalar>::prolate_spheroid(Scalar(D::length / 2), Scalar(D::diameter / 2), m);
  Restoring<Scalar> g;
  g.weight = m * Scalar(D::gravity);
  g.buoyancy = g.weight;
  return Vehicle<Scalar, 4>(rb, ma, fang2021_damping<Scalar>(), g,
                            fang2021_propellers<Scalar>().at(Scalar(1)));
}

}  // namespace lumbricus::presets
