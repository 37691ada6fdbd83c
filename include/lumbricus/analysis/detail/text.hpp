#pragma once
/// @file
/// @brief Internals of the analysis messages: the names of the velocities (u ... r) and loads
/// (X ... N) by DOF index, and numbers in %g.

#include <cstdio>
#include <string>

namespace lumbricus::analysis::detail {

inline const char* velocity_name(int k) {
  static constexpr const char* names[6] = {"u", "v", "w", "p", "q", "r"};
  return names[k];
}
inline const char* load_name(int k) {
  static constexpr const char* names[6] = {"X", "Y", "Z", "K", "M", "N"};
  return names[k];
}

inline std::string fmt(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

template <class Vec>
std::string fmt_vec(const Vec& v) {
  std::string s;
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v(i));
  return s;
}
}  // namespace lumbricus::analysis::detail
