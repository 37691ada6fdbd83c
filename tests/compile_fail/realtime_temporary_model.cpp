// expect: use of deleted function.*RealtimeLoop\(const Model&&
// The loop holds its model by reference: a temporary model would dangle, so it is refused.
#include <lumbricus/lumbricus.hpp>
int main() {
  lumbricus::RealtimeLoop<lumbricus::SixDof<>> loop(
      lumbricus::SixDof<>(lumbricus::presets::fang2021()));
  return static_cast<int>(loop.ticks());
}
