#include "render.hpp"

#include <vector>

#include "dynamics.hpp"

namespace rl::taxi {

namespace {

// gymnasium.utils.colorize: colour 30 + i, + 10 when highlighted, ";1" when bold.
std::string colorize(const std::string& text, int code, bool bold = false, bool highlight = false) {
  std::string attrs = std::to_string(code + (highlight ? 10 : 0));
  if (bold) attrs += ";1";
  return "\x1b[" + attrs + "m" + text + "\x1b[0m";
}

constexpr int kGreen = 32, kYellow = 33, kBlue = 34, kMagenta = 35;

}  // namespace

std::string render(uint32_t state, std::optional<uint32_t> last_action) {
  std::vector<std::vector<std::string>> out;
  for (const char* line : kMap) {
    out.emplace_back();
    for (const char* c = line; *c != '\0'; ++c) out.back().emplace_back(1, *c);
  }
  const Decoded d = decode(state);
  std::string& taxi = out[1 + d.row][2 * d.col + 1];
  if (d.passenger < kInTaxi) {
    taxi = colorize(taxi, kYellow, false, true);
    std::string& waiting = out[1 + kLocs[d.passenger][0]][2 * kLocs[d.passenger][1] + 1];
    waiting = colorize(waiting, kBlue, true);
  } else {
    taxi = colorize(taxi == " " ? "_" : taxi, kGreen, false, true);
  }
  std::string& destination = out[1 + kLocs[d.destination][0]][2 * kLocs[d.destination][1] + 1];
  destination = colorize(destination, kMagenta);

  std::string text;
  for (size_t r = 0; r < out.size(); ++r) {
    for (const auto& cell : out[r]) text += cell;
    text += '\n';
  }
  static constexpr const char* kNames[] = {"South", "North", "East", "West", "Pickup", "Dropoff"};
  if (last_action && *last_action < kActions)
    text += std::string("  (") + kNames[*last_action] + ")\n";
  else
    text += "\n";
  return text;
}

}  // namespace rl::taxi
