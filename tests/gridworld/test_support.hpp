// Helpers for the grid world tests: parameter lists as the host would hand
// them over, and a grid world placed on a chosen cell.
#pragma once

#include <rl/plugin.h>

#include <deque>
#include <string>
#include <vector>

#include "gridworld_env.hpp"
#include "presets.hpp"

namespace gridworld_test {

// Owns the storage behind an rl_params_t.
class ParamList {
 public:
  ParamList& string(const char* name, const std::string& value) {
    auto& v = add(name, RL_PARAM_STRING);
    const std::string& s = text_.emplace_back(value);
    v.string = {s.data(), s.size()};
    return *this;
  }
  ParamList& strings(const char* name, const std::vector<std::string>& values) {
    auto& v = add(name, RL_PARAM_STRING_LIST);
    auto& list = lists_.emplace_back();
    for (const auto& value : values) {
      const std::string& s = text_.emplace_back(value);
      list.push_back({s.data(), s.size()});
    }
    v.strings = list.data();
    v.count = list.size();
    return *this;
  }
  ParamList& real(const char* name, double value) {
    add(name, RL_PARAM_REAL).real = value;
    return *this;
  }
  ParamList& integer(const char* name, int64_t value) {
    add(name, RL_PARAM_INT).integer = value;
    return *this;
  }
  ParamList& boolean(const char* name, bool value) {
    add(name, RL_PARAM_BOOL).integer = value ? 1 : 0;
    return *this;
  }
  const rl_params_t* c() {
    params_ = {items_.data(), items_.size()};
    return &params_;
  }
  rl::sdk::Params params() { return rl::sdk::Params(c()); }

 private:
  rl_param_value_t& add(const char* name, rl_param_type_t type) {
    rl_param_value_t v{};
    v.name = text_.emplace_back(name).c_str();
    v.type = type;
    return items_.emplace_back(v);
  }
  std::deque<std::string> text_;
  std::deque<std::vector<rl_string_t>> lists_;
  std::vector<rl_param_value_t> items_;
  rl_params_t params_{};
};

inline rl::gridworld::GridWorld from_params(ParamList& list) {
  return rl::gridworld::GridWorld(list.params(), rl::sdk::Host(nullptr));
}

}  // namespace gridworld_test
