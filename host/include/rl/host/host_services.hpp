// rl/host/host_services.hpp — the rl_host_t the host hands to the plugin
// instances it creates: the one implementation of rl_host_t, used by
// `rlhost run`, the conformance checker and the tests.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rl::host {

// A tabular model with no environment instance behind it (an MDP written
// in code, a model that fails on purpose), for HostServices::offer_model.
class ModelSource {
 public:
  virtual ~ModelSource() = default;
  // Whether the model is offered: asked on every get_extension call.
  virtual bool available() const { return true; }
  virtual rl_status_t size(uint64_t& states, uint64_t& actions, rl_error_t& err) = 0;
  // The outcomes of (state, action) into `out`. On OK, HostServices sets the
  // count and answers BUFFER_TOO_SMALL when the caller's capacity is short;
  // any other status is returned as it is, with `err`, the count untouched.
  virtual rl_status_t outcomes(uint64_t state, uint64_t action,
                               std::vector<rl_model_outcome_t>& out, rl_error_t& err) = 0;
};

// The rl_host_t given to instances. For agents it may offer a tabular model
// (RL_HOST_EXT_ENV_MODEL): an environment's own (RL_EXT_ENV_TABULAR_MODEL)
// or a ModelSource's. Plugin log lines of the level filter's level or above
// go to the log sink: stderr unless set otherwise.
class HostServices {
 public:
  // Called with the level and the message (which may be NULL).
  using LogSink = std::function<void(uint32_t level, const char* message)>;

  // `name` is rl_host_t's name; `version` its version (NULL: the host's).
  explicit HostServices(std::string name = "rlhost", const char* version = nullptr);
  HostServices(const HostServices&) = delete;
  HostServices& operator=(const HostServices&) = delete;
  const rl_host_t* c() const { return &host_; }

  // Offers `env`'s tabular model when it has one, and no model otherwise.
  // `env` must outlive the offer.
  void offer_env_model(const rl_env_t* env);
  // Offers `source`'s model (NULL: no model). `source` must outlive the offer.
  void offer_model(ModelSource* source);
  // Whether RL_HOST_EXT_ENV_MODEL is offered now.
  bool offers_model() const;

  // Messages of level >= this go to the log sink (RL_LOG_DEBUG: all).
  void set_log_level(uint32_t level) { log_level_ = level; }
  // Where messages go; an empty sink drops them.
  void set_log_sink(LogSink sink) { log_sink_ = std::move(sink); }
  // The default sink: "rlhost: plugin warning: <message>" on stderr.
  static void log_to_stderr(uint32_t level, const char* message);

 private:
  static const void* get_extension(const rl_host_t* host, const char* id);
  static void log(const rl_host_t* host, uint32_t level, const char* message);
  static rl_status_t model_size(const rl_host_t* host, uint64_t* s, uint64_t* a, rl_error_t* err);
  static rl_status_t model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                    rl_model_outcome_t* out, size_t capacity, size_t* count,
                                    rl_error_t* err);
  rl_host_t host_{};
  std::string name_;
  const rl_env_t* env_ = nullptr;
  const rl_env_tabular_model_t* model_ = nullptr;
  ModelSource* source_ = nullptr;
  uint32_t log_level_ = RL_LOG_WARNING;
  LogSink log_sink_ = &log_to_stderr;
};

}  // namespace rl::host
