#include <support/schema_defaults.hpp>

#include "config.hpp"

TEST_CASE("random: the library exports its (empty) schema") {
  rl::test::check_schema_defaults<rl::baselines::RandomConfig::schema>("random");
}

TEST_CASE("constant: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::baselines::ConstantConfig::schema>("constant");
}
