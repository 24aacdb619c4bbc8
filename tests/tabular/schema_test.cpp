// The tabular agents declare their parameters with rl::sdk::schema: each
// library exports its schema's rows, and the host's defaults are the schema's.
#include <support/schema_defaults.hpp>

#include "monte_carlo.hpp"
#include "planning_agent.hpp"
#include "sarsa.hpp"

TEST_CASE("td: the library exports its schema, and the host's defaults are the schema's") {
  for (const char* id : {"sarsa", "q_learning", "expected_sarsa"})
    rl::test::check_schema_defaults<rl::td::Config::schema>(id);
}

TEST_CASE("monte_carlo: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::mc::Config::schema>("monte_carlo");
}

TEST_CASE("dp: the library exports its schemas, and the host's defaults are the schemas'") {
  rl::test::check_schema_defaults<rl::dp::EvaluationConfig::schema>("policy_evaluation");
  for (const char* id : {"policy_iteration", "value_iteration"})
    rl::test::check_schema_defaults<rl::dp::PlanningConfig::schema>(id);
}
