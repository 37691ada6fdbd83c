// expect: Transition leaves the pipe along its axis: the swimming model needs the surge DOF
#include <lumbricus/multimode.hpp>
int main() {
  using Bad = lumbricus::Transition<lumbricus::Heave<double>>;
  return sizeof(Bad) > 0 ? 0 : 1;
}
