// The parameters of `linear_td`, as plain values (defaults = the schema's).
#pragma once

#include <cstdint>
#include <optional>
#include <rl/sdk.hpp>
#include <rl/tabular/epsilon_schedule.hpp>
#include <string>
#include <vector>

namespace rl::linear_td {

// ε by training episode, the same schedules as the tabular agents'.
using tabular::EpsilonSchedule;
using tabular::EpsilonScheduleKind;

enum class Method { Sarsa, QLearning, Lstd };
enum class FeatureKind { Tile, Polynomial, Fourier, Rbf };

struct Config {
  Method method = Method::Sarsa;
  FeatureKind features = FeatureKind::Tile;
  uint32_t tilings = 8;
  std::vector<uint32_t> tiles = {8};      // one number, or one per dimension
  uint64_t hash_size = 0;                 // 0: unhashed tiles
  uint32_t order = 3;                     // polynomial / Fourier
  uint32_t rbf_centers = 5;               // per dimension
  std::optional<double> rbf_width;        // absent: the spacing of the centres
  std::vector<double> obs_low, obs_high;  // empty: the observation box's bounds
  // For tile coding the step size used is alpha / tilings (S&B §9.5.4 and
  // §10.1: "α = 0.5/8" for 8 tilings); for the dense bases alpha itself.
  double alpha = 0.1;
  double gamma = 1.0;
  EpsilonSchedule epsilon;
  double initial_weight = 0.0;
  // Fourier basis: step α / ‖c_i‖ for feature i (α for c = 0), as Konidaris
  // et al. 2011 recommend.
  bool fourier_scaled_alpha = false;
  double lstd_regularizer = 1e-3;  // ε of Â = εI + …

  // The step size applied to the weights.
  double step_size() const { return features == FeatureKind::Tile ? alpha / tilings : alpha; }
};

// Reads and cross-checks the parameters (the host has checked types, bounds
// and choices already). Logs a warning through `host` for ignored values.
Config parse_config(const sdk::Params& params, const sdk::Host& host);

}  // namespace rl::linear_td
