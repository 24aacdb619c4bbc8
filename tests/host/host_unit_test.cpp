// The host's building blocks: suggestions, overrides, parameter checking.
#include <catch2/catch.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/params.hpp>
#include <rl/host/scenario.hpp>
#include <rl/host/seeds.hpp>
#include <rl/host/spaces.hpp>

#include "suggest.hpp"  // private to the host (rl::host_internal)

using namespace rl::host;

namespace {

const char* const kChoices[] = {"constant", "linear", nullptr};
const rl_param_spec_t kSpecs[] = {
    {"alpha", RL_PARAM_REAL, RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX, 0, 1, "0.1", nullptr,
     "step size"},
    {"episodes", RL_PARAM_INT, RL_PARAM_HAS_MIN, 1, 0, "10", nullptr, "count"},
    {"schedule", RL_PARAM_STRING, 0, 0, 0, "\"constant\"", kChoices, "schedule"},
    {"hidden", RL_PARAM_INT_LIST, RL_PARAM_HAS_MIN, 1, 0, "[64, 64]", nullptr, "sizes"},
    {"layout", RL_PARAM_REAL_LIST, 0, 0, 0, nullptr, nullptr, "rows"},
    {"policy", RL_PARAM_INT_LIST, RL_PARAM_REQUIRED, 0, 0, nullptr, nullptr,
     "one action per state"},
};
const rl_plugin_descriptor_t kDesc = {RL_ABI_VERSION_INIT, "test", "Test", "1.0.0",
                                      RL_PLUGIN_AGENT,     "test", kSpecs, 6};

ParamSet build(const std::string& text) {
  toml::table t = toml::parse(text);
  return build_params(kDesc, &t, "agent.params", "f.toml");
}

const rl_param_value_t& get(const ParamSet& p, const std::string& name) {
  for (size_t i = 0; i < p.c()->count; ++i)
    if (name == p.c()->items[i].name) return p.c()->items[i];
  FAIL("no parameter " << name);
  throw 0;
}

}  // namespace

TEST_CASE("edit distance and suggestions") {
  REQUIRE(edit_distance("alpha", "alpah") == 2);
  REQUIRE(edit_distance("", "abc") == 3);
  REQUIRE(did_you_mean("aplha", {"alpha", "gamma"}) == " (did you mean 'alpha'?)");
  REQUIRE(did_you_mean("zzzzzz", {"alpha", "gamma"}).empty());
}

TEST_CASE("parameters: defaults filled, values converted, integers accepted as reals") {
  const ParamSet p = build("alpha = 1\nlayout = [[1, 2], [3, 4.5]]\npolicy = [0, 1]");
  REQUIRE(get(p, "alpha").real == 1.0);
  REQUIRE(get(p, "episodes").integer == 10);
  REQUIRE(std::string(get(p, "schedule").string.ptr, get(p, "schedule").string.len) == "constant");
  REQUIRE(get(p, "hidden").count == 2);
  REQUIRE(get(p, "layout").count == 4);
  REQUIRE(get(p, "layout").columns == 2);
  REQUIRE(get(p, "layout").reals[3] == 4.5);
}

TEST_CASE("parameters: errors name location, key, value and what is allowed") {
  auto message = [](const std::string& text) {
    try {
      build(text);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  REQUIRE_THAT(message("policy = [0]\nalpha = 2"), Catch::Contains("f.toml:2:9") &&
                                                       Catch::Contains("agent.params.alpha = 2") &&
                                                       Catch::Contains("[0, 1]"));
  REQUIRE_THAT(message("policy = [0]\nalpah = 0.2"), Catch::Contains("did you mean 'alpha'?"));
  REQUIRE_THAT(message("policy = [0]\nepisodes = 2.5"), Catch::Contains("must be an integer"));
  REQUIRE_THAT(message("policy = [0]\nschedule = \"cubic\""),
               Catch::Contains("one of \"constant\", \"linear\""));
  REQUIRE_THAT(message("policy = [0]\nhidden = [64, 0]"), Catch::Contains("element 0"));
  REQUIRE_THAT(message("policy = [0]\nlayout = [[1, 2], [3]]"),
               Catch::Contains("rows of different lengths"));
  REQUIRE_THAT(message("alpha = 0.5"), Catch::Contains("needs parameter 'agent.params.policy'"));
}

TEST_CASE("overrides: dotted keys, quoted segments, TOML values, bare words as strings") {
  REQUIRE(parse_override("agent.params.alpha=0.5").key == "agent.params.alpha");
  REQUIRE(parse_override("a=b=c").value == "b=c");
  REQUIRE_THROWS_AS(parse_override("novalue"), UsageError);
}

TEST_CASE("spaces: membership") {
  rl_space_t d{};
  d.kind = RL_SPACE_DISCRETE;
  d.n = 3;
  d.size = 1;
  const double ok = 2, frac = 1.5, out = 3;
  REQUIRE(rl_space_contains(&d, &ok));
  REQUIRE_FALSE(rl_space_contains(&d, &frac));
  REQUIRE_FALSE(rl_space_contains(&d, &out));
  const double low[] = {-1, -1}, high[] = {1, 1};
  rl_space_t b{};
  b.kind = RL_SPACE_BOX;
  b.rank = 1;
  b.shape[0] = 2;
  b.size = 2;
  b.low = low;
  b.high = high;
  const double in[] = {0.5, -1}, nan[] = {0, std::nan("")}, over[] = {0, 1.01};
  REQUIRE(rl_space_contains(&b, in));
  REQUIRE_FALSE(rl_space_contains(&b, nan));
  REQUIRE_FALSE(rl_space_contains(&b, over));
  REQUIRE(describe_space(b) == "box[2] in [-1, 1]");
}

TEST_CASE("seeds: derived seeds differ by label, phase and episode") {
  REQUIRE(derive(1, "agent") != derive(2, "agent"));
  REQUIRE(derive(1, "train", 0) != derive(1, "eval", 0));
  REQUIRE(derive(1, "train", 0) != derive(1, "train", 1));
  REQUIRE(derive(1, "train", 5) == derive(1, "train", 5));
}
