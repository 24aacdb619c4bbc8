// Control agents: determinism, checkpoints, metrics, evaluation without
// learning, refusal of box spaces.
#include <catch2/catch.hpp>

#include "expected_sarsa.hpp"
#include "monte_carlo.hpp"
#include "q_learning.hpp"
#include "sarsa.hpp"
#include "support.hpp"

using namespace tabular_test;
using rl::sdk::Space;
using rl::tabular::ControlAgent;

namespace {

const char* const kIds[] = {"monte_carlo", "sarsa", "q_learning", "expected_sarsa"};

std::unique_ptr<ControlAgent> make(const std::string& id, ParamSet params, uint64_t seed,
                                   const Space& obs, const Space& act) {
  FakeHost host;
  const auto p = params.sdk();
  if (id == "sarsa") return std::make_unique<rl::td::Sarsa>(p, obs, act, host.sdk(), seed);
  if (id == "q_learning") return std::make_unique<rl::td::QLearning>(p, obs, act, host.sdk(), seed);
  if (id == "expected_sarsa")
    return std::make_unique<rl::td::ExpectedSarsa>(p, obs, act, host.sdk(), seed);
  return std::make_unique<rl::mc::MonteCarlo>(p, obs, act, host.sdk(), seed);
}

ParamSet params_for(const std::string& id) {
  return ParamSet(id == "monte_carlo" ? mc_lib().descriptor(id.c_str())
                                      : td_lib().descriptor(id.c_str()))
      .real("epsilon", 0.3);
}

// A small slippery MDP: chain(5, 0.6).
const TabularMdp& mdp() {
  static const TabularMdp m = chain(5, 0.6);
  return m;
}

std::unique_ptr<ControlAgent> agent(const std::string& id, uint64_t seed) {
  return make(id, params_for(id), seed, Space::discrete(5), Space::discrete(2));
}

// Training episodes 0 .. episodes-1 of a run with this seed.
std::vector<double> train(ControlAgent& a, int64_t episodes, uint64_t seed) {
  MdpEnv env(mdp(), 0);
  return rl::test::returns(rl::test::train(env, a, seed, episodes, 30));
}

}  // namespace

TEST_CASE("tabular: same seed, same learning, another seed, another run") {
  for (const char* id : kIds) {
    INFO(id);
    auto a = agent(id, 42), b = agent(id, 42), c = agent(id, 43);
    const auto ra = train(*a, 200, 0), rb = train(*b, 200, 0), rc = train(*c, 200, 0);
    CHECK(ra == rb);
    CHECK(save_bytes(*a) == save_bytes(*b));
    CHECK(save_bytes(*a) != save_bytes(*c));
  }
}

TEST_CASE(
    "tabular: checkpoints: save, load, save gives the same bytes, and training continues "
    "identically") {
  for (const char* id : kIds) {
    INFO(id);
    auto a = agent(id, 1);
    train(*a, 60, 0);
    const std::string bytes = save_bytes(*a);
    auto b = agent(id, 99);  // another seed: the checkpoint must carry the generator
    load_bytes(*b, bytes);
    CHECK(save_bytes(*b) == bytes);
    CHECK(b->greedy_actions() == a->greedy_actions());
    CHECK(b->state_values() == a->state_values());
    // The same 40 further episodes give the same results and the same state.
    CHECK(train(*a, 40, 1000) == train(*b, 40, 1000));
    CHECK(save_bytes(*a) == save_bytes(*b));
    std::vector<rl::sdk::Metric> ma, mb;
    a->training_metrics(ma);
    b->training_metrics(mb);
    REQUIRE(ma.size() == mb.size());
    for (size_t i = 0; i < ma.size(); ++i) CHECK(ma[i].value == mb[i].value);
  }
  // Wrong agent or wrong sizes are refused.
  auto q = agent("q_learning", 1);
  const std::string q_bytes = save_bytes(*q);
  auto s = agent("sarsa", 1);
  CHECK_THROWS_WITH(load_bytes(*s, q_bytes), Catch::Contains("saved by 'q_learning'"));
  auto big =
      make("q_learning", params_for("q_learning"), 1, Space::discrete(6), Space::discrete(2));
  CHECK_THROWS_WITH(load_bytes(*big, q_bytes), Catch::Contains("5 states x 2 actions"));
  CHECK_THROWS(load_bytes(*q, q_bytes.substr(0, q_bytes.size() - 3)));
}

TEST_CASE("tabular: evaluation episodes act greedily and change nothing") {
  for (const char* id : kIds) {
    INFO(id);
    auto a = agent(id, 5);
    train(*a, 50, 0);
    const std::string before = save_bytes(*a);
    MdpEnv env(mdp(), 0);
    rl::test::evaluation(env, *a, 500, 20, 30);
    CHECK(save_bytes(*a) == before);
  }
}

TEST_CASE("tabular: metrics: epsilon follows its schedule, the TD error of the last episode") {
  auto a = make("q_learning",
                params_for("q_learning")
                    .real("epsilon", 0.5)
                    .string("epsilon_schedule", "exponential")
                    .real("epsilon_decay", 0.5)
                    .real("epsilon_min", 0.1)
                    .real("initial_q", 1.0),
                1, Space::discrete(5), Space::discrete(2));
  std::vector<rl::sdk::Metric> m;
  a->training_metrics(m);
  REQUIRE(m.size() == 3);
  CHECK(std::string(m[0].name) == "epsilon");
  CHECK(std::string(m[1].name) == "mean_abs_td_error");
  CHECK(std::string(m[2].name) == "episodes");
  CHECK(m[0].value == 0.5);
  CHECK(m[1].value == 0.0);

  const double expected[] = {0.5, 0.25, 0.125, 0.1, 0.1};
  MdpEnv env(mdp(), 0);
  rl::test::Play play(env, *a, 1);
  for (double eps : expected) {
    play.episodes().train(1, 30);
    CHECK(a->epsilon() == Approx(eps));
  }
  play.episodes().evaluate(1, 30);  // evaluation does not advance k
  m.clear();
  a->training_metrics(m);
  CHECK(m[2].value == 5);
  CHECK(m[1].value > 0.0);  // from q = 1, every target 0 + γ·q differs from q
}

TEST_CASE("tabular: control agents refuse box spaces, naming the agent and the space") {
  for (const char* id : kIds) {
    INFO(id);
    CHECK_THROWS_WITH(make(id, params_for(id), 1, Space::box(3, 0.0, 1.0), Space::discrete(2)),
                      Catch::Contains(id) && Catch::Contains("discrete observation space") &&
                          Catch::Contains("box of shape [3]"));
    CHECK_THROWS_WITH(make(id, params_for(id), 1, Space::discrete(3), Space::box(1, -1.0, 1.0)),
                      Catch::Contains(id) && Catch::Contains("discrete action space"));
  }
  auto a = agent("q_learning", 1);
  a->begin_episode(true);
  const double bad = 7;
  double action = 0;
  CHECK_THROWS_WITH(a->act(std::span<const double>(&bad, 1), true, std::span<double>(&action, 1)),
                    Catch::Contains("not a state of discrete(5)"));
}
