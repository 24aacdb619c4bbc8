#include <cmath>
#include <cstdio>
#include <filesystem>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>
#include <rl/host/sweep.hpp>

namespace fs = std::filesystem;

namespace rl::host {

namespace {

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string g4(double x) {
  if (std::isnan(x)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// A Markdown table cell: '|' escaped.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

bool figure_known(const std::string& f) {
  if (f.rfind("eval.metrics.", 0) == 0 || f.rfind("train.metrics.", 0) == 0) return true;
  for (const auto& k : known_figures())
    if (k == f) return true;
  return false;
}

// Every figure name of the cells, in the order they first appear.
std::vector<std::string> figure_names(const std::vector<CellSummary>& cells) {
  std::vector<std::string> names;
  for (const auto& c : cells)
    for (const auto& f : c.summary.figures) {
      bool seen = false;
      for (const auto& n : names) seen = seen || n == f.name;
      if (!seen) names.push_back(f.name);
    }
  return names;
}

std::string axis_value(const CellSummary& c, const std::string& key) {
  for (const auto& o : c.cell.overrides)
    if (o.key == key) return o.value;
  return "";
}

std::string seeds_text(const std::vector<uint64_t>& seeds) {
  std::string s;
  for (size_t i = 0; i < seeds.size(); ++i) s += (i ? " " : "") + std::to_string(seeds[i]);
  return s;
}

}  // namespace

GridAxis parse_grid(const std::string& argument) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size())
    throw UsageError(
        "--grid needs KEY=V1,V2,... (e.g. --grid agent.params.alpha=0.05,0.1,0.2), got '" +
        argument + "'");
  GridAxis axis{argument.substr(0, eq), {}};
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : argument.substr(eq + 1)) {
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      axis.values.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  axis.values.push_back(cur);
  for (const auto& v : axis.values)
    if (v.empty())
      throw UsageError("--grid " + argument + ": an empty value (two commas, or one at an end)");
  return axis;
}

std::vector<SweepCell> grid_cells(const std::vector<GridAxis>& axes) {
  for (size_t i = 0; i < axes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (axes[i].key == axes[j].key)
        throw UsageError("the sweep's grid gives '" + axes[i].key + "' twice");
  size_t count = 1;
  for (const auto& a : axes) count *= a.values.size();
  const size_t width = std::to_string(count).size();
  std::vector<SweepCell> cells;
  for (size_t n = 0; n < count; ++n) {
    SweepCell c;
    std::string index = std::to_string(n + 1);
    c.name = "cell-" + std::string(width - index.size(), '0') + index;
    size_t rest = n;
    std::vector<Override> reversed;
    for (size_t i = axes.size(); i-- > 0;) {
      reversed.push_back({axes[i].key, axes[i].values[rest % axes[i].values.size()]});
      rest /= axes[i].values.size();
    }
    c.overrides.assign(reversed.rbegin(), reversed.rend());
    cells.push_back(std::move(c));
  }
  return cells;
}

BestBy best_by(const Scenario& s, const std::string& metric_option, bool minimize_option) {
  BestBy by;
  if (!metric_option.empty()) {
    by = {metric_option, minimize_option, "--metric"};
  } else if (!s.sweep.metric.empty()) {
    by = {s.sweep.metric, s.sweep.minimize || minimize_option, "[sweep] metric"};
  } else if (!s.expect.empty()) {
    const Expectation& e = s.expect.front();
    by = {e.figure, (e.max && !e.min) || minimize_option, "the first [expect] figure"};
  } else {
    by = {"eval.mean_return", minimize_option, "the default"};
  }
  if (!figure_known(by.figure))
    throw UsageError("the sweep's metric '" + by.figure + "' (" + by.why +
                     ") is not a figure; use one of " +
                     [] {
                       std::string k;
                       for (const auto& f : known_figures()) k += f + ", ";
                       return k;
                     }() +
                     "eval.metrics.<name>, train.metrics.<name>");
  return by;
}

int best_cell(const std::vector<CellSummary>& cells, const BestBy& by) {
  int best = -1;
  double best_value = 0.0;
  for (size_t i = 0; i < cells.size(); ++i) {
    const FigureAcrossSeeds* f = cells[i].summary.figure(by.figure);
    if (f == nullptr || !std::isfinite(f->stats.mean)) continue;
    const double v = f->stats.mean;
    if (best < 0 || (by.minimize ? v < best_value : v > best_value)) {
      best = static_cast<int>(i);
      best_value = v;
    }
  }
  return best;
}

void write_sweep_tables(const std::string& dir, const std::string& title,
                        const std::vector<GridAxis>& axes, const std::vector<CellSummary>& cells,
                        const BestBy& by) {
  const auto names = figure_names(cells);
  const int best = best_cell(cells, by);

  std::string csv = "cell,folder";
  for (const auto& a : axes) csv += "," + csv_field(a.key);
  csv += ",seeds,passed,best";
  for (const auto& n : names)
    for (const char* s : {".mean", ".std", ".ci95_low", ".ci95_high", ".iqm"})
      csv += "," + csv_field(n + s);
  csv += "\n";
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    csv += csv_field(c.cell.name) + "," + csv_field(c.dir);
    for (const auto& a : axes) csv += "," + csv_field(axis_value(c, a.key));
    csv += "," + seeds_text(c.summary.seeds) + "," + (c.summary.passed ? "true" : "false") + "," +
           (static_cast<int>(i) == best ? "true" : "false");
    for (const auto& n : names) {
      const FigureAcrossSeeds* f = c.summary.figure(n);
      if (f == nullptr) {
        csv += ",,,,,";
        continue;
      }
      for (double x :
           {f->stats.mean, f->stats.std, f->stats.ci95.low, f->stats.ci95.high, f->stats.iqm})
        csv += "," + format_number(x);
    }
    csv += "\n";
  }

  const size_t seeds = cells.empty() ? 0 : cells.front().summary.seeds.size();
  std::string md = "# " + title + "\n\n";
  md += std::to_string(cells.size()) + (cells.size() == 1 ? " cell" : " cells") + ", " +
        std::to_string(seeds) + (seeds == 1 ? " seed" : " seeds") + " each (" +
        (cells.empty() ? std::string() : seeds_text(cells.front().summary.seeds)) +
        "). Each figure is the mean across seeds and its 95% bootstrap confidence interval "
        "(percentile, " +
        std::to_string(kBootstrapResamples) +
        " resamples, fixed seed); sweep.csv adds the standard deviation and the interquartile "
        "mean. ";
  md += "Best cell: the " + std::string(by.minimize ? "lowest" : "highest") + " mean of " +
        by.figure + " (" + by.why + ")" + (best < 0 ? "; no cell has that figure" : "") + ".\n\n";
  md += "| cell |";
  std::string rule = "|---|";
  for (const auto& a : axes) {
    md += " " + md_cell(a.key) + " |";
    rule += "---|";
  }
  md += " best | passed |";
  rule += "---|---|";
  for (const auto& n : names) {
    md += " " + md_cell(n) + " |";
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    md += "| " + md_cell(c.dir) + " |";
    for (const auto& a : axes) md += " " + md_cell(axis_value(c, a.key)) + " |";
    md += std::string(static_cast<int>(i) == best ? " **best** |" : "  |") +
          (c.summary.passed ? " yes |" : " no |");
    for (const auto& n : names) {
      const FigureAcrossSeeds* f = c.summary.figure(n);
      md += f == nullptr ? std::string("  |")
                         : " " + g4(f->stats.mean) + " [" + g4(f->stats.ci95.low) + ", " +
                               g4(f->stats.ci95.high) + "] |";
    }
    md += "\n";
  }

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  write_file_atomic((fs::path(dir) / "sweep.csv").string(), csv);
  write_file_atomic((fs::path(dir) / "sweep.md").string(), md);
}

}  // namespace rl::host
