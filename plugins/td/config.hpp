// The hyper-parameters of `sarsa`, `q_learning` and `expected_sarsa`: the
// tabular control rows (rl/tabular/control_params.hpp), constant α by default.
#pragma once

#include <rl/sdk.hpp>
#include <rl/tabular/control_params.hpp>

namespace rl::td {

struct Config : tabular::ControlParams {
  static constexpr auto schema =
      sdk::schema<Config>(tabular::control_rows(tabular::StepSizeKind::Constant));
};

}  // namespace rl::td
