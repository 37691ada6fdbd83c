#pragma once
/// @file
/// @brief Deprecated path (0.1) of the whole-row CSV file: forwards to
/// <lumbricus/io/csv_file.hpp>, the CSV module.
#include <lumbricus/io/csv_file.hpp>
