#pragma once
/// @file
/// @brief The Boost.Odeint bridge: the whole Eigen adapter, and stepper aliases for a model.
///
/// odeint must see `external/eigen/eigen.hpp` (algebra, resizing and norm) for fixed-size
/// Eigen states; with `eigen_algebra.hpp` alone it silently falls back to a slower algebra.
/// State and derivative are the same fixed-size `Eigen::Matrix<Scalar, N, 1>`; value type =
/// time type = Scalar.

#include <limits>
#include <type_traits>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include <lumbricus/core/error.hpp>
#include <lumbricus/integration/fused_rk.hpp>

namespace lumbricus {

/// @brief Stepper aliases for a model type `Model` (any SwimmingModel, or anything with
/// `state_type` and `scalar_type`). Controlled and dense-output steppers come from
/// `make_controlled` / `make_dense` (below), or the plain odeint factories.
namespace steppers {
namespace odeint = boost::numeric::odeint;

/// @brief Classical fourth-order Runge-Kutta (fixed step): the fused stepper of
/// fused_rk.hpp, bit for bit odeint's runge_kutta4 (which still plugs in as
/// `odeint_rk4<Model>`).
template <class Model>
using rk4 = fused_rk4<typename Model::state_type, typename Model::scalar_type>;
/// @brief odeint's own runge_kutta4 for a model (the reference of the fused rk4).
template <class Model>
using odeint_rk4 = odeint::runge_kutta4<typename Model::state_type, typename Model::scalar_type,
                                        typename Model::state_type, typename Model::scalar_type>;
/// @brief Explicit Euler (fixed step, first order): the fused stepper, bit for bit odeint's
/// euler.
template <class Model>
using euler = fused_euler<typename Model::state_type, typename Model::scalar_type>;
/// @brief Dormand-Prince 5(4) error stepper (MATLAB's ode45 pair, FSAL).
template <class Model>
using dopri5 = odeint::runge_kutta_dopri5<typename Model::state_type, typename Model::scalar_type,
                                          typename Model::state_type, typename Model::scalar_type>;
/// @brief Cash-Karp 5(4) error stepper.
template <class Model>
using cash_karp54 =
    odeint::runge_kutta_cash_karp54<typename Model::state_type, typename Model::scalar_type,
                                    typename Model::state_type, typename Model::scalar_type>;
/// @brief Runge-Kutta-Fehlberg 7(8) error stepper.
template <class Model>
using fehlberg78 =
    odeint::runge_kutta_fehlberg78<typename Model::state_type, typename Model::scalar_type,
                                   typename Model::state_type, typename Model::scalar_type>;
/// @brief Bulirsch-Stoer (controlled, extrapolation).
template <class Model>
using bulirsch_stoer =
    odeint::bulirsch_stoer<typename Model::state_type, typename Model::scalar_type,
                           typename Model::state_type, typename Model::scalar_type>;
/// @brief Bulirsch-Stoer with dense output.
template <class Model>
using bulirsch_stoer_dense =
    odeint::bulirsch_stoer_dense_out<typename Model::state_type, typename Model::scalar_type,
                                     typename Model::state_type, typename Model::scalar_type>;
/// @brief Controlled (adaptive) dopri5.
template <class Model>
using controlled_dopri5 = odeint::controlled_runge_kutta<dopri5<Model>>;
/// @brief Dense-output dopri5 (adaptive, interpolates at the observation times).
template <class Model>
using dense_dopri5 = odeint::dense_output_runge_kutta<controlled_dopri5<Model>>;

/// @brief Checks the tolerances of an adaptive stepper: both finite and positive, the
/// relative one at least 10 epsilon of the scalar type (below it no step can meet it and the
/// step size control never ends).
/// @throws invalid_parameter naming "abs_tol" or "rel_tol"
template <class Scalar>
void check_tolerances(const Scalar& abs_tol, const Scalar& rel_tol) {
  detail::require_positive(abs_tol, "abs_tol");
  detail::require_positive(rel_tol, "rel_tol");
  double eps = std::numeric_limits<double>::epsilon();
  if constexpr (std::is_floating_point_v<Scalar>) eps = std::numeric_limits<Scalar>::epsilon();
  const double floor = 10.0 * eps;
  if (!(detail::value_of(rel_tol) >= floor))
    throw invalid_parameter(
        "rel_tol",
        "must be at least 10 epsilon of the scalar type = " + detail::to_string_value(floor) +
            ", which a step can reach (got " + detail::to_string_value(rel_tol) + ")");
}

/// @brief An adaptive (controlled) stepper from an error stepper, with absolute and relative
/// tolerances (odeint's make_controlled).
/// @throws invalid_parameter naming "abs_tol" or "rel_tol" (see check_tolerances)
template <class ErrorStepper, class Scalar>
auto make_controlled(const Scalar& abs_tol, const Scalar& rel_tol, const ErrorStepper& s = {}) {
  check_tolerances(abs_tol, rel_tol);
  return odeint::make_controlled(abs_tol, rel_tol, s);
}
/// @brief A dense-output stepper from an error stepper (odeint's make_dense_output).
/// @throws invalid_parameter naming "abs_tol" or "rel_tol" (see check_tolerances)
template <class ErrorStepper, class Scalar>
auto make_dense(const Scalar& abs_tol, const Scalar& rel_tol, const ErrorStepper& s = {}) {
  check_tolerances(abs_tol, rel_tol);
  return odeint::make_dense_output(abs_tol, rel_tol, s);
}
}  // namespace steppers
}  // namespace lumbricus
