#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <rl/host/errors.hpp>
#include <rl/host/registry.hpp>
#include <system_error>

#include "suggest.hpp"

namespace fs = std::filesystem;

namespace rl::host {

namespace {

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::vector<std::string> split_colons(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t end = s.find(':', start);
    const std::string part =
        s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!part.empty()) out.push_back(part);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

bool looks_like_path(const std::string& plugin) {
  return plugin.find('/') != std::string::npos ||
         (plugin.size() > 3 && plugin.compare(plugin.size() - 3, 3, ".so") == 0);
}

Registry::Registry(std::vector<std::string> extra) : path_(std::move(extra)) {
  if (const char* env = std::getenv("RL_PLUGIN_PATH"))
    for (auto& p : split_colons(env)) path_.push_back(p);
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    // build/bin/rlhost → build/plugins; PREFIX/bin/rlhost → PREFIX/lib/rlhost/plugins.
    const fs::path build_dir = fs::path(exe).parent_path() / "plugins";
    const fs::path installed = fs::path(exe) / RL_PLUGIN_DIR_FROM_BIN;
    std::error_code ec;
    if (fs::is_directory(build_dir, ec)) path_.push_back(build_dir.string());
    if (fs::is_directory(installed, ec))
      path_.push_back(fs::weakly_canonical(installed, ec).string());
  }
}

std::vector<std::string> Registry::files() {
  std::vector<std::string> out;
  for (const auto& dir : path_) {
    std::error_code ec;
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so" && e.is_regular_file()) here.push_back(e.path().string());
    std::sort(here.begin(), here.end());
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

std::shared_ptr<PluginLibrary> Registry::open(const std::string& path) {
  std::error_code ec;
  const std::string key = fs::weakly_canonical(path, ec).string();
  auto it = open_.find(key);
  if (it != open_.end()) return it->second;
  auto lib = PluginLibrary::open(path);
  open_[key] = lib;
  return lib;
}

std::vector<PluginRef> Registry::all(std::vector<std::string>* problems) {
  std::vector<PluginRef> out;
  for (const auto& file : files()) {
    try {
      auto lib = open(file);
      for (const auto* d : lib->descriptors()) out.push_back({lib, d});
    } catch (const std::exception& e) {
      if (problems) problems->push_back(e.what());
    }
  }
  return out;
}

PluginRef Registry::resolve(const std::string& plugin, const std::string& id, uint32_t kind,
                            const std::string& base_dir) {
  const std::string want = kind_name(kind);
  if (looks_like_path(plugin)) {
    fs::path p(plugin);
    if (p.is_relative() && !base_dir.empty() && fs::exists(fs::path(base_dir) / p))
      p = fs::path(base_dir) / p;
    if (!fs::exists(p))
      throw UsageError(
          "plugin file '" + plugin + "' does not exist" +
          (base_dir.empty() ? "" : " (looked beside the scenario and in the working directory)"));
    auto lib = open(p.string());
    std::vector<const rl_plugin_descriptor_t*> of_kind;
    for (const auto* d : lib->descriptors())
      if (d->kind == kind) of_kind.push_back(d);
    if (!id.empty()) {
      const auto* d = lib->find(id);
      if (d == nullptr) {
        std::vector<std::string> ids;
        for (const auto* x : lib->descriptors()) ids.push_back(x->id);
        throw UsageError("plugin file '" + p.string() + "' holds no plugin with id '" + id + "'" +
                         did_you_mean(id, ids) + "; it holds: " + join(ids, ", "));
      }
      if (d->kind != kind)
        throw UsageError("plugin '" + id + "' in '" + p.string() + "' is an " + kind_name(d->kind) +
                         ", but an " + want + " is needed here");
      return {lib, d};
    }
    if (of_kind.size() == 1) return {lib, of_kind[0]};
    if (of_kind.empty())
      throw UsageError("plugin file '" + p.string() + "' holds no " + want + " plugin");
    std::vector<std::string> ids;
    for (const auto* x : of_kind) ids.push_back(x->id);
    throw UsageError("plugin file '" + p.string() + "' holds several " + want +
                     " plugins; choose one with id = \"...\": " + join(ids, ", "));
  }

  std::vector<std::string> problems;
  std::vector<std::string> ids_of_kind;
  for (const auto& ref : all(&problems)) {
    if (plugin == ref.descriptor->id) {
      if (ref.descriptor->kind != kind)
        throw UsageError("plugin '" + plugin + "' (" + ref.library->path() + ") is an " +
                         kind_name(ref.descriptor->kind) + ", but an " + want + " is needed here");
      return ref;
    }
    if (ref.descriptor->kind == kind) ids_of_kind.push_back(ref.descriptor->id);
  }
  std::string msg = "no " + want + " plugin with id '" + plugin + "' on the plugin path (" +
                    join(path_, ":") + ")" + did_you_mean(plugin, ids_of_kind) +
                    gymnasium_hint(plugin);
  if (!ids_of_kind.empty()) msg += "; " + want + "s available: " + join(ids_of_kind, ", ");
  for (const auto& p : problems) msg += "\n  (skipped: " + p + ")";
  throw UsageError(msg);
}

}  // namespace rl::host
