#include <cstdio>
#include <cstring>
#include <rl/host/calls.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/version.hpp>

namespace rl::host {

HostServices::HostServices() {
  host_.abi_version = RL_ABI_VERSION_INIT;
  host_.name = "rlhost";
  host_.version = kVersion;
  host_.host_data = this;
  host_.get_extension = &get_extension;
  host_.log = &log;
}

void HostServices::offer_env_model(const rl_env_t* env) {
  env_ = env;
  model_ = find_extension<rl_env_tabular_model_t>(*env);
}

const void* HostServices::get_extension(const rl_host_t* host, const char* id) {
  static constexpr rl_host_env_model_t kModel{&model_size, &model_outcomes};
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (id != nullptr && std::strcmp(id, RL_HOST_EXT_ENV_MODEL) == 0 && self->model_ != nullptr)
    return &kModel;
  return nullptr;
}

void HostServices::log(const rl_host_t* host, uint32_t level, const char* message) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (level < self->log_level_ || message == nullptr) return;
  static const char* const kLevels[] = {"debug", "info", "warning", "error"};
  std::fprintf(stderr, "rlhost: plugin %s: %s\n", level <= RL_LOG_ERROR ? kLevels[level] : "log",
               message);
}

rl_status_t HostServices::model_size(const rl_host_t* host, uint64_t* s, uint64_t* a,
                                     rl_error_t* err) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  return self->model_->size(self->env_, s, a, err);
}

rl_status_t HostServices::model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                         rl_model_outcome_t* out, size_t capacity, size_t* count,
                                         rl_error_t* err) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  return self->model_->outcomes(self->env_, s, a, out, capacity, count, err);
}

}  // namespace rl::host
