// expect: an input must be a force vector, a callable f\(t\) or a callable f\(t, state\)
#include <lumbricus/lumbricus.hpp>
int main() {
  lumbricus::Surge<> m(lumbricus::presets::fang2021());
  auto sys = lumbricus::make_system(m, 42);
  (void)sys;
}
