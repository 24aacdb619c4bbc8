#include <cmath>
#include <rl/features/incremental_lstd.hpp>
#include <rl/sdk/error.hpp>
#include <sstream>

namespace rl::features {

IncrementalLSTD::IncrementalLSTD(size_t d, double epsilon) {
  if (!(epsilon > 0.0) || !std::isfinite(epsilon)) {
    std::ostringstream m;
    m << "incremental lstd: epsilon is " << epsilon
      << "; it needs a finite value > 0 (Â⁻¹ starts as I / epsilon)";
    throw sdk::invalid_argument(m.str());
  }
  const auto n = static_cast<Eigen::Index>(d);
  A_inv_ = Eigen::MatrixXd::Identity(n, n) / epsilon;
  b_ = Eigen::VectorXd::Zero(n);
  w_ = Eigen::VectorXd::Zero(n);
}

void IncrementalLSTD::update(const Eigen::VectorXd& x, double reward, const Eigen::VectorXd& x_next,
                             bool terminal, double gamma, double weight) {
  // Â ← Â + c x zᵀ with z = x − γ x' (x' = 0 at a terminal S'); by
  // Sherman–Morrison, with v = Â⁻ᵀ z:
  //   Â⁻¹ ← Â⁻¹ − c (Â⁻¹ x) vᵀ / (1 + c vᵀ x)
  if (terminal)
    z_ = x;
  else
    z_ = x - gamma * x_next;
  v_.noalias() = A_inv_.transpose() * z_;
  A_inv_x_.noalias() = A_inv_ * x;
  const double denominator = 1.0 + weight * v_.dot(x);
  A_inv_.noalias() -= (weight / denominator) * A_inv_x_ * v_.transpose();
  b_ += (weight * reward) * x;  // b̂ ← b̂ + R x
  w_.noalias() = A_inv_ * b_;   // w ← Â⁻¹ b̂
}

void IncrementalLSTD::set_state(Eigen::MatrixXd A_inverse, Eigen::VectorXd b) {
  A_inv_ = std::move(A_inverse);
  b_ = std::move(b);
  w_ = A_inv_ * b_;
}

}  // namespace rl::features
