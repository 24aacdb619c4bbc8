#include <support/schema_defaults.hpp>

#include "mountain_car.hpp"

TEST_CASE(
    "mountain_car: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::mountain_car::Config::schema>("mountain_car");
}
