#include "double_q_learning.hpp"

namespace rl::td {

// q starts at 2 · initial_q (= Q1 + Q2), each of Q1 and Q2 at initial_q.
DoubleQLearning::DoubleQLearning(const sdk::Params& params, const sdk::Space& observation,
                                 const sdk::Space& action, const sdk::Host& host, uint64_t seed)
    : ControlAgent("double_q_learning", "mean_abs_td_error",
                   Config::schema.read(params, "double_q_learning"), host, observation, action,
                   seed),
      q1_(q_.states(), q_.actions(), params_.initial_q),
      q2_(q_.states(), q_.actions(), params_.initial_q) {
  for (double& q : q_.data()) q = 2.0 * params_.initial_q;
}

void DoubleQLearning::save(sdk::ByteWriter& out) const {
  ControlAgent::save(out);
  out.vector(q1_.data());
  out.vector(q2_.data());
}

void DoubleQLearning::load(sdk::ByteReader& in) {
  ControlAgent::load(in);
  const auto n = static_cast<int64_t>(q_.data().size());
  std::vector<double> q1, q2;
  in.vector(q1, n);
  in.vector(q2, n);
  q1_.data() = std::move(q1);
  q2_.data() = std::move(q2);
}

}  // namespace rl::td
