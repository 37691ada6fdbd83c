#pragma once
/// @file
/// @brief Deprecated path (0.1) of the transition CSV: forwards to <lumbricus/io/csv.hpp>, the
/// CSV module.
#include <lumbricus/io/csv.hpp>
