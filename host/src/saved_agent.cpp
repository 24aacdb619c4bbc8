#include <filesystem>
#include <nlohmann/json.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>
#include <rl/host/saved_agent.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace rl::host {

namespace {

constexpr char kMagic[] = "rlhost-agent-state/1\n";

// A decimal byte count on its own line at `at`, then that many bytes.
std::string counted(const std::string& in, size_t& at, const std::string& file, const char* what) {
  const size_t eol = in.find('\n', at);
  if (eol == std::string::npos || eol == at || eol - at > 20)
    throw UsageError(file + ": not an rlhost agent state file (no " + what + " length)");
  uint64_t n = 0;
  for (size_t i = at; i < eol; ++i) {
    if (in[i] < '0' || in[i] > '9')
      throw UsageError(file + ": not an rlhost agent state file (bad " + what + " length)");
    n = n * 10 + static_cast<uint64_t>(in[i] - '0');
  }
  at = eol + 1;
  if (n > in.size() - at)
    throw UsageError(file + ": the agent state file is cut short (" + std::to_string(in.size()) +
                     " bytes)");
  std::string out = in.substr(at, n);
  at += n;
  return out;
}

}  // namespace

void write_saved_agent(const std::string& path, const SavedAgent& a) {
  nlohmann::ordered_json j;
  j["agent"] = a.agent_id;
  j["agent_params"] = a.agent_params;
  j["env"] = a.env_id;
  j["env_params"] = a.env_params;
  j["observation_space"] = a.observation_space;
  j["action_space"] = a.action_space;
  j["seed"] = a.seed;
  j["train_steps"] = a.steps;
  j["train_episodes"] = a.episodes;
  const std::string header = j.dump(2) + "\n";
  std::string out = kMagic;
  out += std::to_string(header.size()) + "\n" + header;
  out += std::to_string(a.state.size()) + "\n" + a.state;
  write_file_atomic(path, out);
}

SavedAgent read_saved_agent(const std::string& path) {
  if (!fs::exists(path)) throw UsageError("'" + path + "' does not exist");
  const std::string in = read_file(path);
  if (in.compare(0, sizeof kMagic - 1, kMagic) != 0)
    throw UsageError(path + ": not an rlhost agent state file (it does not start with " +
                     std::string(kMagic, sizeof kMagic - 2) + ")");
  size_t at = sizeof kMagic - 1;
  const std::string header = counted(in, at, path, "header");
  SavedAgent a;
  a.state = counted(in, at, path, "state");
  if (at != in.size())
    throw UsageError(path + ": " + std::to_string(in.size() - at) +
                     " unexpected bytes after the agent state");
  try {
    const auto j = nlohmann::json::parse(header);
    a.agent_id = j.at("agent").get<std::string>();
    a.agent_params = j.at("agent_params").get<std::string>();
    a.env_id = j.at("env").get<std::string>();
    a.env_params = j.at("env_params").get<std::string>();
    a.observation_space = j.at("observation_space").get<std::string>();
    a.action_space = j.at("action_space").get<std::string>();
    a.seed = j.at("seed").get<uint64_t>();
    a.steps = j.at("train_steps").get<int64_t>();
    a.episodes = j.at("train_episodes").get<int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(path + ": not an rlhost agent state file (" + e.what() + ")");
  }
  return a;
}

}  // namespace rl::host
