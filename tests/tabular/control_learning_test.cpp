// Monte Carlo, Sarsa, Q-learning and Expected Sarsa each learn an optimal
// greedy policy on small MDPs, within a stated budget, for several seeds.
#include <catch2/catch.hpp>
#include <deque>

#include "expected_sarsa.hpp"
#include "monte_carlo.hpp"
#include "q_learning.hpp"
#include "sarsa.hpp"
#include "support.hpp"

using namespace tabular_test;
using rl::sdk::Space;
using rl::tabular::ControlAgent;

namespace {

// 3 × 4, wall at (1,1), goal top right, start bottom left (state 8);
// −1 per move, γ = 1: q*(s, a) = −1 − (moves from the cell a leads to).
const std::vector<std::string> kLayout = {"...G", ".#..", "...."};
constexpr uint64_t kStart = 8;

// Breadth-first distances to the goal over the deterministic moves.
std::vector<double> distances(const TabularMdp& mdp, uint64_t goal) {
  std::vector<double> d(mdp.states, -1);
  d[goal] = 0;
  std::deque<uint64_t> queue{goal};
  while (!queue.empty()) {
    const uint64_t t = queue.front();
    queue.pop_front();
    for (uint64_t s = 0; s < mdp.states; ++s)
      for (uint64_t a = 0; a < mdp.actions; ++a)
        if (d[s] < 0 && s != t && mdp.at(s, a)[0].next_state == t) {
          d[s] = d[t] + 1;
          queue.push_back(s);
        }
  }
  return d;
}

std::unique_ptr<ControlAgent> make(const char* id, ParamSet params, uint64_t seed, uint64_t states,
                                   uint64_t actions) {
  FakeHost host;
  const auto p = params.sdk();
  const Space obs = Space::discrete(states), act = Space::discrete(actions);
  const std::string name = id;
  if (name == "sarsa") return std::make_unique<rl::td::Sarsa>(p, obs, act, host.sdk(), seed);
  if (name == "q_learning")
    return std::make_unique<rl::td::QLearning>(p, obs, act, host.sdk(), seed);
  if (name == "expected_sarsa")
    return std::make_unique<rl::td::ExpectedSarsa>(p, obs, act, host.sdk(), seed);
  return std::make_unique<rl::mc::MonteCarlo>(p, obs, act, host.sdk(), seed);
}

ParamSet params_for(const char* id) {
  return ParamSet(std::string(id) == "monte_carlo" ? mc_lib().descriptor(id)
                                                   : td_lib().descriptor(id));
}

}  // namespace

TEST_CASE("tabular: control agents learn the shortest paths of a deterministic grid") {
  const TabularMdp mdp = grid(kLayout, -1.0);
  const uint64_t goal = 3;
  const auto d = distances(mdp, goal);
  // Budget: 400 training episodes of at most 100 steps; ε decays linearly
  // from 0.3 to 0 over 300 episodes (so Sarsa's and MC's ε-greedy targets
  // become greedy); optimistic q = 0 against −1 rewards; seeds 1, 2, 3.
  const char* ids[] = {"monte_carlo", "sarsa", "q_learning", "expected_sarsa"};
  for (const char* id : ids)
    for (uint64_t seed : {1u, 2u, 3u}) {
      INFO(id << ", seed " << seed);
      ParamSet p = params_for(id)
                       .real("gamma", 1.0)
                       .real("epsilon", 0.3)
                       .string("epsilon_schedule", "linear")
                       .real("epsilon_decay", 0.001)
                       .real("epsilon_min", 0.0);
      if (std::string(id) != "monte_carlo") p.real("alpha", 0.5);
      auto agent = make(id, p, seed, mdp.states, mdp.actions);
      MdpEnv env(mdp, kStart);
      rl::test::train(env, *agent, seed, 400, 100);

      // TD bootstraps, so every state's greedy action must be optimal. MC
      // learns only from the returns of the episodes it generates, averaged
      // since the start: states off its greedy path keep the returns of
      // early, exploratory episodes, so for MC only the states on the greedy
      // path from the start are required to be optimal.
      const bool every_state = std::string(id) != "monte_carlo";
      const auto greedy = agent->greedy_actions();
      std::vector<bool> on_path(mdp.states, false);
      for (uint64_t s = kStart, t = 0; s != goal && t < 20; ++t) {
        on_path[s] = true;
        s = mdp.at(s, static_cast<uint64_t>(greedy[s]))[0].next_state;
      }
      for (uint64_t s = 0; s < mdp.states; ++s) {
        if (kLayout[s / 4][s % 4] != '.' || !(every_state || on_path[s])) continue;
        std::vector<double> q_star(4);
        for (uint64_t a = 0; a < 4; ++a) q_star[a] = -1.0 - d[mdp.at(s, a)[0].next_state];
        const auto best = best_actions(q_star, 1e-9);
        INFO("state " << s << ", greedy action " << greedy[s]);
        CHECK(std::find(best.begin(), best.end(), static_cast<uint64_t>(greedy[s])) != best.end());
      }
      const auto e = rl::test::evaluation(env, *agent, 7, 1, 100).at(0);
      CHECK(static_cast<double>(e.steps) == d[kStart]);  // the shortest path: 5 moves
      CHECK(e.episode_return == -d[kStart]);
    }
}

TEST_CASE("tabular: control agents learn to go right on a slippery chain") {
  // chain(6, 0.7): "right" succeeds with probability 0.7; reward 1 at the goal;
  // γ = 0.9. q*(s, right) = V*(s) exceeds q*(s, left) = γ V*(s − 1) by a factor
  // 1/(γc) ≈ 1.29 (c = pγ/(1 − (1 − p)γ)), so the optimal policy is unique.
  // Budget: 1000 training episodes of at most 100 steps; seeds 1, 2, 3.
  // TD: ε = 0.1 with optimistic initial_q = 1 (S&B 2.6), so that "right" gets
  // tried and bootstrapping spreads the optimism. MC cannot bootstrap: its
  // first returns (0, the goal unreached) erase any optimism, so it explores
  // with a GLIE schedule instead, ε = 1 decaying by 0.99 per episode to 0.05.
  const TabularMdp mdp = chain(6, 0.7);
  const char* ids[] = {"monte_carlo", "sarsa", "q_learning", "expected_sarsa"};
  for (const char* id : ids)
    for (uint64_t seed : {1u, 2u, 3u}) {
      INFO(id << ", seed " << seed);
      ParamSet p = params_for(id).real("gamma", 0.9);
      if (std::string(id) == "monte_carlo")
        p.real("epsilon", 1.0)
            .string("epsilon_schedule", "exponential")
            .real("epsilon_decay", 0.99)
            .real("epsilon_min", 0.05);
      else
        p.real("initial_q", 1.0);
      auto agent = make(id, p, seed, mdp.states, mdp.actions);
      MdpEnv env(mdp, 0);
      rl::test::train(env, *agent, seed, 1000, 100);
      const auto greedy = agent->greedy_actions();
      for (uint64_t s = 0; s < 5; ++s) {
        INFO("state " << s);
        CHECK(greedy[s] == 1);
      }
    }
}

TEST_CASE("tabular: Monte Carlo with epsilon = 1 estimates q of the uniform random policy") {
  // With ε = 1 the policy is uniform whatever q is, so MC control reduces to
  // MC prediction of q_π, π uniform, known exactly from (I − γ P_π) v = r_π.
  // Budget: 40000 episodes of at most 200 steps (γ^200 ≈ 7e-10 truncation
  // bias), seed 11. The least visited pair's sample mean has a standard
  // error of about 0.03 at this budget (measured with a separate brute-force
  // estimate), so the bound 0.15 is about 5 standard errors.
  const TabularMdp mdp = grid(kLayout, -1.0);
  const double gamma = 0.9;
  const uint64_t n = mdp.states;
  std::vector<double> a(n * n, 0.0), r(n, 0.0);
  for (uint64_t s = 0; s < n; ++s) {
    a[s * n + s] += 1.0;
    for (uint64_t act = 0; act < 4; ++act)
      for (const auto& o : mdp.at(s, act)) {
        r[s] += 0.25 * o.probability * o.reward;
        if (!o.terminal) a[s * n + o.next_state] -= 0.25 * gamma * o.probability;
      }
  }
  const std::vector<double> v = solve(a, r);
  for (bool first_visit : {true, false}) {
    INFO("first_visit = " << first_visit);
    auto agent = make("monte_carlo",
                      params_for("monte_carlo")
                          .real("gamma", gamma)
                          .real("epsilon", 1.0)
                          .boolean("first_visit", first_visit),
                      11, mdp.states, mdp.actions);
    MdpEnv env(mdp, kStart);
    rl::test::train(env, *agent, 11, 40000, 200);
    double worst = 0.0;
    for (uint64_t s = 0; s < n; ++s) {
      if (kLayout[s / 4][s % 4] != '.') continue;
      for (uint64_t act = 0; act < 4; ++act) {
        const auto& o = mdp.at(s, act)[0];
        const double q = o.reward + (o.terminal ? 0.0 : gamma * v[o.next_state]);
        worst = std::max(worst, std::abs(agent->q()(s, act) - q));
      }
    }
    INFO("largest |q_MC - q_pi| = " << worst);
    CHECK(worst < 0.15);
  }
}
