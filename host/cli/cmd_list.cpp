// rlhost list — every plugin on the plugin path.
#include <cstdio>
#include <rl/host/errors.hpp>
#include <rl/host/registry.hpp>

#include "commands.hpp"
#include "suggest.hpp"

namespace rl::cli {

int cmd_list(Args& args, const Globals& globals) {
  if (!args.done()) throw host::UsageError("list takes no arguments; got '" + args.peek() + "'");
  host::Registry registry(globals.plugin_path);
  std::vector<std::string> problems;
  const auto plugins = registry.all(&problems);
  std::printf("%-20s %-12s %-9s %s\n", "ID", "KIND", "VERSION", "FILE");
  for (const auto& p : plugins)
    std::printf("%-20s %-12s %-9s %s\n", p.descriptor->id, host::kind_name(p.descriptor->kind),
                p.descriptor->version ? p.descriptor->version : "?", p.library->path().c_str());
  for (const auto& p : problems) std::fprintf(stderr, "rlhost: skipped: %s\n", p.c_str());
  if (plugins.empty())
    std::fprintf(stderr, "rlhost: no plugins found on the plugin path (%s)\n",
                 host::join(registry.search_path(), ":").c_str());
  return 0;
}

}  // namespace rl::cli
