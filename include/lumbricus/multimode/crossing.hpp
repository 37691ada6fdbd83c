#pragma once
/// @file
/// @brief Deprecated path (0.1) of the crawl's located events: forwards to
/// <lumbricus/gait/crossing.hpp>.
#include <lumbricus/gait/crossing.hpp>
