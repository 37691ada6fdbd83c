#pragma once
/// @file
/// @brief The model contracts (C++20 concepts): what the integrators, trim() and Transition
/// require of a model, so a wrong argument fails naming the rule it breaks.
///
/// Three levels, each refining the one before:
/// - CheckedModel: what simulate() needs of `system.model()` (types, check, normalize);
/// - ForcedModel: what RealtimeLoop needs (adds forces, a rest state and a derivative);
/// - VehicleModel: what analysis (trim) and multimode (Transition) need of a swimming model
///   (adds the vehicle, the DOF set, pose and velocity access).
///
/// They are contracts only (type names and expressions, no code), so they live on the ground
/// floor: integration/ (floor 2) cannot include models/ (floor 3), and analysis/ sits beside
/// models/ on floor 3; core/ is below all three users. SwimmingModel satisfies VehicleModel and
/// ActuatedModel ForcedModel (static_asserts in their headers).

#include <concepts>
#include <type_traits>

#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief A model whose states an integration loop can check and renormalise:
/// - `M::state_type` (odeint's state, also the derivative type) and `M::scalar_type` (value and
///   time type);
/// - `M::check(x, t)`: throws simulation_error if x is unusable at time t [s] (non-finite,
///   singular attitude);
/// - `M::normalize(x, tolerance)`: renormalises the attitude in place when it drifted by more
///   than tolerance, returns whether x changed (false for an Euler attitude).
///
/// Every SwimmingModel and ActuatedModel satisfies it; simulate() requires it of
/// `system.model()`.
template <class M>
concept CheckedModel = requires {
  typename M::state_type;
  typename M::scalar_type;
}
&&requires(typename M::state_type& x, const typename M::state_type& cx, double t,
           double tolerance) {
  M::check(cx, t);
  { M::normalize(x, tolerance) } -> std::convertible_to<bool>;
};

namespace detail {
template <class M>
concept derivative_with_time = requires(const M& m, const typename M::state_type& x,
                                        const typename M::force_type& f,
                                        typename M::state_type& dxdt,
                                        const typename M::scalar_type& t) {
  m.derivative(x, f, dxdt, t);
};
template <class M>
concept derivative_without_time = requires(const M& m, const typename M::state_type& x,
                                           const typename M::force_type& f,
                                           typename M::state_type& dxdt) {
  m.derivative(x, f, dxdt);
};
}  // namespace detail

/// @brief A CheckedModel driven by forces: what RealtimeLoop (and make_system) need.
/// Adds `M::force_type` (the thrust forces [N]), `M::make_state()` (the state at rest at the
/// origin) and a derivative `m.derivative(x, f, dxdt, t)` or `m.derivative(x, f, dxdt)`.
template <class M>
concept ForcedModel = CheckedModel<M> && requires {
  typename M::force_type;
} && requires {
  { M::make_state() } -> std::convertible_to<typename M::state_type>;
} &&(detail::derivative_with_time<M> || detail::derivative_without_time<M>);

/// @brief A ForcedModel of a vehicle with a compile-time DOF set: what trim() and Transition
/// need (every SwimmingModel: Surge, Heave, SurgeYaw, Planar, Vertical, SixDof).
/// Adds `M::vehicle_type` and `m.vehicle()`, `m.current()`, the DOF set `M::dofs` (with
/// `index` and `has(Dof)`), the sizes `velocity_size`, `pose_size`, `state_size`, the moving
/// angles `has_phi`, `has_theta`, `has_psi`, and the pose and velocity access
/// `make_state(eta, nu_r)`, `pose(x)` (eta = [x y z phi theta psi], NED [m], [rad]),
/// `rotation(x)` (body -> NED), `relative_velocity(x)` (nu_r, body frame [m/s, rad/s]) and
/// `m.velocity(x, t)` (nu over ground at t [s]).
template <class M>
concept VehicleModel = ForcedModel<M> && requires {
  typename M::vehicle_type;
  typename M::dofs;
  M::dofs::index;
  { M::dofs::has(Dof::u) } -> std::convertible_to<bool>;
  { M::velocity_size } -> std::convertible_to<int>;
  { M::pose_size } -> std::convertible_to<int>;
  { M::state_size } -> std::convertible_to<int>;
  { M::has_phi } -> std::convertible_to<bool>;
  { M::has_theta } -> std::convertible_to<bool>;
  { M::has_psi } -> std::convertible_to<bool>;
} && requires(const M& m, const typename M::state_type& x,
              const Vector6<typename M::scalar_type>& v, const typename M::scalar_type& t) {
  m.vehicle();
  m.current();
  { M::make_state(v, v) } -> std::convertible_to<typename M::state_type>;
  { M::pose(x) } -> std::convertible_to<Vector6<typename M::scalar_type>>;
  { M::rotation(x) } -> std::convertible_to<Matrix3<typename M::scalar_type>>;
  { M::relative_velocity(x) } -> std::convertible_to<Vector6<typename M::scalar_type>>;
  { m.velocity(x, t) } -> std::convertible_to<Vector6<typename M::scalar_type>>;
};

}  // namespace lumbricus
