// The one translation unit that compiles the decompositions cmake/eigen_instances.hpp declares
// `extern template` (library lumbricus_dev_eigen, linked by every target that uses the PCH, and
// a source of the Python module).
#include "eigen_instances.hpp"

#ifdef LUMBRICUS_EIGEN_INSTANCES_DECLARED
namespace Eigen {
LUMBRICUS_EIGEN_INSTANCES(template)
}  // namespace Eigen
#endif
