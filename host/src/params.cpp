#include <cmath>
#include <cstring>
#include <rl/host/errors.hpp>
#include <rl/host/params.hpp>
#include <rl/sdk/format.hpp>
#include <sstream>

#include "suggest.hpp"

namespace rl::host {

namespace {

std::string node_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](const auto& n) { out << toml::toml_formatter(n, toml::format_flags::none); });
  return out.str();
}

std::string node_json(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](const auto& n) { out << toml::json_formatter(n, toml::format_flags::none); });
  return out.str();
}

bool in_bounds(const rl_param_spec_t& spec, double x) {
  if ((spec.flags & RL_PARAM_HAS_MIN) && x < spec.min) return false;
  if ((spec.flags & RL_PARAM_HAS_MAX) && x > spec.max) return false;
  return true;
}

std::optional<double> as_number(const toml::node& n, bool integer_only) {
  if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
  if (integer_only) return std::nullopt;
  if (auto d = n.value_exact<double>()) return *d;
  return std::nullopt;
}

// Checks the elements of a numeric list (flat, or rows of equal length).
std::string check_number_list(const rl_param_spec_t& spec, const toml::array& a, bool integer_only,
                              bool allow_matrix) {
  const char* what = integer_only ? "integers" : "numbers";
  size_t row_length = 0;
  bool first = true;
  for (const auto& e : a) {
    if (const auto* row = e.as_array(); row && allow_matrix) {
      if (!first && row_length == 0) return std::string("mixes numbers and rows");
      if (!first && row->size() != row_length) return std::string("has rows of different lengths");
      row_length = row->size();
      for (const auto& x : *row) {
        auto v = as_number(x, integer_only);
        if (!v) return std::string("must hold only ") + what;
        if (!in_bounds(spec, *v))
          return "has element " + rl::sdk::format_number(*v) + " outside " + allowed_text(spec);
      }
    } else {
      if (!first && row_length != 0) return std::string("mixes numbers and rows");
      auto v = as_number(e, integer_only);
      if (!v) return std::string("must hold only ") + what;
      if (!in_bounds(spec, *v))
        return "has element " + rl::sdk::format_number(*v) + " outside " + allowed_text(spec);
    }
    first = false;
  }
  return "";
}

}  // namespace

const char* param_type_name(uint32_t type) {
  switch (type) {
    case RL_PARAM_BOOL:
      return "boolean";
    case RL_PARAM_INT:
      return "integer";
    case RL_PARAM_REAL:
      return "real";
    case RL_PARAM_STRING:
      return "string";
    case RL_PARAM_INT_LIST:
      return "list of integers";
    case RL_PARAM_REAL_LIST:
      return "list of reals (or rows of reals)";
    case RL_PARAM_STRING_LIST:
      return "list of strings";
    default:
      return "unknown type";
  }
}

std::string allowed_text(const rl_param_spec_t& spec) {
  if (spec.type == RL_PARAM_STRING && spec.choices != nullptr) {
    std::vector<std::string> c;
    for (auto p = spec.choices; *p; ++p) c.push_back(std::string("\"") + *p + "\"");
    return "one of " + join(c, ", ");
  }
  const bool lo = spec.flags & RL_PARAM_HAS_MIN, hi = spec.flags & RL_PARAM_HAS_MAX;
  if (!lo && !hi) return "any";
  if (lo && hi)
    return "[" + rl::sdk::format_number(spec.min) + ", " + rl::sdk::format_number(spec.max) + "]";
  if (lo) return ">= " + rl::sdk::format_number(spec.min);
  return "<= " + rl::sdk::format_number(spec.max);
}

std::string location(const toml::node& node, const std::string& file) {
  return location(node.source(), file);
}

bool from_command_line(const toml::source_region& src) {
  return src.begin.line == 0 || (src.path && *src.path == kCommandLineSource);
}

std::string location(const toml::source_region& src, const std::string& file) {
  if (from_command_line(src)) return file + " (set on the command line)";
  return file + ":" + std::to_string(src.begin.line) + ":" + std::to_string(src.begin.column);
}

std::string check_value(const rl_param_spec_t& spec, const toml::node& value) {
  const std::string want = std::string(spec.type == RL_PARAM_INT ? "must be an " : "must be a ") +
                           param_type_name(spec.type);
  switch (spec.type) {
    case RL_PARAM_BOOL:
      return value.is_boolean() ? "" : want;
    case RL_PARAM_INT:
    case RL_PARAM_REAL: {
      auto v = as_number(value, spec.type == RL_PARAM_INT);
      if (!v) return want;
      if (!std::isfinite(*v)) return "must be finite";
      return in_bounds(spec, *v) ? "" : "is out of range " + allowed_text(spec);
    }
    case RL_PARAM_STRING: {
      auto s = value.value_exact<std::string>();
      if (!s) return want;
      if (spec.choices == nullptr) return "";
      for (auto p = spec.choices; *p; ++p)
        if (*s == *p) return "";
      return "is not allowed; use " + allowed_text(spec);
    }
    case RL_PARAM_INT_LIST:
    case RL_PARAM_REAL_LIST: {
      const auto* a = value.as_array();
      if (!a) return want;
      return check_number_list(spec, *a, spec.type == RL_PARAM_INT_LIST,
                               spec.type == RL_PARAM_REAL_LIST);
    }
    case RL_PARAM_STRING_LIST: {
      const auto* a = value.as_array();
      if (!a) return want;
      for (const auto& e : *a)
        if (!e.is_string()) return "must hold only strings";
      return "";
    }
    default:
      return "has a type this host does not know (" + std::to_string(spec.type) + ")";
  }
}

toml::table parse_default(const rl_plugin_descriptor_t& d, const rl_param_spec_t& spec) {
  try {
    toml::table t = toml::parse(std::string("v = ") + spec.default_value);
    const std::string why = check_value(spec, *t.get("v"));
    if (!why.empty())
      throw PluginError(std::string("plugin '") + d.id + "' declares a default for '" + spec.name +
                        "' that " + why);
    return t;
  } catch (const toml::parse_error& e) {
    throw PluginError(std::string("plugin '") + d.id + "' declares a default for '" + spec.name +
                      "' that is not a TOML value: " + spec.default_value);
  }
}

std::string check_default(const rl_plugin_descriptor_t& d, const rl_param_spec_t& spec) {
  (void)d;
  try {
    toml::table t = toml::parse(std::string("v = ") + spec.default_value);
    const std::string why = check_value(spec, *t.get("v"));
    return why;
  } catch (const toml::parse_error&) {
    return "is not a TOML value";
  }
}

void ParamSet::add(const rl_param_spec_t& spec, const toml::node& value) {
  auto item = std::make_unique<Item>();
  item->name = spec.name;
  item->text = node_text(value);
  item->json = node_json(value);
  rl_param_value_t& v = item->v;
  v.type = spec.type;
  switch (spec.type) {
    case RL_PARAM_BOOL:
      v.integer = *value.value_exact<bool>() ? 1 : 0;
      break;
    case RL_PARAM_INT:
      v.integer = *value.value_exact<int64_t>();
      break;
    case RL_PARAM_REAL:
      v.real = *as_number(value, false);
      break;
    case RL_PARAM_STRING:
      item->string = *value.value_exact<std::string>();
      v.string = {item->string.data(), item->string.size()};
      break;
    case RL_PARAM_INT_LIST:
      for (const auto& e : *value.as_array()) item->ints.push_back(*e.value_exact<int64_t>());
      v.ints = item->ints.data();
      v.count = item->ints.size();
      break;
    case RL_PARAM_REAL_LIST:
      for (const auto& e : *value.as_array()) {
        if (const auto* row = e.as_array()) {
          v.columns = row->size();
          for (const auto& x : *row) item->reals.push_back(*as_number(x, false));
        } else {
          item->reals.push_back(*as_number(e, false));
        }
      }
      v.reals = item->reals.data();
      v.count = item->reals.size();
      break;
    case RL_PARAM_STRING_LIST:
      for (const auto& e : *value.as_array())
        item->strings.push_back(*e.value_exact<std::string>());
      for (const auto& s : item->strings) item->slices.push_back({s.data(), s.size()});
      v.strings = item->slices.data();
      v.count = item->slices.size();
      break;
  }
  v.name = item->name.c_str();
  items_.push_back(std::move(item));
  values_.clear();
  for (const auto& it : items_) values_.push_back(it->v);
  view_ = {values_.data(), values_.size()};
}

std::string ParamSet::text(size_t i) const { return items_[i]->text; }
std::string ParamSet::json(size_t i) const { return items_[i]->json; }

ParamSet build_params(const rl_plugin_descriptor_t& d, const toml::table* table,
                      const std::string& section, const std::string& file) {
  std::vector<std::string> known;
  for (size_t i = 0; i < d.param_count; ++i) known.push_back(d.params[i].name);

  if (table != nullptr) {
    for (const auto& [key, value] : *table) {
      (void)value;
      const std::string k(key.str());
      bool found = false;
      for (const auto& name : known) found = found || name == k;
      if (!found) {
        std::string msg = location(key.source(), file) + ": unknown parameter '" + section + "." +
                          k + "' for plugin '" + d.id + "'" + did_you_mean(k, known);
        msg += known.empty() ? "; this plugin takes no parameters"
                             : "; its parameters are: " + join(known, ", ");
        throw UsageError(msg);
      }
    }
  }

  ParamSet set;
  for (size_t i = 0; i < d.param_count; ++i) {
    const rl_param_spec_t& spec = d.params[i];
    const toml::node* given = table ? table->get(spec.name) : nullptr;
    if (given != nullptr) {
      const std::string why = check_value(spec, *given);
      if (!why.empty())
        throw UsageError(location(*given, file) + ": " + section + "." + spec.name + " = " +
                         node_text(*given) + " " + why + " (plugin '" + d.id + "', " +
                         param_type_name(spec.type) + ", allowed " + allowed_text(spec) + ")");
      set.add(spec, *given);
    } else if (spec.flags & RL_PARAM_REQUIRED) {
      throw UsageError(file + ": plugin '" + d.id + "' needs parameter '" + section + "." +
                       spec.name + "' (" + param_type_name(spec.type) + (spec.doc ? ": " : "") +
                       (spec.doc ? spec.doc : "") + ")");
    } else if (spec.default_value != nullptr) {
      const toml::table t = parse_default(d, spec);
      set.add(spec, *t.get("v"));
    }
  }
  return set;
}

}  // namespace rl::host
