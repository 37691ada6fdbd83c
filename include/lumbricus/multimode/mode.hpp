#pragma once
/// @file
/// @brief The locomotion modes of the crawl -> expand -> swim transition (Fig. 10 of the paper).

#include <string_view>

namespace lumbricus {

/// @brief Locomotion mode of the robot at one instant of a transition, in the order the
/// transition goes through them (crawling < expanding < swimming).
enum class Mode : int {
  crawling = 0,   ///< peristaltic crawl in the pipe; left/right propellers contracted
  expanding = 1,  ///< the propeller module is past the pipe mouth, the four-bar is expanding
  swimming = 2,   ///< propellers expanded, the swimming model moves the robot
};

/// @brief The mode's name as written in CSV files, spelled like the enumerator: "crawling",
/// "expanding" or "swimming" ("invalid" for a value outside the enumeration).
[[nodiscard]] constexpr std::string_view to_string(Mode mode) noexcept {
  switch (mode) {
    case Mode::crawling: return "crawling";
    case Mode::expanding: return "expanding";
    case Mode::swimming: return "swimming";
  }
  return "invalid";
}

}  // namespace lumbricus
