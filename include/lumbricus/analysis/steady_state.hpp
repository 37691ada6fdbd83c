#pragma once
/// @file
/// @brief Steady states, by their old one-header path: forwards to the trim, the turning circle
/// and the linear stability, one header each. (The printable report of a trim, format_trim,
/// is the maneuver tool's and lives in examples/support/trim_report.hpp.)
#include <lumbricus/analysis/stability.hpp>
#include <lumbricus/analysis/trim.hpp>
#include <lumbricus/analysis/turning.hpp>
