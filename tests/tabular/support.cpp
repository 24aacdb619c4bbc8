#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <support/plugins.hpp>

namespace tabular_test {

MdpBuilder::MdpBuilder(uint64_t states, uint64_t actions) {
  mdp.states = states;
  mdp.actions = actions;
  mdp.outcomes.resize(states * actions);
}

MdpBuilder& MdpBuilder::add(uint64_t s, uint64_t a, double p, uint64_t next, double r,
                            bool terminal) {
  rl_model_outcome_t o{};
  o.probability = p;
  o.next_state = next;
  o.reward = r;
  o.terminal = terminal ? 1 : 0;
  mdp.outcomes[s * mdp.actions + a].push_back(o);
  return *this;
}

MdpBuilder& MdpBuilder::absorbing(uint64_t s) {
  for (uint64_t a = 0; a < mdp.actions; ++a) {
    mdp.outcomes[s * mdp.actions + a].clear();
    add(s, a, 1.0, s, 0.0, true);
  }
  return *this;
}

TabularMdp chain(uint64_t n, double p) {
  MdpBuilder b(n, 2);
  const uint64_t goal = n - 1;
  for (uint64_t s = 0; s < goal; ++s) {
    b.add(s, 0, 1.0, s == 0 ? 0 : s - 1, 0.0, false);
    b.add(s, 1, p, s + 1, s + 1 == goal ? 1.0 : 0.0, s + 1 == goal);
    if (p < 1.0) b.add(s, 1, 1.0 - p, s, 0.0, false);
  }
  b.absorbing(goal);
  return b.mdp;
}

TabularMdp grid(const std::vector<std::string>& layout, double step_reward) {
  const int rows = static_cast<int>(layout.size());
  const int cols = static_cast<int>(layout[0].size());
  MdpBuilder b(static_cast<uint64_t>(rows * cols), 4);
  const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const auto s = static_cast<uint64_t>(r * cols + c);
      if (layout[r][c] == 'G' || layout[r][c] == '#') {
        b.absorbing(s);
        continue;
      }
      for (uint64_t a = 0; a < 4; ++a) {
        int nr = r + dr[a], nc = c + dc[a];
        if (nr < 0 || nr >= rows || nc < 0 || nc >= cols || layout[nr][nc] == '#') nr = r, nc = c;
        const auto next = static_cast<uint64_t>(nr * cols + nc);
        b.add(s, a, 1.0, next, step_reward, layout[nr][nc] == 'G');
      }
    }
  return b.mdp;
}

TabularMdp frozen_lake(const std::vector<std::string>& map) {
  const int rows = static_cast<int>(map.size());
  const int cols = static_cast<int>(map[0].size());
  MdpBuilder b(static_cast<uint64_t>(rows * cols), 4);
  const int dr[] = {-1, 0, 1, 0}, dc[] = {0, 1, 0, -1};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const auto s = static_cast<uint64_t>(r * cols + c);
      if (map[r][c] == 'H' || map[r][c] == 'G') {
        b.absorbing(s);
        continue;
      }
      for (uint64_t a = 0; a < 4; ++a)
        for (uint64_t dir : {(a + 3) % 4, a, (a + 1) % 4}) {
          int nr = r + dr[dir], nc = c + dc[dir];
          if (nr < 0 || nr >= rows || nc < 0 || nc >= cols) nr = r, nc = c;
          const char cell = map[nr][nc];
          b.add(s, a, 1.0 / 3.0, static_cast<uint64_t>(nr * cols + nc), cell == 'G' ? 1.0 : 0.0,
                cell == 'H' || cell == 'G');
        }
    }
  return b.mdp;
}

TabularMdp random_mdp(uint64_t states, uint64_t actions, uint64_t seed) {
  rl::sdk::Rng rng(seed);
  MdpBuilder b(states, actions);
  const uint64_t terminal = states - 1;
  for (uint64_t s = 0; s < terminal; ++s)
    for (uint64_t a = 0; a < actions; ++a) {
      const uint64_t k = 1 + rng.below(3);
      std::vector<double> w(k);
      double total = 0;
      for (auto& x : w) total += (x = 0.1 + rng.uniform());
      for (uint64_t i = 0; i < k; ++i) {
        const uint64_t next = rng.below(states);
        b.add(s, a, w[i] / total, next, rng.uniform(-1.0, 1.0), next == terminal);
      }
    }
  b.absorbing(terminal);
  return b.mdp;
}

std::vector<double> solve(std::vector<double> a, std::vector<double> b) {
  const size_t n = b.size();
  for (size_t col = 0; col < n; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r * n + col]) > std::abs(a[pivot * n + col])) pivot = r;
    for (size_t c = 0; c < n; ++c) std::swap(a[col * n + c], a[pivot * n + c]);
    std::swap(b[col], b[pivot]);
    for (size_t r = col + 1; r < n; ++r) {
      const double f = a[r * n + col] / a[col * n + col];
      for (size_t c = col; c < n; ++c) a[r * n + c] -= f * a[col * n + c];
      b[r] -= f * b[col];
    }
  }
  std::vector<double> x(n);
  for (size_t r = n; r-- > 0;) {
    double sum = b[r];
    for (size_t c = r + 1; c < n; ++c) sum -= a[r * n + c] * x[c];
    x[r] = sum / a[r * n + r];
  }
  return x;
}

// ---------------------------------------------------------------- FakeHost

FakeHost::FakeHost(const TabularMdp* mdp) {
  if (mdp == nullptr) return;
  states = mdp->states;
  actions = mdp->actions;
  outcomes = [mdp](uint64_t s, uint64_t a) {
    const auto& list = mdp->at(s, a);
    return Outcomes(list.begin(), list.end());
  };
}

// --------------------------------------------------------------- PluginLib

PluginLib::PluginLib(const std::string& file)
    : library(rl::test::library(file)), factory(library->factory()) {}

const rl_plugin_descriptor_t& PluginLib::descriptor(const char* id) const {
  const rl_plugin_descriptor_t* d = library->find(id);
  if (d == nullptr) throw std::runtime_error(std::string("no plugin '") + id + "'");
  return *d;
}

const PluginLib& dp_lib() {
  static const PluginLib lib("librl_dp.so");
  return lib;
}
const PluginLib& td_lib() {
  static const PluginLib lib("librl_td.so");
  return lib;
}
const PluginLib& mc_lib() {
  static const PluginLib lib("librl_monte_carlo.so");
  return lib;
}

// ------------------------------------------------------------ environment

rl::sdk::Space MdpEnv::observation_space() const { return rl::sdk::Space::discrete(mdp_.states); }
rl::sdk::Space MdpEnv::action_space() const { return rl::sdk::Space::discrete(mdp_.actions); }

void MdpEnv::reset(uint64_t seed, std::span<double> obs) {
  rng_.reseed(seed);
  obs[0] = static_cast<double>(s_ = start_);
}

rl::sdk::StepResult MdpEnv::step(std::span<const double> action, std::span<double> obs) {
  const auto& outcomes = mdp_.at(s_, static_cast<uint64_t>(action[0]));
  double u = rng_.uniform();
  const rl_model_outcome_t* o = &outcomes.back();
  for (const auto& candidate : outcomes) {
    if (u < candidate.probability) {
      o = &candidate;
      break;
    }
    u -= candidate.probability;
  }
  obs[0] = static_cast<double>(s_ = o->next_state);
  return {o->reward, o->terminal != 0, false};
}

std::vector<uint64_t> best_actions(const std::vector<double>& q_row, double tolerance) {
  const double best = *std::max_element(q_row.begin(), q_row.end());
  std::vector<uint64_t> out;
  for (uint64_t a = 0; a < q_row.size(); ++a)
    if (q_row[a] >= best - tolerance) out.push_back(a);
  return out;
}

}  // namespace tabular_test
