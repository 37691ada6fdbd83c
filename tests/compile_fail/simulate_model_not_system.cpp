// expect: satisfaction of .*ModelSystem<
// simulate() takes a system (make_system(model, input)), not the model itself.
#include <lumbricus/lumbricus.hpp>
int main() {
  using namespace lumbricus;
  const SurgeYaw<> m(presets::fang2021());
  const auto r = simulate(steppers::rk4<SurgeYaw<>>{}, m, SurgeYaw<>::make_state(), 0.0, 1.0, 0.1);
  return r.steps > 0 ? 0 : 1;
}
