#include "maximization_bias.hpp"

namespace rl::maximization_bias {

namespace {

const Config& validated(const Config& c) {
  if (c.left_actions >= c.actions)
    sdk::bad_param("maximization_bias", "left_actions", static_cast<double>(c.left_actions),
                   "must be less than actions (" + std::to_string(c.actions) +
                       "): at least one of A's actions goes right");
  return c;
}

}  // namespace

MaximizationBias::MaximizationBias(const Config& config) : config_(validated(config)) {}

MaximizationBias::MaximizationBias(const sdk::Params& params, const sdk::Host&)
    : MaximizationBias(Config::schema.read(params, "maximization_bias")) {}

void MaximizationBias::reset(uint64_t seed) {
  rng_.reseed(seed);
  state_ = A;
  left_ = 0;
}

sdk::StepResult MaximizationBias::step_discrete(uint64_t action, uint64_t& state) {
  if (state_ == A && goes_left(action)) {
    left_ = 1;
    state = state_ = B;
    return {0.0, false, false};
  }
  // Right from A pays 0; any action in B pays N(mean_b, 1); both end the episode.
  const double reward = state_ == B ? rng_.normal(config_.mean_b, 1.0) : 0.0;
  state = state_ = End;
  return {reward, true, false};
}

void MaximizationBias::episode_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"success", static_cast<double>(state_ == End && !left_)});
  out.push_back({"left", static_cast<double>(left_)});
}

std::string MaximizationBias::render_ansi() const {
  std::string out = "[End] <- B <- A -> [End]\n";
  out += state_ == A ? "              ^ agent\n" : state_ == B ? "         ^ agent\n" : "(ended)\n";
  return out;
}

void MaximizationBias::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(state_);
  out.pod(left_);
}

void MaximizationBias::load(sdk::ByteReader& in) {
  sdk::Rng rng;
  in.rng(rng);
  const auto state = in.pod<uint32_t>();
  const auto left = in.pod<uint8_t>();
  if (state > End || left > 1)
    throw sdk::Error(RL_STATUS_IO, "maximization_bias checkpoint: corrupt state");
  rng_ = rng;
  state_ = state;
  left_ = left;
}

}  // namespace rl::maximization_bias
