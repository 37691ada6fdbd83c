#pragma once
/// @file
/// @brief The paper's robot as a Vehicle (presets::fang2021): forwards to
/// <lumbricus/presets/fang2021/vehicle.hpp>, where the paper's data lives.
#include <lumbricus/presets/fang2021/vehicle.hpp>
