// rl/host/params.hpp — scenario values checked against a plugin's schema and
// turned into the rl_params_t handed to create_*.
#pragma once

#include <rl/plugin.h>
#include <toml++/toml.h>

#include <memory>
#include <string>
#include <vector>

namespace rl::host {

// Owns every value and the C view over them.
class ParamSet {
 public:
  const rl_params_t* c() const { return &view_; }
  size_t size() const { return items_.size(); }
  // The value of parameter `i` as TOML text ("0.1", "[64, 64]", "\"linear\"").
  std::string text(size_t i) const;
  // The same value as JSON text.
  std::string json(size_t i) const;
  const std::string& name(size_t i) const { return items_[i]->name; }

  // Adds a value already checked to be of the spec's type.
  void add(const rl_param_spec_t& spec, const toml::node& value);

 private:
  struct Item {
    std::string name;
    rl_param_value_t v{};
    std::string string;
    std::vector<int64_t> ints;
    std::vector<double> reals;
    std::vector<std::string> strings;
    std::vector<rl_string_t> slices;
    std::string text, json;
  };
  std::vector<std::unique_ptr<Item>> items_;
  std::vector<rl_param_value_t> values_;
  rl_params_t view_{};
};

// Checks `table` (the scenario's [env.params] or [agent.params], may be null)
// against the plugin's schema and fills in defaults. `section` is the dotted
// name used in messages ("agent.params"), `file` the scenario's path.
// Throws UsageError naming file:line:column, the key, the value and what is
// allowed (or the closest known key); PluginError if the plugin's own schema
// is invalid (e.g. a default that does not parse).
ParamSet build_params(const rl_plugin_descriptor_t& descriptor, const toml::table* table,
                      const std::string& section, const std::string& file);

// The source path toml++ records for values parsed from --set KEY=VALUE.
inline constexpr const char* kCommandLineSource = "<--set>";
// Whether a node's source is --set (or no file at all).
bool from_command_line(const toml::source_region& source);

// "file:line:column" of a node, or "file (set on the command line)" for a
// value from --set.
std::string location(const toml::node& node, const std::string& file);
std::string location(const toml::source_region& source, const std::string& file);

// Human-readable type of a parameter ("real", "list of integers", ...).
const char* param_type_name(uint32_t type);

// Allowed values of a spec as text: "[0, 1]", "one of: a, b", "any".
std::string allowed_text(const rl_param_spec_t& spec);

// Parses a spec's default literal; throws PluginError when it is invalid.
toml::table parse_default(const rl_plugin_descriptor_t& d, const rl_param_spec_t& spec);

// "" when a spec's default literal parses and lies inside its own bounds and
// choices, else why not (a rl::host::validate::DefaultCheck).
std::string check_default(const rl_plugin_descriptor_t& d, const rl_param_spec_t& spec);

// Checks a node against a spec; returns "" if it fits, else why not.
std::string check_value(const rl_param_spec_t& spec, const toml::node& value);

}  // namespace rl::host
