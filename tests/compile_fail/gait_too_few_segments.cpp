// expect: N .segments. must be at least k..nA.nR.: each module holds nA.nR contracted segments
// Two modules of 1 + 2 contracted segments do not fit on 5 segments.
#include <lumbricus/gait/gait.hpp>

int main() {
  const lumbricus::GaitParameters gait = lumbricus::Gait<5, 2, 1, 2>{};
  return gait.segments();
}
