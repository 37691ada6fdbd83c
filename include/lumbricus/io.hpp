#pragma once
/// @file
/// @brief Module umbrella: the CSV module (every CSV file the library writes, one number format,
/// the destination first).
#include <lumbricus/io/csv.hpp>
#include <lumbricus/io/csv_file.hpp>
