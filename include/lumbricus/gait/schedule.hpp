#pragma once
/// @file
/// @brief The time-resolved schedule of a peristaltic gait: which segment does what in every
/// actuation (docs/theory.md section 7).
///
/// Conventions (so that runs are comparable):
/// - segments are numbered from 0 at the head to N - 1 at the tail (segment 0 is the paper's
///   segment 1); "behind" means towards the tail;
/// - module m (0 .. k-1) owns a block of nA + nR contracted segments. At actuation 0 the block of
///   module m starts at segment floor(m N / k): module 0's block is segments 0 .. nA+nR-1 (the
///   paper's 1 .. nA+nR) and the blocks are spaced as evenly as whole segments allow. When k does
///   not divide N the spacings are floor(N/k) or floor(N/k) + 1 (e.g. N = 7, k = 2: blocks at 0
///   and 3, spacings 3 and 4); every spacing is at least nA + nR, so blocks never overlap;
/// - within a block, the first nR segments (head side) elongate during the actuation, the next nA
///   are anchored, and the nR segments just behind the block contract: the block moves nR
///   segments back per actuation (the retrograde wave), modulo N: it re-enters at the head when
///   it leaves the tail. At actuation n module m's block starts at (floor(m N / k) + n nR) mod N.
///
/// Written as sets, with C_n the contracted segments at the start of actuation n: a segment
/// elongates if it is in C_n but not C_{n+1}, contracts if in C_{n+1} but not C_n, is anchored if
/// it is in the anchoring part of a block, and otherwise idles (contracted or elongated). This
/// set form also covers the tight gaits N < k (nA + 2 nR), where a block's contracting segments
/// are its own (wrapped) or its neighbour's elongating ones: those simply stay contracted
/// (`SegmentState::idle_contracted`), and the block still moves nR back per actuation.
///
/// The schedule is integer arithmetic only: no storage, nothing allocated, O(k) per query.

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/gait.hpp>
#include <lumbricus/gait/segment_state.hpp>

#include <cstdint>
#include <numeric>
#include <span>
#include <string>

namespace lumbricus {

/// @brief The schedule of a gait: per actuation, the state of every segment.
class GaitSchedule {
 public:
  /// @brief The schedule of `gait` (a `GaitParameters` or any `Gait<N, k, nA, nR>`).
  constexpr explicit GaitSchedule(const GaitParameters& gait) noexcept : gait_(gait) {}

  /// @brief The gait.
  [[nodiscard]] constexpr const GaitParameters& gait() const noexcept { return gait_; }

  /// @brief Number of actuations after which the whole schedule repeats,
  /// N / gcd(N, nR): one period T = (N / nR) dt when nR divides N, else nR / gcd(N, nR) periods.
  [[nodiscard]] constexpr std::int64_t actuations_per_cycle() const noexcept {
    return gait_.segments() / std::gcd(gait_.segments(), gait_.relaxing_segments());
  }

  /// @brief First (head-most) segment of module m's contracted block at the start of actuation n.
  /// @param module module index, 0 .. k-1
  /// @param actuation actuation index n >= 0 (actuation n runs over [n dt, (n+1) dt))
  /// @throws invalid_parameter naming "module" or "actuation"
  [[nodiscard]] int block_start(int module, std::int64_t actuation) const {
    check_module(module);
    check_actuation(actuation);
    return block_start_unchecked(module, actuation);
  }

  /// @brief Whether segment j is contracted at the start of actuation n (equivalently at the end
  /// of actuation n - 1).
  /// @param segment segment index, 0 (head) .. N-1 (tail)
  /// @param actuation actuation index n >= 0
  /// @throws invalid_parameter naming "segment" or "actuation"
  [[nodiscard]] bool contracted(int segment, std::int64_t actuation) const {
    check_segment(segment);
    check_actuation(actuation);
    return offset_in_block(segment, actuation) < gait_.block_size();
  }

  /// @brief State of segment j during actuation n.
  /// @param segment segment index, 0 (head) .. N-1 (tail)
  /// @param actuation actuation index n >= 0
  /// @throws invalid_parameter naming "segment" or "actuation"
  [[nodiscard]] SegmentState state(int segment, std::int64_t actuation) const {
    check_segment(segment);
    check_actuation(actuation);
    return state_unchecked(segment, actuation);
  }

  /// @brief Writes the state of every segment during actuation n into `out` (size N).
  /// @throws invalid_parameter naming "out" (wrong size) or "actuation"
  void states(std::int64_t actuation, std::span<SegmentState> out) const {
    check_actuation(actuation);
    if (out.size() != static_cast<std::size_t>(gait_.segments()))
      throw invalid_parameter("out", "must hold N = " + std::to_string(gait_.segments()) +
                                         " states (got " + std::to_string(out.size()) + ")");
    for (int j = 0; j < gait_.segments(); ++j)
      out[static_cast<std::size_t>(j)] = state_unchecked(j, actuation);
  }

  /// @brief Contracted flag without range checks (used per sample by the kinematics).
  /// Preconditions: 0 <= segment < N, actuation >= 0.
  [[nodiscard]] constexpr bool contracted_unchecked(int segment,
                                                    std::int64_t actuation) const noexcept {
    return offset_in_block(segment, actuation) < gait_.block_size();
  }

  /// @brief State without range checks. Preconditions: 0 <= segment < N, actuation >= 0.
  [[nodiscard]] constexpr SegmentState state_unchecked(int segment,
                                                       std::int64_t actuation) const noexcept {
    const int offset = offset_in_block(segment, actuation);
    const int nR = gait_.relaxing_segments();
    if (offset >= nR && offset < nR + gait_.anchoring_segments()) return SegmentState::anchored;
    const bool now = offset < gait_.block_size();
    const bool next = contracted_unchecked(segment, actuation + 1);
    if (now && !next) return SegmentState::elongating;
    if (!now && next) return SegmentState::contracting;
    return now ? SegmentState::idle_contracted : SegmentState::idle_elongated;
  }

 private:
  [[nodiscard]] constexpr int block_start_unchecked(int module,
                                                    std::int64_t actuation) const noexcept {
    const std::int64_t N = gait_.segments();
    const std::int64_t origin = static_cast<std::int64_t>(module) * N / gait_.modules();
    return static_cast<int>((origin + (actuation % N) * gait_.relaxing_segments()) % N);
  }

  // Offset of segment j behind the start of the block that contains it, or the smallest offset
  // behind any block start when it lies in none (then >= nA + nR). Blocks never overlap, so at
  // most one module has offset < nA + nR.
  [[nodiscard]] constexpr int offset_in_block(int segment, std::int64_t actuation) const noexcept {
    const int N = gait_.segments();
    int best = N;
    for (int m = 0; m < gait_.modules(); ++m) {
      const int offset = ((segment - block_start_unchecked(m, actuation)) % N + N) % N;
      if (offset < best) best = offset;
    }
    return best;
  }

  void check_segment(int segment) const {
    if (segment < 0 || segment >= gait_.segments())
      throw invalid_parameter(
          "segment", "must be in 0 .. N-1 = " + std::to_string(gait_.segments() - 1) + " (got " +
                         std::to_string(segment) + ")");
  }
  void check_module(int module) const {
    if (module < 0 || module >= gait_.modules())
      throw invalid_parameter(
          "module", "must be in 0 .. k-1 = " + std::to_string(gait_.modules() - 1) + " (got " +
                        std::to_string(module) + ")");
  }
  static void check_actuation(std::int64_t actuation) {
    if (actuation < 0)
      throw invalid_parameter("actuation",
                              "must be non-negative (got " + std::to_string(actuation) + ")");
  }

  GaitParameters gait_;
};

}  // namespace lumbricus
