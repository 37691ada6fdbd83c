#pragma once
/// @file
/// @brief lumbricus: dynamics of an earthworm-inspired multi-mode underwater robot.
/// The umbrella header: every module except optional adapters.
#include <lumbricus/analysis.hpp>
#include <lumbricus/control.hpp>
#include <lumbricus/core.hpp>
#include <lumbricus/gait.hpp>
#include <lumbricus/integration.hpp>
#include <lumbricus/io.hpp>
#include <lumbricus/models.hpp>
#include <lumbricus/multimode.hpp>
#include <lumbricus/presets.hpp>
#include <lumbricus/vehicle.hpp>
