#include <support/schema_defaults.hpp>

#include "config.hpp"

TEST_CASE("linear_td: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::linear_td::Config::schema>("linear_td");
}
