// rl/host/calls.hpp — two patterns of the C ABI written once for every part of
// the host (the runner, the checker, the sandbox and its worker): typed
// extension lookup and the two-call protocol of counted outputs.
// Header-only, and needs nothing but <rl/plugin.h>.
#pragma once

#include <rl/plugin.h>

#include <cstddef>
#include <cstdio>
#include <mutex>
#include <rl/host/validate.hpp>
#include <set>
#include <string>
#include <vector>

namespace rl::host {

// Which instance offers an extension, and under which id. Only the ABI's
// extensions have an entry, so find_extension cannot cast to the wrong type.
template <class Ext>
struct Extension;  // no definition: not an extension of the ABI

#define RL_HOST_EXTENSION(type, owner, ext_id) \
  template <>                                  \
  struct Extension<type> {                     \
    using Owner = owner;                       \
    static constexpr const char* id = ext_id;  \
  }
RL_HOST_EXTENSION(rl_env_tabular_model_t, rl_env_t, RL_EXT_ENV_TABULAR_MODEL);
RL_HOST_EXTENSION(rl_env_render_ansi_t, rl_env_t, RL_EXT_ENV_RENDER_ANSI);
RL_HOST_EXTENSION(rl_env_render_png_t, rl_env_t, RL_EXT_ENV_RENDER_PNG);
RL_HOST_EXTENSION(rl_env_state_t, rl_env_t, RL_EXT_ENV_STATE);
RL_HOST_EXTENSION(rl_env_discrete_t, rl_env_t, RL_EXT_ENV_DISCRETE);
RL_HOST_EXTENSION(rl_env_metric_names_t, rl_env_t, RL_EXT_ENV_METRIC_NAMES);
RL_HOST_EXTENSION(rl_agent_state_t, rl_agent_t, RL_EXT_AGENT_STATE);
RL_HOST_EXTENSION(rl_agent_metrics_t, rl_agent_t, RL_EXT_AGENT_METRICS);
RL_HOST_EXTENSION(rl_agent_metric_names_t, rl_agent_t, RL_EXT_AGENT_METRIC_NAMES);
RL_HOST_EXTENSION(rl_agent_discrete_t, rl_agent_t, RL_EXT_AGENT_DISCRETE);
RL_HOST_EXTENSION(rl_agent_tabular_values_t, rl_agent_t, RL_EXT_AGENT_TABULAR_VALUES);
RL_HOST_EXTENSION(rl_host_env_model_t, rl_host_t, RL_HOST_EXT_ENV_MODEL);
#undef RL_HOST_EXTENSION

namespace detail {
inline std::string owner_name(const rl_env_t& e) { return validate::who(e.descriptor); }
inline std::string owner_name(const rl_agent_t& a) { return validate::who(a.descriptor); }
inline std::string owner_name(const rl_host_t&) { return "the host"; }
// Warns once per extension struct (find_extension runs once per episode in
// places, and the warning need not repeat).
inline void warn_absent(const void* ext, const std::string& text) {
  static std::mutex m;
  static std::set<const void*> warned;
  std::lock_guard<std::mutex> lock(m);
  if (warned.insert(ext).second) std::fprintf(stderr, "warning: %s\n", text.c_str());
}
}  // namespace detail

// The extension `Ext` of an environment, agent or host, or nullptr when it
// is not offered (or the instance has no get_extension at all). An extension
// whose struct has a NULL member is treated as absent, with a warning naming
// it on stderr (once per struct):
//   const auto* state = find_extension<rl_agent_state_t>(*agent);
template <class Ext>
const Ext* find_extension(const typename Extension<Ext>::Owner& owner) {
  if (owner.get_extension == nullptr) return nullptr;
  const auto* ext = static_cast<const Ext*>(owner.get_extension(&owner, Extension<Ext>::id));
  if (ext == nullptr) return nullptr;
  if (const char* member = validate::null_member(*ext)) [[unlikely]] {
    detail::warn_absent(ext, detail::owner_name(owner) + ": extension " + Extension<Ext>::id +
                                 " ignored: " + member + " is NULL");
    return nullptr;
  }
  return ext;
}

// When the owner offers `Ext` but its struct has a NULL member (so that
// find_extension treats it as absent): that member ("rl_env_state_t.load");
// else nullptr. For the checker, which reports it as a FAIL.
template <class Ext>
const char* extension_null_member(const typename Extension<Ext>::Owner& owner) {
  if (owner.get_extension == nullptr) return nullptr;
  const auto* ext = static_cast<const Ext*>(owner.get_extension(&owner, Extension<Ext>::id));
  return ext == nullptr ? nullptr : validate::null_member(*ext);
}

// Accepts every count (read_counted's default).
struct AnyCount {
  bool operator()(size_t) const { return true; }
};

// The two-call protocol of the ABI's counted outputs (episode_metrics,
// metrics, outcomes): a call whose buffer is too small answers
// BUFFER_TOO_SMALL with the count it needs, and is made again with a buffer of
// that size.
//
// Makes `call(out, capacity, &count, &err)` with `buffer` as given (empty:
// capacity 0, the count alone; `out` then points at a spare element, never
// NULL, so that a plugin that writes regardless harms nothing). On
// BUFFER_TOO_SMALL, when `retry(count)` agrees (it may refuse a count too
// large), grows `buffer` to `count` and calls again. `count` is set to 0
// before each call. Returns the last call's status; on OK the first `count`
// elements of `buffer` hold the answer.
template <class T, class Call, class Retry = AnyCount>
rl_status_t read_counted(std::vector<T>& buffer, size_t& count, rl_error_t& err, Call&& call,
                         Retry&& retry = {}) {
  T spare{};
  count = 0;
  rl_status_t status = call(buffer.empty() ? &spare : buffer.data(), buffer.size(), &count, &err);
  if (status != RL_STATUS_BUFFER_TOO_SMALL || !retry(count)) return status;
  buffer.resize(count);
  count = 0;
  return call(buffer.data(), buffer.size(), &count, &err);
}

}  // namespace rl::host
