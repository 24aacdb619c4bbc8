// Running rlhost from the tests: a fresh work folder, a file's bytes, a
// shell command's exit status, JSON without the keys that differ from run to
// run. Used by the isolation and grade tests.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace rl_test_cli {

const std::string kHost = RL_HOST_EXE;

// RL_BUILD_DIR/<area>/<name>, emptied.
inline std::string work_dir(const std::string& area, const std::string& name) {
  const std::string d = std::string(RL_BUILD_DIR) + "/" + area + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; returns its exit status.
inline int sh(const std::string& command) {
  const int st = std::system(command.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// `j` without the object keys named in `keys`, at any depth.
inline nlohmann::json without_keys(const nlohmann::json& j,
                                   std::initializer_list<const char*> keys) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : j.items()) {
      bool drop = false;
      for (const char* key : keys) drop = drop || k == key;
      if (!drop) out[k] = without_keys(v, keys);
    }
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : j) out.push_back(without_keys(v, keys));
    return out;
  }
  return j;
}

}  // namespace rl_test_cli
