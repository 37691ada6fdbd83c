// expect: use of deleted function.*make_system\(const Model&&
// A System holds its model by reference: a temporary model would dangle, so it is refused.
#include <lumbricus/lumbricus.hpp>
int main() {
  auto sys = lumbricus::make_system(lumbricus::Surge<>(lumbricus::presets::fang2021()),
                                    lumbricus::Vector4<double>(1, 1, 0, 0));
  lumbricus::Surge<>::state_type x = lumbricus::Surge<>::make_state(), dx;
  sys(x, dx, 0.0);
  return 0;
}
