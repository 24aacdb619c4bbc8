#include "taxi_env.hpp"

#include "render.hpp"

namespace rl::taxi {

const Dynamics& Taxi::dynamics() {
  static const Dynamics d;
  return d;
}

uint32_t Taxi::reset(uint64_t seed) {
  rng_.reseed(seed);
  const auto& initial = dynamics().initial_states();
  state_ = initial[rng_.below(initial.size())];
  last_action_.reset();
  success_ = 0;
  illegal_ = 0;
  return state_;
}

void Taxi::place(uint32_t state) {
  if (state >= kStates)
    throw sdk::invalid_argument("taxi: state " + std::to_string(state) +
                                " does not exist; allowed are 0 to 499");
  state_ = state;
}

void Taxi::episode_metrics(std::vector<sdk::Metric>& out) const {
  out.push_back({"success", static_cast<double>(success_)});
  out.push_back({"illegal_actions", static_cast<double>(illegal_)});
}

void Taxi::model_outcomes(uint64_t state, uint64_t action,
                          std::vector<rl_model_outcome_t>& out) const {
  const Outcome& o = dynamics().at(static_cast<uint32_t>(state), static_cast<uint32_t>(action));
  rl_model_outcome_t m{};
  m.probability = 1.0;
  m.next_state = o.next;
  m.reward = o.reward;
  m.terminal = o.terminated;
  out.push_back(m);
}

std::string Taxi::render_ansi() const { return render(state_, last_action_); }

void Taxi::save(sdk::ByteWriter& out) const {
  out.rng(rng_);
  out.pod(state_);
  out.pod(static_cast<uint32_t>(last_action_ ? *last_action_ : kActions));
  out.pod(success_);
  out.pod(illegal_);
}

void Taxi::load(sdk::ByteReader& in) {
  sdk::Rng rng;
  in.rng(rng);
  const auto state = in.pod<uint32_t>();
  const auto last = in.pod<uint32_t>();
  const auto success = in.pod<uint8_t>();
  const auto illegal = in.pod<uint64_t>();
  if (state >= kStates || last > kActions || success > 1)
    throw sdk::Error(RL_STATUS_IO, "taxi checkpoint: corrupt state");
  rng_ = rng;
  state_ = state;
  last_action_ = last < kActions ? std::optional<uint32_t>(last) : std::nullopt;
  success_ = success;
  illegal_ = illegal;
}

}  // namespace rl::taxi
