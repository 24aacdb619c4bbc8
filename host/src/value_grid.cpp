#include <algorithm>
#include <cmath>
#include <cstdio>
#include <rl/host/calls.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/status.hpp>
#include <rl/host/value_grid.hpp>
#include <rl/sdk/streams.hpp>
#include <sstream>

namespace rl::host {

namespace {

// The visible characters of one line: escape sequences (ESC [ ... final
// byte) removed, one string per UTF-8 character.
std::vector<std::string> visible(const std::string& line) {
  std::vector<std::string> out;
  for (size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c == 0x1b) {
      if (i + 1 < line.size() && line[i + 1] == '[') {
        i += 2;
        while (i < line.size() && !(line[i] >= 0x40 && line[i] <= 0x7e)) ++i;
      }
      continue;
    }
    if (c == '\r') continue;
    if ((c & 0xc0) == 0x80 && !out.empty())
      out.back() += line[i];  // a continuation byte
    else
      out.emplace_back(1, line[i]);
  }
  return out;
}

std::string render_ansi(const rl_env_t* env, const rl_env_render_ansi_t& ext,
                        const std::string& name) {
  std::string text;
  rl::sdk::StringSink out(text);
  rl_error_t err{};
  require_ok(ext.render(env, out.stream(), &err), err, name, "render_ansi");
  return text;
}

std::vector<rl_model_outcome_t> outcomes(const rl_env_t* env, const rl_env_tabular_model_t& model,
                                         const std::string& name, uint64_t s, uint64_t a) {
  std::vector<rl_model_outcome_t> out(8);
  size_t count = 0;
  rl_error_t err{};
  require_ok(read_counted(out, count, err,
                          [&](rl_model_outcome_t* o, size_t capacity, size_t* n, rl_error_t* e) {
                            return model.outcomes(env, s, a, o, capacity, n, e);
                          }),
             err, name, "tabular model: outcomes");
  out.resize(std::min(count, out.size()));
  return out;
}

// Each action's direction from the model (see value_grid), and which states
// end the episode whatever the action.
void arrows_from_model(const rl_env_t* env, const rl_env_tabular_model_t& model,
                       const std::string& name, ValueGrid& g, uint64_t actions) {
  const auto states = static_cast<uint64_t>(g.rows * g.cols);
  std::vector<double> dr(actions, 0.0), dc(actions, 0.0);
  g.ended.assign(states, true);
  for (uint64_t s = 0; s < states; ++s) {
    const int64_t r = static_cast<int64_t>(s) / g.cols, c = static_cast<int64_t>(s) % g.cols;
    for (uint64_t a = 0; a < actions; ++a) {
      for (const auto& o : outcomes(env, model, name, s, a)) {
        if (!(o.next_state == s && o.terminal != 0)) g.ended[s] = false;
        if (o.next_state >= states) continue;
        const int64_t nr = static_cast<int64_t>(o.next_state) / g.cols;
        const int64_t nc = static_cast<int64_t>(o.next_state) % g.cols;
        if (std::abs(nr - r) + std::abs(nc - c) != 1) continue;  // not a neighbour
        dr[a] += o.probability * static_cast<double>(nr - r);
        dc[a] += o.probability * static_cast<double>(nc - c);
      }
    }
  }
  for (uint64_t a = 0; a < actions; ++a) {
    const double x = std::abs(dc[a]), y = std::abs(dr[a]);
    if (x < 1e-9 && y < 1e-9)
      g.arrows[a] = "·";
    else if (y > 2 * x)
      g.arrows[a] = dr[a] < 0 ? "↑" : "↓";
    else if (x > 2 * y)
      g.arrows[a] = dc[a] < 0 ? "←" : "→";
  }
  g.arrows_from = "each action's mean move in the environment's tabular model";
}

// The columns a UTF-8 text takes (one per character).
size_t width(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
  return n;
}

// v(s) to 4 significant digits of the largest |v|, in columns of one width.
std::vector<std::string> value_texts(const std::vector<double>& v) {
  double largest = 0;
  for (double x : v)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  const int magnitude = largest > 0 ? static_cast<int>(std::floor(std::log10(largest))) : 0;
  const int decimals = std::clamp(3 - magnitude, 0, 6);
  std::vector<std::string> out;
  size_t width = 0;
  for (double x : v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    out.emplace_back(buf);
    width = std::max(width, out.back().size());
  }
  for (auto& t : out) t.insert(0, width - t.size(), ' ');
  return out;
}

}  // namespace

std::optional<ValueGrid> value_grid(const rl_env_t* env, const std::string& env_name,
                                    uint64_t states, const rl_space_t& action_space) {
  const auto* ansi = find_extension<rl_env_render_ansi_t>(*env);
  if (ansi == nullptr || states == 0) return std::nullopt;
  std::istringstream lines(render_ansi(env, *ansi, env_name));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(lines, line);) {
    auto cells = visible(line);
    if (cells.empty() || (!rows.empty() && cells.size() != rows.front().size())) break;
    rows.push_back(std::move(cells));
    if (rows.size() * rows.front().size() >= states) break;
  }
  if (rows.empty() || rows.size() * rows.front().size() != states) return std::nullopt;
  ValueGrid g;
  g.rows = static_cast<int64_t>(rows.size());
  g.cols = static_cast<int64_t>(rows.front().size());
  for (auto& row : rows)
    for (auto& cell : row) g.cells.push_back(std::move(cell));
  g.ended.assign(states, false);
  const uint64_t actions = action_space.kind == RL_SPACE_DISCRETE ? action_space.n : 0;
  for (uint64_t a = 0; a < actions; ++a) g.arrows.push_back(std::to_string(a));
  g.arrows_from = "action numbers (the environment has no tabular model)";
  if (const auto* model = find_extension<rl_env_tabular_model_t>(*env); model && actions > 0) {
    uint64_t model_states = 0, model_actions = 0;
    rl_error_t err{};
    require_ok(model->size(env, &model_states, &model_actions, &err), err, env_name,
               "tabular model: size");
    if (model_states == states && model_actions == actions)
      arrows_from_model(env, *model, env_name, g, actions);
  }
  return g;
}

std::string draw_values(const RunResult& r) {
  if (!r.values || !r.policy) return "";
  const auto& v = *r.values;
  const auto& policy = *r.policy;
  const auto values = value_texts(v);
  auto action = [&](size_t s) -> std::string {
    const int64_t a = policy[s];
    if (r.grid && a >= 0 && static_cast<size_t>(a) < r.grid->arrows.size())
      return r.grid->arrows[static_cast<size_t>(a)];
    return std::to_string(a);
  };
  std::string out = "v(s) and greedy actions of agent '" + r.agent_id + "' on env '" + r.env_id +
                    "' (" + std::to_string(v.size()) + " states)\n";
  if (!r.grid) {
    out += "state  value  action\n";
    for (size_t s = 0; s < v.size(); ++s)
      out += std::to_string(s) + "  " + values[s] + "  " + action(s) + "\n";
    return out;
  }
  const ValueGrid& g = *r.grid;
  out += std::to_string(g.rows) + " x " + std::to_string(g.cols) +
         " grid as the environment draws it; arrows: ";
  for (size_t a = 0; a < g.arrows.size(); ++a)
    out += (a ? ", " : "") + std::to_string(a) + " " + g.arrows[a];
  out += " (from " + g.arrows_from + ")";
  if (std::find(g.ended.begin(), g.ended.end(), true) != g.ended.end())
    out += "; cells where every action ends the episode show only their character";
  out += "\n";
  size_t arrow_width = 1;
  for (size_t s = 0; s < v.size(); ++s) arrow_width = std::max(arrow_width, width(action(s)));
  for (int64_t row = 0; row < g.rows; ++row) {
    std::string line;
    for (int64_t col = 0; col < g.cols; ++col) {
      const auto s = static_cast<size_t>(row * g.cols + col);
      line += (col ? "  " : "") + g.cells[s] + " ";
      const std::string a = g.ended[s] ? std::string() : action(s);
      line += (g.ended[s] ? std::string(values[s].size(), ' ') : values[s]) + " " + a +
              std::string(arrow_width - width(a), ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace rl::host
