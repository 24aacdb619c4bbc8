// The library checks (loading, exported symbols, ABI, factory) and the walk
// over every plugin the library holds.
#include <dlfcn.h>

#include <cstring>
#include <rl/host/check.hpp>
#include <rl/host/plugin_library.hpp>
#include <rl/host/validate.hpp>
#include <set>
#include <stdexcept>

#include "env_pool.hpp"

namespace rl::host::check {

namespace {

const char* const kScope = "library";

// Closes the library when the checks are done (every instance is gone by then).
struct Handle {
  void* h = nullptr;
  ~Handle() {
    if (h) dlclose(h);
  }
};

void check_symbols(const std::string& path, Report& report) {
  std::vector<std::string> symbols;
  try {
    symbols = exported_symbols(path);
  } catch (const std::exception& e) {
    report.fail(kScope, "symbols", e.what());
    return;
  }
  bool entry = false;
  std::vector<std::string> others;
  for (const auto& s : symbols) {
    if (s == RL_PLUGIN_ENTRY_SYMBOL)
      entry = true;
    else
      others.push_back(s);
  }
  std::string list;
  for (size_t i = 0; i < others.size() && i < 20; ++i) list += (i ? ", " : "") + others[i];
  if (others.size() > 20) list += ", ... (" + std::to_string(others.size()) + " in all)";
  if (entry && others.empty())
    report.pass(kScope, "symbols", "exports exactly one dynamic symbol, " RL_PLUGIN_ENTRY_SYMBOL);
  else if (!entry)
    report.fail(kScope, "symbols",
                "does not export " RL_PLUGIN_ENTRY_SYMBOL +
                    (others.empty() ? std::string() : "; exports " + list));
  else
    report.fail(kScope, "symbols",
                "exports " + std::to_string(others.size()) +
                    " symbol(s) besides " RL_PLUGIN_ENTRY_SYMBOL ": " + list +
                    " (build with rl_add_plugin: hidden visibility and the version script)");
}

}  // namespace

Report check_library(const std::string& path, const Options& options) {
  Report report;
  check_library(path, options, report);
  return report;
}

void check_library(const std::string& path, const Options& options, Report& report) {
  Handle lib;
  EnvPool pool(options);  // destroyed before `lib` closes the library its instances come from
  dlerror();
  lib.h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib.h == nullptr) {
    const char* why = dlerror();
    report.fail(
        kScope, "load",
        std::string("dlopen(RTLD_NOW | RTLD_LOCAL) failed: ") + (why ? why : "unknown error"));
    check_symbols(path, report);
    return;
  }
  report.pass(kScope, "load", "dlopen(RTLD_NOW | RTLD_LOCAL) succeeded");
  check_symbols(path, report);

  const auto* entry = static_cast<const rl_plugin_entry_t*>(dlsym(lib.h, RL_PLUGIN_ENTRY_SYMBOL));
  if (entry == nullptr) {
    report.fail(kScope, "abi", "no " RL_PLUGIN_ENTRY_SYMBOL " to read the ABI version from");
    return;
  }
  const std::string versions = "library ABI " + version_string(entry->abi_version) + ", host ABI " +
                               version_string(rl_version_t RL_ABI_VERSION_INIT);
  if (entry->abi_version.major != RL_ABI_VERSION_MAJOR) {
    report.fail(kScope, "abi", versions + ": the major versions differ, so nothing else is called");
    return;
  }
  report.pass(kScope, "abi", versions);

  validate::Problems problems;  // the host's validator, as the loader uses it
  validate::entry(*entry, problems);
  if (!problems.empty()) {
    report.fail(kScope, "factory", validate::join(problems));
    return;
  }
  const auto* factory =
      static_cast<const rl_plugin_factory_t*>(entry->get_factory(RL_PLUGIN_FACTORY_ID));
  if (factory != nullptr) validate::factory(*factory, problems);
  if (factory == nullptr || !problems.empty()) {
    report.fail(kScope, "factory",
                factory == nullptr ? "get_factory(\"" RL_PLUGIN_FACTORY_ID "\") returned NULL"
                                   : validate::join(problems));
    return;
  }
  const uint32_t n = factory->count(factory);
  std::string problem;
  if (n == 0)
    problem = "count() is 0: the library holds no plugins";
  else if (entry->get_factory("rl.no_such_factory") != nullptr)
    problem = "get_factory of an unknown id did not return NULL";
  else if (factory->descriptor(factory, n) != nullptr)
    problem = "descriptor(count) did not return NULL";
  if (!problem.empty()) {
    report.fail(kScope, "factory", problem);
    if (n == 0) return;
  } else {
    report.pass(kScope, "factory", std::to_string(n) + " plugin(s)");
  }

  for (const auto& path : options.env_libraries) pool.add_library(path, report);
  pool.add_factory(*factory);

  std::set<std::string> ids;
  for (uint32_t i = 0; i < n; ++i) {
    const rl_plugin_descriptor_t* d = factory->descriptor(factory, i);
    if (d == nullptr) {
      report.fail(kScope, "descriptor." + std::to_string(i),
                  "descriptor(" + std::to_string(i) + ") returned NULL");
      continue;
    }
    check_descriptor(*d, report);
    if (d->id == nullptr || d->id[0] == '\0') continue;  // nothing to create it by
    const bool unique = ids.insert(d->id).second;
    report.expect(
        unique, d->id, "descriptor.unique",
        unique ? "id unique within the library" : "another plugin in this library has the same id");
    if (!unique) continue;
    if (d->kind == RL_PLUGIN_ENVIRONMENT)
      check_env(*factory, *d, options, report);
    else if (d->kind == RL_PLUGIN_AGENT)
      check_agent(*factory, *d, options, report, pool.spaces());
  }
}

}  // namespace rl::host::check
