// rl/host/validate.hpp — the one validator of what a plugin hands the host:
// the entry, the factory, each descriptor and its parameter schema, each
// instance and each extension struct. Every part of the host (the loader
// behind run, describe and grade, the checker, the sandboxed worker) calls
// these functions once per load or create, never per step.
//
// Each function appends one line per problem to `out`, in the form
// "<struct>.<member> is NULL" prefixed by the plugin it belongs to
// ("agent 'x': rl_agent_t.observe is NULL"); an empty list means sound.
// Header-only and needs nothing but <rl/plugin.h> (the worker links nothing
// else of the host). Checking that a default value parses needs the host's
// TOML reader: callers that have it pass a DefaultCheck.
#pragma once

#include <rl/plugin.h>

#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace rl::host::validate {

using Problems = std::vector<std::string>;

// "" when the default literal of `spec` parses and lies inside its own
// bounds and choices, else why not ("is out of range [0, 1]").
using DefaultCheck = std::string (*)(const rl_plugin_descriptor_t& d, const rl_param_spec_t& spec);

// [a-z][a-z0-9]*(_[a-z0-9]+)*
inline bool lower_snake_case(const char* s) {
  if (s == nullptr || !(*s >= 'a' && *s <= 'z')) return false;
  bool after_underscore = false;
  for (const char* p = s; *p; ++p) {
    const char c = *p;
    if (c == '_') {
      if (after_underscore) return false;
      after_underscore = true;
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
      after_underscore = false;
    } else {
      return false;
    }
  }
  return !after_underscore;
}

inline const char* kind_label(uint32_t kind) {
  return kind == RL_PLUGIN_ENVIRONMENT ? "env" : kind == RL_PLUGIN_AGENT ? "agent" : "plugin";
}

// "agent 'q_learning'", "env 'gridworld'", or "descriptor 3" without an id.
inline std::string who(const rl_plugin_descriptor_t* d, uint32_t index = 0) {
  if (d == nullptr || d->id == nullptr) return "descriptor " + std::to_string(index);
  return std::string(kind_label(d->kind)) + " '" + d->id + "'";
}

namespace detail {
inline void null(Problems& out, const std::string& prefix, const char* member) {
  out.push_back(prefix + member + " is NULL");
}
}  // namespace detail

#define RL_VALIDATE_MEMBER(obj, type, member, out, prefix) \
  if ((obj).member == nullptr) ::rl::host::validate::detail::null(out, prefix, #type "." #member)

inline void entry(const rl_plugin_entry_t& e, Problems& out) {
  if (e.abi_version.major != RL_ABI_VERSION_MAJOR)
    out.push_back("rl_plugin_entry_t.abi_version is " + std::to_string(e.abi_version.major) + "." +
                  std::to_string(e.abi_version.minor) + "." + std::to_string(e.abi_version.patch) +
                  ", this host speaks ABI " + std::to_string(RL_ABI_VERSION_MAJOR) +
                  ".x (the major versions must match)");
  RL_VALIDATE_MEMBER(e, rl_plugin_entry_t, get_factory, out, "");
}

inline void factory(const rl_plugin_factory_t& f, Problems& out) {
  RL_VALIDATE_MEMBER(f, rl_plugin_factory_t, count, out, "");
  RL_VALIDATE_MEMBER(f, rl_plugin_factory_t, descriptor, out, "");
  RL_VALIDATE_MEMBER(f, rl_plugin_factory_t, create_env, out, "");
  RL_VALIDATE_MEMBER(f, rl_plugin_factory_t, create_agent, out, "");
}

// Every problem of one parameter spec (its index `i` names it when it has
// no usable name), prefixed with "<who>: parameter 'name': ".
inline void param(const rl_plugin_descriptor_t& d, const rl_param_spec_t& s, size_t i,
                  DefaultCheck check_default, Problems& out) {
  const std::string prefix = who(&d) + ": rl_param_spec_t " +
                             (s.name ? "'" + std::string(s.name) + "'" : "#" + std::to_string(i)) +
                             ": ";
  if (s.name == nullptr)
    out.push_back(prefix + "name is NULL");
  else if (!lower_snake_case(s.name))
    out.push_back(prefix + "name is not a lower_snake_case identifier");
  const bool known_type = s.type <= RL_PARAM_STRING_LIST;
  if (!known_type)
    out.push_back(prefix + "type " + std::to_string(s.type) + " is not an rl_param_type_t");
  if ((s.flags & RL_PARAM_HAS_MIN) && (s.flags & RL_PARAM_HAS_MAX) && !(s.min <= s.max)) {
    char bounds[96];
    std::snprintf(bounds, sizeof bounds, "bounds with min > max (min %g, max %g, or NaN)", s.min,
                  s.max);
    out.push_back(prefix + bounds);
  }
  if (s.choices != nullptr && s.type != RL_PARAM_STRING)
    out.push_back(prefix + "choices on a parameter that is not a string");
  if (s.choices != nullptr && s.choices[0] == nullptr)
    out.push_back(prefix + "choices is an empty list (NULL-terminated at once)");
  if ((s.flags & RL_PARAM_REQUIRED) && s.default_value != nullptr)
    out.push_back(prefix + "RL_PARAM_REQUIRED together with a default");
  if (s.default_value != nullptr && known_type && s.name != nullptr && check_default != nullptr &&
      !(s.choices != nullptr && s.choices[0] == nullptr)) {
    const std::string why = check_default(d, s);
    if (!why.empty()) out.push_back(prefix + "default " + s.default_value + " " + why);
  }
}

// One descriptor: its ABI major, the pointers the host reads, its kind and
// its parameter schema.
inline void descriptor(const rl_plugin_descriptor_t& d, DefaultCheck check_default, Problems& out) {
  const std::string prefix = who(&d) + ": rl_plugin_descriptor_t.";
  if (d.abi_version.major != RL_ABI_VERSION_MAJOR)
    out.push_back(prefix + "abi_version is " + std::to_string(d.abi_version.major) + "." +
                  std::to_string(d.abi_version.minor) + "." + std::to_string(d.abi_version.patch) +
                  ", this host speaks ABI " + std::to_string(RL_ABI_VERSION_MAJOR) +
                  ".x (the major versions must match)");
  if (d.id == nullptr || d.id[0] == '\0') out.push_back(prefix + "id is NULL or empty");
  RL_VALIDATE_MEMBER(d, rl_plugin_descriptor_t, name, out, who(&d) + ": ");
  RL_VALIDATE_MEMBER(d, rl_plugin_descriptor_t, version, out, who(&d) + ": ");
  RL_VALIDATE_MEMBER(d, rl_plugin_descriptor_t, description, out, who(&d) + ": ");
  if (d.kind != RL_PLUGIN_ENVIRONMENT && d.kind != RL_PLUGIN_AGENT)
    out.push_back(prefix + "kind " + std::to_string(d.kind) +
                  " is neither environment (0) nor agent (1)");
  if (d.param_count > 0 && d.params == nullptr) {
    out.push_back(prefix + "params is NULL with param_count " + std::to_string(d.param_count));
    return;
  }
  std::set<std::string> seen;
  for (size_t i = 0; i < d.param_count; ++i) {
    const rl_param_spec_t& s = d.params[i];
    param(d, s, i, check_default, out);
    if (s.name != nullptr && !seen.insert(s.name).second)
      out.push_back(who(&d) + ": rl_param_spec_t '" + s.name + "': name declared twice");
  }
}

// The problems of one parameter spec alone, for a checker that reports
// each parameter on its own line.
inline Problems param_problems(const rl_plugin_descriptor_t& d, size_t i,
                               DefaultCheck check_default) {
  Problems out;
  param(d, d.params[i], i, check_default, out);
  return out;
}

inline void env(const rl_env_t& e, const std::string& name, Problems& out) {
  const std::string p = name + ": ";
  RL_VALIDATE_MEMBER(e, rl_env_t, destroy, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, observation_space, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, action_space, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, reset, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, step, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, episode_metrics, out, p);
  RL_VALIDATE_MEMBER(e, rl_env_t, get_extension, out, p);
}

inline void agent(const rl_agent_t& a, const std::string& name, Problems& out) {
  const std::string p = name + ": ";
  RL_VALIDATE_MEMBER(a, rl_agent_t, destroy, out, p);
  RL_VALIDATE_MEMBER(a, rl_agent_t, begin_episode, out, p);
  RL_VALIDATE_MEMBER(a, rl_agent_t, act, out, p);
  RL_VALIDATE_MEMBER(a, rl_agent_t, observe, out, p);
  RL_VALIDATE_MEMBER(a, rl_agent_t, end_episode, out, p);
  RL_VALIDATE_MEMBER(a, rl_agent_t, get_extension, out, p);
}

// The first NULL member of an extension struct ("rl_env_state_t.load"), or
// nullptr when every member is set.
#define RL_VALIDATE_FIRST_NULL(obj, type, member) \
  if ((obj).member == nullptr) return #type "." #member
inline const char* null_member(const rl_env_tabular_model_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_tabular_model_t, size);
  RL_VALIDATE_FIRST_NULL(x, rl_env_tabular_model_t, outcomes);
  return nullptr;
}
inline const char* null_member(const rl_env_render_ansi_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_render_ansi_t, render);
  return nullptr;
}
inline const char* null_member(const rl_env_render_png_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_render_png_t, render);
  return nullptr;
}
inline const char* null_member(const rl_env_state_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_state_t, save);
  RL_VALIDATE_FIRST_NULL(x, rl_env_state_t, load);
  return nullptr;
}
inline const char* null_member(const rl_env_discrete_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_discrete_t, step);
  return nullptr;
}
inline const char* null_member(const rl_agent_state_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_agent_state_t, save);
  RL_VALIDATE_FIRST_NULL(x, rl_agent_state_t, load);
  return nullptr;
}
inline const char* null_member(const rl_agent_metrics_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_agent_metrics_t, metrics);
  return nullptr;
}
inline const char* null_member(const rl_env_metric_names_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_env_metric_names_t, names);
  return nullptr;
}
inline const char* null_member(const rl_agent_metric_names_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_agent_metric_names_t, names);
  return nullptr;
}
inline const char* null_member(const rl_agent_discrete_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_agent_discrete_t, act);
  RL_VALIDATE_FIRST_NULL(x, rl_agent_discrete_t, observe);
  return nullptr;
}
inline const char* null_member(const rl_agent_tabular_values_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_agent_tabular_values_t, states);
  RL_VALIDATE_FIRST_NULL(x, rl_agent_tabular_values_t, values);
  RL_VALIDATE_FIRST_NULL(x, rl_agent_tabular_values_t, greedy_actions);
  return nullptr;
}
inline const char* null_member(const rl_host_env_model_t& x) {
  RL_VALIDATE_FIRST_NULL(x, rl_host_env_model_t, size);
  RL_VALIDATE_FIRST_NULL(x, rl_host_env_model_t, outcomes);
  return nullptr;
}
#undef RL_VALIDATE_FIRST_NULL
#undef RL_VALIDATE_MEMBER

// Whether bytes [s, s + n) are well-formed UTF-8 (no overlong forms, no
// surrogates, nothing above U+10FFFF).
inline bool valid_utf8(const char* s, size_t n) {
  const auto* p = reinterpret_cast<const unsigned char*>(s);
  size_t i = 0;
  while (i < n) {
    const unsigned c = p[i];
    size_t len = c < 0x80           ? 1
                 : (c >> 5) == 0x6  ? 2
                 : (c >> 4) == 0xE  ? 3
                 : (c >> 3) == 0x1E ? 4
                                    : 0;
    if (len == 0 || i + len > n || (len == 2 && c < 0xC2) || (len == 4 && c > 0xF4)) return false;
    for (size_t k = 1; k < len; ++k)
      if ((p[i + k] & 0xC0) != 0x80) return false;
    if (len == 3 && ((c == 0xE0 && p[i + 1] < 0xA0) || (c == 0xED && p[i + 1] >= 0xA0)))
      return false;
    if (len == 4 && ((c == 0xF0 && p[i + 1] < 0x90) || (c == 0xF4 && p[i + 1] >= 0x90)))
      return false;
    i += len;
  }
  return true;
}

// Cuts `s` to at most `max_bytes` bytes on a character boundary: never inside
// a UTF-8 sequence, so that a valid string stays valid.
inline void truncate_utf8(std::string& s, size_t max_bytes) {
  if (s.size() <= max_bytes) return;
  size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  s.resize(cut);
}

// A status as the host acts on it: one the ABI defines, else
// RL_STATUS_INTERNAL.
inline bool known_status(rl_status_t s) { return s >= RL_STATUS_OK && s <= RL_STATUS_INTERNAL; }
inline std::string unknown_status_note(int64_t s) {
  return "status " + std::to_string(s) +
         " is not an rl_status_t value the host knows (treated as RL_STATUS_INTERNAL)";
}

// Joins problems into one message, "; "-separated.
inline std::string join(const Problems& p) {
  std::string s;
  for (const auto& x : p) s += (s.empty() ? "" : "; ") + x;
  return s;
}

}  // namespace rl::host::validate
