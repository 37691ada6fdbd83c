#pragma once
/// @file
/// @brief The paper's robot with actuators: forwards to <lumbricus/presets/fang2021/actuators.hpp>,
/// where the paper's data lives.
#include <lumbricus/presets/fang2021/actuators.hpp>
