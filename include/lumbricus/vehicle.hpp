#pragma once
/// @file
/// @brief Module umbrella: vehicle physics (rigid body, added mass, damping, restoring, current,
/// thrusters).
#include <lumbricus/vehicle/vehicle.hpp>
