#pragma once
/// @file
/// @brief What one segment does during one actuation of a peristaltic gait.

#include <string_view>

namespace lumbricus {

/// @brief State of one segment during one actuation (docs/theory.md section 7).
enum class SegmentState {
  anchored,         ///< contracted, radially expanded, holding the pipe wall; length constant
  elongating,       ///< contracted at the start, elongated at the end (pushes the front on)
  contracting,      ///< elongated at the start, contracted at the end (pulls the rear on)
  idle_elongated,   ///< elongated throughout, not touching the wall
  idle_contracted,  ///< contracted throughout but not anchoring (only when a block wraps onto
                    ///< itself or its neighbour, i.e. N < k (nA + 2 nR))
};

/// @brief Name of a state, spelled like the enumerator ("anchored", "elongating",
/// "contracting", "idle_elongated", "idle_contracted"; "invalid" for a value outside the
/// enumeration).
[[nodiscard]] constexpr std::string_view to_string(SegmentState state) noexcept {
  switch (state) {
    case SegmentState::anchored: return "anchored";
    case SegmentState::elongating: return "elongating";
    case SegmentState::contracting: return "contracting";
    case SegmentState::idle_elongated: return "idle_elongated";
    case SegmentState::idle_contracted: return "idle_contracted";
  }
  return "invalid";
}

/// @brief Whether a segment in this state is contracted at the start of the actuation.
[[nodiscard]] constexpr bool contracted_at_start(SegmentState state) noexcept {
  return state == SegmentState::anchored || state == SegmentState::elongating ||
         state == SegmentState::idle_contracted;
}

/// @brief Whether a segment in this state is contracted at the end of the actuation.
[[nodiscard]] constexpr bool contracted_at_end(SegmentState state) noexcept {
  return state == SegmentState::anchored || state == SegmentState::contracting ||
         state == SegmentState::idle_contracted;
}

}  // namespace lumbricus
