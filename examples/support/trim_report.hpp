#pragma once
// The text of the maneuver tool's --trim (and of the Python binding's TrimResult.lines): a trim
// result as printable lines. Not part of the library.

#include <complex>
#include <string>
#include <vector>

#include <lumbricus/analysis/detail/text.hpp>
#include <lumbricus/analysis/trim.hpp>

namespace swim {

/// @brief Printable lines of a trim result: u, v, w, p, q, r, and for turning states the
/// diameter, tangential speed, direction and stability; or the reason when there is none.
/// The `maneuver --trim` output.
/// @param r a trim result; @param digits significant digits
template <class Model>
[[nodiscard]] std::vector<std::string> format_trim(const lumbricus::analysis::TrimResult<Model>& r,
                                                   int digits = 6) {
  using lumbricus::analysis::detail::fmt;
  using namespace lumbricus::analysis;
  std::vector<std::string> out;
  if (r.status == TrimStatus::no_steady_state || r.status == TrimStatus::not_converged) {
    out.push_back("no steady state found (" + std::string(to_string(r.status)) + "): " + r.message);
    return out;
  }
  out.push_back("steady state: " + std::string(to_string(r.status)) + " after " +
                std::to_string(r.iterations) +
                " iterations, |nu_dot| = " + fmt(r.residual_norm, 3));
  if (r.status == TrimStatus::not_stationary)
    out.push_back("warning: " + r.message);
  else if (!r.message.empty())
    out.push_back("note: " + r.message);
  out.push_back("u = " + fmt(r.nu(0), digits) + " m/s, v = " + fmt(r.nu(1), digits) +
                " m/s, w = " + fmt(r.nu(2), digits) + " m/s");
  out.push_back("p = " + fmt(r.nu(3), digits) + " rad/s, q = " + fmt(r.nu(4), digits) +
                " rad/s, r = " + fmt(r.nu(5), digits) + " rad/s");
  const TurningState& t = r.turning;
  switch (t.category) {
    case TurnCategory::not_applicable: break;
    case TurnCategory::at_rest: out.push_back("turning: at rest"); break;
    case TurnCategory::straight:
      out.push_back("turning: straight line (diameter infinite), speed = " + fmt(t.speed, digits) +
                    " m/s");
      break;
    case TurnCategory::spinning:
      out.push_back("turning: spinning on the spot to the " + std::string(to_string(t.direction)) +
                    " (diameter 0), r = " + fmt(t.yaw_rate, digits) + " rad/s");
      break;
    case TurnCategory::circle:
      out.push_back("turning: circle to the " + std::string(to_string(t.direction)) +
                    ", diameter = " + fmt(t.diameter, digits) +
                    " m, tangential speed = " + fmt(t.speed, digits) + " m/s");
      break;
  }
  auto eigenvalues = [](const auto& eig) {
    std::string ev;
    for (int i = 0; i < eig.size(); ++i) {
      if (i) ev += ", ";
      const std::complex<double> l = eig(i);
      ev += fmt(l.real(), 4);
      if (l.imag() != 0.0) ev += (l.imag() > 0 ? "+" : "-") + fmt(std::abs(l.imag()), 4) + "i";
    }
    return ev;
  };
  const std::string ev = eigenvalues(r.eigenvalues);
  if (r.attitude_trimmed)
    out.push_back("hydrostatic trim: phi = " + fmt(r.eta(3), digits) +
                  " rad, theta = " + fmt(r.eta(4), digits) +
                  " rad; eigenvalues with the pose stiffness: " + eigenvalues(r.pose_eigenvalues) +
                  " 1/s");
  out.push_back(std::string("stable: ") +
                (r.stability == Stability::stable     ? "yes"
                 : r.stability == Stability::marginal ? "marginal"
                                                      : "no") +
                " (eigenvalues of the velocity Jacobian: " + ev + " 1/s)");
  return out;
}

}  // namespace swim
