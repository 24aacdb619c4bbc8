#include <support/schema_defaults.hpp>

#include "pendulum.hpp"

TEST_CASE("pendulum: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::pendulum::Config::schema>("pendulum");
}
