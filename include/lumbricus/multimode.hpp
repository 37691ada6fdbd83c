#pragma once
/// @file
/// @brief Module umbrella: the multi-mode transition (docs/theory.md section 8, Fig. 10 of the
/// paper): modes, located crawl events, the crawl -> expand -> swim mission. Its CSV output:
/// <lumbricus/io/csv.hpp>; the paper's scenario: <lumbricus/presets/fang2021/transition.hpp>.

#include <lumbricus/multimode/mode.hpp>
#include <lumbricus/multimode/transition.hpp>
