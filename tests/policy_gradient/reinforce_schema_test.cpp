#include <support/schema_defaults.hpp>

#include "reinforce.hpp"

TEST_CASE("reinforce: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::pg::ReinforceConfig::schema>("reinforce");
}
