// rl/sdk/host.hpp — the host's services as seen from a C++ plugin.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <rl/sdk/error.hpp>
#include <string>
#include <vector>

namespace rl::sdk {

class Host {
 public:
  explicit Host(const rl_host_t* host) : host_(host) {}

  void log(rl_log_level_t level, const std::string& message) const {
    if (host_ != nullptr && host_->log != nullptr) host_->log(host_, level, message.c_str());
  }

  const void* extension(const char* id) const {
    if (host_ == nullptr || host_->get_extension == nullptr) return nullptr;
    return host_->get_extension(host_, id);
  }

  // True when the environment offers its tabular model through the host.
  bool has_env_model() const { return extension(RL_HOST_EXT_ENV_MODEL) != nullptr; }

  const rl_host_t* c() const { return host_; }

 private:
  const rl_host_t* host_;
};

// The environment's finite MDP, read through the host: p(s', r | s, a) for
// every state and action.
struct TabularMdp {
  uint64_t states = 0;
  uint64_t actions = 0;
  // outcomes[s * actions + a]
  std::vector<std::vector<rl_model_outcome_t>> outcomes;

  const std::vector<rl_model_outcome_t>& at(uint64_t s, uint64_t a) const {
    return outcomes[s * actions + a];
  }

  // Reads the whole model; throws Error(RL_STATUS_UNSUPPORTED) when the
  // environment has none.
  static TabularMdp read(const Host& host) {
    const auto* model =
        static_cast<const rl_host_env_model_t*>(host.extension(RL_HOST_EXT_ENV_MODEL));
    if (model == nullptr)
      throw Error(RL_STATUS_UNSUPPORTED,
                  "this agent plans with the environment's tabular model, and the environment "
                  "offers none (it lacks the '" RL_EXT_ENV_TABULAR_MODEL "' extension)");
    TabularMdp mdp;
    rl_error_t err{};
    if (model->size(host.c(), &mdp.states, &mdp.actions, &err) != RL_STATUS_OK)
      throw Error(RL_STATUS_INTERNAL, std::string("environment model: ") + err.message);
    mdp.outcomes.resize(mdp.states * mdp.actions);
    std::vector<rl_model_outcome_t> buffer(8);
    for (uint64_t s = 0; s < mdp.states; ++s) {
      for (uint64_t a = 0; a < mdp.actions; ++a) {
        size_t count = 0;
        rl_status_t st =
            model->outcomes(host.c(), s, a, buffer.data(), buffer.size(), &count, &err);
        if (st == RL_STATUS_BUFFER_TOO_SMALL) {
          buffer.resize(count);
          st = model->outcomes(host.c(), s, a, buffer.data(), buffer.size(), &count, &err);
        }
        if (st != RL_STATUS_OK)
          throw Error(RL_STATUS_INTERNAL, std::string("environment model: ") + err.message);
        mdp.outcomes[s * mdp.actions + a].assign(buffer.begin(), buffer.begin() + count);
      }
    }
    return mdp;
  }
};

}  // namespace rl::sdk
