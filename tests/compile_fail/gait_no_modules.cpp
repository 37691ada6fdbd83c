// expect: k .driving modules. must be at least 1
// A gait needs at least one driving module.
#include <lumbricus/gait/gait.hpp>

int main() {
  const lumbricus::GaitParameters gait = lumbricus::Gait<6, 0, 1, 1>{};
  return gait.segments();
}
