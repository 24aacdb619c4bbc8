#include <cmath>
#include <rl/tabular/bellman.hpp>
#include <string>

namespace rl::tabular {

void validate_model(const char* agent, const Mdp& mdp) {
  const std::string who(agent);
  if (mdp.states == 0 || mdp.actions == 0)
    throw sdk::invalid_argument(who + ": the environment's model has " +
                                std::to_string(mdp.states) + " states and " +
                                std::to_string(mdp.actions) + " actions");
  for (uint64_t s = 0; s < mdp.states; ++s)
    for (uint64_t a = 0; a < mdp.actions; ++a) {
      const std::string pair = "(s = " + std::to_string(s) + ", a = " + std::to_string(a) + ")";
      const auto& outcomes = mdp.at(s, a);
      if (outcomes.empty())
        throw sdk::invalid_argument(who + ": the environment's model gives no outcome for " + pair);
      double total = 0.0;
      for (const auto& o : outcomes) {
        if (o.next_state >= mdp.states)
          throw sdk::invalid_argument(who + ": the environment's model sends " + pair +
                                      " to state " + std::to_string(o.next_state) +
                                      ", outside its " + std::to_string(mdp.states) + " states");
        if (!(o.probability >= 0.0) || !std::isfinite(o.reward))
          throw sdk::invalid_argument(who +
                                      ": the environment's model has a negative or "
                                      "non-finite probability or reward for " +
                                      pair);
        total += o.probability;
      }
      if (std::abs(total - 1.0) > 1e-9)
        throw sdk::invalid_argument(who + ": the environment's outcome probabilities for " + pair +
                                    " sum to " + std::to_string(total) + ", not 1");
    }
}

uint64_t greedy_action(const Mdp& mdp, const std::vector<double>& v, uint64_t s, double gamma) {
  const double best = best_return(mdp, v, s, gamma);
  for (uint64_t a = 0; a < mdp.actions; ++a)
    if (expected_return(mdp, v, s, a, gamma) >= best - tie_tolerance(best)) return a;
  return 0;
}

double best_return(const Mdp& mdp, const std::vector<double>& v, uint64_t s, double gamma) {
  double best = expected_return(mdp, v, s, 0, gamma);
  for (uint64_t a = 1; a < mdp.actions; ++a) {
    const double q = expected_return(mdp, v, s, a, gamma);
    if (q > best) best = q;
  }
  return best;
}

std::vector<int64_t> greedy_policy(const Mdp& mdp, const std::vector<double>& v, double gamma) {
  std::vector<int64_t> pi(mdp.states);
  for (uint64_t s = 0; s < mdp.states; ++s)
    pi[s] = static_cast<int64_t>(greedy_action(mdp, v, s, gamma));
  return pi;
}

}  // namespace rl::tabular
