#pragma once
/// @file
/// @brief The in-pipe peristaltic gait (N, k, nA, nR): a compile-time policy `Gait<N, k, nA, nR>`
/// and the runtime value `GaitParameters`, validated by the same rules.
///
/// The rules (docs/theory.md section 7, the paper's section 4.4):
/// - nA >= 1: every driving module holds at least one anchoring segment;
/// - nR >= 1: every module moves at least one relaxing/contracting segment per actuation;
/// - k >= 1: at least one driving module;
/// - N >= k (nA + nR): at rest each module holds nA + nR contracted segments and the k blocks
///   may not overlap.
///
/// N == k (nA + nR) is **allowed**: it is the limit of Eq. (11) with V = 0 (every segment is
/// contracted, the wave moves but no segment changes length, the body stands still). Motion needs
/// N > k (nA + nR); `GaitParameters::moves()` says which case a gait is.

#include <lumbricus/core/error.hpp>

#include <concepts>
#include <string>

namespace lumbricus {

/// @brief A validated runtime gait: N segments, k driving modules, nA anchoring and nR
/// relaxing/contracting segments per module.
///
/// Class invariant: nA >= 1, nR >= 1, k >= 1 and N >= k (nA + nR) (see the file comment).
/// @note Symbols of Eq. (11) of the paper.
class GaitParameters {
 public:
  /// @brief Builds and validates a gait.
  /// @param N total number of segments of the robot (segment 1 is at the head)
  /// @param k number of driving modules (peristaltic waves travelling at once)
  /// @param nA number of anchoring segments in a driving module
  /// @param nR number of relaxing/contracting segments in a driving module
  /// @throws invalid_parameter naming "nA", "nR", "k" or "N" when a rule is broken
  constexpr GaitParameters(int N, int k, int nA, int nR) : N_(N), k_(k), nA_(nA), nR_(nR) {
    if (nA < 1) throw invalid_parameter("nA", rule("anchoring segments per module", 1, nA));
    if (nR < 1)
      throw invalid_parameter("nR", rule("relaxing/contracting segments per module", 1, nR));
    if (k < 1) throw invalid_parameter("k", rule("driving modules", 1, k));
    // In 64 bits: nA + nR and k (nA + nR) overflow int for large counts (k < 2^31 and
    // nA + nR < 2^32 keep the product below 2^63).
    const long long blocks = static_cast<long long>(k) * (static_cast<long long>(nA) + nR);
    if (static_cast<long long>(N) < blocks)
      throw invalid_parameter(
          "N", "segments must be at least k*(nA+nR) = " + std::to_string(blocks) +
                   " (each module holds nA+nR contracted segments; got " + std::to_string(N) + ")");
  }

  /// @brief N, the total number of segments.
  [[nodiscard]] constexpr int segments() const noexcept { return N_; }
  /// @brief k, the number of driving modules.
  [[nodiscard]] constexpr int modules() const noexcept { return k_; }
  /// @brief nA, the anchoring segments per module (those that hold the wall in an actuation).
  [[nodiscard]] constexpr int anchoring_segments() const noexcept { return nA_; }
  /// @brief nR, the relaxing/contracting segments per module (the wave's step per actuation).
  [[nodiscard]] constexpr int relaxing_segments() const noexcept { return nR_; }
  /// @brief Deprecated name of anchoring_segments() (nA).
  [[deprecated(
      "GaitParameters::anchoring() is nA: use anchoring_segments()")]] [[nodiscard]] constexpr int
  anchoring() const noexcept {
    return nA_;
  }
  /// @brief Deprecated name of relaxing_segments() (nR).
  [[deprecated(
      "GaitParameters::relaxing() is nR: use relaxing_segments()")]] [[nodiscard]] constexpr int
  relaxing() const noexcept {
    return nR_;
  }
  /// @brief nA + nR, the contracted segments of one module's block.
  [[nodiscard]] constexpr int block_size() const noexcept { return nA_ + nR_; }
  /// @brief N - k (nA + nR), the numerator of Eq. (11): segments outside every block.
  /// @note Eq. (11) of the paper.
  [[nodiscard]] constexpr int free_segments() const noexcept { return N_ - k_ * (nA_ + nR_); }
  /// @brief Whether the gait moves (N > k (nA + nR)); false for the standing limit V = 0.
  [[nodiscard]] constexpr bool moves() const noexcept { return free_segments() > 0; }

  /// @brief Equal when all four numbers are equal.
  friend constexpr bool operator==(const GaitParameters&, const GaitParameters&) = default;

 private:
  static std::string rule(const char* what, int least, int got) {
    return std::string(what) + " must be at least " + std::to_string(least) + " (got " +
           std::to_string(got) + ")";
  }

  int N_;
  int k_;
  int nA_;
  int nR_;
};

/// @brief The gait as a compile-time policy; an impossible gait fails to compile with a
/// static_assert that names the broken rule. Converts to `GaitParameters`, so the same code
/// (schedule, kinematics, crawler) serves both.
/// @tparam N total number of segments
/// @tparam k number of driving modules
/// @tparam nA anchoring segments per module
/// @tparam nR relaxing/contracting segments per module
/// @note Symbols of Eq. (11) of the paper.
template <int N, int k, int nA, int nR>
struct Gait {
  static_assert(nA >= 1,
                "Gait<N, k, nA, nR>: nA (anchoring segments per module) must be at "
                "least 1: a module with nothing anchored cannot hold the wall");
  static_assert(nR >= 1,
                "Gait<N, k, nA, nR>: nR (relaxing/contracting segments per module) must "
                "be at least 1: with nR = 0 the wave never moves");
  static_assert(k >= 1, "Gait<N, k, nA, nR>: k (driving modules) must be at least 1");
  static_assert(static_cast<long long>(N) >= static_cast<long long>(k) * (nA + nR),
                "Gait<N, k, nA, nR>: N (segments) must be at least k*(nA+nR): each module holds "
                "nA+nR contracted segments (N == k*(nA+nR) is allowed and gives V = 0)");

  /// @brief N, the total number of segments.
  static constexpr int segments = N;
  /// @brief k, the number of driving modules.
  static constexpr int modules = k;
  /// @brief nA, the anchoring segments per module (those that hold the wall in an actuation).
  static constexpr int anchoring_segments = nA;
  /// @brief nR, the relaxing/contracting segments per module.
  static constexpr int relaxing_segments = nR;
  /// @brief Deprecated name of anchoring_segments (nA).
  [[deprecated("Gait::anchoring is nA: use anchoring_segments")]] static constexpr int anchoring =
      nA;
  /// @brief Deprecated name of relaxing_segments (nR).
  [[deprecated("Gait::relaxing is nR: use relaxing_segments")]] static constexpr int relaxing = nR;
  /// @brief Whether the gait moves (N > k (nA + nR)).
  static constexpr bool moves = N > k*(nA + nR);

  /// @brief The same gait as a runtime value.
  [[nodiscard]] static constexpr GaitParameters parameters() noexcept {
    return GaitParameters(N, k, nA, nR);
  }
  /// @brief Implicit conversion to the runtime value.
  constexpr operator GaitParameters() const noexcept { return parameters(); }  // NOLINT
};

/// @brief A compile-time gait policy: a type with the four numbers and a conversion to
/// `GaitParameters` (any `Gait<N, k, nA, nR>`).
template <class G>
concept GaitPolicy = requires {
  { G::segments } -> std::convertible_to<int>;
  { G::modules } -> std::convertible_to<int>;
  { G::anchoring_segments } -> std::convertible_to<int>;
  { G::relaxing_segments } -> std::convertible_to<int>;
  { G::parameters() } -> std::same_as<GaitParameters>;
};

}  // namespace lumbricus
