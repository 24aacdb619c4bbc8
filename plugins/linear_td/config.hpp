// The hyper-parameters of `linear_td`: each declared once, in `schema`.
#pragma once

#include <cstdint>
#include <optional>
#include <rl/sdk.hpp>
#include <rl/tabular/epsilon_schedule.hpp>
#include <vector>

namespace rl::linear_td {

// ε by training episode, the same schedules as the tabular agents'.
using tabular::EpsilonSchedule;
using tabular::EpsilonScheduleKind;

// The values of `method`, `features` and `epsilon_schedule`, in the order of
// their names.
enum class Method { Sarsa, QLearning, Lstd };
enum class FeatureKind { Tile, Polynomial, Fourier, Rbf };
inline constexpr const char* kMethods[] = {"sarsa", "q_learning", "lstd", nullptr};
inline constexpr const char* kFeatures[] = {"tile", "polynomial", "fourier", "rbf", nullptr};
inline constexpr const char* kSchedules[] = {"constant", "linear", "exponential", nullptr};

struct Config {
  Method method;
  FeatureKind features;
  int tilings;
  std::vector<int> tiles;                       // one number, or one per dimension
  int64_t hash_size;                            // 0: unhashed tiles
  int order;                                    // polynomial / Fourier
  int rbf_centers;                              // per dimension
  std::optional<double> rbf_width;              // absent: the spacing of the centres
  std::optional<std::vector<double>> obs_low;   // absent: the observation box's bounds
  std::optional<std::vector<double>> obs_high;  // absent: the observation box's bounds
  // For tile coding the step size used is alpha / tilings (S&B §9.5.4 and
  // §10.1: "α = 0.5/8" for 8 tilings); for the dense bases alpha itself.
  double alpha;
  double gamma;
  double epsilon;                        // ε in the first training episode
  EpsilonScheduleKind epsilon_schedule;  // how ε changes over training episodes
  std::optional<double> epsilon_decay;   // its amount or factor per episode
  double epsilon_min;                    // the floor of a decaying ε
  double initial_weight;
  // Fourier basis: step α / ‖c_i‖ for feature i (α for c = 0), as Konidaris
  // et al. 2011 recommend.
  bool fourier_scaled_alpha;
  double lstd_regularizer;  // ε of Â = εI + …

  static constexpr auto schema = sdk::schema<Config>(
      sdk::param("method", &Config::method, Method::Sarsa)
          .choices(kMethods)
          .doc("sarsa: episodic semi-gradient SARSA (S&B 10.1); q_learning: semi-gradient "
               "Q-learning; lstd: incremental LSTD evaluation of the uniformly random policy (S&B "
               "9.8)."),
      sdk::param("features", &Config::features, FeatureKind::Tile)
          .choices(kFeatures)
          .doc("Feature family over the observation box normalised to [0, 1]: tile coding, "
               "polynomial, Fourier cosine or Gaussian RBF basis."),
      sdk::param("tilings", &Config::tilings, 8)
          .range(1, 1024)
          .doc("Tile coding: number of tilings, each offset by the asymmetric displacements (1, "
               "3, 5, ...)."),
      sdk::param("tiles", &Config::tiles, {8})
          .min(1)
          .doc("Tile coding: tiles per dimension in each tiling, one number for all dimensions or "
               "one per dimension."),
      sdk::param("hash_size", &Config::hash_size, 0)
          .min(0)
          .doc("Tile coding: hash the tiles into this many features (0: no hashing, one feature "
               "per tile)."),
      sdk::param("order", &Config::order, 3)
          .range(0, 64)
          .doc("Polynomial / Fourier: the order n; (n + 1)^k features for k observation "
               "dimensions."),
      sdk::param("rbf_centers", &Config::rbf_centers, 5)
          .min(1)
          .doc("RBF: centres per dimension on a regular grid over [0, 1]."),
      sdk::param("rbf_width", &Config::rbf_width)
          .min(0)
          .doc("RBF: the width sigma in normalised units (default: the spacing of the centres)."),
      sdk::param("obs_low", &Config::obs_low)
          .doc("Lower bounds used to normalise each observation dimension (default: the "
               "observation box; required where the box is unbounded)."),
      sdk::param("obs_high", &Config::obs_high)
          .doc("Upper bounds used to normalise each observation dimension (default: the "
               "observation box; required where the box is unbounded)."),
      sdk::param("alpha", &Config::alpha, 0.1)
          .min(0)
          .doc("Step size. For tile coding the weights move by alpha / tilings (S&B: alpha = "
               "0.5/8 for 8 tilings is alpha = 0.5 here); for the other bases by alpha."),
      sdk::param("gamma", &Config::gamma, 1.0).range(0, 1).doc("Discount factor."),
      sdk::param("epsilon", &Config::epsilon, 0.1)
          .range(0, 1)
          .doc("Exploration rate of the epsilon-greedy policy (its starting value under a "
               "schedule)."),
      sdk::param("epsilon_schedule", &Config::epsilon_schedule, EpsilonScheduleKind::Constant)
          .choices(kSchedules)
          .doc("How epsilon changes per training episode: constant, linear (minus epsilon_decay) "
               "or exponential (times epsilon_decay), never below epsilon_min."),
      sdk::param("epsilon_decay", &Config::epsilon_decay)
          .min(0)
          .doc("Per-episode decrement (linear) or factor (exponential) of epsilon; needed by "
               "those schedules."),
      sdk::param("epsilon_min", &Config::epsilon_min, 0.0)
          .range(0, 1)
          .doc("Floor of a decaying epsilon."),
      sdk::param("initial_weight", &Config::initial_weight, 0.0)
          .doc("Initial value of every weight (0 with rewards of -1 is optimistic on Mountain "
               "Car)."),
      sdk::param("fourier_scaled_alpha", &Config::fourier_scaled_alpha, false)
          .doc("Fourier basis: step alpha / |c_i| on feature i (alpha on the constant), as "
               "Konidaris et al. 2011 recommend."),
      sdk::param("lstd_regularizer", &Config::lstd_regularizer, 0.001)
          .min(0)
          .doc("LSTD: the epsilon of the regulariser epsilon * I that starts the matrix A (must "
               "be > 0)."));

  // The step size applied to the weights.
  double step_size() const { return features == FeatureKind::Tile ? alpha / tilings : alpha; }
  // ε as a function of the training episodes begun.
  EpsilonSchedule schedule() const {
    return {epsilon_schedule, epsilon, epsilon_decay.value_or(0.0), epsilon_min};
  }

  // Checks each parameter against its row, then what the rows cannot: tiles
  // not empty, rbf_width > 0, alpha > 0 for the semi-gradient methods,
  // lstd_regularizer > 0 for LSTD, epsilon_decay given and in range for a
  // decaying schedule, epsilon_min <= epsilon; throws sdk::invalid_argument
  // naming the parameter.
  void validate() const;
  // Logs through `host` the values that these parameters leave unused.
  void log_unused(const sdk::Host& host) const;
};

}  // namespace rl::linear_td
