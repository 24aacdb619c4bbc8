#include "render.hpp"

namespace rl::gridworld {

namespace {

constexpr const char* kReset = "\x1b[0m";
constexpr const char* kReverse = "\x1b[7m";

const char* colour(Cell cell) {
  switch (cell) {
    case Cell::Target:
      return "\x1b[1;32m";  // bold green
    case Cell::Trap:
      return "\x1b[1;31m";  // bold red
    case Cell::Wall:
      return "\x1b[90m";  // grey
    case Cell::Start:
      return "\x1b[1m";  // bold
    case Cell::Free:
      break;
  }
  return "";
}

}  // namespace

std::string render(const Layout& layout, uint32_t agent) {
  std::string out;
  for (uint32_t r = 0; r < layout.rows(); ++r) {
    for (uint32_t c = 0; c < layout.cols(); ++c) {
      const uint32_t s = r * layout.cols() + c;
      const Cell cell = layout.at(s);
      out += colour(cell);
      if (s == agent) out += kReverse;
      out += static_cast<char>(cell);
      out += kReset;
    }
    out += '\n';
  }
  out += "agent: state " + std::to_string(agent) + " (row " +
         std::to_string(agent / layout.cols()) + ", column " +
         std::to_string(agent % layout.cols()) + ")\n";
  return out;
}

}  // namespace rl::gridworld
