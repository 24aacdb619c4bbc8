// What the bandit agents share: one state (the observation is ignored), k
// discrete actions, a generator, a fresh start at every episode (each episode
// is one independent run of the testbed), learning only in training episodes,
// and checkpoints of the estimates. Each algorithm writes select() and
// update(), and names its arrays for the checkpoint.
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <span>
#include <vector>

namespace rl::bandits {

class BanditAgent : public sdk::Agent, public sdk::DiscreteAgent, public sdk::Checkpointable {
 public:
  // Throws sdk::invalid_argument naming `id` unless both spaces are discrete.
  BanditAgent(const char* id, const sdk::Space& observation, const sdk::Space& action,
              uint64_t seed);

  // A new run: t = 0 and the algorithm's initial estimates (start_run).
  void begin_episode(bool training) override;
  void act(std::span<const double>, bool explore, std::span<double> action) final {
    action[0] = static_cast<double>(act_discrete(0, explore));
  }
  void observe(const sdk::Transition& t) final {
    observe_discrete({a_, t.reward, 0, t.terminated, t.truncated});
  }
  uint64_t act_discrete(uint64_t, bool explore) final {
    a_ = select(explore);
    return a_;
  }
  // Learns from R_t in training episodes only.
  void observe_discrete(const sdk::DiscreteTransition& t) final {
    if (!training_) return;
    ++t_;
    update(a_, t.reward);
  }

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;

  uint64_t arms() const { return k_; }

 protected:
  // Resets the estimates to their initial values.
  virtual void start_run() = 0;
  // A_t: exploring in training, the greedy choice otherwise.
  virtual uint64_t select(bool explore) = 0;
  // Learns from R_t for A_t; t_ counts the rewards seen, this one included.
  virtual void update(uint64_t a, double reward) = 0;
  // The algorithm's per-arm arrays, each of size k (saved in checkpoints).
  virtual std::vector<std::vector<double>*> arrays() = 0;

  // argmax_a v(a), ties broken uniformly at random (S&B 2.2: "with ties broken randomly").
  uint64_t argmax(const std::vector<double>& v);

  const char* id_;
  const uint64_t k_;
  sdk::Rng rng_;
  int64_t t_ = 0;  // rewards seen in this run
  uint64_t a_ = 0;
  bool training_ = false;
};

}  // namespace rl::bandits
