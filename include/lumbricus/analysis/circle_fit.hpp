#pragma once
/// @file
/// @brief Least-squares circle through a planar path (the steady turning circle of a run).

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief A fitted circle: centre [m], diameter [m] and the RMS radial residual [m].
struct CircleFit {
  double center_x = 0;      ///< centre, first plane coordinate [m]
  double center_y = 0;      ///< centre, second plane coordinate [m]
  double diameter = 0;      ///< [m]; infinite for a straight path
  double rms_residual = 0;  ///< RMS of (distance to centre - radius) [m]
  bool valid = false;       ///< false if the points are (nearly) collinear or too few
};

/// @brief Algebraic (Kasa) least-squares circle through points (x_i, y_i) [m]: minimises
/// sum (x^2 + y^2 + D x + E y + F)^2, centre (-D/2, -E/2), radius sqrt(D^2/4 + E^2/4 - F).
/// Exact for points on a circle; `valid` is false for fewer than 3 points or a straight line.
inline CircleFit fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  CircleFit c;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return c;
  // Centre the data for conditioning.
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(n);
  my /= double(n);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, std::hypot(x[i] - mx, y[i] - my));
  if (!(scale > 0)) return c;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = (x[i] - mx) / scale, yi = (y[i] - my) / scale;
    const Eigen::Vector3d row(xi, yi, 1.0);
    A += row * row.transpose();
    b -= row * (xi * xi + yi * yi);
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  if (!(sv(2) > 1e-10 * sv(0))) return c;
  const Eigen::Vector3d s = svd.solve(b);
  const double cx = -s(0) / 2, cy = -s(1) / 2;
  const double r2 = cx * cx + cy * cy - s(2);
  if (!(r2 > 0)) return c;
  const double r = std::sqrt(r2);
  if (r > 1e6) return c;  // straight, numerically
  double res = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::hypot((x[i] - mx) / scale - cx, (y[i] - my) / scale - cy) - r;
    res += d * d;
  }
  c.center_x = mx + cx * scale;
  c.center_y = my + cy * scale;
  c.diameter = 2 * r * scale;
  c.rms_residual = std::sqrt(res / double(n)) * scale;
  c.valid = true;
  return c;
}

}  // namespace lumbricus
