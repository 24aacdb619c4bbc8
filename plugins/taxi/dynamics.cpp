#include "dynamics.hpp"

namespace rl::taxi {

namespace {

// The index of (row, col) among R, G, Y, B, or kLocations when it is none.
uint32_t location_at(uint32_t row, uint32_t col) {
  for (uint32_t i = 0; i < kLocations; ++i)
    if (kLocs[i][0] == row && kLocs[i][1] == col) return i;
  return kLocations;
}

// One step of Gymnasium's rules from (row, col, passenger, destination).
Outcome rule(const Decoded& d, uint32_t action) {
  uint32_t row = d.row, col = d.col, passenger = d.passenger;
  double reward = -1.0;  // every step, unless a pickup or drop-off says otherwise
  bool terminated = false;
  const uint32_t here = location_at(d.row, d.col);
  switch (action) {
    case South:  // no walls between rows: only the edge stops the taxi
      row = d.row + 1 < kRows ? d.row + 1 : d.row;
      break;
    case North:
      row = d.row > 0 ? d.row - 1 : d.row;
      break;
    case East:  // the map character right of the cell: ':' open, '|' wall
      if (kMap[1 + d.row][2 * d.col + 2] == ':') col = d.col + 1;
      break;
    case West:
      if (kMap[1 + d.row][2 * d.col] == ':') col = d.col - 1;
      break;
    case Pickup:
      if (d.passenger < kInTaxi && here == d.passenger)
        passenger = kInTaxi;
      else
        reward = -10.0;  // no passenger waiting here
      break;
    case Dropoff:
      if (d.passenger == kInTaxi && here == d.destination) {
        passenger = d.destination;
        terminated = true;
        reward = 20.0;
      } else if (d.passenger == kInTaxi && here < kLocations) {
        passenger = here;  // the passenger gets out at another R/G/Y/B (reward -1)
      } else {
        reward = -10.0;
      }
      break;
    default:
      break;
  }
  return {encode(row, col, passenger, d.destination), reward, terminated};
}

}  // namespace

Dynamics::Dynamics() {
  uint32_t n = 0;
  for (uint32_t s = 0; s < kStates; ++s) {
    const Decoded d = decode(s);
    if (d.passenger < kInTaxi && d.passenger != d.destination) initial_[n++] = s;
    for (uint32_t a = 0; a < kActions; ++a) table_[s * kActions + a] = rule(d, a);
  }
}

}  // namespace rl::taxi
