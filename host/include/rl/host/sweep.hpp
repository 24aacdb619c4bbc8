// rl/host/sweep.hpp — a grid of scenario overrides, one cell per
// combination, and the tables across cells (sweep.csv, sweep.md).
#pragma once

#include <rl/host/multi_seed.hpp>
#include <rl/host/scenario.hpp>
#include <string>
#include <vector>

namespace rl::host {

using GridAxis = SweepTable::Axis;

// --grid KEY=V1,V2,...: commas inside [], {} or quotes do not split, so
// --grid agent.params.hidden=[64,64],[256,256] has two values.
GridAxis parse_grid(const std::string& argument);

// One combination of the axes' values, as --set overrides.
struct SweepCell {
  std::string name;  // "cell-3"
  std::vector<Override> overrides;
};
// Every combination, the first axis varying slowest. Throws UsageError for a
// key given twice.
std::vector<SweepCell> grid_cells(const std::vector<GridAxis>& axes);

// The figure that picks the best cell: --metric, or [sweep] metric, or the
// first [expect] figure (lower is better when it has only a max), or else
// eval.mean_return; higher is better unless minimize.
struct BestBy {
  std::string figure;
  bool minimize = false;
  std::string why;  // "--metric", "[sweep] metric", "the first [expect] figure", "the default"
};
// Throws UsageError for a figure no run could have.
BestBy best_by(const Scenario& scenario, const std::string& metric_option, bool minimize_option);

struct CellSummary {
  SweepCell cell;
  std::string dir;  // relative to the sweep's folder
  SeedsSummary summary;
};
// The index of the best cell (by the mean of by.figure; the first of equals),
// or -1 when no cell has a finite mean of that figure.
int best_cell(const std::vector<CellSummary>& cells, const BestBy& by);

// Writes DIR/sweep.csv (every figure's mean, std, 95% interval and IQM) and
// DIR/sweep.md (mean and 95% interval), one row per cell, the best marked.
void write_sweep_tables(const std::string& dir, const std::string& title,
                        const std::vector<GridAxis>& axes, const std::vector<CellSummary>& cells,
                        const BestBy& by);

}  // namespace rl::host
