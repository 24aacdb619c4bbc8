#include <support/schema_defaults.hpp>

#include "bandit_env.hpp"
#include "epsilon_greedy.hpp"
#include "gradient_bandit.hpp"
#include "thompson.hpp"
#include "ucb.hpp"

TEST_CASE("bandit: the libraries export their schemas, and the host's defaults are the schemas'") {
  rl::test::check_schema_defaults<rl::bandit::Config::schema>("bandit");
  rl::test::check_schema_defaults<rl::bandits::EpsilonGreedyConfig::schema>("epsilon_greedy");
  rl::test::check_schema_defaults<rl::bandits::UcbConfig::schema>("ucb");
  rl::test::check_schema_defaults<rl::bandits::GradientBanditConfig::schema>("gradient_bandit");
  rl::test::check_schema_defaults<rl::bandits::ThompsonConfig::schema>("thompson");
}
