#include <dlfcn.h>

#include <cstring>
#include <rl/host/errors.hpp>
#include <rl/host/plugin_library.hpp>

namespace rl::host {

std::string version_string(const rl_version_t& v) {
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

const char* kind_name(uint32_t kind) {
  switch (kind) {
    case RL_PLUGIN_ENVIRONMENT:
      return "environment";
    case RL_PLUGIN_AGENT:
      return "agent";
    default:
      return "unknown";
  }
}

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::string& path) {
  std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
  lib->path_ = path;
  dlerror();
  lib->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib->handle_ == nullptr) {
    const char* why = dlerror();
    throw PluginError("cannot load plugin '" + path + "': " + (why ? why : "unknown dlopen error"));
  }
  lib->entry_ = static_cast<const rl_plugin_entry_t*>(dlsym(lib->handle_, RL_PLUGIN_ENTRY_SYMBOL));
  if (lib->entry_ == nullptr)
    throw PluginError("plugin '" + path +
                      "' has no entry symbol '" RL_PLUGIN_ENTRY_SYMBOL
                      "' (is it an rlhost plugin built with RL_SDK_EXPORT or RL_EXPORT?)");
  const rl_version_t v = lib->entry_->abi_version;
  if (v.major != RL_ABI_VERSION_MAJOR)
    throw PluginError("plugin '" + path + "' was built for ABI " + version_string(v) +
                      "; this host speaks ABI " + version_string(rl_version_t RL_ABI_VERSION_INIT) +
                      " (the major versions must match: rebuild the plugin against this SDK)");
  if (lib->entry_->get_factory == nullptr)
    throw PluginError("plugin '" + path + "': the entry's get_factory is NULL");
  lib->factory_ =
      static_cast<const rl_plugin_factory_t*>(lib->entry_->get_factory(RL_PLUGIN_FACTORY_ID));
  if (lib->factory_ == nullptr || lib->factory_->count == nullptr ||
      lib->factory_->descriptor == nullptr)
    throw PluginError("plugin '" + path + "' offers no factory '" RL_PLUGIN_FACTORY_ID "'");
  const uint32_t n = lib->factory_->count(lib->factory_);
  for (uint32_t i = 0; i < n; ++i) {
    const rl_plugin_descriptor_t* d = lib->factory_->descriptor(lib->factory_, i);
    if (d == nullptr || d->id == nullptr || d->id[0] == '\0')
      throw PluginError("plugin '" + path + "': descriptor " + std::to_string(i) +
                        " is missing or has no id");
    lib->descriptors_.push_back(d);
  }
  return lib;
}

PluginLibrary::~PluginLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

const rl_plugin_descriptor_t* PluginLibrary::find(const std::string& id) const {
  for (const auto* d : descriptors_)
    if (id == d->id) return d;
  return nullptr;
}

}  // namespace rl::host
