#include <support/schema_defaults.hpp>

#include "cartpole.hpp"

TEST_CASE("cartpole: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::cartpole::Config::schema>("cartpole");
}
