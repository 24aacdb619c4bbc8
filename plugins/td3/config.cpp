#include "config.hpp"

#include <string>

namespace rl::td3 {

void Config::validate() const {
  schema.check(*this, "td3");
  if (hidden.empty())
    sdk::bad_param("td3", "hidden", "[]", "give at least one hidden layer, e.g. [64, 64]");
  if (batch_size > buffer_size)
    sdk::bad_param("td3", "batch_size", std::to_string(batch_size),
                   "must not exceed buffer_size (" + std::to_string(buffer_size) + ")");
}

}  // namespace rl::td3
