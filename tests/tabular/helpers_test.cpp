// lib_tabular: ε schedules, step sizes, the ε-greedy policy, parameter checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/tabular/control_params.hpp>
#include <rl/tabular/epsilon_greedy.hpp>
#include <rl/tabular/epsilon_schedule.hpp>
#include <rl/tabular/step_size.hpp>

#include "q_learning.hpp"
#include "support.hpp"

using namespace rl::tabular;
using tabular_test::FakeHost;
using tabular_test::ParamSet;
using tabular_test::td_lib;

TEST_CASE("tabular: epsilon schedules follow their formulas in k and stop at epsilon_min") {
  EpsilonSchedule constant{EpsilonScheduleKind::Constant, 0.3, 0.5, 0.2};
  CHECK(constant.at(0) == 0.3);
  CHECK(constant.at(1000) == 0.3);

  EpsilonSchedule linear{EpsilonScheduleKind::Linear, 0.5, 0.1, 0.05};
  CHECK(linear.at(0) == Approx(0.5));
  CHECK(linear.at(1) == Approx(0.4));
  CHECK(linear.at(4) == Approx(0.1));
  CHECK(linear.at(5) == Approx(0.05));  // 0.5 − 0.5 = 0 < ε_min
  CHECK(linear.at(100) == Approx(0.05));

  EpsilonSchedule exponential{EpsilonScheduleKind::Exponential, 0.8, 0.5, 0.06};
  CHECK(exponential.at(0) == Approx(0.8));
  CHECK(exponential.at(1) == Approx(0.4));
  CHECK(exponential.at(3) == Approx(0.1));
  CHECK(exponential.at(4) == Approx(0.06));  // 0.05 < ε_min
}

TEST_CASE("tabular: inverse_count step size is 1/N(s,a) per pair, constant stays alpha") {
  StepSize inverse(StepSizeKind::InverseCount, 0.7, 4);
  CHECK(inverse.next(2) == 1.0);
  CHECK(inverse.next(2) == 0.5);
  CHECK(inverse.next(1) == 1.0);
  CHECK(inverse.next(2) == Approx(1.0 / 3));
  CHECK(inverse.counts() == std::vector<uint64_t>{0, 1, 3, 0});
  StepSize constant(StepSizeKind::Constant, 0.7, 4);
  CHECK(constant.next(2) == 0.7);
  CHECK(constant.next(2) == 0.7);

  // 1/N makes q the sample average of its targets.
  StepSize avg(StepSizeKind::InverseCount, 0.1, 1);
  double q = 123.0;  // the initial value is forgotten at the first update
  const double targets[] = {1.0, 4.0, -2.0, 9.0};
  for (double g : targets) q += avg.next(0) * (g - q);
  CHECK(q == Approx(3.0));
}

TEST_CASE("tabular: epsilon-greedy: one draw when exploiting, the epsilon-soft frequencies") {
  QTable q(1, 4, 0.0);
  q(0, 2) = 1.0;
  q(0, 3) = 1.0;  // a tie with action 2: the lowest index wins

  rl::sdk::Rng rng(5), shadow(5);
  CHECK(epsilon_greedy(q, 0, 0.0, rng) == 2);
  shadow.uniform();
  CHECK(rng.next_u64() == shadow.next_u64());  // exactly one draw was made

  const double epsilon = 0.2;
  const int n = 200000;
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) counts[epsilon_greedy(q, 0, epsilon, rng)]++;
  // π(greedy) = 1 − ε + ε/|A| = 0.85, π(other) = ε/|A| = 0.05; 4σ ≈ 0.0032.
  CHECK(std::abs(counts[2] / double(n) - 0.85) < 0.004);
  for (int a : {0, 1, 3}) CHECK(std::abs(counts[a] / double(n) - 0.05) < 0.003);

  // Σ_a π(a|s) q(s,a) = 0.85·1 + 0.05·(0 + 0 + 1) = 0.9
  CHECK(epsilon_greedy_expectation(q, 0, epsilon) == Approx(0.9));
}

TEST_CASE("tabular: control parameters: errors name the parameter, its value and what is allowed") {
  FakeHost host;
  const auto& d = td_lib().descriptor("q_learning");
  auto read = [&](ParamSet p) {
    const rl::td::Config c = rl::td::Config::schema.read(p.sdk(), "q_learning");
    c.validate("q_learning", host.sdk());
    return c;
  };

  const rl::td::Config defaults = read(ParamSet(d));
  CHECK(defaults.gamma == 0.99);
  CHECK(defaults.alpha == 0.1);
  CHECK(defaults.step_size == StepSizeKind::Constant);
  CHECK(defaults.epsilon == 0.1);
  CHECK(defaults.epsilon_schedule == EpsilonScheduleKind::Constant);
  CHECK(defaults.epsilon_min == 0.01);
  CHECK(defaults.initial_q == 0.0);
  CHECK(!defaults.epsilon_decay);

  CHECK_THROWS_WITH(read(ParamSet(d).real("alpha", 0.0)),
                    Catch::Contains("'alpha' = 0") && Catch::Contains("0 < alpha"));
  // With 1/N the constant alpha is unused, so 0 is harmless.
  CHECK_NOTHROW(read(ParamSet(d).real("alpha", 0.0).string("step_size", "inverse_count")));
  CHECK_THROWS_WITH(read(ParamSet(d).string("epsilon_schedule", "cosine")),
                    Catch::Contains("cosine") && Catch::Contains("linear"));
  CHECK_THROWS_WITH(read(ParamSet(d).string("epsilon_schedule", "linear")),
                    Catch::Contains("epsilon_decay") && Catch::Contains("linear"));
  CHECK_THROWS_WITH(
      read(ParamSet(d).string("epsilon_schedule", "exponential").real("epsilon_decay", 0.0)),
      Catch::Contains("'epsilon_decay' = 0") && Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(read(ParamSet(d)
                             .string("epsilon_schedule", "linear")
                             .real("epsilon_decay", 0.01)
                             .real("epsilon", 0.1)
                             .real("epsilon_min", 0.2)),
                    Catch::Contains("'epsilon_min' = 0.2") && Catch::Contains("epsilon = 0.1"));
  const rl::td::Config exp =
      read(ParamSet(d).string("epsilon_schedule", "exponential").real("epsilon_decay", 0.99));
  CHECK(exp.epsilon_schedule == EpsilonScheduleKind::Exponential);
  CHECK(exp.epsilon_decay == 0.99);
  CHECK(exp.schedule().decay == 0.99);

  CHECK(host.log.empty());
  read(ParamSet(d).real("epsilon_decay", 0.5));
  REQUIRE(host.log.size() == 1);
  CHECK_THAT(host.log[0], Catch::Contains("epsilon_decay is ignored"));
}
