// Taxi-v3's deterministic dynamics, as Gymnasium's TaxiEnv builds its table P
// (gymnasium/envs/toy_text/taxi.py; Dietterich 2000): the map with its walls,
// the state encoding, and for every (state, action) the next state, reward
// and termination, precomputed once.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace rl::taxi {

inline constexpr uint32_t kRows = 5, kCols = 5, kLocations = 4;
inline constexpr uint32_t kInTaxi = 4;  // the passenger location "in the taxi"
inline constexpr uint32_t kStates = 500, kActions = 6;

enum Action : uint32_t { South = 0, North = 1, East = 2, West = 3, Pickup = 4, Dropoff = 5 };

// The map as Gymnasium draws it: '|' a wall between two cells, ':' none.
inline constexpr std::array<const char*, 7> kMap = {
    "+---------+", "|R: | : :G|", "| : | : : |", "| : : : : |",
    "| | : | : |", "|Y| : |B: |", "+---------+",
};
// R, G, Y, B as (row, column): the passenger locations and destinations 0–3.
inline constexpr std::array<std::array<uint32_t, 2>, kLocations> kLocs = {
    {{0, 0}, {0, 4}, {4, 0}, {4, 3}}};

struct Decoded {
  uint32_t row, col, passenger, destination;
};

// ((row · 5 + col) · 5 + passenger) · 4 + destination.
constexpr uint32_t encode(uint32_t row, uint32_t col, uint32_t passenger, uint32_t destination) {
  return ((row * kCols + col) * (kLocations + 1) + passenger) * kLocations + destination;
}
constexpr Decoded decode(uint32_t s) { return {s / 100, s / 20 % 5, s / 4 % 5, s % 4}; }

struct Outcome {
  uint32_t next;
  double reward;
  bool terminated;
};

class Dynamics {
 public:
  Dynamics();
  const Outcome& at(uint32_t state, uint32_t action) const {
    return table_[state * kActions + action];
  }
  // The 300 states an episode starts in, uniformly: passenger at one of
  // R, G, Y, B and a destination elsewhere, the taxi anywhere.
  const std::array<uint32_t, 300>& initial_states() const { return initial_; }

 private:
  std::array<Outcome, kStates * kActions> table_;
  std::array<uint32_t, 300> initial_;
};

}  // namespace rl::taxi
