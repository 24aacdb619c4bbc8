// rl/host/results.hpp — writing a run's results folder.
#pragma once

#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <rl/sdk/format.hpp>
#include <string>
#include <vector>

namespace rl::host {

// Writes summary.json (with the result's status and reason), episodes.csv
// (unless the run streamed it there), and for tabular agents values.csv,
// policy.csv and values.txt (rl/host/value_grid.hpp), plus any rendered
// PNGs, into `dir`, creating it. Each file is written to a temporary name
// and renamed into place, so a reader never sees a half-written file.
void write_results(const std::string& dir, const Scenario& scenario, const RunResult& result,
                   const std::vector<ExpectationResult>& expectations, bool passed);

// Shortest text that reads back as the same double ("0.1", "1e-05", "3").
using rl::sdk::format_number;

// `x` to `digits` significant digits for people to read ("-132.4",
// "0.7412", "20000"; "nan", "inf"): terminal output and summary texts.
std::string significant(double x, int digits = 5);

// The bytes of a file; throws UsageError("cannot read '<path>'").
std::string read_file(const std::string& path);

// Writes `content` to `path` atomically (temporary file, then rename).
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace rl::host
