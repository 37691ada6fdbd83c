#pragma once
/// @file
/// @brief Module umbrella: steady states (trim), the paper's Fig. 13 locomotion maps and
/// damping identification (namespace lumbricus::analysis).
#include <lumbricus/analysis/circle_fit.hpp>
#include <lumbricus/analysis/closed_form.hpp>
#include <lumbricus/analysis/identification.hpp>
#include <lumbricus/analysis/locomotion_maps.hpp>
#include <lumbricus/analysis/parallel.hpp>
#include <lumbricus/analysis/steady_state.hpp>
