// The hyper-parameters of `monte_carlo`: the tabular control rows
// (rl/tabular/control_params.hpp), 1/N by default, and first_visit.
#pragma once

#include <rl/sdk.hpp>
#include <rl/tabular/control_params.hpp>

namespace rl::mc {

struct Config : tabular::ControlParams {
  bool first_visit;  // first-visit (true) or every-visit MC

  static constexpr auto schema =
      sdk::schema<Config>(tabular::control_rows(tabular::StepSizeKind::InverseCount),
                          sdk::param("first_visit", &Config::first_visit, true)
                              .doc("true: first-visit MC (S&B 5.4); false: every-visit MC."));
};

}  // namespace rl::mc
