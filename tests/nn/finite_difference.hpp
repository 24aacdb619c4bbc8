// Central finite differences in double precision, for checking gradients.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>

namespace rl::nn::test {

// ∂f/∂x_i ≈ (f(x + h e_i) − f(x − h e_i)) / 2h for every coefficient of x.
template <class Derived>
Eigen::MatrixXd numerical_gradient(Eigen::MatrixBase<Derived>& x, const std::function<double()>& f,
                                   double h = 1e-6) {
  Eigen::MatrixXd g(x.rows(), x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double saved = x(i, j);
      x(i, j) = saved + h;
      const double up = f();
      x(i, j) = saved - h;
      const double down = f();
      x(i, j) = saved;
      g(i, j) = (up - down) / (2 * h);
    }
  return g;
}

// ‖a − b‖ / max(‖a‖, ‖b‖, tiny): the relative error of a whole gradient.
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max({a.norm(), b.norm(), 1e-300});
  return (a - b).norm() / scale;
}

}  // namespace rl::nn::test
