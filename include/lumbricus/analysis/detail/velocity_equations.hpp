#pragma once
/// @file
/// @brief Internals of trim(): a model's active velocity equations at a fixed pose, in double,
/// with their central-difference Jacobian (the linearisation whose eigenvalues decide
/// stability).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include <lumbricus/core/types.hpp>

namespace lumbricus::analysis::detail {

/// Evaluates the active velocity equations nu_a_dot = f(nu_a) at a fixed pose, in double.
template <class Model>
class VelocityEquations {
 public:
  static constexpr int n = Model::velocity_size;
  using S = typename Model::scalar_type;
  using Vec = Eigen::Matrix<double, n, 1>;
  using Mat = Eigen::Matrix<double, n, n>;

  VelocityEquations(const Model& model, const typename Model::force_type& f,
                    const typename Model::state_type& x_ref)
      : model_(model), f_(f), x_(x_ref) {}

  Vec operator()(const Vec& nu_a) const {
    set(nu_a);
    typename Model::state_type dx;
    model_.derivative(x_, f_, dx);
    Vec out;
    for (int i = 0; i < n; ++i) out(i) = value_of(dx(Model::pose_size + i));
    return out;
  }
  /// Central-difference Jacobian with relative step h.
  Mat jacobian(const Vec& nu_a, double h) const {
    Mat J;
    for (int j = 0; j < n; ++j) {
      const double hj = h * std::max(1.0, std::abs(nu_a(j)));
      Vec xp = nu_a, xm = nu_a;
      xp(j) += hj;
      xm(j) -= hj;
      J.col(j) = ((*this)(xp) - (*this)(xm)) / (xp(j) - xm(j));
    }
    return J;
  }
  /// The full state at velocity nu_a (pose from the reference).
  typename Model::state_type state(const Vec& nu_a) const {
    set(nu_a);
    return x_;
  }
  /// Pose rate and velocity residual at nu_a, pose shifted by s * pose_rate.
  Vec shifted(const Vec& nu_a, const typename Model::state_type& pose_rate, double s) const {
    typename Model::state_type x = state(nu_a);
    for (int i = 0; i < Model::pose_size; ++i) x(i) += S(s) * pose_rate(i);
    typename Model::state_type dx;
    model_.derivative(x, f_, dx);
    Vec out;
    for (int i = 0; i < n; ++i) out(i) = value_of(dx(Model::pose_size + i));
    return out;
  }
  const Model& model() const { return model_; }
  const typename Model::force_type& force() const { return f_; }

 private:
  void set(const Vec& nu_a) const {
    for (int i = 0; i < n; ++i) x_(Model::pose_size + i) = S(nu_a(i));
  }
  static double value_of(const S& s) { return lumbricus::detail::value_of(s); }
  const Model& model_;
  const typename Model::force_type& f_;
  mutable typename Model::state_type x_;
};

}  // namespace lumbricus::analysis::detail
