// rl/host/registry.hpp — finding plugins by id on the plugin path, or by file.
#pragma once

#include <map>
#include <memory>
#include <rl/host/plugin_library.hpp>
#include <string>
#include <vector>

namespace rl::host {

struct PluginRef {
  std::shared_ptr<PluginLibrary> library;
  const rl_plugin_descriptor_t* descriptor = nullptr;
};

class Registry {
 public:
  // Folders searched for plugins, in order: `extra` (from --plugin-path),
  // then RL_PLUGIN_PATH (colon-separated), then the folder `plugins` beside
  // the executable's folder (build/plugins for build/bin/rlhost) and the
  // installed plugin folder (PREFIX/lib/rlhost/plugins for PREFIX/bin/rlhost).
  explicit Registry(std::vector<std::string> extra = {});

  const std::vector<std::string>& search_path() const { return path_; }

  // Every plugin in every library on the path. Libraries that fail to load
  // are reported in `problems` (one line each) rather than thrown.
  std::vector<PluginRef> all(std::vector<std::string>* problems = nullptr);

  // Resolves a scenario's `plugin` (an id, or a path to a .so when it
  // contains '/' or ends in ".so") and optional `id` to a plugin of the
  // given kind. Relative paths are tried against `base_dir` first, then the
  // working directory. Throws UsageError or PluginError with a clear message.
  PluginRef resolve(const std::string& plugin, const std::string& id, uint32_t kind,
                    const std::string& base_dir = "");

  // Opens (or reuses) the library at this path.
  std::shared_ptr<PluginLibrary> open(const std::string& path);

 private:
  std::vector<std::string> path_;
  std::map<std::string, std::shared_ptr<PluginLibrary>> open_;
  std::vector<std::string> files();
};

bool looks_like_path(const std::string& plugin);

}  // namespace rl::host
