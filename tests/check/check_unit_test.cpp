// The checker's pieces used directly: the ELF symbol reader and the
// descriptor checks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <rl/host/check.hpp>

using namespace rl::host::check;

namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

const Line* find(const Report& r, const std::string& check) {
  for (const auto& l : r.lines())
    if (l.check == check) return &l;
  return nullptr;
}

}  // namespace

TEST_CASE("exported_symbols reads .dynsym", "[check]") {
  CHECK(exported_symbols(std::string(RL_PLUGIN_DIR) + "/librl_gridworld.so") ==
        std::vector<std::string>{"rl_plugin_entry"});
  const auto extra =
      exported_symbols(std::string(RL_TEST_PLUGIN_DIR) + "/librl_check_extra_symbol.so");
  CHECK(has(extra, "rl_plugin_entry"));
  CHECK(has(extra, "rl_debug_calls"));
  CHECK_FALSE(has(extra, "printf"));  // imported, not exported
  const auto dir = std::filesystem::path(RL_BUILD_DIR) / "test_tmp" / "check_unit";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "text.so") << "hello";
  CHECK_THROWS(exported_symbols((dir / "text.so").string()));
  CHECK_THROWS(exported_symbols((dir / "missing.so").string()));
}

TEST_CASE("check_descriptor: a sound descriptor passes every line", "[check]") {
  static const char* const kChoices[] = {"a", "b", nullptr};
  const rl_param_spec_t params[] = {
      {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.5", nullptr,
       "Step size."},
      {"mode", RL_PARAM_STRING, 0, 0, 0, "\"b\"", kChoices, "Mode."},
      {"hidden", RL_PARAM_INT_LIST, 0, 0, 0, "[64, 64]", nullptr, "Layers."},
      {"policy", RL_PARAM_INT_LIST, RL_PARAM_REQUIRED, 0, 0, nullptr, nullptr,
       "One action per state."},
  };
  const rl_plugin_descriptor_t d{RL_ABI_VERSION_INIT, "my_agent", "Mine", "2.1.0-beta.1",
                                 RL_PLUGIN_AGENT,     "A test.",  params, 4};
  Report r;
  check_descriptor(d, r);
  INFO(r.lines().size());
  for (const auto& l : r.lines()) {
    INFO(Report::format(l));
    CHECK(l.verdict == Verdict::Pass);
  }
  CHECK(r.lines().size() == 5 + 4);
}

TEST_CASE("check_descriptor: each broken field fails its own line", "[check]") {
  const rl_param_spec_t params[] = {
      {"x", RL_PARAM_REAL, 0, 0, 0, "[1, 2]", nullptr, "A list where a real belongs."},
      {"y", 99, 0, 0, 0, nullptr, nullptr, "Unknown type."},
      {"z", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 2, 1, nullptr, nullptr,
       "min > max."},
      {"w", RL_PARAM_REAL, 0, 0, 0, "0.1", nullptr, nullptr},
      {"x", RL_PARAM_BOOL, 0, 0, 0, "true", nullptr, "Declared twice."},
  };
  const rl_plugin_descriptor_t d{{2, 0, 0}, "Not-Snake", "", "v1", 7, "A test.", params, 5};
  Report r;
  check_descriptor(d, r);
  for (const char* c : {"descriptor.id", "descriptor.text", "descriptor.version", "descriptor.kind",
                        "descriptor.abi"}) {
    INFO(c);
    REQUIRE(find(r, c) != nullptr);
    CHECK(find(r, c)->verdict == Verdict::Fail);
  }
  CHECK(find(r, "descriptor.text")->detail == "missing name");
  size_t failed_params = 0;
  for (const auto& l : r.lines())
    failed_params += l.check.rfind("param.", 0) == 0 && l.verdict == Verdict::Fail;
  CHECK(failed_params == 5);
  CHECK(find(r, "param.y")->detail.find("type 99") != std::string::npos);
  CHECK(find(r, "param.z")->detail.find("min > max") != std::string::npos);
  CHECK(find(r, "param.w")->detail.find("no doc") != std::string::npos);
  CHECK(r.lines().back().detail.find("declared twice") != std::string::npos);
}

TEST_CASE("Report: verdicts, counts and one line per check", "[check]") {
  Report r;
  std::vector<std::string> seen;
  r.on_line = [&](const Line& l) { seen.push_back(Report::format(l)); };
  r.pass("lib", "a", "fine");
  r.skip("lib", "b", "why");
  CHECK(r.passed());
  r.expect(false, "p", "c", "two\nlines");
  CHECK_FALSE(r.passed());
  CHECK(r.count(Verdict::Pass) == 1);
  CHECK(r.count(Verdict::Skip) == 1);
  CHECK(r.count(Verdict::Fail) == 1);
  CHECK(seen == std::vector<std::string>{"PASS [lib] a: fine", "SKIP [lib] b: why",
                                         "FAIL [p] c: two lines"});
}
