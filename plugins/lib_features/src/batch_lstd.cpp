#include <cmath>
#include <rl/features/batch_lstd.hpp>
#include <rl/sdk/error.hpp>
#include <sstream>

namespace rl::features {

BatchLSTD::BatchLSTD(size_t d, double epsilon) {
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon)) {
    std::ostringstream m;
    m << "lstd: epsilon is " << epsilon << "; it needs a finite value >= 0";
    throw sdk::invalid_argument(m.str());
  }
  const auto n = static_cast<Eigen::Index>(d);
  A_ = epsilon * Eigen::MatrixXd::Identity(n, n);
  b_ = Eigen::VectorXd::Zero(n);
}

void BatchLSTD::add(const Eigen::VectorXd& x, double reward, const Eigen::VectorXd& x_next,
                    bool terminal, double gamma, double weight) {
  if (terminal)
    A_.noalias() += weight * x * x.transpose();
  else
    A_.noalias() += weight * x * (x - gamma * x_next).transpose();
  b_ += (weight * reward) * x;
}

Eigen::VectorXd BatchLSTD::solve() const {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A_);
  if (!lu.isInvertible())
    throw sdk::Error(RL_STATUS_INTERNAL,
                     "lstd: the matrix A is singular (too few transitions for the features, "
                     "or epsilon = 0 with dependent features); use epsilon > 0");
  return lu.solve(b_);
}

}  // namespace rl::features
