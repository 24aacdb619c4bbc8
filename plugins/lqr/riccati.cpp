#include "riccati.hpp"

#include <Eigen/Cholesky>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::lqr {

RiccatiSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, double tolerance,
                           int max_iterations) {
  Eigen::MatrixXd p = q;
  for (int it = 1; it <= max_iterations; ++it) {
    const Eigen::MatrixXd bt_p = b.transpose() * p;
    // K = (R + B'PB)^{-1} B'PA
    const Eigen::MatrixXd k = (r + bt_p * b).ldlt().solve(bt_p * a);
    // P <- Q + A'PA - A'PB K, symmetrised against rounding.
    Eigen::MatrixXd next = q + a.transpose() * p * a - a.transpose() * bt_p.transpose() * k;
    next = 0.5 * (next + next.transpose()).eval();
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (!p.allFinite()) break;
    if (change <= tolerance * (1.0 + p.cwiseAbs().maxCoeff())) {
      const Eigen::MatrixXd bt_pn = b.transpose() * p;
      return {p, (r + bt_pn * b).ldlt().solve(bt_pn * a), it};
    }
  }
  throw sdk::Error(RL_STATUS_INTERNAL,
                   "lqr: the Riccati iteration did not converge in " +
                       std::to_string(max_iterations) +
                       " iterations (is (A, B) stabilisable and (A, Q) detectable?)");
}

}  // namespace rl::lqr
