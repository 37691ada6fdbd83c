#pragma once
/// @file
/// @brief Module umbrella: odeint bridge, systems and inputs, simulate(), observers.
#include <lumbricus/integration/odeint.hpp>
#include <lumbricus/integration/observers.hpp>
#include <lumbricus/integration/simulate.hpp>
#include <lumbricus/integration/system.hpp>
