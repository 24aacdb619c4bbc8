// rl/sdk/params.hpp — typed access to the parameters handed to create_*.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <cstring>
#include <rl/sdk/error.hpp>
#include <string>
#include <vector>

namespace rl::sdk {

// A view of rl_params_t, valid for the create call. The host has already
// checked every value against the plugin's schema and filled in defaults;
// asking for a parameter that is absent or of another type throws.
class Params {
 public:
  explicit Params(const rl_params_t* params) : params_(params) {}

  bool has(const char* name) const { return find(name) != nullptr; }

  bool boolean(const char* name) const { return get(name, RL_PARAM_BOOL).integer != 0; }
  int64_t integer(const char* name) const { return get(name, RL_PARAM_INT).integer; }
  double real(const char* name) const { return get(name, RL_PARAM_REAL).real; }
  std::string string(const char* name) const {
    const auto& v = get(name, RL_PARAM_STRING);
    return std::string(v.string.ptr, v.string.len);
  }
  std::vector<int64_t> ints(const char* name) const {
    const auto& v = get(name, RL_PARAM_INT_LIST);
    return std::vector<int64_t>(v.ints, v.ints + v.count);
  }
  std::vector<double> reals(const char* name) const {
    const auto& v = get(name, RL_PARAM_REAL_LIST);
    return std::vector<double>(v.reals, v.reals + v.count);
  }
  // Row length of a real list given as a matrix ([[..], [..]]); 0 if flat.
  size_t columns(const char* name) const { return get(name, RL_PARAM_REAL_LIST).columns; }
  std::vector<std::string> strings(const char* name) const {
    const auto& v = get(name, RL_PARAM_STRING_LIST);
    std::vector<std::string> out;
    out.reserve(v.count);
    for (size_t i = 0; i < v.count; ++i) out.emplace_back(v.strings[i].ptr, v.strings[i].len);
    return out;
  }

 private:
  const rl_param_value_t* find(const char* name) const {
    if (params_ == nullptr) return nullptr;
    for (size_t i = 0; i < params_->count; ++i)
      if (std::strcmp(params_->items[i].name, name) == 0) return &params_->items[i];
    return nullptr;
  }
  const rl_param_value_t& get(const char* name, rl_param_type_t type) const {
    const rl_param_value_t* v = find(name);
    if (v == nullptr) throw invalid_argument(std::string("missing parameter '") + name + "'");
    if (v->type != static_cast<uint32_t>(type))
      throw invalid_argument(std::string("parameter '") + name + "' has another type");
    return *v;
  }

  const rl_params_t* params_;
};

}  // namespace rl::sdk
