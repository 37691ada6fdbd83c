#pragma once
// The paper's swimming results (Fig. 12) recomputed with lumbricus, shared by the Fig. 12
// examples and the showcase.

#include <string>
#include <vector>

#include "swim.hpp"
#include "table.hpp"

namespace paper {

using D = lumbricus::presets::Fang2021Data;

/// The circle manoeuvre of Fig. 12(a, b): F_L = 10 N, F_R = -5 N from rest, 120 s.
inline swim::Summary circle(const std::string& model, const std::string& csv = "") {
  swim::Options o;
  o.thrust = {D::circle_F_L, D::circle_F_R, 0, 0};
  o.duration = 120.0;
  o.dt = 0.01;
  o.csv = csv;
  return *swim::run_named(model, o);
}

/// The forward run of Fig. 12(c): F_L = F_R = 0.3 N (0.6 N in all), 60 s.
inline swim::Summary forward(const std::string& csv = "") {
  swim::Options o;
  o.thrust = {D::forward_force / 2, D::forward_force / 2, 0, 0};
  o.duration = 60.0;
  o.csv = csv;
  return *swim::run_named("surge", o);
}

/// The sinking run of Fig. 12(d): F_F = F_B = 1 N (2 N in all), 60 s.
inline swim::Summary sinking(const std::string& csv = "") {
  swim::Options o;
  o.thrust = {0, 0, D::sinking_force / 2, D::sinking_force / 2};
  o.duration = 60.0;
  o.csv = csv;
  return *swim::run_named("heave", o);
}

/// Table rows for Fig. 12.
inline std::vector<table::Row> fig12_rows(const std::string& csv_prefix = "") {
  auto path = [&](const char* n) { return csv_prefix.empty() ? std::string() : csv_prefix + n; };
  const auto sy = circle("surge-yaw", path("fig12ab_surge_yaw.csv"));
  const auto pl = circle("planar", path("fig12ab_planar.csv"));
  const auto sd = circle("six-dof", path("fig12ab_six_dof.csv"));
  const auto fw = forward(path("fig12c_forward.csv"));
  const auto sk = sinking(path("fig12d_sinking.csv"));
  return {
      {"Fig. 12a circle diameter, SurgeYaw (Eq. 4)", D::circle_diameter, sy.circle.diameter, "m",
       "ODE45; CFD gave 1.756 m"},
      {"Fig. 12b tangential speed, SurgeYaw (Eq. 4)", D::circle_speed, sy.speed, "m/s",
       "ODE45; CFD gave 0.855 m/s"},
      {"Fig. 12a circle diameter, Planar (Eq. 2-3)", D::circle_diameter, pl.circle.diameter, "m",
       "sway + Munk moment: a tighter, slower turn"},
      {"Fig. 12b tangential speed, Planar (Eq. 2-3)", D::circle_speed, pl.speed, "m/s", ""},
      {"Fig. 12a circle diameter, SixDof (Eq. 1)", D::circle_diameter, sd.circle.diameter, "m",
       "= Planar: the run stays in the plane"},
      {"Fig. 12c forward speed, 0.6 N (Eq. 6)", D::forward_speed, fw.speed, "m/s", "ODE45"},
      {"Fig. 12d sinking speed, 2 N (Eq. 10)", D::sinking_speed, sk.speed, "m/s",
       "ODE45; CFD gave 0.251 m/s"},
  };
}

}  // namespace paper
