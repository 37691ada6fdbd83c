#pragma once
/// @file
/// @brief Deprecated path (0.1) of the paper's in-pipe numbers: forwards to
/// <lumbricus/presets/fang2021/gait.hpp>, where the paper's data lives.
#include <lumbricus/presets/fang2021/gait.hpp>
