// rl/host/host_services.hpp — the rl_host_t the host hands to the plugin
// instances it creates.
#pragma once

#include <rl/plugin.h>

namespace rl::host {

// The rl_host_t given to instances. For agents it offers the environment's
// tabular model (RL_HOST_EXT_ENV_MODEL) when the environment has one.
class HostServices {
 public:
  HostServices();
  HostServices(const HostServices&) = delete;
  HostServices& operator=(const HostServices&) = delete;
  const rl_host_t* c() const { return &host_; }
  void offer_env_model(const rl_env_t* env);
  // Messages of level >= this are printed to stderr.
  void set_log_level(uint32_t level) { log_level_ = level; }

 private:
  static const void* get_extension(const rl_host_t* host, const char* id);
  static void log(const rl_host_t* host, uint32_t level, const char* message);
  static rl_status_t model_size(const rl_host_t* host, uint64_t* s, uint64_t* a, rl_error_t* err);
  static rl_status_t model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                    rl_model_outcome_t* out, size_t capacity, size_t* count,
                                    rl_error_t* err);
  rl_host_t host_{};
  const rl_env_t* env_ = nullptr;
  const rl_env_tabular_model_t* model_ = nullptr;
  uint32_t log_level_ = RL_LOG_WARNING;
};

}  // namespace rl::host
