// The `driving` environment: keep a bicycle-model car with Fiala tyres in its
// lane on a circular road, at the expected speed, under road-ramp and
// acceleration disturbances.
//
// Observation [rho - radius, psi, u - u_exp, v, omega]; action (delta, a_x)
// in [-1, 1]^2, scaled by max_steer and max_accel.
#pragma once

#include <rl/sdk.hpp>
#include <string>
#include <vector>
#include <vehicle/bicycle_model.hpp>

#include "driving_config.hpp"
#include "reward.hpp"

namespace rl::driving {

// One recorded instant of the episode (for the picture).
struct Sample {
  double t, d_rho, psi, d_u, theta;
  double steer, accel;  // the action that led here, in [-1, 1] (0 at the start)
};

// The picture shows at most this many instants (10,000 s at dt = 0.05 s);
// the metrics always cover the whole episode.
inline constexpr size_t kMaxRecorded = 200000;

class DrivingEnv : public sdk::Env, public sdk::PngRender, public sdk::Checkpointable {
 public:
  DrivingEnv(const sdk::Params& params, const sdk::Host& host);
  explicit DrivingEnv(const DrivingConfig& config);

  sdk::Space observation_space() const override;
  sdk::Space action_space() const override;
  void reset(uint64_t seed, std::span<double> observation) override;
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override;
  void episode_metrics(std::vector<sdk::Metric>& out) const override;
  std::string render_png() const override;
  // The whole episode so far: state, generator, statistics and the recorded path.
  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

  // For tests: the full state, and the reward's terms of the last step.
  const vehicle::State& state() const { return x_; }
  const RewardTerms& last_reward_terms() const { return last_terms_; }
  const DrivingConfig& config() const { return config_; }
  const std::vector<Sample>& trajectory() const { return trajectory_; }

 private:
  void write_observation(std::span<double> observation) const;
  void record(double steer, double accel);
  bool left_lane() const;

  DrivingConfig config_;
  vehicle::BicycleModel model_;
  sdk::Rng rng_;
  vehicle::State x_;
  RewardTerms last_terms_{};
  // Episode statistics over the states visited, the start included.
  size_t steps_ = 0;
  double sum_abs_d_rho_ = 0.0, max_abs_d_rho_ = 0.0, sum_abs_psi_ = 0.0, sum_abs_d_u_ = 0.0;
  bool failed_ = false;
  std::vector<Sample> trajectory_;
};

}  // namespace rl::driving
