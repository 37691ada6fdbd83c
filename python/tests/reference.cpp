// The C++ side of the Python bindings' exactness tests: the same inputs as
// python/tests/test_exact.py through the C++ API, every number printed as a hex float
// ("key v1 v2 ..."), so that pytest compares bit for bit.
//
//   lumbricus_python_reference                 the reference values
//   lumbricus_python_reference --time-map R    R CPU times [s] of the 41 x 41 surge-yaw turning
//                                              map (F_L, F_R in [-10, 10] N, one thread), for
//                                              python/benchmarks/bench_python.py
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <lumbricus/lumbricus.hpp>

namespace {

using namespace lumbricus;

void put(const char* key, const double* v, int n) {
  std::printf("%s", key);
  for (int i = 0; i < n; ++i) std::printf(" %a", v[i]);
  std::printf("\n");
}
template <class V>
void put(const char* key, const V& v) {
  const Eigen::VectorXd x = v;
  put(key, x.data(), static_cast<int>(x.size()));
}
void put(const char* key, double v) {
  put(key, &v, 1);
}

template <class M, class Stepper>
void run(const char* key, const M& model, const Vector4<double>& f, Stepper&& stepper,
         const typename M::state_type& x0, double duration, double dt) {
  auto system = make_system(model, f);
  std::size_t n = 0;
  const auto r = simulate(stepper, system, x0, 0.0, duration, dt,
                          [&n](const typename M::state_type&, double) { ++n; });
  put(key, r.state);
  put((std::string(key) + "_counts").c_str(),
      std::vector<double>{double(n), double(r.steps), double(r.rejected)}.data(), 3);
}

analysis::TurningMap map41(const SurgeYaw<>& m) {
  const auto g = analysis::linspace(-10.0, 10.0, 41);
  analysis::SweepOptions o;
  o.threads = 1;
  return analysis::turning_map(m, g, g, o);
}

}  // namespace

int main(int argc, char** argv) {
  const SurgeYaw<> surge_yaw(presets::fang2021());
  if (argc == 3 && std::strcmp(argv[1], "--time-map") == 0) {
    const int reps = std::atoi(argv[2]);
    for (int i = 0; i < reps; ++i) {
      const std::clock_t t0 = std::clock();
      const auto m = map41(surge_yaw);
      const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      std::printf("%.9f %zu\n", s, m.cells.size());
    }
    return 0;
  }
  const Vector4<double> circle(10.0, -5.0, 0.0, 0.0);
  // 1. The circle, rk4, 60 s at 0.01 s.
  run("circle_rk4", surge_yaw, circle, steppers::rk4<SurgeYaw<>>{}, SurgeYaw<>::make_state(), 60.0,
      0.01);
  // 2. The circle with dopri5 (dense output), rtol 1e-3.
  run("circle_dopri5", surge_yaw, circle,
      steppers::make_dense<steppers::dopri5<SurgeYaw<>>>(1e-6, 1e-3), SurgeYaw<>::make_state(),
      60.0, 0.1);
  // 3. Six DOF, quaternion, in a current, from a moving start, dopri5 tight.
  using Q = SixDof<double, QuaternionAttitude>;
  const Q six(presets::fang2021(), Current<double>{Vector3<double>(0.1, 0.0, 0.0)});
  Vector6<double> nu0;
  nu0 << 0.1, 0, 0, 0, 0, 0.1;
  run("six_quat_dopri5", six, Vector4<double>(1.0, 1.0, 0.5, 0.5),
      steppers::make_dense<steppers::dopri5<Q>>(1e-10, 1e-8),
      Q::make_state(Vector6<double>::Zero(), nu0), 5.0, 0.1);
  // 4. Vertical, Cash-Karp.
  const Vertical<> vertical(presets::fang2021());
  run("vertical_cash_karp", vertical, Vector4<double>(0.5, 0.5, 1.0, -0.5),
      steppers::make_controlled<steppers::cash_karp54<Vertical<>>>(1e-9, 1e-6),
      Vertical<>::make_state(), 10.0, 0.05);
  // 5. Trims.
  const auto t1 = analysis::trim(surge_yaw, circle);
  put("trim_surge_yaw_nu", t1.nu);
  put("trim_surge_yaw_diameter", t1.turning.diameter);
  const Planar<> planar(presets::fang2021());
  const auto t2 = analysis::trim(planar, circle);
  put("trim_planar_nu", t2.nu);
  put("trim_planar_eigen_re", Eigen::VectorXd(t2.eigenvalues.real()));
  // 6. A 5 x 5 turning map.
  const auto g5 = analysis::linspace(-10.0, 10.0, 5);
  const auto map = analysis::turning_map(surge_yaw, g5, g5);
  std::vector<double> speed, ld;
  for (const auto& c : map.cells) {
    speed.push_back(c.turning.speed);
    ld.push_back(c.turning.log10_diameter);
  }
  put("map5_speed", speed.data(), static_cast<int>(speed.size()));
  put("map5_log10_diameter", ld.data(), static_cast<int>(ld.size()));
  // 7. Damping identification from the paper's three ODE45 results, on the six-DOF model.
  using D = presets::Fang2021Data;
  const SixDof<> six_euler(presets::fang2021());
  const std::vector<analysis::SteadyTrial> trials{
      analysis::forward_trial(D::forward_force, D::forward_speed),
      analysis::sinking_trial(D::sinking_force, D::sinking_speed),
      analysis::circle_trial(D::circle_F_L, D::circle_F_R, D::circle_speed, D::circle_diameter,
                             false)};
  const auto id = analysis::identify_damping(six_euler, trials, {"X_uu", "Z_w|w|", "N_r|r|"});
  put("identify_values", id.values);
  // 8. Gait kinematics of the experiment.
  const auto crawler = fang2021_gait::experiment_crawler<double>();
  const auto s = crawler.sample(12.3);
  put("gait_sample", std::vector<double>{s.head, s.tail, s.mean}.data(), 3);
  std::vector<double> nodes(7);
  crawler.kinematics().node_displacements(7.5, nodes);
  put("gait_nodes", nodes.data(), 7);
  // 9. The Fig. 10 transition, surge-yaw.
  const auto mission = fang2021_transition::transition<SurgeYaw<>>();
  const auto traj = mission.run(fang2021_transition::forward_forces<double>());
  const auto& end = traj.samples.back();
  put("transition",
      std::vector<double>{traj.exit_time, traj.expanded_time, end.t, end.position(0), end.u,
                          double(traj.samples.size())}
          .data(),
      6);
  // 10. The real-time loop: 1000 rk4 ticks of 1 ms under the circle's forces.
  RealtimeLoop<SurgeYaw<>> loop(surge_yaw);
  loop.run(1000, [&](double, const SurgeYaw<>::state_type&) { return circle; });
  put("realtime_state", loop.state());
  return 0;
}
