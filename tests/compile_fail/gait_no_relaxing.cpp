// expect: nR .relaxing/contracting segments per module. must be at least 1
// With no relaxing/contracting segment the peristaltic wave never moves.
#include <lumbricus/gait/gait.hpp>

int main() {
  const lumbricus::GaitParameters gait = lumbricus::Gait<6, 1, 1, 0>{};
  return gait.segments();
}
