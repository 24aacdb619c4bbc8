// What the environment checks share: the plugin, its parameters, the
// report, fresh instances on demand and the spaces (bounds copied).
#pragma once

#include <rl/host/check.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/params.hpp>
#include <string>
#include <vector>

#include "support.hpp"

namespace rl::host::check {

class EnvContext {
 public:
  EnvContext(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d, const Options& o,
             Report& r, const ParamSet& params)
      : factory_(f), d_(d), options_(o), report_(r), scope_(d.id), params_(params) {}

 protected:
  // A fresh instance, or null after a FAIL line (env.create).
  EnvHandle create(bool report_success = false);
  // Reads and validates both spaces; false after a FAIL line (env.spaces).
  bool spaces(const rl_env_t* env, bool report_success = false);

  const rl_plugin_factory_t& factory_;
  const rl_plugin_descriptor_t& d_;
  const Options& options_;
  Report& report_;
  std::string scope_;
  const ParamSet& params_;
  CheckHost host_ = CheckHost::without_model();
  rl_space_t obs_{}, act_{};
  std::vector<double> obs_low_, obs_high_, act_low_, act_high_;
};

// The core checks (call order, determinism, spaces, metrics); false when no
// instance or no valid spaces could be had.
bool check_env_core(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d, const Options& o,
                    Report& r, const ParamSet& params);
// The checks of the optional extensions: state, tabular model, ANSI render.
void check_env_extensions(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d,
                          const Options& o, Report& r, const ParamSet& params);

}  // namespace rl::host::check
