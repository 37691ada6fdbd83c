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

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace {

constexpr int exit_usage = 2;
constexpr int exit_io = 1;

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
  --dl METRES                  axial stroke of one segment per actuation (default 0.02773)
  --dt SECONDS                 duration of one actuation (default 1)
  --actuations COUNT           actuations to simulate (default N / gcd(N, NR): the shortest
                               whole number of actuations after which the schedule repeats,
                               one period T = (N / NR) dt when NR divides N)
  --efficiency E               stroke efficiency in (0, 1], the fraction of each ideal stroke
                               that becomes progress (default 1, ideal; the paper's experiment
                               fits 0.385864)
  --samples-per-actuation S    CSV rows per actuation, servo motion follows a cosine ramp
                               (default 10)
  --csv FILE                   write t,head,tail,mean [s, m, m, m] to FILE
  --help                       print this help and exit

Output: "period: T s", "average speed: V m/s", "average speed [cm/s]: V", and a few more lines.
Exit codes: 0 success, 2 bad arguments (one line on stderr naming the flag), 1 file error.
)";

struct UsageError {
  std::string flag;
  std::string message;
};

// Names of the library's gait parameters as the command line spells them.
std::string flag_of_parameter(const std::string& parameter) {
  static const std::map<std::string, std::string> flags{
      {"N", "--segments"}, {"k", "--modules"}, {"nA", "--anchoring"},         {"nR", "--relaxing"},
      {"dl", "--dl"},      {"dt", "--dt"},     {"efficiency", "--efficiency"}};
  const auto it = flags.find(parameter);
  return it == flags.end() ? parameter : it->second;
}

std::int64_t parse_count(const std::string& flag, const std::string& text) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 1)
    throw UsageError{flag, "must be a positive integer (got '" + text + "')"};
  return value;
}

int parse_int(const std::string& flag, const std::string& text) {
  const std::int64_t value = parse_count(flag, text);
  if (value > 1000000) throw UsageError{flag, "must be at most 1000000 (got '" + text + "')"};
  return static_cast<int>(value);
}

double parse_positive(const std::string& flag, const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    throw UsageError{flag, "is out of range (got '" + text + "')"};
  if (ec != std::errc() || ptr != end || text.empty())
    throw UsageError{flag, "must be a number (got '" + text + "')"};
  if (!std::isfinite(value)) throw UsageError{flag, "must be finite (got '" + text + "')"};
  if (!(value > 0.0)) throw UsageError{flag, "must be positive (got '" + text + "')"};
  return value;
}

struct Options {
  std::map<std::string, std::string> values;
  bool help = false;
};

Options parse_arguments(int argc, char** argv) {
  static const std::map<std::string, bool> known{
      {"--segments", true},   {"--modules", true},    {"--anchoring", true},
      {"--relaxing", true},   {"--dl", true},         {"--dt", true},
      {"--actuations", true}, {"--efficiency", true}, {"--samples-per-actuation", true},
      {"--csv", true}};
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      options.help = true;
      continue;
    }
    std::optional<std::string> value;
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (known.find(arg) == known.end())
      throw UsageError{arg, arg.rfind("-", 0) == 0 ? "unknown flag (see --help)"
                                                   : "unexpected argument (see --help)"};
    if (!value) {
      if (i + 1 >= argc) throw UsageError{arg, "missing value"};
      value = argv[++i];
    }
    options.values[arg] = *value;
  }
  return options;
}

const std::string& required(const Options& options, const std::string& flag) {
  const auto it = options.values.find(flag);
  if (it == options.values.end()) throw UsageError{flag, "is required (see --help)"};
  return it->second;
}

double optional_positive(const Options& options, const std::string& flag, double fallback) {
  const auto it = options.values.find(flag);
  return it == options.values.end() ? fallback : parse_positive(flag, it->second);
}

int run(int argc, char** argv) {
  const Options options = parse_arguments(argc, argv);
  if (options.help) {
    std::cout << usage;
    return 0;
  }
  const int N = parse_int("--segments", required(options, "--segments"));
  const int k = parse_int("--modules", required(options, "--modules"));
  const int nA = parse_int("--anchoring", required(options, "--anchoring"));
  const int nR = parse_int("--relaxing", required(options, "--relaxing"));
  const double dl = optional_positive(options, "--dl", lumbricus::fang2021_gait::stroke);
  const double dt = optional_positive(options, "--dt", lumbricus::fang2021_gait::actuation_time);
  const double efficiency = optional_positive(options, "--efficiency", 1.0);
  if (efficiency > 1.0)
    throw UsageError{"--efficiency",
                     "must be in (0, 1] (got '" + options.values.at("--efficiency") + "')"};

  // Gait rules and numbers are validated by the library; its errors name the parameter.
  std::optional<lumbricus::GaitKinematics<double>> kinematics;
  try {
    kinematics.emplace(lumbricus::GaitParameters(N, k, nA, nR), dl, dt, efficiency);
  } catch (const lumbricus::invalid_parameter& e) {
    const std::string what = e.what();
    throw UsageError{flag_of_parameter(e.parameter()), what.substr(what.find(": ") + 2)};
  }

  std::int64_t actuations = kinematics->schedule().actuations_per_cycle();
  if (const auto it = options.values.find("--actuations"); it != options.values.end())
    actuations = parse_count("--actuations", it->second);
  std::int64_t samples = 10;
  if (const auto it = options.values.find("--samples-per-actuation"); it != options.values.end())
    samples = parse_count("--samples-per-actuation", it->second);
  if (actuations > 100000000 / samples)
    throw UsageError{"--actuations", "times --samples-per-actuation must be at most 1e8 rows"};

  if (const auto it = options.values.find("--csv"); it != options.values.end()) {
    std::ofstream csv(it->second);
    if (!csv) {
      std::cerr << "crawl: --csv: cannot open '" << it->second << "' for writing\n";
      return exit_io;
    }
    csv << "t,head,tail,mean\n" << std::setprecision(12);
    const std::int64_t rows = actuations * samples;
    for (std::int64_t i = 0; i <= rows; ++i) {
      const double t = dt * static_cast<double>(i) / static_cast<double>(samples);
      const lumbricus::CrawlSample<double> s = kinematics->sample(t);
      csv << s.t << ',' << s.head << ',' << s.tail << ',' << s.mean << '\n';
    }
    if (!csv) {
      std::cerr << "crawl: --csv: writing '" << it->second << "' failed\n";
      return exit_io;
    }
  }

  const double end_time = dt * static_cast<double>(actuations);
  const lumbricus::CrawlSample<double> end = kinematics->sample(end_time);
  std::cout << std::setprecision(10);
  std::cout << "gait: N = " << N << ", k = " << k << ", nA = " << nA << ", nR = " << nR << '\n';
  std::cout << "period: " << kinematics->period() << " s\n";
  std::cout << "average speed: " << kinematics->average_speed() << " m/s\n";
  std::cout << "average speed [cm/s]: " << 100.0 * kinematics->average_speed() << '\n';
  std::cout << "ideal speed (Eq. 11) [m/s]: " << kinematics->ideal_speed() << '\n';
  std::cout << "efficiency: " << efficiency << '\n';
  std::cout << "actuations: " << actuations << " (" << end_time << " s)\n";
  std::cout << "displacement at the end [m]: head " << end.head << ", tail " << end.tail
            << ", mean " << end.mean << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "crawl: " << e.flag << ": " << e.message << '\n';
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "crawl: " << e.what() << '\n';
    return exit_usage;
  }
}
