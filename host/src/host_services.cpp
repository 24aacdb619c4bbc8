#include <algorithm>
#include <cstdio>
#include <cstring>
#include <rl/host/calls.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/version.hpp>

namespace rl::host {

HostServices::HostServices(std::string name, const char* version) : name_(std::move(name)) {
  host_.abi_version = RL_ABI_VERSION_INIT;
  host_.name = name_.c_str();
  host_.version = version != nullptr ? version : kVersion;
  host_.host_data = this;
  host_.get_extension = &get_extension;
  host_.log = &log;
}

void HostServices::offer_env_model(const rl_env_t* env) {
  env_ = env;
  model_ = find_extension<rl_env_tabular_model_t>(*env);
  source_ = nullptr;
}

void HostServices::offer_model(ModelSource* source) {
  env_ = nullptr;
  model_ = nullptr;
  source_ = source;
}

bool HostServices::offers_model() const {
  return model_ != nullptr || (source_ != nullptr && source_->available());
}

const void* HostServices::get_extension(const rl_host_t* host, const char* id) {
  static constexpr rl_host_env_model_t kModel{&model_size, &model_outcomes};
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (id != nullptr && std::strcmp(id, RL_HOST_EXT_ENV_MODEL) == 0 && self->offers_model())
    return &kModel;
  return nullptr;
}

void HostServices::log(const rl_host_t* host, uint32_t level, const char* message) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (level < self->log_level_ || !self->log_sink_) return;
  self->log_sink_(level, message);
}

void HostServices::log_to_stderr(uint32_t level, const char* message) {
  if (message == nullptr) return;
  static const char* const kLevels[] = {"debug", "info", "warning", "error"};
  std::fprintf(stderr, "rlhost: plugin %s: %s\n", level <= RL_LOG_ERROR ? kLevels[level] : "log",
               message);
}

rl_status_t HostServices::model_size(const rl_host_t* host, uint64_t* s, uint64_t* a,
                                     rl_error_t* err) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (self->model_ != nullptr) return self->model_->size(self->env_, s, a, err);
  return self->source_->size(*s, *a, *err);
}

rl_status_t HostServices::model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                         rl_model_outcome_t* out, size_t capacity, size_t* count,
                                         rl_error_t* err) {
  const auto* self = static_cast<const HostServices*>(host->host_data);
  if (self->model_ != nullptr)
    return self->model_->outcomes(self->env_, s, a, out, capacity, count, err);
  std::vector<rl_model_outcome_t> outcomes;
  const rl_status_t st = self->source_->outcomes(s, a, outcomes, *err);
  if (st != RL_STATUS_OK) return st;
  *count = outcomes.size();
  if (capacity < outcomes.size()) return RL_STATUS_BUFFER_TOO_SMALL;
  std::copy(outcomes.begin(), outcomes.end(), out);
  return RL_STATUS_OK;
}

}  // namespace rl::host
