#pragma once
/// @file
/// @brief A fixed-tick, allocation-free integration loop for software-in-the-loop control:
/// a controller sets the thrust once per tick, a fixed-step odeint stepper advances the model
/// by one tick with the forces held, and the loop runs as fast as possible or paced to the
/// wall clock, timing every tick into a fixed-size histogram.

#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <thread>
#include <type_traits>
#include <utility>

#include <lumbricus/core/error.hpp>
#include <lumbricus/integration/concepts.hpp>
#include <lumbricus/integration/fused_rk.hpp>
#include <lumbricus/integration/sampled.hpp>
#include <lumbricus/integration/simulate.hpp>
#include <lumbricus/integration/system.hpp>

namespace lumbricus {

/// @brief Summary of tick compute times [s] (see TickStatistics for the accuracy).
struct TickSummary {
  std::uint64_t count = 0;  ///< number of timed ticks
  double mean = 0.0;        ///< mean compute time [s] (exact, from the sum of the samples)
  double min = 0.0;         ///< shortest tick [s] (exact)
  double p50 = 0.0;         ///< median [s] (histogram estimate)
  double p99 = 0.0;         ///< 99th percentile [s] (histogram estimate)
  double max = 0.0;         ///< longest tick [s] (exact)
};

/// @brief Tick compute-time statistics in constant memory: no allocation, ever.
///
/// Samples are integer nanoseconds. They go into a log-linear histogram (the scheme of
/// HdrHistogram): values below 2^SubBits ns each have their own bin; above, every octave
/// [2^e, 2^(e+1)) is split into 2^(SubBits-1) equal bins. A bin is therefore at most
/// 2^-(SubBits-1) of its lower edge wide, and a percentile reported at the bin's midpoint is
/// within half of that of the true sample quantile: with the default SubBits = 6, within
/// +-1.6 % (and exact below 64 ns). Samples of 2^(MaxOctave+1) ns or more (137 s by default)
/// go to one overflow bin, reported as the (exact) max. The default histogram has 1057 bins,
/// 8.5 KB, held in a std::array. Mean, min and max are exact. Recording a sample
/// is a bit_width, a shift and an increment: a few nanoseconds.
///
/// @tparam SubBits log2 of the exactly-resolved range; 2^(SubBits-1) bins per octave above it
/// @tparam MaxOctave log2 of the largest sample [ns] resolved by the histogram
template <int SubBits = 6, int MaxOctave = 36>
class TickStatistics {
  static_assert(SubBits >= 1 && SubBits < MaxOctave && MaxOctave < 63,
                "TickStatistics needs 1 <= SubBits < MaxOctave < 63");

 public:
  /// @brief Number of histogram bins (fixed at compile time; the histogram is a std::array).
  static constexpr int bin_count = (MaxOctave - SubBits + 3) * (1 << (SubBits - 1)) + 1;
  /// @brief Worst-case relative error of a reported percentile (half a bin).
  static constexpr double relative_accuracy = 1.0 / double(1 << SubBits);

  /// @brief Records one sample of `ns` nanoseconds.
  void record(std::uint64_t ns) noexcept {
    ++counts_[static_cast<std::size_t>(bin_of(ns))];
    ++count_;
    sum_ += ns;
    if (ns < min_) min_ = ns;
    if (ns > max_) max_ = ns;
  }
  /// @brief Forgets every sample.
  void clear() noexcept {
    counts_.fill(0);
    count_ = 0;
    sum_ = 0;
    min_ = std::numeric_limits<std::uint64_t>::max();
    max_ = 0;
  }
  /// @brief Number of samples.
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  /// @brief Mean sample [s] (0 without samples).
  [[nodiscard]] double mean() const noexcept {
    return count_ ? 1e-9 * double(sum_) / double(count_) : 0.0;
  }
  /// @brief Shortest sample [s] (0 without samples).
  [[nodiscard]] double min() const noexcept { return count_ ? 1e-9 * double(min_) : 0.0; }
  /// @brief Longest sample [s] (0 without samples).
  [[nodiscard]] double max() const noexcept { return 1e-9 * double(max_); }
  /// @brief The q-quantile (q in [0, 1]) [s]: the midpoint of the bin holding the
  /// ceil(q n)-th smallest sample, clamped to [min, max]; 0 without samples.
  [[nodiscard]] double quantile(double q) const noexcept {
    if (count_ == 0) return 0.0;
    q = q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
    auto rank = static_cast<std::uint64_t>(std::ceil(q * double(count_)));
    if (rank < 1) rank = 1;
    std::uint64_t seen = 0;
    for (int b = 0; b < bin_count; ++b) {
      seen += counts_[static_cast<std::size_t>(b)];
      if (seen >= rank) {
        double mid = bin_midpoint(b);
        if (mid < double(min_)) mid = double(min_);
        if (mid > double(max_)) mid = double(max_);
        return 1e-9 * mid;
      }
    }
    return max();
  }
  /// @brief Count, mean, min, p50, p99 and max [s].
  [[nodiscard]] TickSummary summary() const noexcept {
    return TickSummary{count_, mean(), min(), quantile(0.5), quantile(0.99), max()};
  }

  /// @brief Histogram bin of a sample [ns] (exposed for tests).
  static constexpr int bin_of(std::uint64_t ns) noexcept {
    constexpr std::uint64_t exact = std::uint64_t{1} << SubBits;
    constexpr std::uint64_t limit = std::uint64_t{1} << (MaxOctave + 1);
    if (ns < exact) return static_cast<int>(ns);
    if (ns >= limit) return bin_count - 1;
    const int e = static_cast<int>(std::bit_width(ns)) - 1;  // 2^e <= ns < 2^(e+1), e >= SubBits
    const int shift = e - (SubBits - 1);
    const auto top = static_cast<int>(ns >> shift);  // in [2^(SubBits-1), 2^SubBits)
    return shift * (1 << (SubBits - 1)) + top;
  }
  /// @brief Lower edge of a bin [ns].
  static constexpr double bin_lower(int b) noexcept {
    constexpr int half = 1 << (SubBits - 1);
    if (b < 2 * half) return double(b);
    const int shift = b / half - 1;
    const int top = b % half + half;
    return double(top) * double(std::uint64_t{1} << shift);
  }
  /// @brief Width of a bin [ns].
  static constexpr double bin_width(int b) noexcept {
    constexpr int half = 1 << (SubBits - 1);
    if (b < 2 * half) return 1.0;
    return double(std::uint64_t{1} << (b / half - 1));
  }

 private:
  double bin_midpoint(int b) const noexcept {
    // Exact bins hold one integer value; the others report their centre; overflow the max.
    if (b == bin_count - 1) return double(max_);
    return b < (1 << SubBits) ? double(b) : bin_lower(b) + 0.5 * bin_width(b);
  }

  std::array<std::uint64_t, static_cast<std::size_t>(bin_count)> counts_{};
  std::uint64_t count_ = 0;
  std::uint64_t sum_ = 0;
  std::uint64_t min_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_ = 0;
};

/// @brief Options of the real-time loop.
struct RealtimeOptions {
  /// Tick length = integration step [s] (1 kHz by default): positive and finite, and at most
  /// RealtimeLoop::max_paced_tick when paced.
  double tick = 1e-3;
  /// Sample period of the controller [s], its own rate independent of the tick; 0 (default):
  /// one sample per tick. Sample instants t_0 + j T that fall inside a tick split it: the
  /// stepper steps to the instant, the controller is called there, the step goes on.
  double sample_period = 0.0;
  /// Pace the loop to the wall clock (sleep until each tick's deadline, std::chrono::
  /// steady_clock) instead of running as fast as possible.
  bool paced = false;
  /// Time every tick's compute (controller + step + normalise + check + observer). Costs one
  /// steady_clock read per tick unpaced, two paced.
  bool measure = true;
  /// Run Model::check on the state after every tick (throws simulation_error).
  bool check_state = true;
  /// Quaternion drift from unit norm after which the state is renormalised (Model::normalize).
  double normalize_tolerance = 1e-12;
};

/// @brief What one RealtimeLoop::run did.
struct RealtimeReport {
  std::uint64_t ticks = 0;      ///< ticks run
  std::uint64_t overruns = 0;   ///< paced: ticks that finished after the next tick's deadline
  double wall_time = 0.0;       ///< wall-clock duration of the run [s]
  double simulated_time = 0.0;  ///< model time advanced [s]
  /// simulated_time / wall_time (1 when paced without overruns, >> 1 unpaced)
  double real_time_factor = 0.0;
  TickSummary compute;  ///< tick compute times of this run [s]
};

/// @brief A fixed-tick integration loop of a model under a feedback controller.
///
/// Every tick k (t_k = t_0 + k h, h = options.tick):
///  1. f_k = controller(t_k, x_k) (called exactly once per tick; its forces [N] are held
///     constant over the tick, a zero-order hold as in a digital controller);
///  2. x_{k+1} = one step of `Stepper` from t_k to t_{k+1} with f_k held;
/// With options.sample_period = T > 0 the controller runs at its own rate instead: it is
/// called exactly once at every sample instant s_j = t_0 + j T (j = 0, 1, ...) with x(s_j), and
/// its output is held until s_{j+1}; a tick containing sample instants is stepped to each of
/// them in turn (so with T a multiple of h the ticks are not split, and with T = h this is the
/// per-tick controller above, bit for bit). The controller may keep a state.
///  3. Model::normalize (quaternion attitude), then Model::check (if enabled);
///  4. observer(x_{k+1}, t_{k+1}), or observer(x_{k+1}, t_{k+1}, f_k) if it takes three
///     arguments.
/// The time of tick k is computed as t_0 + k h (no accumulated round-off), and the step is
/// taken exactly like simulate() takes it with a plain stepper, so the loop reproduces
/// simulate() with the same stepper and dt bit for bit under a constant controller.
///
/// Paced, tick k+1 starts at the wall-clock deadline T_0 + (k+1) h (absolute schedule,
/// std::chrono::steady_clock, std::this_thread::sleep_until): a tick that ends after its
/// successor's deadline counts one overrun, and the loop then runs without sleeping until it
/// has caught up (model time stays locked to wall time on average).
///
/// Nothing on the hot path allocates, throws (unless check() fails) or calls through a
/// pointer: the controller, observer and stepper are template parameters, the statistics are a
/// fixed-size histogram member. The model is held by reference and must outlive the loop.
///
/// @tparam Model a ForcedModel (core/model_concept.hpp): a SwimmingModel, an
/// ActuatedModel, or anything with state_type, scalar_type, force_type, make_state(),
/// derivative(x, f, dxdt) or derivative(x, f, dxdt, t), normalize(x, tol) and check(x, t)
/// @tparam Stepper a fixed-step odeint stepper (rk4 by default; euler, or an error stepper
/// such as dopri5 used with fixed steps); adaptive and dense-output steppers are rejected
/// @tparam Load an external body-frame load tau_ext(t, x) [N, N m] added beside the thrusters
/// (NoLoad by default), evaluated inside the step like the model
template <ForcedModel Model, class Stepper = steppers::rk4<Model>, class Load = NoLoad>
class RealtimeLoop {
  static_assert(
      std::is_base_of_v<boost::numeric::odeint::stepper_tag, typename Stepper::stepper_category>,
      "RealtimeLoop needs a fixed-step odeint stepper (rk4, euler, or an error stepper such as "
      "dopri5 used plainly); a controlled or dense-output stepper cannot keep a fixed tick");

 public:
  /// The model's state type.
  using state_type = typename Model::state_type;
  /// The model's scalar (value and time) type.
  using scalar_type = typename Model::scalar_type;
  /// Thrust forces [N].
  using force_type = typename Model::force_type;
  /// The statistics type.
  using statistics_type = TickStatistics<>;

  /// @brief The longest tick a paced loop takes [s]: an eighth of steady_clock's range (about
  /// 36 years in nanoseconds), so that the deadlines stay representable.
  static constexpr double max_paced_tick = 1.15e9;

  /// @param model the swimming model (held by reference, must outlive the loop)
  /// @param x0 initial state, @param t0 initial time [s]
  /// @param options tick, pacing, measurement; @param stepper the stepper (its state persists
  /// across ticks and runs); @param load the external load policy, callable (t, x) -> Vector6
  /// @throws invalid_parameter naming "tick" (not positive and finite, or above max_paced_tick
  /// when paced) or "sample_period" for a bad option, or "x0" when
  /// the start state fails Model::check() (non-finite, singular attitude), with check()'s message
  explicit RealtimeLoop(const Model& model, const state_type& x0 = Model::make_state(),
                        scalar_type t0 = scalar_type(0), const RealtimeOptions& options = {},
                        Stepper stepper = Stepper{}, Load load = Load{})
      : model_(&model), options_(options), stepper_(std::move(stepper)), load_(std::move(load)) {
    if (!(options_.tick > 0.0) || !std::isfinite(options_.tick))
      throw invalid_parameter("tick", "must be positive and finite (got " +
                                          detail::to_string_value(options_.tick) + ")");
    if (options_.paced && !(options_.tick <= max_paced_tick))
      throw invalid_parameter("tick", "must be at most " + detail::to_string_value(max_paced_tick) +
                                          " s when paced (the deadlines are steady_clock times, "
                                          "about 292 years of nanoseconds; got " +
                                          detail::to_string_value(options_.tick) + " s)");
    if (!(options_.sample_period >= 0.0) || !std::isfinite(options_.sample_period))
      throw invalid_parameter("sample_period",
                              "must be >= 0 and finite (0: one sample per tick; got " +
                                  detail::to_string_value(options_.sample_period) + ")");
    reset(x0, t0);
  }

  /// @brief Refused: the loop holds the model by reference, and a temporary model would be
  /// destroyed at the end of the declaration (a dangling reference). Keep the model in a
  /// variable that outlives the loop.
  explicit RealtimeLoop(const Model&& model, const state_type& x0 = Model::make_state(),
                        scalar_type t0 = scalar_type(0), const RealtimeOptions& options = {},
                        Stepper stepper = Stepper{}, Load load = Load{}) = delete;

  /// @brief Restarts at (x0, t0): tick and overrun counters and statistics are cleared.
  /// @throws invalid_parameter naming "x0" when x0 fails Model::check() (a bad argument, not a
  /// failed simulation: nothing has run), with check()'s message
  void reset(const state_type& x0, scalar_type t0 = scalar_type(0)) {
    try {
      Model::check(x0, detail::value_of(t0));
    } catch (const simulation_error& e) {
      throw invalid_parameter("x0", e.what());
    }
    x_ = x0;
    t0_ = t0;
    t_ = t0;
    tick_ = 0;
    sample_ = 0;
    overruns_ = 0;
    held_.setZero();
    stats_.clear();
  }

  /// @brief Runs `ticks` ticks. @param ticks number of ticks; @param controller callable (t, const
  /// state_type&) -> force_type [N]; @param observer callable (x, t) or (x, t, forces), called
  /// after each tick.
  /// @throws simulation_error from Model::check (the loop's state is then the failed one).
  template <class Controller, class Observer = NullObserver>
  RealtimeReport run(std::uint64_t ticks, Controller&& controller, Observer&& observer = {}) {
    using clock = std::chrono::steady_clock;
    const std::uint64_t overruns0 = overruns_;
    const bool measure = options_.measure;
    stats_.clear();
    const scalar_type t_start = t_;
    const auto wall0 = clock::now();
    // The clock's period for pacing only: an unpaced loop may run ticks longer than the clock's
    // range (~292 years of nanoseconds), whose conversion would overflow.
    const auto period = options_.paced ? std::chrono::duration_cast<clock::duration>(
                                             std::chrono::duration<double>(options_.tick))
                                       : clock::duration::zero();
    auto before = wall0;
    for (std::uint64_t k = 0; k < ticks; ++k) {
      tick_once(controller, observer);
      if (options_.paced) {
        const auto deadline = wall0 + static_cast<clock::rep>(k + 1) * period;
        const auto done = clock::now();
        if (measure) record(before, done);
        if (done > deadline) {
          ++overruns_;
        } else {
          std::this_thread::sleep_until(deadline);
        }
        if (measure) before = clock::now();
      } else if (measure) {
        const auto done = clock::now();
        record(before, done);
        before = done;
      }
    }
    const double wall = std::chrono::duration<double>(clock::now() - wall0).count();
    RealtimeReport rep;
    rep.ticks = ticks;
    rep.overruns = overruns_ - overruns0;
    rep.wall_time = wall;
    rep.simulated_time = detail::value_of(t_ - t_start);
    rep.real_time_factor = wall > 0.0 ? rep.simulated_time / wall : 0.0;
    rep.compute = stats_.summary();
    return rep;
  }

  /// @brief One tick, untimed and unpaced (for callers that run their own clock).
  template <class Controller, class Observer = NullObserver>
  void step(Controller&& controller, Observer&& observer = {}) {
    tick_once(controller, observer);
  }

  /// @brief Current state.
  [[nodiscard]] const state_type& state() const noexcept { return x_; }
  /// @brief Current model time [s].
  [[nodiscard]] const scalar_type& time() const noexcept { return t_; }
  /// @brief The forces held over the last tick [N] (zero before the first).
  [[nodiscard]] const force_type& forces() const noexcept { return held_; }
  /// @brief Ticks since construction / reset().
  [[nodiscard]] std::uint64_t ticks() const noexcept { return tick_; }
  /// @brief Controller calls (samples) since construction / reset().
  [[nodiscard]] std::uint64_t samples() const noexcept {
    return options_.sample_period > 0.0 ? sample_ : tick_;
  }
  /// @brief Overruns since construction / reset() (paced runs only).
  [[nodiscard]] std::uint64_t overruns() const noexcept { return overruns_; }
  /// @brief Tick compute-time statistics of the last run() (cleared when a run starts).
  [[nodiscard]] const statistics_type& statistics() const noexcept { return stats_; }
  /// @brief The model.
  [[nodiscard]] const Model& model() const noexcept { return *model_; }
  /// @brief The options.
  [[nodiscard]] const RealtimeOptions& options() const noexcept { return options_; }
  /// @brief The stepper.
  [[nodiscard]] Stepper& stepper() noexcept { return stepper_; }

 private:
  // The external load by reference (the system is rebuilt every tick; the load is not copied).
  struct LoadRef {
    const Load* l;
    template <class S, class X>
    Vector6<scalar_type> operator()(const S& t, const X& x) const {
      return (*l)(t, x);
    }
  };
  using LoadRefType = std::conditional_t<std::is_same_v<Load, NoLoad>, NoLoad, LoadRef>;

  template <class Controller, class Observer>
  void tick_once(Controller& controller, Observer& observer) {
    System<Model, HeldInput<force_type>, LoadRefType> sys(*model_, HeldInput<force_type>{&held_},
                                                          load_ref());
    ++tick_;
    const scalar_type t_next = t0_ + scalar_type(static_cast<double>(tick_) * options_.tick);
    if (options_.sample_period > 0.0) {
      sample_within(controller, sys, t_next);
    } else {
      held_ = controller(t_, static_cast<const state_type&>(x_));
    }
    stepper_.do_step(std::ref(sys), x_, t_, scalar_type(t_next - t_));
    t_ = t_next;
    Model::normalize(x_, options_.normalize_tolerance);
    if (options_.check_state) Model::check(x_, detail::value_of(t_));
    auto& obs = static_cast<std::unwrap_reference_t<std::remove_reference_t<Observer>>&>(observer);
    if constexpr (std::is_invocable_v<decltype(obs), const state_type&, const scalar_type&,
                                      const force_type&>) {
      obs(static_cast<const state_type&>(x_), static_cast<const scalar_type&>(t_),
          static_cast<const force_type&>(held_));
    } else {
      obs(static_cast<const state_type&>(x_), static_cast<const scalar_type&>(t_));
    }
  }

  // The sample instants within [t_, t_next): step to each, call the controller there. An
  // instant within 1e-9 of a tick of the tick's end belongs to the next tick. Out of line: the
  // fused steppers inline their whole step into the caller, and a second copy of it in the
  // tick slowed the plain tick (quaternion p99 162 -> 190 ns).
  template <class Controller, class Sys>
  [[gnu::noinline]] void sample_within(Controller& controller, Sys& sys,
                                       const scalar_type& t_next) {
    const double T = options_.sample_period;
    const double tol = 1e-9 * options_.tick;
    for (;;) {
      const scalar_type ts = t0_ + scalar_type(static_cast<double>(sample_) * T);
      if (!(detail::value_of(ts) < detail::value_of(t_next) - tol)) break;
      if (detail::value_of(ts) > detail::value_of(t_) + tol) {
        stepper_.do_step(std::ref(sys), x_, t_, scalar_type(ts - t_));
        t_ = ts;
        Model::normalize(x_, options_.normalize_tolerance);
      }
      held_ = controller(t_, static_cast<const state_type&>(x_));
      ++sample_;
    }
  }

  template <class TimePoint>
  void record(const TimePoint& a, const TimePoint& b) noexcept {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
    const auto v = static_cast<std::uint64_t>(ns > 0 ? ns : 0);
    stats_.record(v);
  }

  LoadRefType load_ref() const {
    if constexpr (std::is_same_v<Load, NoLoad>) {
      return NoLoad{};
    } else {
      return LoadRef{&load_};
    }
  }

  const Model* model_;
  RealtimeOptions options_;
  Stepper stepper_;
  Load load_;
  state_type x_;
  scalar_type t0_{0}, t_{0};
  std::uint64_t tick_ = 0, sample_ = 0, overruns_ = 0;
  force_type held_ = force_type::Zero();
  statistics_type stats_;
};

}  // namespace lumbricus
