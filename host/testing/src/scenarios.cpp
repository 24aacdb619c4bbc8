#include <algorithm>
#include <catch2/catch.hpp>
#include <deque>
#include <filesystem>
#include <rl/host/registry.hpp>
#include <rl/testing/scenarios.hpp>
#include <stdexcept>

namespace fs = std::filesystem;

namespace rl::testing {

namespace {

std::string bounds(const rl::host::Expectation& e) {
  std::string s;
  if (e.min) s += " min " + std::to_string(*e.min);
  if (e.max) s += " max " + std::to_string(*e.max);
  return s;
}

ScenarioResult run_loaded(std::shared_ptr<const rl::host::Scenario> scenario,
                          const std::vector<std::string>& plugin_path) {
  ScenarioResult out;
  out.scenario = std::move(scenario);
  const rl::host::Scenario& s = *out.scenario;
  rl::host::Registry registry(plugin_path);
  if (!s.seeds.empty()) {
    // train.seeds: one run per seed, expectations per seed or on the mean, as `rlhost run`.
    out.runs = rl::host::run_each_seed(s, registry, {});
    out.across_seeds = rl::host::check_across_seeds(s, out.runs);
    out.passed = std::all_of(out.across_seeds.begin(), out.across_seeds.end(),
                             [](const rl::host::AcrossSeeds& c) { return c.passed; });
    return out;
  }
  rl::host::SeedRun run{s.seed, rl::host::run_scenario(s, registry, {}), {}, true};
  run.expectations = rl::host::check_expectations(s, run.result);
  for (const auto& e : run.expectations) run.passed = run.passed && e.passed;
  out.passed = run.passed;
  out.runs.push_back(std::move(run));
  return out;
}

std::shared_ptr<const rl::host::Scenario> load(const std::string& file,
                                               const std::vector<rl::host::Override>& overrides) {
  return std::make_shared<const rl::host::Scenario>(rl::host::load_scenario(file, overrides));
}

class ScenarioTest : public Catch::ITestInvoker {
 public:
  ScenarioTest(std::string file, const RegisterOptions& options)
      : file_(std::move(file)), options_(options) {}
  void invoke() const override {
    auto scenario = load(file_, options_.overrides);
    {
      INFO(file_ << " has no [expect] table: a scenario test must expect something");
      REQUIRE_FALSE(scenario->expect.empty());
    }
    check_expectations(run_loaded(std::move(scenario), options_.plugin_path));
  }

 private:
  std::string file_;
  RegisterOptions options_;
};

std::vector<std::string> scenario_files(const fs::path& root, const RegisterOptions& options) {
  std::vector<std::string> files;
  std::error_code ec;
  auto it = fs::recursive_directory_iterator(root, ec);
  if (ec)
    throw std::runtime_error("rl::testing::register_scenarios: cannot read folder '" +
                             root.string() + "': " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec)
      throw std::runtime_error("rl::testing::register_scenarios: cannot read '" + root.string() +
                               "': " + ec.message());
    const auto& skip = options.skip_folders;
    if (it->is_directory() &&
        std::find(skip.begin(), skip.end(), it->path().filename().string()) != skip.end()) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->path().extension() == ".toml" && it->is_regular_file())
      files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

const rl::host::RunResult& ScenarioResult::result(size_t run) const {
  if (run >= runs.size())
    throw std::out_of_range("rl::testing::ScenarioResult: run " + std::to_string(run) +
                            " of a scenario run " + std::to_string(runs.size()) + " time(s)");
  return runs[run].result;
}

double ScenarioResult::figure(const std::string& name, size_t run) const {
  std::string known;
  for (const auto& [figure, value] : rl::host::figures(result(run))) {
    if (figure == name) return value;
    known += (known.empty() ? "" : ", ") + figure;
  }
  throw std::out_of_range("rl::testing::ScenarioResult: no figure '" + name +
                          "' (there are: " + known + ")");
}

ScenarioResult run_scenario(const std::string& file,
                            const std::vector<rl::host::Override>& overrides,
                            const std::vector<std::string>& plugin_path) {
  return run_loaded(load(file, overrides), plugin_path);
}

void check_expectations(const ScenarioResult& result) {
  const std::string& file = result.scenario->file;
  if (!result.scenario->seeds.empty()) {
    for (const auto& c : result.across_seeds) {
      std::string values;
      for (double v : c.values) values += " " + std::to_string(v);
      INFO(file << ": " << c.expectation.figure << bounds(c.expectation) << " per seed:" << values
                << "; mean " << c.mean
                << (c.expectation.per_seed ? "; seeds passed " + std::to_string(c.seeds_passed) +
                                                 " of " + std::to_string(c.seeds_needed) + " needed"
                                           : std::string()));
      CHECK(c.passed);
    }
    return;
  }
  for (const auto& run : result.runs)
    for (const auto& e : run.expectations) {
      INFO(file << ": " << e.expectation.figure << " = " << e.value << bounds(e.expectation));
      CHECK(e.passed);
    }
}

size_t register_scenarios(const std::string& folder, const RegisterOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error("rl::testing::register_scenarios: '" + folder + "' is not a folder");
  // Catch2 keeps pointers to the names and tags: they live as long as the program.
  static std::deque<std::string> strings;
  const auto files = scenario_files(folder, options);
  for (const auto& file : files) {
    strings.push_back(options.name_prefix + fs::relative(file, folder).generic_string());
    const std::string& name = strings.back();
    strings.push_back(options.tags);
    const std::string& tags = strings.back();
    Catch::AutoReg(new ScenarioTest(file, options), Catch::SourceLineInfo(__FILE__, __LINE__), "",
                   Catch::NameAndTags{name.c_str(), tags.c_str()});
  }
  return files.size();
}

}  // namespace rl::testing
