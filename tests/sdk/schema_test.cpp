// rl::sdk::schema: one row per parameter gives the descriptor's table, the
// typed defaults, the reading of rl_params_t and the checks of bounds and
// choices; Schema::problem() finds what the descriptor's static_asserts refuse.
#include <catch2/catch.hpp>
#include <cstring>
#include <optional>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

namespace {

using rl::sdk::param;
using rl::sdk::SchemaProblem;

enum class Rule { Constant, Linear };
constexpr const char* kRules[] = {"constant", "linear", nullptr};
constexpr const char* kColours[] = {"red", "green", nullptr};

struct Shared {
  double gamma;
};
constexpr auto kSharedRows =
    rl::sdk::rows(param("gamma", &Shared::gamma, 0.99).range(0, 1).doc("Discount."));

struct Config : Shared {
  std::vector<int> hidden;
  int64_t batch;
  std::optional<double> decay;
  Rule rule;
  std::string colour;
  bool flag;
  std::vector<std::string> rows;
  rl::sdk::RealMatrix layout;
  double tau;

  static constexpr auto schema = rl::sdk::schema<Config>(
      kSharedRows, param("hidden", &Config::hidden, {64, 64}).min(1).doc("Widths."),
      param("batch", &Config::batch, 100).min(1).doc("Batch."),
      param("decay", &Config::decay).range(0, 1).doc("Decay."),
      param("rule", &Config::rule, Rule::Linear).choices(kRules).doc("Rule."),
      param("colour", &Config::colour, "green").choices(kColours).doc("Colour."),
      param("flag", &Config::flag, true).doc("Flag."),
      param("rows", &Config::rows, {"S.", ".G"}).doc("Rows."),
      param("layout", &Config::layout, {}).doc("Layout."),
      param("tau", &Config::tau).min(0).doc("Required."));
};
static_assert(Config::schema.problem() == SchemaProblem::None);
const auto kDescriptor =
    rl::sdk::agent_descriptor<Config::schema>("schema_test", "Schema test", "1.0.0", "Test.");

struct Literals {
  double hundred;
  std::string quoted;
  static constexpr auto schema =
      rl::sdk::schema<Literals>(param("hundred", &Literals::hundred, 100.0).doc("A real."),
                                param("quoted", &Literals::quoted, "a\"b\\").doc("A string."));
};

struct Bad {
  double x;
  std::string s;
  int64_t n;
};
constexpr auto bad(auto... rows) { return rl::sdk::schema<Bad>(rows...).problem(); }
static_assert(bad(param("x", &Bad::x, 2.0).range(0, 1).doc("X.")) ==
              SchemaProblem::DefaultOutOfBounds);
static_assert(bad(param("x", &Bad::x, 0.5).range(1, 0).doc("X.")) == SchemaProblem::MinAboveMax);
static_assert(bad(param("Alpha", &Bad::x, 0.5).doc("X.")) == SchemaProblem::NameNotLowerSnakeCase);
static_assert(bad(param("x", &Bad::x, 0.5).doc("X."), param("x", &Bad::n, 1).doc("N.")) ==
              SchemaProblem::DuplicateName);
static_assert(bad(param("x", &Bad::x, 0.5)) == SchemaProblem::NoDoc);
static_assert(bad(param("n", &Bad::n, 1).choices(kColours).doc("N.")) ==
              SchemaProblem::ChoicesOnNonString);
static_assert(bad(param("s", &Bad::s, "blue").choices(kColours).doc("S.")) ==
              SchemaProblem::DefaultNotAChoice);
static_assert(bad(param("s", &Bad::s, "a").min(0).doc("S.")) == SchemaProblem::BoundsOnNonNumber);

// rl_params_t as a host passes it.
struct Values {
  std::vector<rl_param_value_t> items;
  rl_params_t view() const { return {items.data(), items.size()}; }
};
rl_param_value_t real(const char* name, double x) {
  rl_param_value_t v{};
  v.name = name;
  v.type = RL_PARAM_REAL;
  v.real = x;
  return v;
}
rl_param_value_t text(const char* name, const char* s) {
  rl_param_value_t v{};
  v.name = name;
  v.type = RL_PARAM_STRING;
  v.string = {s, std::strlen(s)};
  return v;
}

}  // namespace

TEST_CASE("schema: the descriptor's rows, with the defaults as TOML literals") {
  REQUIRE(kDescriptor.param_count == 10);
  const rl_param_spec_t* p = kDescriptor.params;
  CHECK(std::string(p[0].name) == "gamma");
  CHECK(std::string(p[0].default_value) == "0.99");
  CHECK(p[0].flags == (RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX));
  CHECK(p[0].type == RL_PARAM_REAL);
  CHECK(std::string(p[1].default_value) == "[64, 64]");
  CHECK(p[1].type == RL_PARAM_INT_LIST);
  CHECK(std::string(p[2].default_value) == "100");
  CHECK(p[3].default_value == nullptr);
  CHECK(p[3].flags == (RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX));
  CHECK(std::string(p[4].default_value) == "\"linear\"");
  CHECK(p[4].choices == kRules);
  CHECK(std::string(p[5].default_value) == "\"green\"");
  CHECK(std::string(p[6].default_value) == "true");
  CHECK(std::string(p[7].default_value) == "[\"S.\", \".G\"]");
  CHECK(std::string(p[8].default_value) == "[]");
  CHECK(p[9].default_value == nullptr);
  CHECK(p[9].flags == (RL_PARAM_HAS_MIN | RL_PARAM_REQUIRED));
  CHECK(std::string(p[9].doc) == "Required.");
}

TEST_CASE("schema: typed defaults, and reading parameters over them") {
  const Config d = Config::schema.defaults();
  CHECK(d.gamma == 0.99);
  CHECK(d.hidden == std::vector<int>{64, 64});
  CHECK(d.batch == 100);
  CHECK_FALSE(d.decay.has_value());
  CHECK(d.rule == Rule::Linear);
  CHECK(d.colour == "green");
  CHECK(d.rows == std::vector<std::string>{"S.", ".G"});

  Values v{{real("tau", 0.5), real("decay", 0.25), text("rule", "constant"), real("gamma", 0.5)}};
  const rl_params_t view = v.view();
  const Config c = Config::schema.read(rl::sdk::Params(&view), "schema_test");
  CHECK(c.tau == 0.5);
  CHECK(c.decay == 0.25);
  CHECK(c.rule == Rule::Constant);
  CHECK(c.gamma == 0.5);
  CHECK(c.batch == 100);
  CHECK_FALSE(Config::schema.equal(c, d));
}

TEST_CASE("schema: what a foreign host passes is checked, naming the plugin and parameter") {
  Values missing{{}};
  const rl_params_t m = missing.view();
  CHECK_THROWS_WITH(Config::schema.read(rl::sdk::Params(&m), "schema_test"),
                    "schema_test: 'tau' = (absent); it must be set");
  Values out{{real("tau", 1.0), real("gamma", 1.5)}};
  const rl_params_t o = out.view();
  CHECK_THROWS_WITH(Config::schema.read(rl::sdk::Params(&o), "schema_test"),
                    "schema_test: 'gamma' = 1.5; must lie in [0, 1]");
  Values choice{{real("tau", 1.0), text("colour", "blue")}};
  const rl_params_t ch = choice.view();
  CHECK_THROWS_WITH(Config::schema.read(rl::sdk::Params(&ch), "schema_test"),
                    "schema_test: 'colour' = 'blue'; allowed: 'red', 'green'");
  Config c = Config::schema.defaults();
  c.tau = 1;
  c.hidden = {64, 0};
  CHECK_THROWS_WITH(Config::schema.check(c, "schema_test"),
                    "schema_test: 'hidden' = 0; must be >= 1");
}

TEST_CASE("format_number writes the shortest text that reads back") {
  CHECK(rl::sdk::format_number(0.1) == "0.1");
  CHECK(rl::sdk::format_number(1e-12) == "1e-12");
  CHECK(rl::sdk::format_number(100) == "100");
  // The descriptor's TOML literals: a real stays a real, a string is escaped.
  const rl_param_spec_t* p = rl::sdk::spec_table<Literals::schema>();
  CHECK(std::string(p[0].default_value) == "100.0");
  CHECK(std::string(p[1].default_value) == "\"a\\\"b\\\\\"");
}
