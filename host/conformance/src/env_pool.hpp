// Environment instances (default parameters, or --set values) whose spaces and models the
// agent checks borrow: from --env libraries and from the checked library.
#pragma once

#include <memory>
#include <rl/host/check.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/plugin_library.hpp>
#include <string>
#include <vector>

#include "support.hpp"

namespace rl::host::check {

class EnvPool {
 public:
  explicit EnvPool(const Options& options) : options_(options) {}
  EnvPool(const EnvPool&) = delete;
  EnvPool& operator=(const EnvPool&) = delete;

  // Opens an environment library given with --env and adds its
  // environments; a library that fails to load, or an environment that
  // fails to be created, is a FAIL line with scope "--env".
  void add_library(const std::string& path, Report& report);
  // Adds the environments of the checked library (their own checks report
  // any failure, so nothing is reported here).
  void add_factory(const rl_plugin_factory_t& factory);

  const std::vector<EnvSpaces>& spaces() const { return spaces_; }

 private:
  // Creates `d` with default parameters; returns "" or why not.
  std::string add(const rl_plugin_factory_t& factory, const rl_plugin_descriptor_t& d);
  const Options& options_;
  // Declared in this order so that instances go first, then the host
  // they were given, then the libraries.
  std::vector<std::shared_ptr<PluginLibrary>> libraries_;
  CheckHost host_ = CheckHost::without_model();
  std::vector<EnvHandle> envs_;
  std::vector<EnvSpaces> spaces_;
};

}  // namespace rl::host::check
