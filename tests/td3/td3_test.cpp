// TD3: parameter errors, determinism, checkpoints, and bootstrapping at
// terminated versus truncated episode ends.
#include <catch2/catch.hpp>
#include <cstring>
#include <pendulum.hpp>
#include <string>
#include <support/play.hpp>
#include <td3.hpp>
#include <vector>

using rl::td3::Config;
using rl::td3::Td3;

namespace {

Config small_config() {
  Config c = Config::schema.defaults();
  c.hidden = {16, 16};
  c.batch_size = 32;
  c.warmup_steps = 200;
  return c;
}

struct Bytes {
  std::string data;
  size_t at = 0;
};

std::string save(const Td3& agent) {
  std::string bytes;
  const rl_ostream_t out{&bytes, [](const rl_ostream_t* s, const void* p, uint64_t n) -> int64_t {
                           static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(p),
                                                                     n);
                           return static_cast<int64_t>(n);
                         }};
  rl::sdk::ByteWriter w(&out);
  agent.save(w);
  return bytes;
}

void load(Td3& agent, const std::string& bytes) {
  Bytes b{bytes};
  const rl_istream_t in{&b, [](const rl_istream_t* s, void* p, uint64_t n) -> int64_t {
                          auto* c = static_cast<Bytes*>(s->ctx);
                          const uint64_t k = std::min<uint64_t>(n, c->data.size() - c->at);
                          std::memcpy(p, c->data.data() + c->at, k);
                          c->at += k;
                          return static_cast<int64_t>(k);
                        }};
  rl::sdk::ByteReader r(&in);
  agent.load(r);
}

// One state (0), actions in [−1, 1], reward 1; every step ends the episode,
// as terminated or as truncated.
class OneStep : public rl::sdk::Env {
 public:
  explicit OneStep(bool terminate) : terminate_(terminate) {}
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::box(1, -1, 1); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::box(1, -1, 1); }
  void reset(uint64_t, std::span<double> obs) override { obs[0] = 0.0; }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> obs) override {
    obs[0] = 0.0;
    return {1.0, terminate_, !terminate_};
  }

 private:
  bool terminate_;
};

}  // namespace

TEST_CASE("td3: refuses what it cannot handle, naming the parameter") {
  const auto obs = rl::sdk::Space::box(3, -1, 1);
  CHECK_THROWS_WITH(Td3(Config::schema.defaults(), obs, rl::sdk::Space::discrete(3), 1),
                    Catch::Contains("action space is discrete"));
  CHECK_THROWS_WITH(
      Td3(Config::schema.defaults(), obs, rl::sdk::Space::box(1, -INFINITY, INFINITY), 1),
      Catch::Contains("bounded"));
  Config c = Config::schema.defaults();
  c.batch_size = 500;
  c.buffer_size = 100;
  CHECK_THROWS_WITH(Td3(c, obs, obs, 1),
                    Catch::Contains("'batch_size' = 500") && Catch::Contains("buffer_size (100)"));
  Config h = Config::schema.defaults();
  h.hidden = {};
  CHECK_THROWS_WITH(Td3(h, obs, obs, 1), Catch::Contains("'hidden'"));
}

TEST_CASE("td3: same seed, same run, another seed, another run") {
  auto run = [](uint64_t seed) {
    rl::pendulum::Pendulum env;
    Td3 agent(small_config(), env.observation_space(), env.action_space(), seed);
    rl::test::train_steps(env, agent, 1, 800);
    const auto eval = rl::test::evaluation(env, agent, 1, 2);
    return std::make_pair(rl::test::returns(eval), agent.critic_loss());
  };
  const auto a = run(5), b = run(5), c = run(6);
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  CHECK(a.first != c.first);
}

TEST_CASE("td3: a checkpoint between episodes continues exactly as the uninterrupted run") {
  rl::pendulum::Pendulum env;
  Td3 agent(small_config(), env.observation_space(), env.action_space(), 3);
  rl::test::Play first(env, agent, 9);
  first.episodes().train_steps(600, rl::test::kNoStepLimit);  // episodes 0..2, past the warm-up
  const std::string bytes = save(agent);
  const auto rest = rl::test::returns(first.episodes().train_steps(400, rl::test::kNoStepLimit));

  Td3 resumed(small_config(), env.observation_space(), env.action_space(), 999);
  load(resumed, bytes);
  CHECK(resumed.steps() == 600);
  rl::test::Play second(env, resumed, 9);
  second.episodes().continue_from(3);
  const auto rest2 = rl::test::returns(second.episodes().train_steps(400, rl::test::kNoStepLimit));
  CHECK(rest == rest2);
  CHECK(resumed.actor().parameters() == agent.actor().parameters());
  CHECK(resumed.critic_loss() == agent.critic_loss());
  CHECK(resumed.updates() == agent.updates());

  Config other = small_config();
  other.hidden = {8, 8};
  Td3 wrong(other, env.observation_space(), env.action_space(), 3);
  CHECK_THROWS(load(wrong, bytes));
}

TEST_CASE("td3: no bootstrap after a terminated step, bootstrap after a truncated one") {
  // Reward 1 on every step, γ = 0.9. Terminated: Q = 1. Truncated (the same
  // state continues): Q = 1 / (1 − γ) = 10. Budget 3000 steps, τ = 0.05 so the
  // targets follow within it (Q's fixed-point iteration contracts by γ per
  // target update).
  Config c = small_config();
  c.gamma = 0.9;
  c.tau = 0.05;
  const double s[] = {0.0}, a[] = {0.3};
  for (const bool ddpg : {false, true}) {
    c.ddpg = ddpg;
    OneStep terminating(true), truncating(false);
    Td3 t1(c, terminating.observation_space(), terminating.action_space(), 1);
    Td3 t2(c, truncating.observation_space(), truncating.action_space(), 1);
    rl::test::train_steps(terminating, t1, 1, 3000);
    rl::test::train_steps(truncating, t2, 1, 3000);
    INFO("ddpg = " << ddpg);
    CHECK(t1.q1(s, a) == Approx(1.0).margin(0.1));
    CHECK(t2.q1(s, a) == Approx(10.0).margin(1.0));
  }
}

TEST_CASE("td3: training metrics name the two losses") {
  rl::pendulum::Pendulum env;
  Td3 agent(small_config(), env.observation_space(), env.action_space(), 2);
  rl::test::train_steps(env, agent, 1, 400);
  std::vector<rl::sdk::Metric> m;
  agent.training_metrics(m);
  REQUIRE(m.size() == 2);
  CHECK(std::string(m[0].name) == "critic_loss");
  CHECK(std::string(m[1].name) == "actor_loss");
  CHECK(m[0].value > 0.0);
  CHECK(agent.updates() == 400 - 200 + 1);  // one update per step from step 200 on
}
