#include <support/schema_defaults.hpp>

#include "actor_critic.hpp"

TEST_CASE(
    "actor_critic: the library exports its schema, and the host's defaults are the schema's") {
  rl::test::check_schema_defaults<rl::pg::ActorCriticConfig::schema>("actor_critic");
}
