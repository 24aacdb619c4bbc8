#include "layout.hpp"

#include <rl/sdk/error.hpp>

namespace rl::gridworld {

namespace {

// Largest map accepted (512 x 512): keeps the precomputed tables near 100 MB at most.
constexpr size_t kMaxCells = size_t{1} << 18;

std::string position(size_t row, size_t col) {
  return "row " + std::to_string(row) + ", column " + std::to_string(col);
}

}  // namespace

Layout::Layout(const std::vector<std::string>& rows) {
  if (rows.empty())
    throw sdk::invalid_argument("gridworld: 'layout' is empty; give at least one row");
  const size_t width = rows[0].size();
  if (width == 0) throw sdk::invalid_argument("gridworld: 'layout' row 0 is empty");
  if (rows.size() * width > kMaxCells)
    throw sdk::invalid_argument("gridworld: 'layout' has " + std::to_string(rows.size()) + " x " +
                                std::to_string(width) + " cells; at most " +
                                std::to_string(kMaxCells) + " are allowed");
  bool have_start = false, have_target = false;
  size_t start_row = 0, start_col = 0;
  cells_.reserve(rows.size() * width);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != width)
      throw sdk::invalid_argument("gridworld: 'layout' is not rectangular: row " +
                                  std::to_string(r) + " (\"" + rows[r] + "\") has " +
                                  std::to_string(rows[r].size()) + " characters, row 0 has " +
                                  std::to_string(width));
    for (size_t c = 0; c < width; ++c) {
      const char ch = rows[r][c];
      switch (ch) {
        case '.':
        case '#':
        case 'X':
          break;
        case 'G':
          have_target = true;
          break;
        case 'S':
          if (have_start)
            throw sdk::invalid_argument("gridworld: 'layout' has a second start 'S' at " +
                                        position(r, c) + " (the first is at " +
                                        position(start_row, start_col) +
                                        "); exactly one is allowed");
          have_start = true;
          start_row = r;
          start_col = c;
          break;
        default:
          throw sdk::invalid_argument(
              "gridworld: 'layout' has the character '" + std::string(1, ch) + "' at " +
              position(r, c) + "; allowed are S (start), G (target), X (trap), # (wall), . (free)");
      }
      cells_.push_back(static_cast<Cell>(ch));
    }
  }
  if (!have_start)
    throw sdk::invalid_argument("gridworld: 'layout' has no start 'S'; exactly one is needed");
  if (!have_target)
    throw sdk::invalid_argument("gridworld: 'layout' has no target 'G'; at least one is needed");
  rows_ = static_cast<uint32_t>(rows.size());
  cols_ = static_cast<uint32_t>(width);
  start_ = static_cast<uint32_t>(start_row * width + start_col);
}

std::vector<std::string> Layout::text() const {
  std::vector<std::string> out(rows_);
  for (uint32_t r = 0; r < rows_; ++r)
    for (uint32_t c = 0; c < cols_; ++c) out[r].push_back(static_cast<char>(at(r, c)));
  return out;
}

}  // namespace rl::gridworld
