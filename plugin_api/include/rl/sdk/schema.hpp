// rl/sdk/schema.hpp — each parameter declared once: a schema row binds a name,
// its type, default, bounds, choices and doc to a member of the plugin's
// Config, and the schema is the only place those are written.
//
//   struct Config {
//     std::vector<int64_t> hidden;
//     int64_t batch_size;
//     double gamma;
//     static constexpr auto schema = rl::sdk::schema<Config>(
//         rl::sdk::param("hidden", &Config::hidden, {64, 64}).min(1).doc("Hidden layer sizes."),
//         rl::sdk::param("batch_size", &Config::batch_size, 100).min(1).doc("Per update."),
//         rl::sdk::param("gamma", &Config::gamma, 0.99).range(0, 1).doc("Discount factor."));
//   };
//   constexpr auto kTd3 = rl::sdk::agent_descriptor<Config::schema>("td3", ...);
//
// From the schema:
//   - the descriptor's rl_param_spec_t table (agent_descriptor/env_descriptor
//     below), the TOML default literals formatted once from the typed values;
//   - Config::schema.read(params, "td3"): the Config, every value checked
//     against its row (type, bounds, choices), whatever the host did;
//   - Config::schema.defaults(): the Config with every default (for tests);
//   - a compile-time check (Schema::problem(), static_asserted by the
//     descriptor): names in
//     lower_snake_case and unique, min <= max, choices only on strings,
//     defaults inside their own bounds and choices, a doc on every row.
//
// Member types and the parameter type they declare:
//   bool → BOOL; int64_t, int → INT; double → REAL; std::string → STRING;
//   an enum with .choices(names) → STRING, names[i] being the value E(i);
//   std::vector<int64_t | int> → INT_LIST; std::vector<double> → REAL_LIST;
//   RealMatrix → REAL_LIST that may be given as rows; std::vector<std::string>
//   → STRING_LIST. std::optional<T>: a parameter with no default, absent
//   (nullopt) unless the scenario sets it. param(name, member) without a
//   default and without std::optional is required (RL_PARAM_REQUIRED).
#pragma once

#include <rl/plugin.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <rl/sdk/error.hpp>
#include <rl/sdk/format.hpp>
#include <rl/sdk/params.hpp>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace rl::sdk {

// A real list that may be written as a matrix ([[x, y], [x, y]]): the values
// row-major and the row length (0 for a flat list).
struct RealMatrix {
  std::vector<double> values;
  size_t columns = 0;
  bool operator==(const RealMatrix&) const = default;
};

// The error for a parameter value that its plugin refuses:
// "td3: 'batch_size' = 200; must not exceed buffer_size (100)".
[[noreturn, gnu::cold]] inline void bad_param(std::string_view plugin, std::string_view name,
                                              std::string_view value, std::string_view allowed) {
  throw invalid_argument(std::string(plugin) + ": '" + std::string(name) +
                         "' = " + std::string(value) + "; " + std::string(allowed));
}
[[noreturn, gnu::cold]] inline void bad_param(std::string_view plugin, std::string_view name,
                                              double value, std::string_view allowed) {
  bad_param(plugin, name, format_number(value), allowed);
}

// What a compile-time check of a schema can find wrong (Schema::problem()).
enum class SchemaProblem {
  None,
  NameNotLowerSnakeCase,
  DuplicateName,
  NoDoc,
  BoundsOnNonNumber,
  MinAboveMax,
  ChoicesOnNonString,
  EnumWithoutChoices,
  EmptyChoices,
  DefaultOutOfBounds,
  DefaultNotAChoice,
};

namespace detail {

// A list default kept in the constexpr row (at most 16 elements).
template <class T>
struct FixedList {
  T items[16]{};
  size_t count = 0;
  constexpr FixedList() = default;
  constexpr FixedList(std::initializer_list<T> list) {
    for (const T& x : list) {
      if (count == 16) throw "a list default holds at most 16 elements";
      items[count++] = x;
    }
  }
};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

// What a member of type V declares, and how its default is kept.
template <class V, class = void>
struct Kind;
template <>
struct Kind<bool> {
  static constexpr rl_param_type_t type = RL_PARAM_BOOL;
  using Default = bool;
};
template <>
struct Kind<int64_t> {
  static constexpr rl_param_type_t type = RL_PARAM_INT;
  using Default = int64_t;
};
template <>
struct Kind<int> {
  static constexpr rl_param_type_t type = RL_PARAM_INT;
  using Default = int64_t;
};
template <>
struct Kind<double> {
  static constexpr rl_param_type_t type = RL_PARAM_REAL;
  using Default = double;
};
template <>
struct Kind<std::string> {
  static constexpr rl_param_type_t type = RL_PARAM_STRING;
  using Default = const char*;
};
template <class E>
struct Kind<E, std::enable_if_t<std::is_enum_v<E>>> {
  static constexpr rl_param_type_t type = RL_PARAM_STRING;
  using Default = E;
};
template <>
struct Kind<std::vector<int64_t>> {
  static constexpr rl_param_type_t type = RL_PARAM_INT_LIST;
  using Default = FixedList<int64_t>;
};
template <>
struct Kind<std::vector<int>> {
  static constexpr rl_param_type_t type = RL_PARAM_INT_LIST;
  using Default = FixedList<int64_t>;
};
template <>
struct Kind<std::vector<double>> {
  static constexpr rl_param_type_t type = RL_PARAM_REAL_LIST;
  using Default = FixedList<double>;
};
template <>
struct Kind<RealMatrix> {
  static constexpr rl_param_type_t type = RL_PARAM_REAL_LIST;
  using Default = FixedList<double>;
};
template <>
struct Kind<std::vector<std::string>> {
  static constexpr rl_param_type_t type = RL_PARAM_STRING_LIST;
  using Default = FixedList<const char*>;
};

template <class M>
using value_t = typename std::conditional_t<is_optional<M>::value, M, std::optional<M>>::value_type;

constexpr bool is_lower_snake(const char* s) {
  if (s == nullptr || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  for (; *s != '\0'; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}
constexpr bool same_text(const char* a, const char* b) {
  if (a == nullptr || b == nullptr) return a == b;
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}

inline std::string toml_string(std::string_view s);
inline std::string toml_real(double x);

}  // namespace detail

// One row: a parameter bound to the member `member` of the class C (the
// plugin's Config or a base of it).
template <class C, class M>
class Param {
 public:
  using Value = detail::value_t<M>;
  using Kind = detail::Kind<Value>;
  static constexpr bool optional = detail::is_optional<M>::value;

  constexpr Param(const char* name, M C::*member) : name_(name), member_(member) {
    if constexpr (!optional) flags_ |= RL_PARAM_REQUIRED;
  }
  constexpr Param(const char* name, M C::*member, typename Kind::Default value)
      : name_(name), member_(member), default_(value), has_default_(true) {
    static_assert(!optional, "a std::optional member has no default: it is absent unless set");
  }

  // Inclusive bounds on the value (on each element of a list).
  constexpr Param min(double lo) const {
    Param p = *this;
    p.flags_ |= RL_PARAM_HAS_MIN;
    p.min_ = lo;
    return p;
  }
  constexpr Param max(double hi) const {
    Param p = *this;
    p.flags_ |= RL_PARAM_HAS_MAX;
    p.max_ = hi;
    return p;
  }
  constexpr Param range(double lo, double hi) const { return min(lo).max(hi); }
  // The allowed strings: a NULL-terminated array (for an enum member, the
  // name of E(0), E(1), ... in order).
  constexpr Param choices(const char* const* names) const {
    Param p = *this;
    p.choices_ = names;
    // Counted here, and `has_choices_` kept, so that no constant expression
    // compares the array's address with NULL (which GCC cannot evaluate for
    // an inline variable under -fsanitize=undefined).
    p.has_choices_ = true;
    p.choice_count_ = 0;
    while (names[p.choice_count_] != nullptr) ++p.choice_count_;
    return p;
  }
  constexpr Param doc(const char* text) const {
    Param p = *this;
    p.doc_ = text;
    return p;
  }

  constexpr const char* name() const { return name_; }

  // The first thing wrong with this row alone.
  constexpr SchemaProblem problem() const {
    if (!detail::is_lower_snake(name_)) return SchemaProblem::NameNotLowerSnakeCase;
    if (doc_ == nullptr || doc_[0] == '\0') return SchemaProblem::NoDoc;
    const bool numeric = Kind::type == RL_PARAM_INT || Kind::type == RL_PARAM_REAL ||
                         Kind::type == RL_PARAM_INT_LIST || Kind::type == RL_PARAM_REAL_LIST;
    if ((flags_ & (RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX)) != 0 && !numeric)
      return SchemaProblem::BoundsOnNonNumber;
    if ((flags_ & RL_PARAM_HAS_MIN) && (flags_ & RL_PARAM_HAS_MAX) && !(min_ <= max_))
      return SchemaProblem::MinAboveMax;
    if (has_choices_ && Kind::type != RL_PARAM_STRING) return SchemaProblem::ChoicesOnNonString;
    if constexpr (std::is_enum_v<Value>)
      if (!has_choices_) return SchemaProblem::EnumWithoutChoices;
    if (has_choices_ && choice_count_ == 0) return SchemaProblem::EmptyChoices;
    if (has_default_) {
      if constexpr (Kind::type == RL_PARAM_INT || Kind::type == RL_PARAM_REAL) {
        if (!in_bounds(static_cast<double>(default_))) return SchemaProblem::DefaultOutOfBounds;
      } else if constexpr (Kind::type == RL_PARAM_INT_LIST || Kind::type == RL_PARAM_REAL_LIST) {
        for (size_t i = 0; i < default_.count; ++i)
          if (!in_bounds(static_cast<double>(default_.items[i])))
            return SchemaProblem::DefaultOutOfBounds;
      } else if constexpr (std::is_enum_v<Value>) {
        if (static_cast<size_t>(default_) >= choice_count_) return SchemaProblem::DefaultNotAChoice;
      } else if constexpr (Kind::type == RL_PARAM_STRING) {
        if (default_ == nullptr) return SchemaProblem::DefaultNotAChoice;
        if (has_choices_ && !is_choice(default_)) return SchemaProblem::DefaultNotAChoice;
      }
    }
    return SchemaProblem::None;
  }

  // The descriptor's row; `literal` holds the default's TOML text.
  rl_param_spec_t spec(const std::string* literal) const {
    return {name_, static_cast<uint32_t>(Kind::type),         flags_,   min_,
            max_,  has_default_ ? literal->c_str() : nullptr, choices_, doc_};
  }
  std::string default_literal() const {
    if (!has_default_) return {};
    if constexpr (Kind::type == RL_PARAM_BOOL) {
      return default_ ? "true" : "false";
    } else if constexpr (Kind::type == RL_PARAM_INT) {
      return std::to_string(default_);
    } else if constexpr (Kind::type == RL_PARAM_REAL) {
      return detail::toml_real(default_);
    } else if constexpr (std::is_enum_v<Value>) {
      return detail::toml_string(choices_[static_cast<size_t>(default_)]);
    } else if constexpr (Kind::type == RL_PARAM_STRING) {
      return detail::toml_string(default_);
    } else {
      std::string out = "[";
      for (size_t i = 0; i < default_.count; ++i) {
        if (i > 0) out += ", ";
        if constexpr (Kind::type == RL_PARAM_INT_LIST)
          out += std::to_string(default_.items[i]);
        else if constexpr (Kind::type == RL_PARAM_REAL_LIST)
          out += detail::toml_real(default_.items[i]);
        else
          out += detail::toml_string(default_.items[i]);
      }
      return out + "]";
    }
  }

  // Sets the member to its default (or leaves an optional empty).
  void set_default(C& config) const {
    if (!has_default_) return;
    M& m = config.*member_;
    if constexpr (Kind::type == RL_PARAM_INT_LIST || Kind::type == RL_PARAM_REAL_LIST ||
                  Kind::type == RL_PARAM_STRING_LIST) {
      Value v;
      for (size_t i = 0; i < default_.count; ++i) append(v, default_.items[i]);
      m = std::move(v);
    } else if constexpr (std::is_same_v<Value, std::string>) {
      m = default_;
    } else {
      m = static_cast<Value>(default_);
    }
  }

  // Reads the member from `params` (whose types the SDK checks).
  void read(C& config, const Params& params, std::string_view plugin) const {
    if (!params.has(name_)) {
      if (flags_ & RL_PARAM_REQUIRED) bad_param(plugin, name_, "(absent)", "it must be set");
      return;  // a default the host did not pass is the schema's
    }
    config.*member_ = read_value(params, plugin);
  }

  constexpr bool same(const C& a, const C& b) const { return a.*member_ == b.*member_; }

  // Throws bad_param unless the member lies within the row's bounds and
  // choices.
  void check(const C& config, std::string_view plugin) const {
    const M& m = config.*member_;
    if constexpr (optional) {
      if (m.has_value()) check_value(*m, plugin);
    } else {
      check_value(m, plugin);
    }
  }

 private:
  void check_value(const Value& v, std::string_view plugin) const {
    if constexpr (Kind::type == RL_PARAM_INT) {
      check_bounds(plugin, static_cast<double>(v), std::to_string(v));
    } else if constexpr (Kind::type == RL_PARAM_REAL) {
      check_bounds(plugin, v, format_number(v));
    } else if constexpr (std::is_enum_v<Value>) {
      if (static_cast<size_t>(v) >= choice_count_)
        bad_param(plugin, name_, std::to_string(static_cast<long long>(v)), "not a known value");
    } else if constexpr (Kind::type == RL_PARAM_STRING) {
      if (has_choices_ && !is_choice(v.c_str())) bad_choice(plugin, v);
    } else if constexpr (Kind::type == RL_PARAM_INT_LIST) {
      for (auto x : v) check_bounds(plugin, static_cast<double>(x), std::to_string(x));
    } else if constexpr (std::is_same_v<Value, RealMatrix>) {
      for (double x : v.values) check_bounds(plugin, x, format_number(x));
    } else if constexpr (Kind::type == RL_PARAM_REAL_LIST) {
      for (double x : v) check_bounds(plugin, x, format_number(x));
    }
  }

  Value read_value(const Params& p, std::string_view plugin) const {
    if constexpr (Kind::type == RL_PARAM_BOOL) {
      return p.boolean(name_);
    } else if constexpr (Kind::type == RL_PARAM_INT) {
      const int64_t v = p.integer(name_);
      if constexpr (std::is_same_v<Value, int>)
        if (v < INT32_MIN || v > INT32_MAX)
          bad_param(plugin, name_, std::to_string(v), "must fit in 32 bits");
      return static_cast<Value>(v);
    } else if constexpr (Kind::type == RL_PARAM_REAL) {
      return p.real(name_);
    } else if constexpr (Kind::type == RL_PARAM_STRING) {
      std::string s = p.string(name_);
      if constexpr (std::is_enum_v<Value>) {
        for (size_t i = 0; choices_[i] != nullptr; ++i)
          if (s == choices_[i]) return static_cast<Value>(i);
        bad_choice(plugin, s);
      } else {
        return s;
      }
    } else if constexpr (Kind::type == RL_PARAM_INT_LIST) {
      Value out;
      for (int64_t x : p.ints(name_)) {
        if constexpr (std::is_same_v<typename Value::value_type, int>)
          if (x < INT32_MIN || x > INT32_MAX)
            bad_param(plugin, name_, std::to_string(x), "each element must fit in 32 bits");
        out.push_back(static_cast<typename Value::value_type>(x));
      }
      return out;
    } else if constexpr (std::is_same_v<Value, RealMatrix>) {
      return RealMatrix{p.reals(name_), p.columns(name_)};
    } else if constexpr (Kind::type == RL_PARAM_REAL_LIST) {
      return p.reals(name_);
    } else {
      return p.strings(name_);
    }
  }

  constexpr bool in_bounds(double x) const {
    return !(((flags_ & RL_PARAM_HAS_MIN) && !(x >= min_)) ||
             ((flags_ & RL_PARAM_HAS_MAX) && !(x <= max_)));
  }
  void check_bounds(std::string_view plugin, double x, const std::string& text) const {
    if (in_bounds(x)) return;
    const bool lo = flags_ & RL_PARAM_HAS_MIN, hi = flags_ & RL_PARAM_HAS_MAX;
    bad_param(plugin, name_, text,
              lo && hi ? "must lie in [" + format_number(min_) + ", " + format_number(max_) + "]"
              : lo     ? "must be >= " + format_number(min_)
                       : "must be <= " + format_number(max_));
  }
  constexpr bool is_choice(const char* s) const {
    for (size_t i = 0; choices_[i] != nullptr; ++i)
      if (detail::same_text(choices_[i], s)) return true;
    return false;
  }
  [[noreturn]] void bad_choice(std::string_view plugin, const std::string& s) const {
    std::string allowed = "allowed: ";
    for (size_t i = 0; choices_[i] != nullptr; ++i)
      allowed += std::string(i > 0 ? ", '" : "'") + choices_[i] + "'";
    bad_param(plugin, name_, "'" + s + "'", allowed);
  }
  template <class V, class X>
  static void append(V& v, X x) {
    if constexpr (std::is_same_v<V, RealMatrix>)
      v.values.push_back(x);
    else
      v.push_back(static_cast<typename V::value_type>(x));
  }

  const char* name_;
  M C::*member_;
  typename Kind::Default default_{};
  bool has_default_ = false;
  uint32_t flags_ = 0;
  double min_ = 0, max_ = 0;
  const char* const* choices_ = nullptr;
  bool has_choices_ = false;
  size_t choice_count_ = 0;
  const char* doc_ = nullptr;
};

// A row: param("gamma", &Config::gamma, 0.99), param("hidden", &Config::hidden,
// {64, 64}), or without a default param("decay", &Config::decay) (optional
// when the member is a std::optional, else required).
template <class C, class M>
constexpr Param<C, M> param(const char* name, M C::*member) {
  return Param<C, M>(name, member);
}
template <class C, class M>
constexpr Param<C, M> param(const char* name, M C::*member,
                            typename detail::Kind<detail::value_t<M>>::Default value) {
  return Param<C, M>(name, member, value);
}
// Rows shared by several plugins' schemas (a Config base's members):
//   constexpr auto kControlRows = rl::sdk::rows(param(...), param(...));
//   schema<Config>(kControlRows, param(...)).
template <class... P>
constexpr std::tuple<P...> rows(P... p) {
  return {p...};
}

// The parameter schema of a plugin whose parameters fill a C.
template <class C, class... P>
class Schema {
 public:
  static constexpr size_t size = sizeof...(P);

  constexpr explicit Schema(std::tuple<P...> rows) : rows_(rows) {}

  // The first thing wrong with the schema.
  constexpr SchemaProblem problem() const {
    SchemaProblem found = SchemaProblem::None;
    std::apply(
        [&](const auto&... r) {
          ((found = found != SchemaProblem::None ? found : r.problem()), ...);
        },
        rows_);
    if (found != SchemaProblem::None) return found;
    const char* names[size > 0 ? size : 1] = {};
    size_t i = 0;
    std::apply([&](const auto&... r) { ((names[i++] = r.name()), ...); }, rows_);
    for (size_t a = 0; a < size; ++a)
      for (size_t b = a + 1; b < size; ++b)
        if (detail::same_text(names[a], names[b])) return SchemaProblem::DuplicateName;
    return SchemaProblem::None;
  }

  // The Config with every default.
  C defaults() const {
    C c{};
    std::apply([&](const auto&... r) { (r.set_default(c), ...); }, rows_);
    return c;
  }

  // The Config from the parameters handed to create, checked; `plugin`
  // names it in errors. A parameter the host left out takes its default.
  C read(const Params& params, std::string_view plugin) const {
    C c = defaults();
    std::apply([&](const auto&... r) { (r.read(c, params, plugin), ...); }, rows_);
    check(c, plugin);
    return c;
  }

  // Throws bad_param for the first member outside its row's bounds or
  // choices (for a Config filled in code, e.g. by a test).
  void check(const C& config, std::string_view plugin) const {
    std::apply([&](const auto&... r) { (r.check(config, plugin), ...); }, rows_);
  }

  // Whether two Configs agree in every parameter.
  bool equal(const C& a, const C& b) const {
    return std::apply([&](const auto&... r) { return (r.same(a, b) && ...); }, rows_);
  }

  template <class F>
  void for_each(F&& f) const {
    std::apply([&](const auto&... r) { (f(r), ...); }, rows_);
  }

 private:
  std::tuple<P...> rows_;
};

namespace detail {

template <class T>
constexpr auto as_tuple(const T& row) {
  return std::tuple<T>(row);
}
template <class... T>
constexpr auto as_tuple(const std::tuple<T...>& rows) {
  return rows;
}
template <class C, class... T>
constexpr Schema<C, T...> make_schema(std::tuple<T...> rows) {
  return Schema<C, T...>(rows);
}

// The descriptor's table of a schema, built once when the library loads.
template <const auto& S>
struct SpecTable {
  std::array<std::string, std::remove_cvref_t<decltype(S)>::size> literals;
  std::array<rl_param_spec_t, std::remove_cvref_t<decltype(S)>::size> specs;

  SpecTable() {
    size_t i = 0;
    S.for_each([&](const auto& row) { literals[i++] = row.default_literal(); });
    i = 0;
    S.for_each([&](const auto& row) {
      specs[i] = row.spec(&literals[i]);
      ++i;
    });
  }
  SpecTable(const SpecTable&) = delete;
  static const SpecTable& get() {
    static const SpecTable table;
    return table;
  }
};

inline std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// A TOML float: the shortest round-trip text, with ".0" if it would read as
// an integer.
inline std::string toml_real(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = format_number(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace detail

// schema<Config>(rows or row tuples...): the rows in order.
template <class C, class... R>
constexpr auto schema(const R&... rows) {
  return detail::make_schema<C>(std::tuple_cat(detail::as_tuple(rows)...));
}

// The descriptor's parameter table of a schema; compiling it checks the
// schema (a problem stops the build with its message).
template <const auto& S>
const rl_param_spec_t* spec_table() {
  constexpr SchemaProblem p = S.problem();
  static_assert(p != SchemaProblem::NameNotLowerSnakeCase,
                "a parameter name is not lower_snake_case");
  static_assert(p != SchemaProblem::DuplicateName, "a parameter name appears twice");
  static_assert(p != SchemaProblem::NoDoc, "a parameter has no doc");
  static_assert(p != SchemaProblem::BoundsOnNonNumber,
                "bounds on a parameter that is not a number");
  static_assert(p != SchemaProblem::MinAboveMax, "a parameter's min exceeds its max");
  static_assert(p != SchemaProblem::ChoicesOnNonString,
                "choices on a parameter that is not a string");
  static_assert(p != SchemaProblem::EnumWithoutChoices, "an enum parameter needs .choices(names)");
  static_assert(p != SchemaProblem::EmptyChoices, "a parameter's choices are empty");
  static_assert(p != SchemaProblem::DefaultOutOfBounds, "a default lies outside its own bounds");
  static_assert(p != SchemaProblem::DefaultNotAChoice, "a default is not one of its choices");
  return detail::SpecTable<S>::get().specs.data();
}

}  // namespace rl::sdk
