/* A plugin built for a future ABI major version: the host must refuse it
 * before calling any of its code. */
#include <rl/plugin.h>
#include <stdlib.h>

static const void* get_factory(const char* id) {
  (void)id;
  abort(); /* never reached: the host reads abi_version first */
}

RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {{RL_ABI_VERSION_MAJOR + 98, 0, 0},
                                                     get_factory};
