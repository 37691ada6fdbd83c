// The Eigen decompositions that the library's headers instantiate in many translation units,
// declared `extern template` for the tests and examples: the dynamic-size ones of the analysis
// headers (trim, stability, the Newton solver, identification; ~10-30 s of compile CPU per
// translation unit at -O1), the 6 x 6 LU of the swimming models' mass-matrix inverse and the
// thrust allocators' SVDs. Part of the precompiled umbrella header (LUMBRICUS_PCH) and of the
// Python module's sources, compiled once in cmake/eigen_instances.cpp. Build time only: the same
// code runs.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

// `prefix` is `extern template` (here) or `template` (cmake/eigen_instances.cpp).
#define LUMBRICUS_EIGEN_INSTANCES(prefix)                                                          \
  prefix class EigenSolver<MatrixXd>;                                                              \
  prefix EigenSolver<MatrixXd>& EigenSolver<MatrixXd>::compute<MatrixXd>(                          \
      const EigenBase<MatrixXd>&, bool);                                                           \
  prefix class RealSchur<MatrixXd>;                                                                \
  prefix RealSchur<MatrixXd>& RealSchur<MatrixXd>::compute<MatrixXd>(const EigenBase<MatrixXd>&,   \
                                                                     bool);                        \
  prefix RealSchur<MatrixXd>& RealSchur<MatrixXd>::computeFromHessenberg<                          \
      internal::HessenbergDecompositionMatrixHReturnType<MatrixXd>, MatrixXd>(                     \
      const internal::HessenbergDecompositionMatrixHReturnType<MatrixXd>&, const MatrixXd&, bool); \
  prefix class HessenbergDecomposition<MatrixXd>;                                                  \
  prefix class FullPivLU<MatrixXd>;                                                                \
  prefix void FullPivLU<MatrixXd>::_solve_impl<VectorXd, VectorXd>(const VectorXd&, VectorXd&)     \
      const;                                                                                       \
  prefix class JacobiSVD<MatrixXd>;                                                                \
  prefix class JacobiSVD<Matrix<double, 6, 4>>;                                                    \
  prefix class JacobiSVD<Matrix<double, 6, 6>>;                                                    \
  prefix class PartialPivLU<Matrix<double, 6, 6>>;                                                 \
  prefix void SVDBase<JacobiSVD<MatrixXd>>::_solve_impl<VectorXd, VectorXd>(const VectorXd&,       \
                                                                            VectorXd&) const;

// The member-template signatures above are Eigen 3.4's (Debian's libeigen3-dev); with another
// Eigen the set is not declared and every translation unit instantiates what it uses, as before.
#if EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION == 4
#define LUMBRICUS_EIGEN_INSTANCES_DECLARED 1
namespace Eigen {
LUMBRICUS_EIGEN_INSTANCES(extern template)
}  // namespace Eigen
#endif
