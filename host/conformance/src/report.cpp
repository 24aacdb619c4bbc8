#include <algorithm>
#include <rl/host/check.hpp>

namespace rl::host::check {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "PASS";
    case Verdict::Fail:
      return "FAIL";
    case Verdict::Skip:
      return "SKIP";
  }
  return "?";
}

void Report::add(Line line) {
  lines_.push_back(std::move(line));
  if (on_line) on_line(lines_.back());
}
void Report::pass(const std::string& scope, const std::string& check, const std::string& detail) {
  add({Verdict::Pass, scope, check, detail});
}
void Report::fail(const std::string& scope, const std::string& check, const std::string& detail) {
  add({Verdict::Fail, scope, check, detail});
}
void Report::skip(const std::string& scope, const std::string& check, const std::string& reason) {
  add({Verdict::Skip, scope, check, reason});
}
void Report::expect(bool ok, const std::string& scope, const std::string& check,
                    const std::string& detail) {
  add({ok ? Verdict::Pass : Verdict::Fail, scope, check, detail});
}

bool Report::passed() const { return count(Verdict::Fail) == 0; }

size_t Report::count(Verdict v) const {
  return static_cast<size_t>(
      std::count_if(lines_.begin(), lines_.end(), [v](const Line& l) { return l.verdict == v; }));
}

std::string Report::format(const Line& line) {
  std::string s = std::string(verdict_name(line.verdict)) + " [" + line.scope + "] " + line.check;
  if (!line.detail.empty()) s += ": " + line.detail;
  // One check, one line: a plugin's message may hold newlines.
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace rl::host::check
