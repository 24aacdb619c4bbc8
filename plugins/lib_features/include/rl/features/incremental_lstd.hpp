// rl/features/incremental_lstd.hpp — least-squares TD in O(d²) per step
// (S&B §9.8, the boxed "LSTD … O(d²) version"): Â⁻¹ is kept directly and
// updated with the Sherman–Morrison formula, starting from Â⁻¹ = ε⁻¹ I.
#pragma once

#include <Eigen/Dense>

namespace rl::features {

class IncrementalLSTD {
 public:
  // ε > 0: Â starts as εI, as in the batch form.
  IncrementalLSTD(size_t d, double epsilon);

  // One transition, counted `weight` times (see BatchLSTD::add).
  void update(const Eigen::VectorXd& x, double reward, const Eigen::VectorXd& x_next, bool terminal,
              double gamma, double weight = 1.0);

  const Eigen::VectorXd& w() const { return w_; }
  const Eigen::MatrixXd& A_inverse() const { return A_inv_; }
  const Eigen::VectorXd& b() const { return b_; }
  // For checkpoints.
  void set_state(Eigen::MatrixXd A_inverse, Eigen::VectorXd b);

 private:
  Eigen::MatrixXd A_inv_;
  Eigen::VectorXd b_, w_;
  Eigen::VectorXd z_, v_, A_inv_x_;
};

}  // namespace rl::features
