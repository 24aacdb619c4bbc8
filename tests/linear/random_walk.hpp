// S&B's 19-state random walk (§7.1, figure 9.2's setting with 19 states):
// states 0 … 18, start in the middle (9), step left or right with probability
// ½; leaving on the left ends with reward −1, on the right with +1, every
// other reward 0; γ = 1. True values v(s) = (s + 1)/10 − 1.
#pragma once

#include <Eigen/Dense>
#include <rl/features/feature_vector.hpp>
#include <rl/sdk/random.hpp>
#include <vector>

namespace rl::test {

struct RandomWalk {
  static constexpr int states = 19;
  static constexpr int start = 9;

  // The fixed feature matrix X (states × d): row s is x(s).
  Eigen::MatrixXd X;

  explicit RandomWalk(Eigen::MatrixXd features) : X(std::move(features)) {}

  // True values.
  static Eigen::VectorXd v_true();
  // η(s), expected visits per episode (S&B eq. 9.2), from η = h + Pᵀη.
  static Eigen::VectorXd visits();
  // P among non-terminal states, and r̄(s) the expected reward leaving s.
  static Eigen::MatrixXd P();
  static Eigen::VectorXd expected_reward();

  // One episode's transitions: (s, reward, s', terminal).
  struct Step {
    int s;
    double reward;
    int s_next;
    bool terminal;
  };
  static std::vector<Step> episode(sdk::Rng& rng);

  features::FeatureVector x(int s) const;
};

}  // namespace rl::test
