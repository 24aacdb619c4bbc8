// The parameters of `bandit`, each declared once in its schema.
#pragma once

#include <optional>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::bandit {

// How rewards are drawn: N(q*(a), 1), or 1 with probability q*(a) else 0.
enum class Distribution { Gaussian, Bernoulli };

// The parameter names of Distribution(0), (1); NULL-terminated.
inline constexpr const char* kDistributions[] = {"gaussian", "bernoulli", nullptr};

struct Config {
  int64_t arms;
  Distribution distribution;
  double mean;
  double q_std;
  std::optional<std::vector<double>> probabilities;
  double walk_std;
  int64_t steps;
  int64_t final_window;

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("arms", &Config::arms, int64_t{10}).range(1, 1 << 20).doc("Number of arms k."),
      sdk::param("distribution", &Config::distribution, Distribution::Gaussian)
          .choices(kDistributions)
          .doc("gaussian: q*(a) ~ N(mean, q_std^2) at reset, rewards N(q*(a), 1) (the 10-armed "
               "testbed, S&B 2.3); bernoulli: rewards 1 with probability q*(a), else 0, q*(a) = "
               "probabilities[a] or drawn uniformly on [0, 1) at reset."),
      sdk::param("mean", &Config::mean, 0.0)
          .range(-1e6, 1e6)
          .doc("gaussian: the mean of q*(a) (4 for S&B figure 2.5)."),
      sdk::param("q_std", &Config::q_std, 1.0)
          .range(0, 1e6)
          .doc("gaussian: the standard deviation of q*(a) around mean (0: all arms start equal, "
               "as in S&B exercise 2.5)."),
      sdk::param("probabilities", &Config::probabilities)
          .range(0, 1)
          .doc("bernoulli: q*(a) for each arm (length arms); default none: drawn uniformly at "
               "each reset."),
      sdk::param("walk_std", &Config::walk_std, 0.0)
          .range(0, 1e6)
          .doc("Nonstationary testbed (S&B exercise 2.5): after every step each q*(a) takes an "
               "independent N(0, walk_std^2) step (gaussian only); 0: stationary."),
      sdk::param("steps", &Config::steps, int64_t{1000})
          .range(1, int64_t{1} << 40)
          .doc("Steps per episode (one episode is one independent run); the last is truncated."),
      sdk::param("final_window", &Config::final_window, int64_t{100})
          .range(1, int64_t{1} << 40)
          .doc("The metrics final_reward and final_optimal_action average over the last "
               "final_window steps of the episode (at most steps)."));

  // Checks what the rows cannot: probabilities only with bernoulli and of
  // length arms; walk_std only with gaussian; final_window <= steps. Throws
  // sdk::invalid_argument naming the parameter.
  void validate() const;
};

}  // namespace rl::bandit
