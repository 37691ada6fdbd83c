#pragma once
/// @file
/// @brief Deprecated path (0.1) of the paper's Fig. 10 scenario: forwards to
/// <lumbricus/presets/fang2021/transition.hpp>, where the paper's data lives.
#include <lumbricus/presets/fang2021/transition.hpp>
