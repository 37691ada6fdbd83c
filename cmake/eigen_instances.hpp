// The dynamic-size Eigen decompositions that the library's analysis headers use (trim,
// stability, the Newton solver, identification), declared `extern template` for the tests and
// examples: part of the precompiled umbrella header (LUMBRICUS_PCH), compiled once in
// cmake/eigen_instances.cpp (lumbricus_dev_eigen) instead of in every translation unit that
// trims or identifies (~10 s of compile CPU each at -O1). Build-time only: the same code runs.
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
  prefix void SVDBase<JacobiSVD<MatrixXd>>::_solve_impl<VectorXd, VectorXd>(const VectorXd&,       \
                                                                            VectorXd&) const;

namespace Eigen {
LUMBRICUS_EIGEN_INSTANCES(extern template)
}  // namespace Eigen
