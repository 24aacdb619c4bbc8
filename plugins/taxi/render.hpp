// Taxi-v3's ANSI text, character for character as Gymnasium's
// TaxiEnv._render_text (its colours from gymnasium.utils.colorize).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rl::taxi {

// The map with the taxi (yellow background, or green with the passenger in
// it), the waiting passenger (bold blue) and the destination (magenta), then
// the last action in parentheses ("  (South)") or an empty line.
std::string render(uint32_t state, std::optional<uint32_t> last_action);

}  // namespace rl::taxi
