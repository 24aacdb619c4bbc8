#include <support/schema_defaults.hpp>

#include "curling_env.hpp"

TEST_CASE("curling: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::curling::CurlingConfig::schema>("curling");
}
