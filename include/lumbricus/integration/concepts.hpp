#pragma once
/// @file
/// @brief The contracts of simulate()'s other arguments: an odeint system (plain, or bound to a
/// model) and an odeint stepper (C++20 concepts; the model contracts are in
/// core/model_concept.hpp).

#include <type_traits>

#include <boost/numeric/odeint/util/unwrap_reference.hpp>

#include <lumbricus/core/model_concept.hpp>

namespace lumbricus {

/// @brief An odeint system for states X at times T: a callable `sys(x, dxdt, t)` that writes
/// dx/dt into dxdt (odeint's system signature).
template <class S, class X, class T>
concept OdeSystem = requires(S& sys, const X& x, X& dxdt, const T& t) {
  sys(x, dxdt, t);
};

/// @brief An odeint system bound to a model (System, make_system()): `state_type`,
/// `scalar_type`, a `model()` that is a CheckedModel, and odeint's system signature.
/// simulate() checks and renormalises its states through the model.
template <class S>
concept ModelSystem = requires(const S& s) {
  typename S::state_type;
  typename S::scalar_type;
  s.model();
}
&&CheckedModel<std::remove_cvref_t<decltype(std::declval<const S&>().model())>>&&
    OdeSystem<S, typename S::state_type, typename S::scalar_type>;

/// @brief An odeint stepper of any category (plain, controlled, dense output), or a
/// std::reference_wrapper / boost::ref of one: it names its `stepper_category`.
template <class S>
concept OdeintStepper = requires {
  typename boost::numeric::odeint::unwrap_reference<std::remove_cvref_t<S>>::type::stepper_category;
};

}  // namespace lumbricus
