#include "scenario_lookup.hpp"

#include <algorithm>
#include <filesystem>
#include <rl/host/errors.hpp>
#include <system_error>
#include <vector>

#include "suggest.hpp"

namespace fs = std::filesystem;

namespace rl::cli {

namespace {

struct Installed {
  std::string name;  // "tabular/lecture3x3-value-iteration"
  std::string stem;  // "lecture3x3-value-iteration"
  std::string path;
};

std::vector<Installed> installed_scenarios(const std::string& dir) {
  std::vector<Installed> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".toml" || !it->is_regular_file(ec)) continue;
    fs::path rel = fs::relative(it->path(), dir, ec);
    rel.replace_extension();
    out.push_back({rel.generic_string(), it->path().stem().string(), it->path().string()});
  }
  std::sort(out.begin(), out.end(),
            [](const Installed& a, const Installed& b) { return a.name < b.name; });
  return out;
}

}  // namespace

std::string installed_scenario_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path dir = exe.parent_path() / RL_SCENARIO_DIR_FROM_BIN;
  if (!fs::is_directory(dir, ec)) return "";
  return fs::weakly_canonical(dir, ec).string();
}

std::string find_scenario(const std::string& arg, const std::string& installed_dir) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  if (fs::exists(arg, ec)) throw host::UsageError("scenario '" + arg + "' is not a file");
  if (installed_dir.empty())
    throw host::UsageError("scenario file '" + arg +
                           "' does not exist (and this rlhost has no installed scenarios to "
                           "look a name up in)");
  std::string name = arg;
  if (fs::path(name).extension() == ".toml") name.resize(name.size() - 5);
  const auto all = installed_scenarios(installed_dir);
  std::vector<const Installed*> by_stem;
  for (const auto& s : all) {
    if (s.name == name) return s.path;
    if (s.stem == name) by_stem.push_back(&s);
  }
  if (by_stem.size() == 1) return by_stem.front()->path;
  if (by_stem.size() > 1) {
    std::vector<std::string> names;
    for (const auto* s : by_stem) names.push_back(s->name);
    throw host::UsageError("scenario name '" + arg + "' is ambiguous: " + host::join(names, ", ") +
                           " are installed in " + installed_dir + "; give the folder too");
  }
  std::vector<std::string> candidates;
  for (const auto& s : all) {
    candidates.push_back(s.name);
    candidates.push_back(s.stem);
  }
  throw host::UsageError("scenario '" + arg +
                         "' is neither a file nor the name of an installed scenario" +
                         host::did_you_mean(name, candidates) + " (" + std::to_string(all.size()) +
                         " installed in " + installed_dir + ")");
}

}  // namespace rl::cli
