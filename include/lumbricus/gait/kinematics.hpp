#pragma once
/// @file
/// @brief Time-resolved kinematics of a peristaltic gait: displacement of every node (segment
/// boundary), of the head, the tail and the mean of the segment midpoints, at any time.
///
/// The model (docs/theory.md section 7). Every segment is elongated (length L) or contracted
/// (L - dl); during actuation n the segments that `GaitSchedule` marks elongating or contracting
/// change length together, following the servo profile s(tau) (`CosineRamp` by default), and
/// the anchored segments hold the wall. Holding one anchored segment fixed and summing the
/// length changes gives every node; holding another anchored segment gives the same answer,
/// because between two anchors as many segments elongate as contract.
///
/// **Theorem (the per-actuation oracle).** With no slip, the mean of the segment midpoints
/// advances by exactly
/// @f[ \Delta X = s(\tau)\,\frac{n_R [N - k(n_A+n_R)]}{N}\,\Delta l = s(\tau)\,\bar V \Delta t @f]
/// in every actuation, for every gait, including k > 1, wrapping blocks and N/nR not an
/// integer. Proof sketch: with segment a held, elongating segment j (0-based, from the head) by
/// delta moves the midpoints' sum by delta (j + 1/2) if j is ahead of a and by
/// delta (j + 1/2) - N delta if behind. Each module elongates nR segments and contracts the nR
/// segments nA + nR places behind them, so the first terms give -k nR (nA + nR) dl / N per
/// actuation (a block segment that wraps from the tail to the head adds N dl here and removes
/// the same from the second term), and the second terms give +nR dl (one module's contraction
/// lies behind the held anchor). Hence the mean advances V dt: Eq. (11) is the exact per-step
/// progress, not only its average over a period, so the literal reading of the paper's gait is
/// kept. The implementation uses the theorem: node i sits at X(t) + (its offset from the mean in
/// the current shape); the tests check it against a step-by-step simulation that holds the
/// anchors, and that anchored segments do not move.
///
/// Losses: a stroke efficiency eta in (0, 1] is the fraction of each ideal stroke that becomes
/// progress. The anchored segments slip back by (1 - eta) V dt per actuation, with the same servo
/// profile, so every node (head, tail, mean) is moved back by it: X(t) = eta V dt (n + s(tau)).
/// The paper's gait (1, 1, 1) needs eta = 0.3859 (`fang2021_gait::stroke_efficiency`).
///
/// Evaluation is allocation-free, O(N k) per sample; nothing is stored but the parameters.

#include <lumbricus/core/error.hpp>
#include <lumbricus/gait/gait.hpp>
#include <lumbricus/gait/schedule.hpp>
#include <lumbricus/gait/servo_profile.hpp>
#include <lumbricus/gait/speed.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace lumbricus {

namespace detail {
/// Throws invalid_parameter naming `parameter` unless 0 < efficiency <= 1.
template <class Scalar>
void require_efficiency(const Scalar& efficiency, std::string_view parameter) {
  require_positive(efficiency, parameter);
  if (!(efficiency <= Scalar(1)))
    throw invalid_parameter(parameter,
                            "must be in (0, 1] (got " + to_string_value(efficiency) + ")");
}
}  // namespace detail

/// @brief One sample of the crawl: displacements from the start, forward positive.
template <class Scalar>
struct CrawlSample {
  Scalar t;     ///< time [s]
  Scalar head;  ///< displacement of the head node (front of segment 0) [m]
  Scalar tail;  ///< displacement of the tail node (rear of segment N-1) [m]
  Scalar mean;  ///< displacement of the mean of the N segment midpoints [m]
};

/// @brief Kinematics of a gait with a stroke dl, an actuation time dt and a stroke
/// efficiency; immutable, evaluated at any time t >= 0.
/// @tparam Scalar floating-point type (double, float)
/// @tparam Profile servo profile policy (`CosineRamp`, `Smoothstep`, `LinearRamp`)
/// @note Eq. (11) of the paper and its time-resolved schedule (docs/theory.md section 7).
template <class Scalar = double, class Profile = CosineRamp>
requires ServoProfile<Profile, Scalar>
class GaitKinematics {
 public:
  /// @brief Kinematics of a gait that anchors (its contracted segments hold the wall).
  /// @param gait the gait (`GaitParameters` or any `Gait<N, k, nA, nR>`)
  /// @param dl the stroke: how much one segment shortens (or lengthens) per actuation [m], > 0
  ///        and at most the scalar's maximum / N^2 (N segments)
  /// @param dt duration of one actuation [s], > 0
  /// @param efficiency stroke efficiency eta in (0, 1]: fraction of each ideal stroke that
  ///        becomes progress (1 = no slip)
  /// @throws invalid_parameter naming "dl", "dt" or "efficiency"
  GaitKinematics(const GaitParameters& gait, Scalar dl, Scalar dt, Scalar efficiency = Scalar(1))
      : schedule_(gait), dl_(dl), dt_(dt), efficiency_(efficiency), progress_(efficiency) {
    detail::require_positive(dl, "dl");
    detail::require_positive(dt, "dt");
    detail::require_efficiency(efficiency, "efficiency");
    // The node positions reach N dl and the midpoints' sums about N^2 dl / 2 (N segments).
    const Scalar n = static_cast<Scalar>(gait.segments());
    const Scalar dl_max = std::numeric_limits<Scalar>::max() / (n * n);
    if (!(dl <= dl_max))
      throw invalid_parameter(
          "dl", "must be at most " + detail::to_string_value(dl_max) +
                    " m (the scalar's maximum / N^2, N = " + std::to_string(gait.segments()) +
                    " segments: beyond it the body's shape overflows; got " +
                    detail::to_string_value(dl) + " m)");
    step_ = displacement_per_actuation(gait, dl);
  }

  /// @brief The same segments moving with no wall contact (e.g. a pipe too wide to anchor in):
  /// the body changes shape but makes no progress; the mean of the segment midpoints (the centre
  /// of mass of equal segments, which nothing external pushes) stays at 0.
  /// @throws invalid_parameter naming "dl" or "dt"
  [[nodiscard]] static GaitKinematics unanchored(const GaitParameters& gait, Scalar dl, Scalar dt) {
    GaitKinematics result(gait, dl, dt, Scalar(1));
    result.progress_ = Scalar(0);
    return result;
  }

  /// @brief The gait.
  [[nodiscard]] const GaitParameters& gait() const noexcept { return schedule_.gait(); }
  /// @brief The gait's schedule.
  [[nodiscard]] const GaitSchedule& schedule() const noexcept { return schedule_; }
  /// @brief The stroke dl: how much one segment shortens (or lengthens) per actuation [m].
  [[nodiscard]] Scalar dl() const noexcept { return dl_; }
  /// @brief Duration of one actuation dt [s].
  [[nodiscard]] Scalar dt() const noexcept { return dt_; }
  /// @brief Stroke efficiency eta (the value given; 1 for `unanchored`).
  [[nodiscard]] Scalar efficiency() const noexcept { return efficiency_; }
  /// @brief Whether the gait anchors: its anchoring segments hold the wall (false for
  /// `unanchored`).
  [[nodiscard]] bool anchors() const noexcept { return progress_ > Scalar(0); }
  /// @brief Deprecated name of anchors().
  [[deprecated("GaitKinematics::anchored() is now anchors()")]] [[nodiscard]] bool anchored()
      const noexcept {
    return anchors();
  }

  /// @brief Period T = (N / nR) dt [s]. @note Eq. (11) of the paper.
  [[nodiscard]] Scalar period() const { return gait_period(gait(), dt_); }
  /// @brief Ideal (no-slip) average speed of Eq. (11) [m/s]. @note Eq. (11) of the paper.
  [[nodiscard]] Scalar ideal_speed() const noexcept { return step_ / dt_; }
  /// @brief Average speed including the losses, eta V (0 for `unanchored`) [m/s].
  [[nodiscard]] Scalar average_speed() const noexcept { return progress_ * step_ / dt_; }

  /// @brief Displacement of the mean of the segment midpoints at time t [m]:
  /// eta V dt (n + s(tau)) with n = floor(t / dt), tau = t / dt - n.
  /// @throws invalid_parameter naming "t" when t is negative, not finite, later than
  /// max_actuations() dt, or its displacement overflows the scalar's range
  [[nodiscard]] Scalar mean_displacement(Scalar t) const {
    const Phase phase = phase_at(t);
    return finite_at(mean_at(phase), t);
  }

  /// @brief Fraction of the stroke dl by which segment j is shortened at time t, in [0, 1]
  /// (0 elongated, 1 contracted).
  /// @throws invalid_parameter naming "segment" or "t"
  [[nodiscard]] Scalar contracted_fraction(int segment, Scalar t) const {
    if (segment < 0 || segment >= gait().segments())
      throw invalid_parameter("segment",
                              "must be in 0 .. N-1 (got " + std::to_string(segment) + ")");
    return fraction(segment, phase_at(t));
  }

  /// @brief Writes the displacement of every node at time t into `out` [m]: node 0 is the head,
  /// node i the boundary between segments i-1 and i, node N the tail.
  /// @param t time [s], >= 0
  /// @param out caller storage of size N + 1 (e.g. std::array<Scalar, N + 1>)
  /// @throws invalid_parameter naming "out" or "t"
  void node_displacements(Scalar t, std::span<Scalar> out) const {
    const int N = gait().segments();
    if (out.size() != static_cast<std::size_t>(N) + 1)
      throw invalid_parameter("out", "must hold N + 1 = " + std::to_string(N + 1) + " nodes (got " +
                                         std::to_string(out.size()) + ")");
    const Phase phase = phase_at(t);
    const Shape shape = shape_sums(phase);
    const Scalar base = mean_at(phase) - shape.mean_now + shape.mean_start;
    Scalar now(0);
    Scalar start(0);
    out[0] = finite_at(base, t);
    for (int j = 0; j < N; ++j) {
      now += fraction(j, phase);
      start += initial_fraction(j);
      out[static_cast<std::size_t>(j) + 1] = finite_at(base + dl_ * (now - start), t);
    }
  }

  /// @brief Displacement of node i (0 head .. N tail) at time t [m].
  /// @throws invalid_parameter naming "node" or "t"
  [[nodiscard]] Scalar node_displacement(int node, Scalar t) const {
    const int N = gait().segments();
    if (node < 0 || node > N)
      throw invalid_parameter("node", "must be in 0 .. N = " + std::to_string(N) + " (got " +
                                          std::to_string(node) + ")");
    const Phase phase = phase_at(t);
    const Shape shape = shape_sums(phase);
    Scalar diff(0);
    for (int j = 0; j < node; ++j) diff += fraction(j, phase) - initial_fraction(j);
    return finite_at(mean_at(phase) - shape.mean_now + shape.mean_start + dl_ * diff, t);
  }

  /// @brief The latest time a sample can be taken at, in actuations: 2^(digits - 11) of the
  /// scalar type (4.4e12 for double, 8192 for float), so that the phase within an actuation
  /// keeps 11 bits (1/2048 of an actuation) and the actuation count an exact integer.
  [[nodiscard]] static constexpr Scalar max_actuations() {
    return Scalar(
        static_cast<double>(std::int64_t{1} << (std::numeric_limits<Scalar>::digits - 11)));
  }

  /// @brief Head, tail and mean displacement at time t (one O(N k) pass).
  /// @throws invalid_parameter naming "t" (negative, not finite, later than
  /// max_actuations() dt, or a time whose crawled distance overflows the scalar's range)
  [[nodiscard]] CrawlSample<Scalar> sample(Scalar t) const {
    const Phase phase = phase_at(t);
    const Shape shape = shape_sums(phase);
    const Scalar mean = mean_at(phase);
    const Scalar head = mean - shape.mean_now + shape.mean_start;
    const Scalar tail = head + dl_ * (shape.total_now - shape.total_start);
    return CrawlSample<Scalar>{t, finite_at(head, t), finite_at(tail, t), finite_at(mean, t)};
  }

 private:
  struct Phase {
    std::int64_t n;  // actuation index
    Scalar s;        // servo profile value s(tau) in [0, 1]
  };
  // Offset [m] of the midpoints' mean from the head node (shape part only), and the summed
  // contracted fractions, now and at t = 0.
  struct Shape {
    Scalar mean_now;
    Scalar mean_start;
    Scalar total_now;
    Scalar total_start;
  };

  [[nodiscard]] Phase phase_at(Scalar t) const {
    using std::floor;
    detail::require_non_negative(t, "t");
    const Scalar x = t / dt_;
    if (!(x <= max_actuations()))
      throw invalid_parameter(
          "t", "must be at most " + detail::to_string_value(max_actuations()) +
                   " actuations (dt = " + detail::to_string_value(dt_) +
                   " s each): beyond it the phase within an actuation is lost in rounding (got " +
                   detail::to_string_value(t) + " s)");
    const Scalar whole = floor(x);
    return Phase{static_cast<std::int64_t>(whole), Profile::template value<Scalar>(x - whole)};
  }

  // A displacement at time t, refused (naming "t") when it overflowed the scalar's range.
  [[nodiscard]] Scalar finite_at(Scalar value, Scalar t) const {
    if (!std::isfinite(value))
      throw invalid_parameter(
          "t", "the crawled distance at t = " + detail::to_string_value(t) +
                   " s overflows the scalar's range (dl = " + detail::to_string_value(dl_) +
                   " m per actuation of " + detail::to_string_value(dt_) + " s)");
    return value;
  }

  [[nodiscard]] Scalar mean_at(const Phase& phase) const {
    return progress_ * step_ * (static_cast<Scalar>(phase.n) + phase.s);
  }

  [[nodiscard]] Scalar fraction(int j, const Phase& phase) const {
    const Scalar a = schedule_.contracted_unchecked(j, phase.n) ? Scalar(1) : Scalar(0);
    const Scalar b = schedule_.contracted_unchecked(j, phase.n + 1) ? Scalar(1) : Scalar(0);
    return a + (b - a) * phase.s;
  }

  [[nodiscard]] Scalar initial_fraction(int j) const {
    return schedule_.contracted_unchecked(j, 0) ? Scalar(1) : Scalar(0);
  }

  // Node i lies dl * (sum of contracted fractions ahead of it) behind its fully-elongated place
  // relative to the head (the elongated length cancels in every displacement), so with
  // p_i = dl * sum_{j<i} c_j the midpoints' mean is dl/N * sum_j (P_j + c_j / 2), P_j = sum_{l<j}.
  [[nodiscard]] Shape shape_sums(const Phase& phase) const {
    const int N = gait().segments();
    Scalar now(0), start(0), sum_now(0), sum_start(0);
    for (int j = 0; j < N; ++j) {
      const Scalar c = fraction(j, phase);
      const Scalar c0 = initial_fraction(j);
      sum_now += now + Scalar(0.5) * c;
      sum_start += start + Scalar(0.5) * c0;
      now += c;
      start += c0;
    }
    const Scalar scale = dl_ / static_cast<Scalar>(N);
    return Shape{scale * sum_now, scale * sum_start, now, start};
  }

  GaitSchedule schedule_;
  Scalar dl_;
  Scalar dt_;
  Scalar efficiency_;
  Scalar progress_;
  Scalar step_{};
};

}  // namespace lumbricus
