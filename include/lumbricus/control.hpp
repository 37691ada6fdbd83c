#pragma once
/// @file
/// @brief Module umbrella: control (thrust allocation; PID, reference models, autopilots,
/// guidance, sensor models).
#include <lumbricus/control/allocation.hpp>

// Closed loop (issue 13): signal helpers, PID and pole placement, reference models, sensors,
// autopilots and the sampled closed loop, line-of-sight guidance.
#include <lumbricus/control/autopilot.hpp>
#include <lumbricus/control/autopilot_setup.hpp>
#include <lumbricus/control/guidance.hpp>
#include <lumbricus/control/pid.hpp>
#include <lumbricus/control/reference_model.hpp>
#include <lumbricus/control/sensors.hpp>
#include <lumbricus/control/signal.hpp>
