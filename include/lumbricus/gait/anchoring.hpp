#pragma once
/// @file
/// @brief Deprecated header: the wall-contact check is `<lumbricus/gait/wall_contact.hpp>`
/// (`WallContact`, `wall_contact()`); this header only includes it.

#include <lumbricus/gait/wall_contact.hpp>
