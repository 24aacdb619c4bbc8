// ANSI text picture of a grid world with the agent on it.
#pragma once

#include <string>

#include "layout.hpp"

namespace rl::gridworld {

// One line per row, one character per cell: S start, G target (green),
// X trap (red), # wall (grey), . free; the agent's cell is shown in reverse
// video. A last line names the state and its row and column.
std::string render(const Layout& layout, uint32_t agent);

}  // namespace rl::gridworld
