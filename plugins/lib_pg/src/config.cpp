#include <rl/pg/config.hpp>
#include <string>

namespace rl::pg {

void PolicyGradientParams::validate(const char* agent) const {
  for (int width : hidden)
    if (width > 1 << 16)
      sdk::bad_param(agent, "hidden", std::to_string(width), "every layer needs 1 to 65536 units");
}

}  // namespace rl::pg
