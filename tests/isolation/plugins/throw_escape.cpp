// iso_throw_escape: an agent written against the raw C ABI (no SDK guard)
// whose act lets a C++ exception escape through the C call.
#include <rl/plugin.h>

#include <cstring>
#include <stdexcept>

namespace {

const rl_plugin_descriptor_t kDesc = {
    RL_ABI_VERSION_INIT, "throw_escape",     "Throw escape", "1.0.0",
    RL_PLUGIN_AGENT,     "Throws from act.", nullptr,        0};

void destroy(const rl_agent_t* a) { delete a; }
rl_status_t begin(const rl_agent_t*, uint8_t, rl_error_t*) { return RL_STATUS_OK; }
rl_status_t act(const rl_agent_t*, const double*, size_t, uint8_t, double*, size_t, rl_error_t*) {
  throw std::runtime_error("thrown across the C boundary");
}
rl_status_t observe(const rl_agent_t*, const rl_transition_t*, rl_error_t*) { return RL_STATUS_OK; }
rl_status_t end(const rl_agent_t*, uint32_t, rl_error_t*) { return RL_STATUS_OK; }
const void* ext(const rl_agent_t*, const char*) { return nullptr; }

uint32_t count(const rl_plugin_factory_t*) { return 1; }
const rl_plugin_descriptor_t* descriptor(const rl_plugin_factory_t*, uint32_t i) {
  return i == 0 ? &kDesc : nullptr;
}
rl_status_t create_env(const rl_plugin_factory_t*, const char*, const rl_params_t*,
                       const rl_host_t*, rl_env_t**, rl_error_t*) {
  return RL_STATUS_UNSUPPORTED;
}
rl_status_t create_agent(const rl_plugin_factory_t*, const char*, const rl_params_t*,
                         const rl_space_t*, const rl_space_t*, const rl_host_t*, uint64_t,
                         rl_agent_t** out, rl_error_t*) {
  *out = new rl_agent_t{&kDesc, nullptr, &destroy, &begin, &act, &observe, &end, &ext};
  return RL_STATUS_OK;
}
const rl_plugin_factory_t kFactory = {&count, &descriptor, &create_env, &create_agent};
const void* get_factory(const char* id) {
  return std::strcmp(id, RL_PLUGIN_FACTORY_ID) == 0 ? &kFactory : nullptr;
}

}  // namespace

extern "C" RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, &get_factory};
