#include "lqr_agent.hpp"

#include <Eigen/Eigenvalues>
#include <string>

namespace rl::lqr {

namespace {

// A weight as parameter messages write it: [a, b] or [[a, b], [c, d]].
std::string text_of(const sdk::RealMatrix& m) {
  std::string out = "[";
  const size_t columns = m.columns > 0 ? m.columns : m.values.size();
  for (size_t i = 0; i < m.values.size(); ++i) {
    if (i > 0) out += ", ";
    if (m.columns > 0 && i % columns == 0) out += "[";
    out += sdk::format_number(m.values[i]);
    if (m.columns > 0 && i % columns == columns - 1) out += "]";
  }
  return out + "]";
}

// A weight matrix from a list: n numbers (the diagonal) or an n x n matrix.
Eigen::MatrixXd matrix_of(const sdk::RealMatrix& weight, const char* name, int n) {
  const auto& values = weight.values;
  const size_t columns = weight.columns;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  const auto nn = static_cast<size_t>(n);
  if (values.size() == nn && columns != nn) {
    for (int i = 0; i < n; ++i) m(i, i) = values[static_cast<size_t>(i)];
  } else if (values.size() == nn * nn && columns == nn) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = values[static_cast<size_t>(i * n + j)];
  } else {
    sdk::bad_param("lqr", name, text_of(weight),
                   "give " + std::to_string(n) + " numbers (the diagonal) or a " +
                       std::to_string(n) + "x" + std::to_string(n) + " matrix");
  }
  if (!m.isApprox(m.transpose(), 1e-12))
    sdk::bad_param("lqr", name, text_of(weight), "must be a symmetric matrix");
  return m;
}

double smallest_eigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
}

}  // namespace

LqrWeights weights_of(const Config& config) {
  LqrWeights w;
  w.q = matrix_of(config.q, "q", 5);
  w.r = matrix_of(config.r, "r", 2);
  const double q_min = smallest_eigenvalue(w.q), r_min = smallest_eigenvalue(w.r);
  if (q_min < -1e-12)
    sdk::bad_param(
        "lqr", "q", text_of(config.q),
        "must be positive semi-definite; its smallest eigenvalue is " + sdk::format_number(q_min));
  if (!(r_min > 0.0))
    sdk::bad_param(
        "lqr", "r", text_of(config.r),
        "must be positive definite; its smallest eigenvalue is " + sdk::format_number(r_min));
  return w;
}

namespace {

void check_spaces(const sdk::Space& observation, const sdk::Space& action) {
  if (!observation.is_box() || observation.size() != 5)
    throw sdk::invalid_argument(
        "lqr needs the driving environment's observation, a box of 5 numbers "
        "[rho - radius, psi, u - u_exp, v, omega]; got a space of " +
        std::to_string(observation.size()));
  if (!action.is_box() || action.size() != 2)
    throw sdk::invalid_argument(
        "lqr needs a box action of 2 numbers (steer, accel); got a space of " +
        std::to_string(action.size()));
  for (size_t i = 0; i < 2; ++i)
    if (action.low()[i] != -1.0 || action.high()[i] != 1.0)
      throw sdk::invalid_argument("lqr needs the action box [-1, 1]^2 of the driving environment");
}

LqrController make_controller(const sdk::Params& params, const sdk::Space& observation,
                              const sdk::Space& action) {
  check_spaces(observation, action);
  const Config config = Config::schema.read(params, "lqr");
  vehicle::validate(config, "lqr");
  return LqrController(config.vehicle(), weights_of(config));
}

}  // namespace

// Deterministic: the seed is not needed.
LqrAgent::LqrAgent(const sdk::Params& params, const sdk::Space& observation,
                   const sdk::Space& action, const sdk::Host&, uint64_t)
    : controller_(make_controller(params, observation, action)) {}

void LqrAgent::act(std::span<const double> observation, bool, std::span<double> action) {
  const auto w = controller_.act(observation);
  action[0] = w[0];
  action[1] = w[1];
}

}  // namespace rl::lqr
