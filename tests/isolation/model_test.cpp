// The environment's tabular model and the agent's tabular values across the
// boundary: a DP agent in a worker plans on the host's model (read once by
// the host, served by the worker from its copy) and its values come back
// checked; a model too large or broken is refused before any worker starts;
// NaN values and out-of-space greedy actions are protocol errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <rl/isolation/isolated_agent.hpp>
#include <support/test_host.hpp>

#include "support.hpp"

using iso_test::Params;
using iso_test::plugin;
using iso_test::short_limits;
using iso_test::spawn;
using rl::isolation::Verdict;
using rl::isolation::verdict_name;
using rl::test::model_outcome;

namespace {

using Outcomes = std::vector<rl_model_outcome_t>;

// Host services that offer a model given as a function, and count its calls.
using ModelHost = rl::test::TestHost;

// The corridor of driver.hpp as an MDP: the last cell is terminal (a
// self-loop), entering it pays 1.
ModelHost corridor_model(uint64_t length) {
  return ModelHost(length, 2, [length](uint64_t s, uint64_t a) -> Outcomes {
    if (s + 1 == length) return {model_outcome(1, s, 0, true)};
    const uint64_t next = a == 1 ? s + 1 : (s > 0 ? s - 1 : 0);
    return {model_outcome(1, next, next + 1 == length ? 1 : 0, next + 1 == length)};
  });
}

Params gamma_params(double gamma) {
  Params p;
  p.real("gamma", gamma);
  return p;
}
// The dp plugin's parameters, complete (as the host would give them).
Params dp_params() {
  Params p = gamma_params(0.9);
  p.real("tolerance", 1e-10).integer("max_iterations", 100000);
  return p;
}

const std::string kDp = std::string(RL_PLUGIN_DIR) + "/librl_dp.so";

// The values and greedy actions through the proxy's extension.
struct Table {
  rl_status_t status = RL_STATUS_OK;
  std::string message;
  std::vector<double> values;
  std::vector<int64_t> greedy;
};
Table values_of(const rl_agent_t* a) {
  Table t;
  const auto* ext = static_cast<const rl_agent_tabular_values_t*>(
      a->get_extension(a, RL_EXT_AGENT_TABULAR_VALUES));
  REQUIRE(ext != nullptr);
  rl_error_t err{};
  uint64_t n = 0;
  t.status = ext->states(a, &n, &err);
  if (t.status == RL_STATUS_OK) {
    t.values.resize(n);
    t.greedy.resize(n);
    t.status = ext->values(a, t.values.data(), n, &err);
    if (t.status == RL_STATUS_OK) t.status = ext->greedy_actions(a, t.greedy.data(), n, &err);
  }
  t.message = err.message;
  return t;
}

}  // namespace

TEST_CASE(
    "isolation: DP agents plan on the host's model in their worker, and their values come back") {
  // value_iteration (the dp plugin) and iso_planner (which also checks the
  // BUFFER_TOO_SMALL and out-of-range contract inside the worker).
  const iso_test::Corridor env;  // 8 cells
  for (const auto& [so, id] :
       {std::pair{kDp, "value_iteration"}, std::pair{plugin("iso_planner"), "planner"}}) {
    INFO(id);
    ModelHost model = corridor_model(env.length);
    auto agent = spawn(so, id, id == std::string("planner") ? gamma_params(0.9) : dp_params(), 1,
                       short_limits(), model.c());
    const rl_agent_t* a = agent->agent();
    INFO(verdict_name(agent->outcome().verdict) << ": " << agent->outcome().message);
    REQUIRE(a != nullptr);
    // The host read each (state, action) once; the agent's calls were served by the worker.
    CHECK(model.calls == env.length * 2);
    const Table t = values_of(a);
    REQUIRE(t.status == RL_STATUS_OK);
    REQUIRE(t.values.size() == env.length);
    for (uint64_t s = 0; s + 1 < env.length; ++s) {
      CHECK(t.values[s] ==
            Approx(std::pow(0.9, static_cast<double>(env.length - 2 - s))).epsilon(1e-9));
      CHECK(t.greedy[s] == 1);
    }
    CHECK(t.values.back() == 0);
    iso_test::Corridor walk;
    const auto run = iso_test::run(a, walk, 3, 30, false);
    REQUIRE(run.ok);
    CHECK(run.returns == std::vector<double>{1, 1, 1});
    CHECK(run.steps == 3 * (env.length - 1));
    // A buffer of the wrong length is the caller's error.
    const auto* ext = static_cast<const rl_agent_tabular_values_t*>(
        a->get_extension(a, RL_EXT_AGENT_TABULAR_VALUES));
    std::vector<double> short_buffer(3);
    rl_error_t err{};
    CHECK(ext->values(a, short_buffer.data(), short_buffer.size(), &err) ==
          RL_STATUS_INVALID_ARGUMENT);
    CHECK(std::string(err.message).find("has 3 elements; the agent has 8 states") !=
          std::string::npos);
    agent->close();
    CHECK(agent->outcome().verdict == Verdict::ok);
  }
}

TEST_CASE(
    "isolation: the worker keeps the model's BUFFER_TOO_SMALL contract for several outcomes") {
  // A slippery corridor: the move succeeds with probability 0.75, else the
  // agent stays. iso_planner's create probes each (s, a) with capacity 0 and
  // one short of the count (which must write nothing) before planning.
  ModelHost model = corridor_model(8);
  const auto sure = model.outcomes;
  model.outcomes = [sure](uint64_t s, uint64_t a) -> Outcomes {
    Outcomes o = sure(s, a);
    if (o[0].next_state == s) return o;
    o[0].probability = 0.75;
    o.push_back(model_outcome(0.25, s, 0, false));
    return o;
  };
  auto agent =
      spawn(plugin("iso_planner"), "planner", gamma_params(0.9), 1, short_limits(), model.c());
  INFO(agent->outcome().message);
  REQUIRE(agent->agent() != nullptr);
  const Table t = values_of(agent->agent());
  REQUIRE(t.status == RL_STATUS_OK);
  CHECK(t.greedy == std::vector<int64_t>{1, 1, 1, 1, 1, 1, 1, 0});
  // v(6) = 0.75 (1 + 0) + 0.25 * 0.9 v(6)
  CHECK(t.values[6] == Approx(0.75 / (1 - 0.25 * 0.9)).epsilon(1e-9));
}

TEST_CASE("isolation: without a model offered, a DP agent fails to create and says why") {
  auto agent = spawn(kDp, "value_iteration", dp_params());
  CHECK(agent->agent() == nullptr);
  CHECK(agent->outcome().verdict == Verdict::runtime_error);
  CHECK(agent->outcome().message.find(RL_EXT_ENV_TABULAR_MODEL) != std::string::npos);
}

TEST_CASE("isolation: a model beyond 64 MiB is refused with a clear message, read no further") {
  SECTION("its size alone is too large") {
    ModelHost model = corridor_model(8);
    model.states = 1u << 24;
    model.actions = 4;
    auto agent = spawn(kDp, "value_iteration", dp_params(), 1, short_limits(), model.c());
    CHECK(agent->agent() == nullptr);
    CHECK(agent->outcome().verdict == Verdict::internal_error);
    CHECK(agent->outcome().message.find("16777216 states and 4 actions takes more than 64 MiB") !=
          std::string::npos);
    CHECK(model.calls == 0);
  }
  SECTION("its outcomes pile up beyond the cap") {
    ModelHost model;
    model.states = 1u << 20;
    model.actions = 1;
    model.outcomes = [](uint64_t s, uint64_t) -> Outcomes {
      return {model_outcome(0.25, s, 0, false), model_outcome(0.25, 0, 1, false),
              model_outcome(0.5, 1, 2, true)};
    };
    auto agent = spawn(kDp, "value_iteration", dp_params(), 1, short_limits(), model.c());
    CHECK(agent->agent() == nullptr);
    CHECK(agent->outcome().verdict == Verdict::internal_error);
    CHECK(agent->outcome().message.find("up to 64 MiB") != std::string::npos);
    CHECK(model.calls < model.states);  // it stopped at the cap
    CHECK(model.calls > model.states / 2);
  }
}

TEST_CASE("isolation: an agent that does not plan runs even when the model cannot be sent") {
  ModelHost huge = corridor_model(8);
  huge.states = 1u << 24;
  ModelHost broken = corridor_model(8);
  broken.fail_with = RL_STATUS_IO;
  for (ModelHost* model : {&huge, &broken}) {
    Params q;
    q.real("alpha", 0.5).real("gamma", 0.9).real("epsilon", 0.1);
    auto agent = spawn(plugin("iso_good"), "q_learning", q, 1, short_limits(), model->c());
    REQUIRE(agent->agent() != nullptr);
    iso_test::Corridor env;
    CHECK(iso_test::run(agent->agent(), env, 3, 50, true).ok);
    agent->close();
    CHECK(agent->outcome().verdict == Verdict::ok);
  }
}

TEST_CASE("isolation: a broken model is refused, naming the state, action and fault") {
  struct Case {
    const char* what;
    std::function<Outcomes(uint64_t, uint64_t)> outcomes;
    const char* needle;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {"NaN probability",
       [nan](uint64_t s, uint64_t a) -> Outcomes {
         return {model_outcome(s == 2 && a == 1 ? nan : 1, 0, 0, false)};
       },
       "state 2, action 1: outcome 0: probability nan is not in [0, 1]"},
      {"next state outside",
       [](uint64_t s, uint64_t) -> Outcomes {
         return {model_outcome(1, s == 5 ? 8 : 0, 0, false)};
       },
       "state 5, action 0: outcome 0: next state 8 is not below the 8 states"},
      {"infinite reward",
       [](uint64_t s, uint64_t) -> Outcomes {
         return {model_outcome(1, 0, s == 3 ? -std::numeric_limits<double>::infinity() : 0, false)};
       },
       "state 3, action 0: outcome 0: reward -inf is not finite"},
      {"probabilities short of 1",
       [](uint64_t, uint64_t) -> Outcomes {
         return {model_outcome(0.5, 0, 0, false), model_outcome(0.25, 1, 0, false)};
       },
       "state 0, action 0: the probabilities sum to 0.75"},
      {"no outcomes",
       [](uint64_t s, uint64_t) -> Outcomes {
         return s == 1 ? Outcomes{} : Outcomes{model_outcome(1, 0, 0, false)};
       },
       "state 1, action 0: no outcomes"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    ModelHost model = corridor_model(8);
    model.outcomes = c.outcomes;
    auto agent = spawn(kDp, "value_iteration", dp_params(), 1, short_limits(), model.c());
    CHECK(agent->agent() == nullptr);
    CHECK(agent->outcome().verdict == Verdict::internal_error);
    INFO(agent->outcome().message);
    CHECK(agent->outcome().message.find("the environment's tabular model") != std::string::npos);
    CHECK(agent->outcome().message.find(c.needle) != std::string::npos);
  }
  ModelHost failing = corridor_model(8);
  failing.fail_with = RL_STATUS_IO;
  auto agent = spawn(kDp, "value_iteration", dp_params(), 1, short_limits(), failing.c());
  CHECK(agent->agent() == nullptr);
  CHECK(agent->outcome().message.find(
            "state 0, action 0: outcomes failed (status 5: the model broke)") != std::string::npos);
}

TEST_CASE("isolation: tabular values are checked: NaN or out-of-space greedy actions fail") {
  {
    Params p;
    p.str("fault", "none");
    auto agent = spawn(plugin("iso_bad_values"), "bad_values", p);
    REQUIRE(agent->agent() != nullptr);
    const Table t = values_of(agent->agent());
    REQUIRE(t.status == RL_STATUS_OK);
    CHECK(t.values == std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5});
    CHECK(t.greedy == std::vector<int64_t>{0, 1, 0, 1, 0, 1, 0, 1});
  }
  const std::pair<const char*, const char*> faults[] = {
      {"nan", "the value of state 7 is nan, not a finite number"},
      {"inf", "the value of state 7 is -inf, not a finite number"},
      {"out_of_space", "the greedy action of state 7 is 2, outside the action space [0, 2)"},
      {"negative", "the greedy action of state 7 is -1, outside the action space [0, 2)"},
  };
  for (const auto& [fault, needle] : faults) {
    INFO(fault);
    Params p;
    p.str("fault", fault);
    auto agent = spawn(plugin("iso_bad_values"), "bad_values", p);
    const rl_agent_t* a = agent->agent();
    REQUIRE(a != nullptr);
    const Table t = values_of(a);
    CHECK(t.status == RL_STATUS_INTERNAL);
    INFO(t.message);
    CHECK(t.message.find("protocol_error") != std::string::npos);
    CHECK(t.message.find("agent 'bad_values' returned invalid tabular values") !=
          std::string::npos);
    CHECK(t.message.find(needle) != std::string::npos);
    CHECK(agent->outcome().verdict == Verdict::protocol_error);
    CHECK_FALSE(agent->alive());
    // Every later call fails at once.
    iso_test::Corridor env;
    CHECK(!iso_test::run(a, env, 1, 5, false).ok);
  }
}
