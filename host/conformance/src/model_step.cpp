#include "model_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <rl/host/calls.hpp>
#include <rl/host/seeds.hpp>
#include <vector>

#include "support.hpp"

namespace rl::host::check {

namespace {

// Regularized incomplete gamma functions (Numerical Recipes 6.2): the series
// for P when x < a + 1, the continued fraction (modified Lentz) for Q.
double gamma_p_series(double a, double x) {
  double sum = 1.0 / a, term = sum;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

std::string number(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// One distinct outcome of a row: where it leads, what it pays, whether it
// ends the episode; its probability summed over the model's entries.
struct Key {
  uint64_t next;
  double reward;
  bool terminal;
};

bool same_reward(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

struct Row {
  std::vector<Key> keys;
  std::vector<double> p;
  std::vector<uint64_t> counts;
  uint64_t n = 0;
  // A transition of probability 0 under the model, if one was seen.
  std::string impossible;
};

}  // namespace

double chi_square_survival(unsigned df, double x) { return gamma_q(df / 2.0, x / 2.0); }

double chi_square_critical(unsigned df, double alpha) {
  double lo = 0.0, hi = std::max(1.0, 2.0 * df);
  while (chi_square_survival(df, hi) > alpha) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_survival(df, mid) > alpha ? lo : hi) = mid;
  }
  return hi;
}

ModelStepResult check_model_against_step(const rl_env_t& env, const rl_env_tabular_model_t& model,
                                         uint64_t states, uint64_t actions, uint64_t seed) {
  ModelStepResult result;
  std::map<uint64_t, Row> rows;  // by s * actions + a, created on the first visit
  rl_error_t err{};
  std::vector<rl_model_outcome_t> buffer;
  auto row_of = [&](uint64_t s, uint64_t a) -> Row* {
    const uint64_t k = s * actions + a;
    auto it = rows.find(k);
    if (it != rows.end()) return &it->second;
    size_t count = 0;
    const rl_status_t st = read_counted(
        buffer, count, err, [&](rl_model_outcome_t* out, size_t cap, size_t* n, rl_error_t* e) {
          return model.outcomes(&env, s, a, out, cap, n, e);
        });
    if (st != RL_STATUS_OK) return nullptr;  // the model checks above have reported it
    Row r;
    for (size_t i = 0; i < count; ++i) {
      const auto& o = buffer[i];
      if (!(o.probability > 0.0)) continue;
      size_t j = 0;
      while (j < r.keys.size() &&
             !(r.keys[j].next == o.next_state && r.keys[j].terminal == (o.terminal != 0) &&
               same_reward(r.keys[j].reward, o.reward)))
        ++j;
      if (j == r.keys.size()) {
        r.keys.push_back({o.next_state, o.reward, o.terminal != 0});
        r.p.push_back(0.0);
      }
      r.p[j] += o.probability;
    }
    r.counts.assign(r.keys.size(), 0);
    return &rows.emplace(k, std::move(r)).first->second;
  };

  // Sampling: episodes from reset, each visit of s taking the action of s
  // sampled least so far (ties: the lowest), or a seeded random action once
  // every action of s has kModelSamples samples.
  std::vector<uint64_t> taken(states * actions, 0);
  double obs = 0.0, next = 0.0, act = 0.0;
  uint64_t rng = derive(seed, "model_step");
  auto random = [&rng]() {
    uint64_t z = (rng += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  // Steering, once every action of s is full: the model's expected number of
  // steps to a state with an action not yet full (value iteration, an ended
  // episode costing kEnd), recomputed when a row fills. The choice depends on
  // the past only, so the samples of each row stay those of step.
  const bool steer = states * actions <= 20000;
  bool replan = true;
  uint64_t last_plan = 0;
  std::vector<double> to_go;
  constexpr double kEnd = 1e6, kFar = 1e12;
  auto q_value = [&](uint64_t s, uint64_t a) {
    const Row* row = row_of(s, a);
    if (row == nullptr) return kFar;
    double v = 1.0;
    for (size_t j = 0; j < row->keys.size(); ++j)
      v += row->p[j] * (row->keys[j].terminal ? kEnd : to_go[row->keys[j].next]);
    return v;
  };
  auto plan = [&]() {
    to_go.assign(states, kFar);
    for (uint64_t s = 0; s < states; ++s)
      for (uint64_t a = 0; a < actions; ++a)
        if (taken[s * actions + a] < kModelSamples) to_go[s] = 0.0;
    for (int sweep = 0; sweep < 200; ++sweep) {
      bool changed = false;
      for (uint64_t s = 0; s < states; ++s) {
        if (to_go[s] == 0.0) continue;
        double best = kFar;
        for (uint64_t a = 0; a < actions; ++a) best = std::min(best, q_value(s, a));
        if (best < to_go[s] * (1 - 1e-12)) to_go[s] = best, changed = true;
      }
      if (!changed) break;
    }
  };
  auto toward_unfull = [&](uint64_t s) {
    const uint64_t start = random() % actions;  // ties: a seeded choice
    uint64_t best = start;
    double best_q = q_value(s, start);
    for (uint64_t i = 1; i < actions; ++i) {
      const uint64_t a = (start + i) % actions;
      const double q = q_value(s, a);
      if (q < best_q) best = a, best_q = q;
    }
    return best;
  };
  uint64_t steps = 0, episode = 0, last_new_row = 0;
  bool in_episode = false;
  std::string failure;
  while (steps < kModelStepBudget && failure.empty()) {
    if (!in_episode) {
      if (env.reset(&env, derive(seed, "model_step", episode++), &obs, 1, &err) != RL_STATUS_OK) {
        failure = "reset failed: " + message(err);
        break;
      }
      in_episode = true;
    }
    const uint64_t s = static_cast<uint64_t>(obs);
    if (!(obs >= 0.0) || s >= states) {
      failure = "step led to observation " + number(obs) + ", outside the model's states";
      break;
    }
    uint64_t a = 0;
    for (uint64_t b = 1; b < actions; ++b)
      if (taken[s * actions + b] < taken[s * actions + a]) a = b;
    const bool full = taken[s * actions + a] >= kModelSamples;
    if (full) {
      if (steer && (to_go.empty() || (replan && steps - last_plan >= 1000)))
        plan(), replan = false, last_plan = steps;
      a = steer ? toward_unfull(s) : random() % actions;
    }
    Row* row = row_of(s, a);
    if (row == nullptr) {
      failure =
          "outcomes(" + std::to_string(s) + ", " + std::to_string(a) + ") failed: " + message(err);
      break;
    }
    if (row->n == 0 && !full) last_new_row = steps;
    act = static_cast<double>(a);
    rl_step_result_t r{};
    if (env.step(&env, &act, 1, &next, 1, &r, &err) != RL_STATUS_OK) {
      failure = "step failed: " + message(err);
      break;
    }
    ++steps;
    if (!full) {
      if (++taken[s * actions + a] == kModelSamples) replan = true;
      const uint64_t ns = static_cast<uint64_t>(next);
      size_t j = 0;
      while (j < row->keys.size() &&
             !(row->keys[j].next == ns && row->keys[j].terminal == (r.terminated != 0) &&
               same_reward(row->keys[j].reward, r.reward)))
        ++j;
      ++row->n;
      if (j < row->keys.size())
        ++row->counts[j];
      else if (row->impossible.empty())
        row->impossible = "step gave next state " + number(next) + ", reward " + number(r.reward) +
                          (r.terminated ? ", terminated" : "") +
                          ", which the model gives probability 0";
    }
    obs = next;
    in_episode = !(r.terminated || r.truncated);
    // Done when every row met so far is full and none was met for a while
    // (the rows not met by then are taken as unreachable).
    if (steps % 1024 == 0 && steps - last_new_row > 100000) {
      bool all_full = true;
      for (const auto& [k, row2] : rows) all_full = all_full && row2.n >= kModelSamples;
      if (all_full) break;
    }
  }
  if (!failure.empty()) {
    result.ok = false;
    result.detail = "while sampling: " + failure;
    return result;
  }

  // The tests: rows with kModelSamples samples and several outcomes.
  uint64_t tested = 0, exact = 0, partial = 0, reached = 0;
  for (const auto& [k, row] : rows)
    if (row.n >= kModelSamples && row.keys.size() > 1) ++tested;
  const double alpha =
      tested > 0 ? kModelFalseAlarm / static_cast<double>(tested) : kModelFalseAlarm;
  double worst_margin = 0.0;
  std::string worst;
  for (const auto& [k, row] : rows) {
    const std::string sa =
        "(s " + std::to_string(k / actions) + ", a " + std::to_string(k % actions) + ")";
    if (row.n == 0) continue;  // looked up, never sampled
    ++reached;
    if (!row.impossible.empty()) {
      result.ok = false;
      result.detail = sa + ": " + row.impossible;
      return result;
    }
    if (row.n < kModelSamples) {
      ++partial;
      continue;
    }
    if (row.keys.size() <= 1) {
      ++exact;  // every sample matched the one outcome
      continue;
    }
    // Pool the cells expecting fewer than kModelMinExpected samples, the
    // smallest first, into one cell (with the next smallest if still short).
    std::vector<std::pair<double, uint64_t>> cells;  // expected, observed
    for (size_t j = 0; j < row.keys.size(); ++j)
      cells.push_back({row.p[j] * static_cast<double>(row.n), row.counts[j]});
    std::sort(cells.begin(), cells.end());
    while (cells.size() > 1 && cells.front().first < kModelMinExpected) {
      cells[1].first += cells[0].first;
      cells[1].second += cells[0].second;
      cells.erase(cells.begin());
      std::sort(cells.begin(), cells.end());
    }
    if (cells.size() < 2) {
      ++exact;  // too rare to test; still every sample was possible
      continue;
    }
    double x2 = 0.0;
    for (const auto& [e, o] : cells)
      x2 += (static_cast<double>(o) - e) * (static_cast<double>(o) - e) / e;
    const unsigned df = static_cast<unsigned>(cells.size() - 1);
    const double c = chi_square_critical(df, alpha);
    std::string counts, probs;
    for (size_t j = 0; j < row.keys.size(); ++j) {
      counts += (j ? "/" : "") + std::to_string(row.counts[j]);
      probs += (j ? "/" : "") + number(row.p[j]);
    }
    const std::string what = sa + ": step gave " + counts + " of " + std::to_string(row.n) +
                             " where the model says " + probs + ": chi-square " + number(x2) +
                             (x2 > c ? " > " : " <= ") + number(c) + " (df " + std::to_string(df) +
                             ", alpha " + number(alpha) + ")";
    if (x2 > c) {
      result.ok = false;
      result.detail = what;
      return result;
    }
    if (x2 / c >= worst_margin) worst_margin = x2 / c, worst = what;
  }
  const uint64_t total = states * actions;
  result.detail =
      std::to_string(reached) + " of " + std::to_string(total) + " (s, a) reached from reset in " +
      std::to_string(steps) + " steps; " + std::to_string(tested) + " tested by chi-square with " +
      std::to_string(kModelSamples) + " samples each (false alarm <= " + number(kModelFalseAlarm) +
      " for the check), " + std::to_string(exact) + " deterministic rows matched exactly, " +
      std::to_string(partial) +
      " reached too rarely to test (their transitions were all possible), " +
      std::to_string(total - reached) + " not reached (not covered)" +
      (worst.empty() ? "" : "; closest: " + worst);
  return result;
}

}  // namespace rl::host::check
