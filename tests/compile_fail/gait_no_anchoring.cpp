// expect: nA .anchoring segments per module. must be at least 1
// A module with no anchoring segment cannot hold the pipe wall.
#include <lumbricus/gait/gait.hpp>

int main() {
  const lumbricus::GaitParameters gait = lumbricus::Gait<6, 1, 0, 1>{};
  return gait.segments();
}
