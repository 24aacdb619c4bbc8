#include "agent_script.hpp"

#include <rl/host/spaces.hpp>

#include "support.hpp"

namespace rl::host::check {

namespace {

class Script {
 public:
  Script(const rl_agent_t* agent, const rl_space_t& obs, const rl_space_t& act, uint64_t seed,
         const rl_agent_discrete_t* discrete)
      : agent_(agent), discrete_(discrete), obs_(obs), act_(act), rng_(seed) {}

  bool call(rl_status_t st, const rl_error_t& err, const std::string& what) {
    if (st == RL_STATUS_OK) return true;
    run.error = what + " returned " + status_text(st) + ": " + message(err);
    return false;
  }

  bool act(const std::vector<double>& o, bool explore, std::vector<double>& a, const char* where) {
    a.assign(act_.size, 0.0);
    rl_error_t err{};
    rl_status_t st;
    if (discrete_ != nullptr) {
      uint64_t action = 0;
      st = discrete_->act(agent_, static_cast<uint64_t>(o[0]), explore, &action, &err);
      a[0] = static_cast<double>(action);
    } else {
      st = agent_->act(agent_, o.data(), o.size(), explore, a.data(), a.size(), &err);
    }
    if (!call(st, err, std::string("act (") + where + ", explore " + (explore ? "1" : "0") + ")"))
      return false;
    if (run.outside.empty() && !rl_space_contains(&act_, a.data()))
      run.outside = std::string(where) + ": action " + values_text(a) + " for observation " +
                    values_text(o) + " (explore " + (explore ? "1" : "0") + ") lies outside " +
                    describe_space(act_);
    run.actions.push_back(a);
    return true;
  }

  bool episode(bool training, int steps, const char* where) {
    rl_error_t err{};
    if (!call(agent_->begin_episode(agent_, training, &err), err,
              std::string("begin_episode (") + where + ")"))
      return false;
    std::vector<double> o = sample(obs_, rng_), a;
    uint32_t reason = RL_EPISODE_TIME_LIMIT;
    for (int t = 0; t < steps; ++t) {
      if (!act(o, training, a, where)) return false;
      if (!training) {
        o = sample(obs_, rng_);
        continue;
      }
      const std::vector<double> next = sample(obs_, rng_);
      rl_transition_t tr{};
      tr.action = a.data();
      tr.action_length = a.size();
      tr.reward = rng_.uniform(-1.0, 1.0);
      tr.next_observation = next.data();
      tr.observation_length = next.size();
      tr.terminated = rng_.uniform() < 0.1;
      tr.truncated = !tr.terminated && t == steps - 1;
      if (!call(observe(tr, err), err, std::string("observe (") + where + ")")) return false;
      ++run.steps;
      o = next;
      if (tr.terminated) {
        reason = RL_EPISODE_TERMINATED;
        break;
      }
    }
    return call(agent_->end_episode(agent_, reason, &err), err,
                std::string("end_episode (") + where + ")");
  }

  bool probe(int n) {
    rl_error_t err{};
    if (!call(agent_->begin_episode(agent_, 0, &err), err, "begin_episode (probe)")) return false;
    std::vector<double> a;
    for (int i = 0; i < n; ++i) {
      const std::vector<double> o = sample(obs_, rng_);
      if (!act(o, true, a, "probe") || !act(o, false, a, "probe")) return false;
    }
    return call(agent_->end_episode(agent_, RL_EPISODE_ABORTED, &err), err, "end_episode (probe)");
  }

  ScriptRun run;

 private:
  rl_status_t observe(const rl_transition_t& t, rl_error_t& err) {
    if (discrete_ == nullptr) return agent_->observe(agent_, &t, &err);
    const rl_discrete_transition_t d{static_cast<uint64_t>(t.action[0]),
                                     t.reward,
                                     static_cast<uint64_t>(t.next_observation[0]),
                                     t.terminated,
                                     t.truncated,
                                     {}};
    return discrete_->observe(agent_, &d, &err);
  }

  const rl_agent_t* agent_;
  const rl_agent_discrete_t* discrete_;
  rl_space_t obs_, act_;
  sdk::Rng rng_;
};

}  // namespace

ScriptRun run_script(const rl_agent_t* agent, const rl_space_t& observation,
                     const rl_space_t& action, uint64_t seed, const ScriptSize& size,
                     const rl_agent_discrete_t* discrete) {
  Script s(agent, observation, action, seed, discrete);
  bool ok = s.probe(size.probe_observations);
  for (int e = 0; ok && e < size.training_episodes; ++e)
    ok = s.episode(true, size.max_steps, "training");
  if (ok) s.episode(false, size.eval_steps, "evaluation");
  return s.run;
}

std::string first_difference(const ScriptRun& a, const ScriptRun& b) {
  const size_t n = std::min(a.actions.size(), b.actions.size());
  for (size_t i = 0; i < n; ++i)
    if (!same_bits(a.actions[i], b.actions[i]))
      return "act call " + std::to_string(i + 1) + ": " + values_text(a.actions[i]) + " vs " +
             values_text(b.actions[i]);
  if (a.actions.size() != b.actions.size())
    return "one made " + std::to_string(a.actions.size()) + " act calls, the other " +
           std::to_string(b.actions.size());
  return "";
}

}  // namespace rl::host::check
