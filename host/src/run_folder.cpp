#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/registry.hpp>
#include <rl/host/results.hpp>
#include <rl/host/run_folder.hpp>
#include <sstream>

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace rl::host {

namespace {

// The plugin of [section] as an absolute path when it is a relative path.
void absolute_plugin(toml::table& root, const std::string& section, const std::string& dir) {
  toml::table* t = root[section].as_table();
  if (t == nullptr) return;
  const auto plugin = (*t)["plugin"].value<std::string>();
  if (!plugin || !looks_like_path(*plugin) || fs::path(*plugin).is_absolute()) return;
  t->insert_or_assign("plugin", fs::absolute(fs::path(dir) / *plugin).lexically_normal().string());
}

// The table as a TOML file: its values, then each sub-table under its
// [header] (inline tables, such as an expectation's bounds, stay inline).
void write_toml(const toml::table& t, const std::string& path, std::string& out) {
  for (const auto& [key, value] : t)
    if (!value.is_table() || value.as_table()->is_inline())
      out += toml_key_text(std::string(key.str())) + " = " + toml_value_text(value) + "\n";
  for (const auto& [key, value] : t)
    if (value.is_table() && !value.as_table()->is_inline()) {
      const std::string sub =
          path + (path.empty() ? "" : ".") + toml_key_text(std::string(key.str()));
      out += "\n[" + sub + "]\n";
      write_toml(*value.as_table(), sub, out);
    }
}

void flatten_toml(const toml::table& t, const std::string& prefix,
                  std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, value] : t) {
    const std::string k = prefix + std::string(key.str());
    if (const toml::table* sub = value.as_table())
      flatten_toml(*sub, k + ".", out);
    else
      out.emplace_back(k, toml_value_text(value));
  }
}

json read_json(const std::string& path) {
  try {
    return json::parse(read_file(path));
  } catch (const json::exception& e) {
    throw UsageError(path + ": not valid JSON (" + e.what() + ")");
  }
}

double number_at(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) throw UsageError(where + ": no '" + key + "'");
  const json& v = j.at(key);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw UsageError(where + ": '" + key + "' is not a number");
  return v.get<double>();
}

// The figures of figures(RunResult), in its order, from summary.json.
std::vector<std::pair<std::string, double>> read_figures(const json& j, const std::string& file) {
  if (!j.contains("train") || !j.contains("eval") || !j["train"].is_object() ||
      !j["eval"].is_object())
    throw UsageError(file + ": no 'train' and 'eval' results");
  const json& train = j["train"];
  const json& eval = j["eval"];
  std::vector<std::pair<std::string, double>> f;
  for (const char* k : {"episodes", "steps", "mean_return", "last_mean_return"})
    f.emplace_back(std::string("train.") + k, number_at(train, k, file + ": train"));
  for (const char* k : {"episodes", "mean_return", "std_return", "mean_length"})
    f.emplace_back(std::string("eval.") + k, number_at(eval, k, file + ": eval"));
  if (eval.contains("success_rate") && !eval["success_rate"].is_null())
    f.emplace_back("eval.success_rate", number_at(eval, "success_rate", file + ": eval"));
  const json empty = json::object();
  const json& eval_metrics = eval.contains("metrics") ? eval["metrics"] : empty;
  const json& train_metrics = train.contains("metrics") ? train["metrics"] : empty;
  for (const auto& [name, value] : eval_metrics.items()) {
    f.emplace_back("eval.metrics." + name, number_at(eval_metrics, name, file + ": eval.metrics"));
    if (train_metrics.contains(name))
      f.emplace_back("train.metrics." + name,
                     number_at(train_metrics, name, file + ": train.metrics"));
  }
  for (const auto& [name, value] : train_metrics.items())
    if (!eval_metrics.contains(name))
      f.emplace_back("train.metrics." + name,
                     number_at(train_metrics, name, file + ": train.metrics"));
  return f;
}

}  // namespace

void write_scenario_copy(const std::string& dir, const Scenario& s,
                         const std::optional<std::string>& agent_override) {
  toml::table root = s.root;
  root.insert_or_assign("name", s.name);
  root.erase("sweep");
  if (toml::table* train = root["train"].as_table()) {
    train->erase("seeds");
    train->insert_or_assign("seed", static_cast<int64_t>(s.seed));
  } else {
    root.insert_or_assign("train", toml::table{{"seed", static_cast<int64_t>(s.seed)}});
  }
  absolute_plugin(root, "env", s.dir);
  absolute_plugin(root, "agent", s.dir);
  if (agent_override) {
    if (toml::table* agent = root["agent"].as_table()) {
      agent->insert_or_assign("plugin", fs::absolute(*agent_override).lexically_normal().string());
      agent->erase("id");
    }
  }
  std::string out = "# The scenario as this run ran it (overrides applied), written by rlhost.\n";
  write_toml(root, "", out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  write_file_atomic((fs::path(dir) / "scenario.toml").string(), out);
}

RunFolder read_run_folder(const std::string& dir) {
  RunFolder r;
  r.dir = dir;
  const std::string summary = (fs::path(dir) / "summary.json").string();
  if (!fs::exists(summary))
    throw UsageError(dir + ": no summary.json there, so not a finished run folder");
  const json j = read_json(summary);
  if (j.contains("runs"))
    throw UsageError(dir + ": a multi-seed summary, not the folder of one run");
  if (!j.contains("seed") || !j["seed"].is_number_unsigned())
    throw UsageError(summary + ": no 'seed'");
  r.seed = j["seed"].get<uint64_t>();
  if (const std::string status = j.value("status", "completed"); status != "completed")
    throw UsageError(summary + ": the run did not finish (status " + status + ": " +
                     j.value("reason", std::string("no reason given")) +
                     "), so its figures are not a run's");
  r.env_id = j.value("env", "");
  r.agent_id = j.value("agent", "");
  r.passed = j.value("passed", false);
  r.figures = read_figures(j, summary);

  const std::string copy = (fs::path(dir) / "scenario.toml").string();
  if (!fs::exists(copy))
    throw UsageError(dir +
                     ": no scenario.toml there (a run folder written by an older rlhost?), "
                     "so what it ran cannot be compared");
  toml::table root;
  try {
    root = toml::parse_file(copy);
  } catch (const toml::parse_error& e) {
    throw UsageError(copy + ": malformed TOML: " + std::string(e.description()));
  }
  if (toml::table* train = root["train"].as_table()) train->erase("seed");
  flatten_toml(root, "", r.identity);
  for (const char* k : {"env", "agent", "observation_space", "action_space"})
    if (j.contains(k)) r.identity.emplace_back(std::string("summary.json ") + k, j[k].dump());
  for (const char* k : {"env_params", "agent_params"})
    if (j.contains(k) && j[k].is_object())
      for (const auto& [name, value] : j[k].items())
        r.identity.emplace_back(std::string("summary.json ") + k + "." + name, value.dump());
  return r;
}

std::vector<std::string> expand_run_folders(const std::string& dir) {
  const std::string summary = (fs::path(dir) / "summary.json").string();
  if (!fs::exists(summary)) return {dir};
  const json j = read_json(summary);
  if (!j.contains("runs")) return {dir};
  std::vector<std::string> out;
  for (const auto& r : j["runs"]) {
    if (!r.is_string()) throw UsageError(summary + ": 'runs' must list folder names");
    out.push_back((fs::path(dir) / r.get<std::string>()).lexically_normal().string());
  }
  return out;
}

void check_same_scenario(const std::vector<RunFolder>& runs) {
  if (runs.empty()) return;
  std::map<uint64_t, std::string> seeds;
  for (const auto& r : runs) {
    const auto [it, fresh] = seeds.emplace(r.seed, r.dir);
    if (!fresh)
      throw UsageError("seed " + std::to_string(r.seed) + " is there twice: " + it->second +
                       " and " + r.dir);
  }
  const RunFolder& first = runs.front();
  const std::map<std::string, std::string> a(first.identity.begin(), first.identity.end());
  for (size_t i = 1; i < runs.size(); ++i) {
    const std::map<std::string, std::string> b(runs[i].identity.begin(), runs[i].identity.end());
    auto text = [](const std::map<std::string, std::string>& m, const std::string& k) {
      const auto it = m.find(k);
      return it == m.end() ? std::string("(not set)") : it->second;
    };
    for (const auto* m : {&a, &b})
      for (const auto& [key, value] : *m) {
        (void)value;
        if (text(a, key) != text(b, key))
          throw UsageError(first.dir + " and " + runs[i].dir +
                           " ran different scenarios, not only different seeds: " + key + " is " +
                           text(a, key) + " in the first and " + text(b, key) + " in the second");
      }
  }
}

std::optional<double> figure_value(const RunFolder& run, const std::string& name) {
  for (const auto& [n, v] : run.figures)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace rl::host
