#include "suggest.hpp"

#include <algorithm>
#include <numeric>

namespace rl::host {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), size_t{0});
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  size_t best_distance = 0;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (best == nullptr || d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  if (best == nullptr || best_distance > std::max<size_t>(2, word.size() / 3)) return "";
  return " (did you mean '" + *best + "'?)";
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  return out;
}

std::string gymnasium_hint(const std::string& name) {
  struct Id {
    const char* gymnasium;
    const char* plugin;
    const char* params;  // in [env.params], or "" when the defaults are Gymnasium's
  };
  static constexpr Id kIds[] = {
      {"FrozenLake-v1", "gridworld", "preset = \"frozenlake4x4\""},
      {"FrozenLake8x8-v1", "gridworld", "preset = \"frozenlake8x8\""},
      {"CliffWalking-v0", "gridworld", "preset = \"cliffwalking\""},
      {"Taxi-v3", "taxi", ""},
      {"CartPole-v1", "cartpole", ""},
      {"Pendulum-v1", "pendulum", ""},
      {"MountainCar-v0", "mountain_car", ""},
  };
  for (const Id& id : kIds)
    if (name == id.gymnasium)
      return std::string("; Gymnasium's ") + id.gymnasium + " is plugin = \"" + id.plugin + "\"" +
             (*id.params ? std::string(" with ") + id.params + " in [env.params]" : std::string());
  return "";
}

}  // namespace rl::host
