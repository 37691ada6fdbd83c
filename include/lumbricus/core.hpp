#pragma once
/// @file
/// @brief Module umbrella, the ground floor: scalar and matrix types, rotations, errors and the
/// `require_*` validation helpers, the model concepts, typed state access (the whole-row CSV file
/// is in <lumbricus/io/csv_file.hpp>).
#include <lumbricus/core/error.hpp>
#include <lumbricus/core/model_concept.hpp>
#include <lumbricus/core/rotation.hpp>
#include <lumbricus/core/state_access.hpp>
#include <lumbricus/core/types.hpp>
