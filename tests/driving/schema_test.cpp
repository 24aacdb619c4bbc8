#include <support/schema_defaults.hpp>

#include "driving_config.hpp"
#include "lqr_config.hpp"

TEST_CASE("driving: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::driving::DrivingConfig::schema>("driving");
}

TEST_CASE("lqr: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::lqr::Config::schema>("lqr");
}
