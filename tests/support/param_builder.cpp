#include "support/param_builder.hpp"

#include "support/plugins.hpp"

namespace rl::test {

ParamBuilder::ParamBuilder(const rl_plugin_descriptor_t& descriptor) : descriptor_(descriptor) {}

ParamBuilder::ParamBuilder(const ParamBuilder& other)
    : descriptor_(other.descriptor_), overrides_(other.overrides_) {}

ParamBuilder& ParamBuilder::real(const char* name, double value) {
  overrides_.insert_or_assign(name, value);
  return *this;
}

ParamBuilder& ParamBuilder::integer(const char* name, int64_t value) {
  overrides_.insert_or_assign(name, value);
  return *this;
}

ParamBuilder& ParamBuilder::boolean(const char* name, bool value) {
  overrides_.insert_or_assign(name, value);
  return *this;
}

ParamBuilder& ParamBuilder::string(const char* name, const std::string& value) {
  overrides_.insert_or_assign(name, value);
  return *this;
}

ParamBuilder& ParamBuilder::ints(const char* name, const std::vector<int64_t>& value) {
  toml::array list;
  for (int64_t v : value) list.push_back(v);
  overrides_.insert_or_assign(name, std::move(list));
  return *this;
}

ParamBuilder& ParamBuilder::reals(const char* name, const std::vector<double>& value,
                                  size_t columns) {
  toml::array list;
  if (columns == 0) {
    for (double v : value) list.push_back(v);
  } else {
    for (size_t r = 0; r < value.size(); r += columns) {
      toml::array row;
      for (size_t c = r; c < r + columns && c < value.size(); ++c) row.push_back(value[c]);
      list.push_back(std::move(row));
    }
  }
  overrides_.insert_or_assign(name, std::move(list));
  return *this;
}

const rl_params_t* ParamBuilder::c() {
  built_ = params(descriptor_, overrides_);
  return built_->c();
}

}  // namespace rl::test
