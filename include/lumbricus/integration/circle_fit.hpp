#pragma once
/// @file
/// @brief Deprecated path (0.1) of the circle fit: forwards to <lumbricus/analysis/circle_fit.hpp>.
#include <lumbricus/analysis/circle_fit.hpp>
