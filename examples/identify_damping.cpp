// Identification of the damping coefficients from steady-state trials (linear least squares),
// starting with the paper's three ODE45 results (Fig. 12):
//   forward  F_L + F_R = 0.6 N       -> 0.374 m/s
//   sinking  F_F + F_B = 2 N         -> 0.234 m/s
//   circle   F_L = 10 N, F_R = -5 N  -> 1.079 m/s on a 1.733 m diameter
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <lumbricus/analysis.hpp>
#include <lumbricus/lumbricus.hpp>

#include "support/cli.hpp"

using namespace lumbricus;
using namespace lumbricus::analysis;
using D = presets::Fang2021Data;

namespace {

void report(const char* title, const IdentificationResult& r, const Damping<double>* reference) {
  std::printf("\n%s\n", title);
  if (!r.ok()) {
    std::printf("  refused (%s): %s\n", std::string(to_string(r.status)).c_str(),
                r.message.c_str());
    return;
  }
  std::printf("  %-8s %14s %14s %12s %12s\n", "coef", "identified", "reference", "rel. diff",
              "std. error");
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const double v = r.values(static_cast<Eigen::Index>(i));
    const double ref = reference ? reference->get(r.names[i]) : 0.0;
    std::printf("  %-8s %14.8g %14.8g %12.3g %12.3g\n", r.names[i].c_str(), v, ref,
                reference && ref != 0 ? (v - ref) / ref : 0.0,
                r.standard_errors(static_cast<Eigen::Index>(i)));
  }
  std::printf(
      "  equations %zu, degrees of freedom %d, rank %d, condition number %.4g (scaled %.4g)\n",
      r.equation_labels.size(), r.degrees_of_freedom, r.rank, r.condition_number,
      r.scaled_condition_number);
  for (std::size_t k = 0; k < r.equation_labels.size(); ++k)
    std::printf("    %-16s residual %11.3e (relative %10.3e)\n", r.equation_labels[k].c_str(),
                r.residuals(static_cast<Eigen::Index>(k)),
                r.relative_residuals(static_cast<Eigen::Index>(k)));
  if (!r.physical) std::printf("  warning: a direct coefficient came out negative (not passive)\n");
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {}, {});  // no flags: anything else is refused
  if (args.help()) {
    std::printf(
        "usage: identify_damping\n\n"
        "Identifies damping coefficients by least squares from steady trials: the paper's\n"
        "three ODE45 results (Fig. 12), synthetic trials with seeded noise, and two problems\n"
        "that are refused with the reason. Takes no arguments.\n"
        "Exit codes: 0 success, 2 bad arguments, 1 failure.\n");
    return 0;
  }
  const auto robot = presets::fang2021();
  const Damping<double> preset = presets::fang2021_damping();
  const SixDof<> prior(robot);  // every trial's equations are rows of the one six-DOF model
  const std::vector<std::string> paper_coefs{"X_uu", "Z_w|w|", "N_r|r|"};

  // 1. The preset's procedure: each coefficient from its own trial (circle: yaw equation only).
  std::vector<SteadyTrial> paper{
      forward_trial(D::forward_force, D::forward_speed),
      sinking_trial(D::sinking_force, D::sinking_speed),
      circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter, false)};
  report("1. paper's three ODE45 results (circle: N equation only) vs presets::fang2021_damping()",
         identify_damping(prior, paper, paper_coefs), &preset);

  // 2. The circle's surge equation too: X_uu is over-determined, the residuals show how
  //    consistent the paper's numbers are (the circle's X_T = 5 N against u = 1.079 m/s).
  paper[2] = circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter, true);
  const auto joint = identify_damping(prior, paper, paper_coefs);
  report("2. the same with the circle's X equation as well (X_uu from two trials)", joint, &preset);

  // 3. Linear + quadratic from synthetic trials at several forces (truth: X_u = 0.9,
  //    Z_w = 2.5 on top of the preset), with 0.2 % seeded speed noise.
  Damping<double> truth = preset;
  truth.X_u = 0.9;
  truth.Z_w = 2.5;
  const auto veh = robot.with_damping(truth);
  std::mt19937 rng(20210101u);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<SteadyTrial> trials;
  for (double F : {0.3, 1.0, 2.5, 5.0, 9.0}) {
    const double u = trim(Surge<>(veh), Vector4<double>(F / 2, F / 2, 0, 0)).nu(0);
    const double w = trim(Heave<>(veh), Vector4<double>(0, 0, F / 2, F / 2)).nu(2);
    trials.push_back(
        forward_trial(F, u * (1 + noise(rng)), "fwd " + std::to_string(F).substr(0, 3)));
    trials.push_back(
        sinking_trial(F, w * (1 + noise(rng)), "sink " + std::to_string(F).substr(0, 3)));
  }
  report("3. linear + quadratic surge and heave from 5 forces each, 0.2 % noise (seed 20210101)",
         identify_damping(prior, trials, {"X_u", "X_uu", "Z_w", "Z_w|w|"}), &truth);

  // 4. Problems that do not determine the coefficients are refused, with the reason.
  report(
      "4a. linear + quadratic surge from the single forward trial",
      identify_damping(prior, std::vector<SteadyTrial>{forward_trial(0.6, 0.374)}, {"X_u", "X_uu"}),
      nullptr);
  report("4b. linear + quadratic surge from two trials at the same speed",
         identify_damping(prior,
                          std::vector<SteadyTrial>{forward_trial(0.6, 0.374, "run 1"),
                                                   forward_trial(0.6, 0.374, "run 2")},
                          {"X_u", "X_uu"}),
         nullptr);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("identify_damping", [&] { return run(argc, argv); });
}
