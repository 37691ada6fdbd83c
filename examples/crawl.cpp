// crawl: time-resolved in-pipe peristaltic gait kinematics from the command line.
//
//   crawl --segments N --modules K --anchoring NA --relaxing NR [--dl METRES] [--dt SECONDS]
//         [--actuations COUNT] [--efficiency E] [--samples-per-actuation S] [--csv FILE]
//
// Prints the period and the average speed (Eq. (11) of the paper times the stroke efficiency);
// with --csv writes t,head,tail,mean (seconds; metres, displacements from the start, positive
// forward), one row per sample including t = 0. Bad arguments: one line on stderr naming the
// flag, exit code 2.
#include <lumbricus/gait.hpp>
#include <lumbricus/io/csv_file.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>

#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <string>
#include <string_view>

#include "support/cli.hpp"

namespace {

constexpr std::string_view usage =
    R"(usage: crawl --segments N --modules K --anchoring NA --relaxing NR
             [--dl METRES] [--dt SECONDS] [--actuations COUNT] [--efficiency E]
             [--samples-per-actuation S] [--csv FILE]

Kinematics of an in-pipe peristaltic gait (Eq. (11) of Fang, He, Xu and its time-resolved
schedule): N segments, K driving modules, NA anchoring and NR relaxing/contracting segments per
module. Segment 1 is at the head; module m's contracted block starts floor(m N / K) segments
behind the first one; the wave moves NR segments back per actuation.

  --segments N                 total number of segments (N >= K (NA + NR); N = K (NA + NR)
                               is allowed and stands still)
  --modules K                  number of driving modules, >= 1
  --anchoring NA               anchoring segments per module, >= 1
  --relaxing NR                relaxing/contracting segments per module, >= 1
  --dl METRES                  axial stroke of one segment per actuation, at most 1000
                               (default 0.02773)
  --dt SECONDS                 duration of one actuation, at most 1e9 (default 1)
  --actuations COUNT           actuations to simulate (default N / gcd(N, NR): the shortest
                               whole number of actuations after which the schedule repeats,
                               one period T = (N / NR) dt when NR divides N)
  --efficiency E               stroke efficiency in (0, 1], the fraction of each ideal stroke
                               that becomes progress (default 1, ideal; the paper's experiment
                               fits 0.385864)
  --samples-per-actuation S    CSV rows per actuation, servo motion follows a cosine ramp
                               (default 10)
  --csv FILE                   write t,head,tail,mean [s, m, m, m] to FILE (whole rows,
                               flushed at least once a second)
  --help, -h                   print this help and exit

Bounded work: N k times the number of samples (rows + 2) must be at most 2e9.

Output: "period: T s", "average speed: V m/s", "average speed [cm/s]: V", and a few more lines.
Exit codes: 0 success, 2 bad arguments (one line on stderr naming the flag), 1 file error.
)";

// Names of the library's gait parameters as the command line spells them.
const cli::ParameterFlags parameter_flags{
    {"N", "--segments"}, {"k", "--modules"}, {"nA", "--anchoring"},         {"nR", "--relaxing"},
    {"dl", "--dl"},      {"dt", "--dt"},     {"efficiency", "--efficiency"}};

// Work bound: every sample costs O(N k) (the schedule's segments times its modules).
constexpr double max_work = 2e9;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv,
                       {"--segments", "--modules", "--anchoring", "--relaxing", "--dl", "--dt",
                        "--actuations", "--efficiency", "--samples-per-actuation", "--csv"},
                       {});
  if (args.help()) {
    std::cout << usage;
    return 0;
  }
  const auto count = [&](const char* flag, std::int64_t hi) {
    return static_cast<int>(cli::parse_count(flag, args.get(flag), 1, hi));
  };
  const int N = count("--segments", 1000000);
  const int k = count("--modules", 1000000);
  const int nA = count("--anchoring", 1000000);
  const int nR = count("--relaxing", 1000000);
  auto optional_in = [&](const char* flag, double fallback, double hi) {
    if (!args.has(flag)) return fallback;
    const double v = cli::parse_positive(flag, args.get(flag));
    if (v > hi) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "must be at most %g (got '", hi);
      throw cli::UsageError{flag, buf + args.get(flag) + "')"};
    }
    return v;
  };
  const double dl = optional_in("--dl", lumbricus::fang2021_gait::stroke, 1e3);
  const double dt = optional_in("--dt", lumbricus::fang2021_gait::actuation_time, 1e9);
  const double efficiency = optional_in("--efficiency", 1.0, 1.0);

  // Gait rules and numbers are validated by the library; its errors name the parameter, and
  // cli::guarded reports them under the flag's name.
  const lumbricus::GaitKinematics<double> kinematics(lumbricus::GaitParameters(N, k, nA, nR), dl,
                                                     dt, efficiency);

  std::int64_t actuations = kinematics.schedule().actuations_per_cycle();
  if (args.has("--actuations"))
    actuations = cli::parse_count("--actuations", args.get("--actuations"), 1, 1000000000000);
  std::int64_t samples = 10;
  if (args.has("--samples-per-actuation"))
    samples = cli::parse_count("--samples-per-actuation", args.get("--samples-per-actuation"), 1,
                               100000000);
  const bool csv_wanted = args.has("--csv");
  if (csv_wanted && actuations > 100000000 / samples)
    throw cli::UsageError{"--actuations", "times --samples-per-actuation must be at most 1e8 rows"};
  const double rows = csv_wanted ? static_cast<double>(actuations * samples) + 1 : 0.0;
  const double work = (rows + 2) * static_cast<double>(N) * static_cast<double>(k);
  if (work > max_work)
    throw cli::UsageError{"--segments", "times --modules times the samples (" +
                                            std::to_string(work) +
                                            ") exceeds the work bound 2e9 (each sample costs N k)"};
  const double end_time = dt * static_cast<double>(actuations);
  if (!(static_cast<double>(actuations) <= kinematics.max_actuations()))
    throw cli::UsageError{"--actuations", "is beyond the " +
                                              std::to_string(kinematics.max_actuations()) +
                                              " actuations the time resolves"};

  if (csv_wanted) {
    lumbricus::CsvFile csv(args.get("--csv"), "t,head,tail,mean", "--csv");
    lumbricus::CsvRow row;
    const auto total = static_cast<std::int64_t>(rows) - 1;
    for (std::int64_t i = 0; i <= total; ++i) {
      const double t = dt * static_cast<double>(i) / static_cast<double>(samples);
      const lumbricus::CrawlSample<double> s = kinematics.sample(t);
      row.clear();
      csv.row(row.number(s.t).number(s.head).number(s.tail).number(s.mean).view());
    }
    csv.close();
  }

  const lumbricus::CrawlSample<double> end = kinematics.sample(end_time);
  std::cout << std::setprecision(10);
  std::cout << "gait: N = " << N << ", k = " << k << ", nA = " << nA << ", nR = " << nR << '\n';
  std::cout << "period: " << kinematics.period() << " s\n";
  std::cout << "average speed: " << kinematics.average_speed() << " m/s\n";
  std::cout << "average speed [cm/s]: " << 100.0 * kinematics.average_speed() << '\n';
  std::cout << "ideal speed (Eq. 11) [m/s]: " << kinematics.ideal_speed() << '\n';
  std::cout << "efficiency: " << efficiency << '\n';
  std::cout << "actuations: " << actuations << " (" << end_time << " s)\n";
  std::cout << "displacement at the end [m]: head " << end.head << ", tail " << end.tail
            << ", mean " << end.mean << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::guarded(
      "crawl", [&] { return run(argc, argv); }, parameter_flags);
}
