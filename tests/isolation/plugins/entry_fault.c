/* iso_wrong_abi: an entry that claims ABI 99 (WRONG_ABI); iso_no_entry: a
 * library without the entry symbol (NO_ENTRY); iso_missing_dep: a library
 * that needs a shared library the loader cannot find (MISSING_DEP). */
#include <rl/plugin.h>
#include <stddef.h>

#if defined(WRONG_ABI) || defined(NO_ENTRY)
static const void* get_factory(const char* id) {
  (void)id;
  return NULL;
}
#endif

#if defined(WRONG_ABI)
RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {{99, 0, 0}, get_factory};
#elif defined(NO_ENTRY)
RL_EXPORT const rl_plugin_entry_t rl_plugin_entri = {RL_ABI_VERSION_INIT, get_factory};
#elif defined(MISSING_DEP)
int iso_gone_function(void);
static const void* get_factory_dep(const char* id) {
  (void)id;
  return iso_gone_function() ? NULL : NULL;
}
RL_EXPORT const rl_plugin_entry_t rl_plugin_entry = {RL_ABI_VERSION_INIT, get_factory_dep};
#endif
