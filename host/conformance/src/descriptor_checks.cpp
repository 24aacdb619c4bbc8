// Checks of one descriptor and its parameter schema.
#include <regex>
#include <rl/host/check.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/params.hpp>
#include <rl/host/plugin_library.hpp>
#include <rl/host/validate.hpp>
#include <set>

namespace rl::host::check {

namespace {

bool snake_case(const char* s) { return validate::lower_snake_case(s); }

bool present(const char* s) { return s != nullptr && s[0] != '\0'; }

// MAJOR.MINOR.PATCH with optional -prerelease and +build (semver.org 2.0).
bool semver(const char* s) {
  static const std::regex kSemver(
      "(0|[1-9][0-9]*)\\.(0|[1-9][0-9]*)\\.(0|[1-9][0-9]*)"
      "(-[0-9A-Za-z-]+(\\.[0-9A-Za-z-]+)*)?(\\+[0-9A-Za-z-]+(\\.[0-9A-Za-z-]+)*)?");
  return s != nullptr && std::regex_match(s, kSemver);
}

std::string quoted(const char* s) { return s ? "'" + std::string(s) + "'" : "NULL"; }

// Every problem of one parameter spec, or "" when it is sound: the host's
// validator (rl/host/validate.hpp, as the loader uses it) and the checker's
// own advice (a doc for describe, known flag bits).
std::string spec_problems(const rl_plugin_descriptor_t& d, size_t i) {
  const rl_param_spec_t& s = d.params[i];
  std::vector<std::string> problems;
  for (auto& p : validate::param_problems(d, i, &check_default)) problems.push_back(p);
  if (!present(s.doc)) problems.push_back("no doc");
  if (s.flags & ~(RL_PARAM_HAS_MIN | RL_PARAM_HAS_MAX | RL_PARAM_REQUIRED))
    problems.push_back("unknown flag bits " + std::to_string(s.flags));
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "; ") + p;
  return text;
}

}  // namespace

void check_descriptor(const rl_plugin_descriptor_t& d, Report& report) {
  const std::string scope = present(d.id) ? d.id : "(no id)";
  report.expect(
      snake_case(d.id), scope, "descriptor.id",
      "id " + quoted(d.id) + (snake_case(d.id) ? " is" : " is not") + " lower_snake_case");
  std::vector<std::string> missing;
  if (!present(d.name)) missing.push_back("name");
  if (!present(d.version)) missing.push_back("version");
  if (!present(d.description)) missing.push_back("description");
  std::string m;
  for (const auto& x : missing) m += (m.empty() ? "" : ", ") + x;
  report.expect(missing.empty(), scope, "descriptor.text",
                missing.empty() ? "name, version and description present" : "missing " + m);
  report.expect(semver(d.version), scope, "descriptor.version",
                "version " + quoted(d.version) +
                    (semver(d.version) ? " is semver" : " is not MAJOR.MINOR.PATCH (semver)"));
  const bool kind_ok = d.kind == RL_PLUGIN_ENVIRONMENT || d.kind == RL_PLUGIN_AGENT;
  report.expect(
      kind_ok, scope, "descriptor.kind",
      kind_ok ? std::string(kind_name(d.kind))
              : "kind " + std::to_string(d.kind) + " is neither environment (0) nor agent (1)");
  const bool abi_ok = d.abi_version.major == RL_ABI_VERSION_MAJOR;
  report.expect(abi_ok, scope, "descriptor.abi",
                abi_ok ? "descriptor ABI " + version_string(d.abi_version) + ", host ABI " +
                             version_string(rl_version_t RL_ABI_VERSION_INIT)
                       : validate::who(&d) + ": rl_plugin_descriptor_t.abi_version is " +
                             version_string(d.abi_version) + ", host ABI " +
                             version_string(rl_version_t RL_ABI_VERSION_INIT) +
                             " (the major versions must match)");

  if (d.param_count > 0 && d.params == nullptr) {
    report.fail(scope, "params",
                "param_count is " + std::to_string(d.param_count) + " but params is NULL");
    return;
  }
  std::set<std::string> seen;
  for (size_t i = 0; i < d.param_count; ++i) {
    const rl_param_spec_t& s = d.params[i];
    const std::string name = s.name ? s.name : "#" + std::to_string(i);
    std::string problems = spec_problems(d, i);
    if (s.name != nullptr && !seen.insert(s.name).second)
      problems += std::string(problems.empty() ? "" : "; ") + validate::who(&d) +
                  ": rl_param_spec_t '" + s.name + "': name declared twice";
    if (problems.empty()) {
      std::string what = std::string(param_type_name(s.type)) + ", default " +
                         (s.default_value                 ? s.default_value
                          : (s.flags & RL_PARAM_REQUIRED) ? "(required)"
                                                          : "(none)") +
                         ", allowed " + allowed_text(s);
      report.pass(scope, "param." + name, what);
    } else {
      report.fail(scope, "param." + name, problems);
    }
  }
  if (d.param_count == 0) report.pass(scope, "params", "no parameters");
}

}  // namespace rl::host::check
