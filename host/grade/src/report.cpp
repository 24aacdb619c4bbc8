// The reports a person and a program read: per submission and for the class.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <rl/host/results.hpp>

#include "grade_internal.hpp"

namespace rl::host::grade_detail {

using json = nlohmann::ordered_json;

namespace {

json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string threshold_text(const GradeCheck& c) {
  std::string t;
  if (c.min) t += ">= " + format_number(*c.min);
  if (c.min && c.max) t += " and ";
  if (c.max) t += "<= " + format_number(*c.max);
  return t;
}

// A table cell: no pipes or line breaks.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string seeds_text(const std::vector<uint64_t>& seeds) {
  std::string t;
  for (size_t i = 0; i < seeds.size(); ++i) t += (i ? ", " : "") + std::to_string(seeds[i]);
  return t;
}

struct Row {
  std::string metric, threshold, value;
  std::optional<double> min, max, mean;
  bool passed = false;
};

// A submission's runs of one scenario, and what they say together.
struct ScenarioRuns {
  std::vector<const GradeRun*> runs;
  std::string verdict = "ok";  // the worst
  bool nondeterministic = false;
  double wall = 0;
  bool all_ok() const { return !runs.empty() && verdict == "ok" && !nondeterministic; }
};

// Collects the runs of `sc`, adding a note for each that went wrong.
ScenarioRuns collect(const ScenarioInfo& sc, const std::vector<GradeRun>& runs,
                     std::string& notes) {
  ScenarioRuns m;
  for (const auto& r : runs)
    if (r.scenario == sc.name) m.runs.push_back(&r);
  for (const auto* r : m.runs) {
    if (verdict_rank(r->verdict) < verdict_rank(m.verdict)) m.verdict = r->verdict;
    m.nondeterministic = m.nondeterministic || r->nondeterministic;
    m.wall += r->wall_seconds;
    if (r->verdict != "ok")
      notes += "- " + sc.name + ", seed " + std::to_string(r->seed) + ": **" + r->verdict +
               "**: " + cell(r->message) + "\n";
    else if (r->nondeterministic)
      notes += "- " + sc.name + ", seed " + std::to_string(r->seed) +
               ": **nondeterministic**: two runs with the same seed gave different results\n";
  }
  return m;
}

// Expectation `i` across the seeds: per seed (enough seeds pass) or on the
// mean (every seed has the figure).
Row check_row(const ScenarioRuns& m, size_t i) {
  const GradeCheck& c0 = m.runs.front()->checks[i];
  Row row;
  row.metric = c0.figure;
  row.threshold = threshold_text(c0);
  row.min = c0.min;
  row.max = c0.max;
  if (c0.per_seed) {
    int64_t ok = 0;
    for (const auto* r : m.runs) ok += i < r->checks.size() && r->checks[i].passed;
    const int64_t need = c0.min_seeds.value_or(static_cast<int64_t>(m.runs.size()));
    row.value = std::to_string(ok) + " of " + std::to_string(m.runs.size()) + " seeds";
    row.threshold += " (" + std::to_string(need) + " seeds)";
    row.passed = ok >= need;
  } else {
    double total = 0;
    bool complete = true;
    for (const auto* r : m.runs) {
      if (i < r->checks.size() && r->checks[i].value)
        total += *r->checks[i].value;
      else
        complete = false;
    }
    if (complete) {
      row.mean = total / static_cast<double>(m.runs.size());
      row.value = format_number(*row.mean);
      row.passed = (!c0.min || *row.mean >= *c0.min) && (!c0.max || *row.mean <= *c0.max);
    } else {
      row.value = "-";
    }
  }
  row.passed = row.passed && m.all_ok();
  return row;
}

std::vector<Row> rows_of(const ScenarioRuns& m) {
  std::vector<Row> rows;
  const size_t n_checks = m.runs.empty() ? 0 : m.runs.front()->checks.size();
  for (size_t i = 0; i < n_checks; ++i) rows.push_back(check_row(m, i));
  if (rows.empty()) rows.push_back({"(no expectations)", "-", "-", {}, {}, {}, m.all_ok()});
  return rows;
}

json row_json(const Row& row) {
  json x;
  x["metric"] = row.metric;
  x["min"] = row.min ? json(*row.min) : json(nullptr);
  x["max"] = row.max ? json(*row.max) : json(nullptr);
  x["threshold"] = row.threshold;
  x["value"] = row.value;
  x["passed"] = row.passed;
  return x;
}

std::string row_md(const ScenarioInfo& sc, const ScenarioRuns& m, const Row& row) {
  return "| " + cell(sc.name) + " | " + seeds_text(sc.seeds) + " | " + cell(row.metric) + " | " +
         row.threshold + " | " + row.value + " | " + (row.passed ? "pass" : "**FAIL**") + " | " +
         m.verdict + (m.nondeterministic ? ", nondeterministic" : "") + " | " +
         seconds_text(m.wall) + " |\n";
}

// The report's scenario entry (and its table rows in `md`), counted in `sum`.
json scenario_json(const ScenarioInfo& sc, const ScenarioRuns& m, std::string& md,
                   SubmissionSummary& sum) {
  json js;
  js["scenario"] = sc.name;
  js["seeds"] = sc.seeds;
  js["verdict"] = m.verdict;
  js["nondeterministic"] = m.nondeterministic;
  js["wall_seconds"] = number(m.wall);
  json jrows = json::array();
  bool scenario_passed = true;
  for (const auto& row : rows_of(m)) {
    jrows.push_back(row_json(row));
    md += row_md(sc, m, row);
    ++sum.rows;
    sum.rows_passed += row.passed;
    scenario_passed = scenario_passed && row.passed;
  }
  js["rows"] = jrows;
  js["passed"] = scenario_passed;
  if (verdict_rank(m.verdict) < verdict_rank(sum.worst_verdict)) sum.worst_verdict = m.verdict;
  sum.nondeterministic = sum.nondeterministic || m.nondeterministic;
  sum.wall_seconds += m.wall;
  return js;
}

}  // namespace

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

SubmissionSummary write_submission_report(const std::string& dir, const std::string& name,
                                          const std::string& file,
                                          const std::vector<ScenarioInfo>& scenarios,
                                          const std::vector<GradeRun>& runs) {
  SubmissionSummary sum;
  sum.name = name;
  sum.file = file;
  std::vector<std::string> protections;
  for (const auto& r : runs)
    if (protections.empty() && !r.protections.empty()) protections = r.protections;

  json j;
  j["submission"] = name;
  j["file"] = file;
  j["host_version"] = host_version();
  j["protections"] = protections;
  json scenario_list = json::array();
  std::string md =
      "# Grade report: " + name + "\n\nFile: `" + file + "`  \nHost: " + host_version() +
      "\n\n| scenario | seeds | metric | threshold | value | result | verdict | time |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::string notes;
  for (const auto& sc : scenarios)
    scenario_list.push_back(scenario_json(sc, collect(sc, runs, notes), md, sum));
  sum.passed = sum.rows > 0 && sum.rows == sum.rows_passed;
  j["passed"] = sum.passed;
  j["scenarios"] = scenario_list;
  json jruns = json::array();
  for (const auto& r : runs) jruns.push_back(json::parse(encode_run(r)));
  j["runs"] = jruns;
  md += "\n" + std::string(sum.passed ? "**Passed**" : "**Not passed**") + ": " +
        std::to_string(sum.rows_passed) + " of " + std::to_string(sum.rows) + " checks.\n";
  if (!notes.empty()) md += "\n## What went wrong\n\n" + notes;
  if (!protections.empty()) {
    md += "\n## Sandbox\n\nThe agent ran in a sandboxed worker with:\n\n";
    for (const auto& p : protections) md += "- " + cell(p) + "\n";
  }
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/report.json", j.dump(2) + "\n");
  write_file_atomic(dir + "/report.md", md);
  return sum;
}

void write_class_summary(const std::string& out_dir, const std::vector<SubmissionSummary>& all) {
  json j;
  j["host_version"] = host_version();
  json subs = json::array();
  std::string md =
      "# Grades\n\nHost: " + host_version() +
      "\n\n| submission | passed | checks | verdict | time |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& s : all) {
    json x;
    x["submission"] = s.name;
    x["file"] = s.file;
    x["passed"] = s.passed;
    x["checks"] = s.rows;
    x["checks_passed"] = s.rows_passed;
    x["verdict"] = s.worst_verdict;
    x["nondeterministic"] = s.nondeterministic;
    x["wall_seconds"] = number(s.wall_seconds);
    x["report"] = s.name + "/report.md";
    subs.push_back(x);
    md += "| [" + cell(s.name) + "](" + s.name + "/report.md) | " + (s.passed ? "yes" : "**no**") +
          " | " + std::to_string(s.rows_passed) + "/" + std::to_string(s.rows) + " | " +
          s.worst_verdict + (s.nondeterministic ? ", nondeterministic" : "") + " | " +
          seconds_text(s.wall_seconds) + " |\n";
  }
  j["submissions"] = subs;
  std::filesystem::create_directories(out_dir);
  write_file_atomic(out_dir + "/summary.json", j.dump(2) + "\n");
  write_file_atomic(out_dir + "/summary.md", md);
}

}  // namespace rl::host::grade_detail
