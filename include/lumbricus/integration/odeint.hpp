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
#include <utility>

// Only the odeint parts the aliases below name: <boost/numeric/odeint.hpp> would also pull in
// uBLAS (its wrapper, rosenbrock4, implicit Euler), Boost.MultiArray, the multistep and
// symplectic steppers, the integrate functions and the iterators, none of which the library
// uses (scripts/compile-cost.sh measures what a consumer pays). Include it yourself for the
// rest of odeint.
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_fehlberg78.hpp>
#include <boost/numeric/odeint/stepper/generation/make_controlled.hpp>
#include <boost/numeric/odeint/stepper/generation/make_dense_output.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>
// After the algebra dispatcher it specialises (as in <boost/numeric/odeint.hpp>).
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include <lumbricus/core/error.hpp>
#include <lumbricus/integration/fused_dopri5.hpp>
#include <lumbricus/integration/fused_embedded_rk.hpp>
#include <lumbricus/integration/fused_rk.hpp>

namespace lumbricus {

/// @brief Stepper aliases for a model type `Model` (any SwimmingModel, or anything with
/// `state_type` and `scalar_type`). Controlled and dense-output steppers come from
/// `make_controlled` / `make_dense` (below), or the plain odeint factories.
namespace steppers {
namespace odeint = boost::numeric::odeint;

// rk4<Model> and euler<Model> (the fused fixed-step steppers) are in fused_rk.hpp, which needs
// none of odeint's stepper headers; bulirsch_stoer<Model> is in bulirsch_stoer.hpp.
/// @brief odeint's own runge_kutta4 for a model (the reference of the fused rk4).
template <class Model>
using odeint_rk4 = odeint::runge_kutta4<typename Model::state_type, typename Model::scalar_type,
                                        typename Model::state_type, typename Model::scalar_type>;
/// @brief Dormand-Prince 5(4) error stepper (MATLAB's ode45 pair, FSAL): the fused stepper of
/// fused_dopri5.hpp, bit for bit odeint's runge_kutta_dopri5 (which still plugs in as
/// `odeint_dopri5<Model>`).
template <class Model>
using dopri5 = fused_dopri5<typename Model::state_type, typename Model::scalar_type>;
/// @brief odeint's own runge_kutta_dopri5 for a model (the reference of the fused dopri5).
template <class Model>
using odeint_dopri5 =
    odeint::runge_kutta_dopri5<typename Model::state_type, typename Model::scalar_type,
                               typename Model::state_type, typename Model::scalar_type>;
/// @brief Cash-Karp 5(4) error stepper: the fused stepper of fused_embedded_rk.hpp, bit for
/// bit odeint's runge_kutta_cash_karp54 (which still plugs in as `odeint_cash_karp54<Model>`).
template <class Model>
using cash_karp54 = fused_cash_karp54<typename Model::state_type, typename Model::scalar_type>;
/// @brief odeint's own runge_kutta_cash_karp54 for a model (the reference of the fused one).
template <class Model>
using odeint_cash_karp54 =
    odeint::runge_kutta_cash_karp54<typename Model::state_type, typename Model::scalar_type,
                                    typename Model::state_type, typename Model::scalar_type>;
/// @brief Runge-Kutta-Fehlberg 7(8) error stepper: the fused stepper of fused_embedded_rk.hpp,
/// bit for bit odeint's runge_kutta_fehlberg78 (which still plugs in as
/// `odeint_fehlberg78<Model>`).
template <class Model>
using fehlberg78 = fused_fehlberg78<typename Model::state_type, typename Model::scalar_type>;
/// @brief odeint's own runge_kutta_fehlberg78 for a model (the reference of the fused one).
template <class Model>
using odeint_fehlberg78 =
    odeint::runge_kutta_fehlberg78<typename Model::state_type, typename Model::scalar_type,
                                   typename Model::state_type, typename Model::scalar_type>;
/// @brief Controlled (adaptive) dopri5: the fused one (fused_controlled_dopri5, the same steps
/// as odeint's controlled_runge_kutta of runge_kutta_dopri5), what make_controlled<dopri5<Model>>
/// wraps.
template <class Model>
using controlled_dopri5 =
    fused_controlled_dopri5<typename Model::state_type, typename Model::scalar_type>;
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

/// @brief An adaptive odeint stepper (controlled or dense output) that keeps its error
/// tolerances at hand: what make_controlled and make_dense return. It is the odeint stepper
/// `Base` (same category, same steps); simulate() reads the tolerances to choose the first
/// trial step from the derivative's scale (starting_step(), integration/starting_step.hpp).
/// @tparam Base the odeint controlled or dense-output stepper
/// @tparam ErrorStepper the error stepper inside it (for its error order)
template <class Base, class ErrorStepper>
class adaptive_stepper : public Base {
 public:
  /// @brief The scalar type of the tolerances.
  using tolerance_type = typename ErrorStepper::value_type;
  /// @brief The order of the error estimate (4 for dopri5 and cash-karp, 7 for fehlberg78).
  static constexpr unsigned short error_order = ErrorStepper::error_order_value;
  /// @brief Wraps `base`, made with the tolerances abs_tol and rel_tol (checked by the caller).
  adaptive_stepper(Base base, const tolerance_type& abs_tol, const tolerance_type& rel_tol)
      : Base(std::move(base)), abs_tol_(abs_tol), rel_tol_(rel_tol) {}
  /// @brief The absolute error tolerance (state units).
  [[nodiscard]] const tolerance_type& abs_tol() const noexcept { return abs_tol_; }
  /// @brief The relative error tolerance (dimensionless).
  [[nodiscard]] const tolerance_type& rel_tol() const noexcept { return rel_tol_; }

 private:
  tolerance_type abs_tol_;
  tolerance_type rel_tol_;
};

/// @brief An adaptive (controlled) stepper from an error stepper, with absolute and relative
/// tolerances (odeint's make_controlled; the result also keeps the tolerances, see
/// adaptive_stepper).
/// @throws invalid_parameter naming "abs_tol" or "rel_tol" (see check_tolerances)
template <class ErrorStepper, class Scalar>
auto make_controlled(const Scalar& abs_tol, const Scalar& rel_tol, const ErrorStepper& s = {}) {
  check_tolerances(abs_tol, rel_tol);
  using Base = decltype(odeint::make_controlled(abs_tol, rel_tol, s));
  return adaptive_stepper<Base, ErrorStepper>(odeint::make_controlled(abs_tol, rel_tol, s), abs_tol,
                                              rel_tol);
}
/// @brief A dense-output stepper from an error stepper (odeint's make_dense_output; the result
/// also keeps the tolerances, see adaptive_stepper).
/// @throws invalid_parameter naming "abs_tol" or "rel_tol" (see check_tolerances)
template <class ErrorStepper, class Scalar>
auto make_dense(const Scalar& abs_tol, const Scalar& rel_tol, const ErrorStepper& s = {}) {
  check_tolerances(abs_tol, rel_tol);
  using Base = decltype(odeint::make_dense_output(abs_tol, rel_tol, s));
  return adaptive_stepper<Base, ErrorStepper>(odeint::make_dense_output(abs_tol, rel_tol, s),
                                              abs_tol, rel_tol);
}
}  // namespace steppers
}  // namespace lumbricus
