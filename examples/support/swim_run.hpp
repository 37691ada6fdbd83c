#pragma once
// swim::run_model: one streamed run of any swimming or actuated model, shared by swim.cpp (the
// ideal models, every stepper) and swim_actuated.cpp (the actuated ones). Not part of the
// library; include it only from those two sources (each instantiation is costly).
#include "swim.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

namespace swim {
namespace run_detail {

// A number for messages, 4 significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// rk4's amplification factor |R(z)| for z = h lambda.
inline double rk4_amplification(std::complex<double> z) {
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

// The worst |R(h lambda)| over the damped eigenvalues of the state Jacobian at x.
template <class System, class State>
StepStability step_stability(const System& system, const State& x, double h) {
  constexpr int n = State::RowsAtCompileTime;
  Eigen::Matrix<double, n, n> J;
  State f1, f2;
  for (int j = 0; j < n; ++j) {
    const double d = 1e-6 * std::max(1.0, std::abs(x(j)));
    State a = x, b = x;
    a(j) += d;
    b(j) -= d;
    system(a, f1, 0.0);
    system(b, f2, 0.0);
    J.col(j) = (f1 - f2) / (2 * d);
  }
  StepStability out;
  if (!J.allFinite()) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(J), false);
  double worst = 0;
  for (const std::complex<double>& l : es.eigenvalues()) {
    if (!(l.real() < 0)) continue;
    const double a = rk4_amplification(h * l);
    if (a > out.amplification) {
      out.amplification = a;
      worst = std::abs(l);
    }
  }
  out.bound = worst > 0 ? 2.785 / worst : 0;  // rk4's interval on the negative real axis
  return out;
}

}  // namespace run_detail

/// One run of `model` under the constant `command` from rest at the origin with o's initial
/// velocities, stepper, tolerances, step limit and CSV, streamed in constant memory. The CSV
/// appends F_L,F_R,F_F,F_B (delivered thrust) for a model that reports it
/// (ActuatedModel::thrust). AllSteppers: every stepper of the maneuver tool, else rk4 and
/// dopri5 only (fewer instantiations).
template <bool AllSteppers, class Model, class Command>
Summary run_model(const Model& model, const Command& command, const Options& o) {
  using namespace lumbricus;
  using State = typename Model::state_type;
  static constexpr bool reports_thrust =
      requires(const Model& m, const State& x, const Command& c) {
    m.thrust(x, c, 0.0);
  };
  auto system = make_system(model, command);
  Vector6<double> nu0;
  for (int i = 0; i < 6; ++i) nu0(i) = o.initial[static_cast<std::size_t>(i)];
  const State x0 = Model::make_state(Vector6<double>::Zero(), nu0);
  std::unique_ptr<CsvObserver<Model>> csv;
  if (!o.csv.empty())
    csv = std::make_unique<CsvObserver<Model>>(o.csv, &model,
                                               reports_thrust ? ",F_L,F_R,F_F,F_B" : "");
  // Streaming, in constant memory whatever the duration: the last state, the heading and pitch
  // change over the second half (trapezoids of r and q) and at most max_points points of the
  // second half for the circle fit (every stride-th observation).
  const auto n_obs = static_cast<std::size_t>(std::ceil(o.duration / o.dt - 1e-9));
  const std::size_t n = n_obs + 1, half = n / 2;
  constexpr std::size_t max_points = 20000;
  const std::size_t stride = std::max<std::size_t>(1, (n - half + max_points - 1) / max_points);
  struct Stream {
    const Model* m;
    const Command* cmd;
    CsvObserver<Model>* c;
    std::size_t half, stride, index = 0;
    double dpsi = 0, dth = 0, t_prev = 0;
    Vector6<double> nu_prev = Vector6<double>::Zero();
    Vector6<double> eta_first = Vector6<double>::Zero();
    State first{}, last{};
    bool have_first = false;
    std::vector<Vector6<double>> poses;
    void operator()(const State& x, double t) {
      if (c) {
        if constexpr (reports_thrust) {
          const Vector4<double> F = m->thrust(x, *cmd, t);
          c->row(x, t, F.data(), 4);
        } else {
          (*c)(x, t);
        }
      }
      const Vector6<double> nu = Model::velocity(x);
      if (index > half) {
        dpsi += 0.5 * (nu_prev(5) + nu(5)) * (t - t_prev);
        dth += 0.5 * (nu_prev(4) + nu(4)) * (t - t_prev);
      }
      if (index >= half && (index - half) % stride == 0) poses.push_back(Model::pose(x));
      if (index == 1) {
        first = x;
        have_first = true;
      }
      nu_prev = nu;
      t_prev = t;
      last = x;
      ++index;
    }
    void flush() {
      if (c) c->flush();
    }
  } obs{&model, &command, csv.get(), half, stride, 0, 0, 0, 0, {}, {}, {}, {}, false, {}};
  obs.poses.reserve(std::min(max_points + 1, n - half + 1));
  SimulationOptions sim;
  sim.max_steps = o.max_steps;
  const bool rk4 = o.stepper == "rk4";
  auto stability_at = [&](const State& x) { return run_detail::step_stability(system, x, o.dt); };
  SimulationResult<State, double> res;
  try {
    if (rk4) {
      res = simulate(steppers::rk4<Model>{}, system, x0, 0.0, o.duration, o.dt, std::ref(obs), sim);
    } else if (o.stepper == "dopri5") {
      auto s = steppers::make_dense<steppers::dopri5<Model>>(o.atol, o.rtol);
      res = simulate(s, system, x0, 0.0, o.duration, o.dt, std::ref(obs), sim);
    } else {
      bool done = false;
      if constexpr (AllSteppers) {
        done = true;
        if (o.stepper == "cash-karp") {
          auto s = steppers::make_controlled<steppers::cash_karp54<Model>>(o.atol, o.rtol);
          res = simulate(s, system, x0, 0.0, o.duration, o.dt, std::ref(obs), sim);
        } else if (o.stepper == "fehlberg78") {
          auto s = steppers::make_controlled<steppers::fehlberg78<Model>>(o.atol, o.rtol);
          res = simulate(s, system, x0, 0.0, o.duration, o.dt, std::ref(obs), sim);
        } else if (o.stepper == "bulirsch-stoer") {
          steppers::check_tolerances(o.atol, o.rtol);
          steppers::bulirsch_stoer<Model> s(o.atol, o.rtol);
          res = simulate(s, system, x0, 0.0, o.duration, o.dt, std::ref(obs), sim);
        } else {
          done = false;
        }
      }
      if (!done)
        throw lumbricus::invalid_parameter(
            "stepper", "one of " +
                           std::string(AllSteppers ? stepper_names : actuated_stepper_names) +
                           " (got '" + o.stepper + "')");
    }
  } catch (const simulation_error& e) {
    // A blow-up of rk4 is reported as such, not as what it broke first (a NaN, an Euler
    // singularity): the last good state tells whether the step was beyond the bound.
    if (rk4 && obs.index > 0) {
      const StepStability st = stability_at(obs.last);
      if (st.unstable())
        throw BlowUp("rk4 blew up at t = " + run_detail::num(e.time()) + " s: --dt " +
                     run_detail::num(o.dt) +
                     " s is beyond rk4's stability bound (|R(h lambda)| = " +
                     run_detail::num(st.amplification) + " at t = " + run_detail::num(obs.t_prev) +
                     " s; stable below about " + run_detail::num(st.bound) +
                     " s): use a smaller --dt or an adaptive --stepper");
    }
    throw;
  }
  if (csv) csv->close();
  Summary sum;
  sum.t = res.time;
  sum.eta = Model::pose(res.state);
  sum.nu = model.velocity(res.state, res.time);        // over ground
  sum.speed = sum.nu.template head<3>().stableNorm();  // no overflow at 1e300
  sum.steps = res.steps;
  if constexpr (reports_thrust) {
    sum.actuated = true;
    sum.thrust = model.thrust(res.state, command, res.time);
  }
  if (rk4) {
    struct At {
      const char* where;
      const State* x;
    };
    for (const At& a : {At{"the initial state", &x0}, At{"the first step", &obs.first},
                        At{"the end", &res.state}}) {
      if (a.x == &obs.first && !obs.have_first) continue;
      const StepStability st = stability_at(*a.x);
      if (st.unstable()) {
        sum.unstable_step =
            "--dt " + run_detail::num(o.dt) + " s is beyond rk4's stability bound at " + a.where +
            " (|R(h lambda)| = " + run_detail::num(st.amplification) + " > 1; stable below about " +
            run_detail::num(st.bound) + " s): the result cannot be trusted";
        break;
      }
    }
  }
  // The turn: heading (xy) or pitch (xz) change over the second half of the run (Euler models
  // keep psi unwrapped; the quaternion's yaw is wrapped, so the body rates are integrated).
  if (n >= 8) {
    const bool yaw_turn = std::abs(obs.dpsi) > 1.0, pitch_turn = std::abs(obs.dth) > 1.0;
    if (yaw_turn || pitch_turn) {
      sum.turning = true;
      const int j = yaw_turn ? 1 : 2;
      sum.plane[1] = yaw_turn ? 'y' : 'z';
      std::vector<double> px, py;
      px.reserve(obs.poses.size());
      py.reserve(obs.poses.size());
      for (const Vector6<double>& e : obs.poses) {
        px.push_back(e(0));
        py.push_back(e(j));
      }
      sum.circle = fit_circle(px, py);
      sum.turning = sum.circle.valid;
    }
  }
  return sum;
}

}  // namespace swim
