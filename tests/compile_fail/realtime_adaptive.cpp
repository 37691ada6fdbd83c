// expect: RealtimeLoop needs a fixed-step odeint stepper
#include <lumbricus/lumbricus.hpp>
int main() {
  using M = lumbricus::SurgeYaw<>;
  using Bad = lumbricus::RealtimeLoop<M, lumbricus::steppers::controlled_dopri5<M>>;
  return sizeof(Bad) > 0 ? 0 : 1;
}
