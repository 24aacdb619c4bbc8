// The rl_params_t a host would hand to create_*: a descriptor's defaults with
// overrides, built by the host's own rl::host::build_params (through
// rl::test::ParamBuilder), so the values are checked as a scenario's are.
#pragma once

#include <support/param_builder.hpp>
#include <vector>

namespace rl::test {

class CParams : public ParamBuilder {
 public:
  using ParamBuilder::ParamBuilder;
  CParams& set_real(const char* name, double x) { return as(real(name, x)); }
  CParams& set_int(const char* name, int64_t x) { return as(integer(name, x)); }
  CParams& set_bool(const char* name, bool x) { return as(boolean(name, x)); }
  CParams& set_reals(const char* name, const std::vector<double>& x, size_t columns = 0) {
    return as(reals(name, x, columns));
  }
  const rl_params_t* get() { return c(); }

 private:
  CParams& as(ParamBuilder&) { return *this; }
};

}  // namespace rl::test
