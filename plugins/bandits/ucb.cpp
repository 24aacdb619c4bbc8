#include "ucb.hpp"

namespace rl::bandits {

Ucb::Ucb(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
         const sdk::Host&, uint64_t seed)
    : BanditAgent("ucb", observation, action, seed),
      config_(UcbConfig::schema.read(params, "ucb")),
      q_(k_, 0.0),
      n_(k_, 0.0),
      bound_(k_, 0.0) {}

void Ucb::start_run() {
  q_.assign(k_, 0.0);
  n_.assign(k_, 0.0);
}

}  // namespace rl::bandits
