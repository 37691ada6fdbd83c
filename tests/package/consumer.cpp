// A downstream project: the paper's forward run through the installed / add_subdirectory'd
// lumbricus, checked against the closed form V = sqrt(F / X_uu).
#include <cmath>
#include <cstdio>
#include <lumbricus/lumbricus.hpp>

int main() {
  using namespace lumbricus;
  Surge<> model(presets::fang2021());
  auto system = make_system(model, Vector4<double>(0.3, 0.3, 0.0, 0.0));
  const auto result = simulate(steppers::rk4<Surge<>>{}, system, Surge<>::make_state(), 0.0, 60.0,
                               0.01, NullObserver{});
  const double u = Surge<>::velocity(result.state)(0);
  std::printf("consumer: steady forward speed %.6f m/s (paper 0.374)\n", u);
  return std::abs(u - 0.374) < 1e-6 ? 0 : 1;
}
