#pragma once
/// @file
/// @brief Bulirsch-Stoer stepper aliases for a model (odeint's extrapolation steppers), apart
/// from integration/odeint.hpp because odeint's bulirsch_stoer_dense_out pulls in
/// Boost.Math's special functions (measured: +0.13 GB of compiler memory and +1.3 s at -O2 for a
/// TU that includes this header beside integration/odeint.hpp, g++ 12).

#include <boost/numeric/odeint/stepper/bulirsch_stoer.hpp>
#include <boost/numeric/odeint/stepper/bulirsch_stoer_dense_out.hpp>

#include <lumbricus/integration/odeint.hpp>

namespace lumbricus {
namespace steppers {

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

}  // namespace steppers
}  // namespace lumbricus
