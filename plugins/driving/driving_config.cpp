#include "driving_config.hpp"

#include <cmath>
#include <string>

namespace rl::driving {

void validate(const DrivingConfig& c) {
  DrivingConfig::schema.check(c, "driving");
  vehicle::validate(c, "driving");
  if (c.max_lateral_error >= c.radius)
    sdk::bad_param("driving", "max_lateral_error", c.max_lateral_error,
                   "must be smaller than radius (" + sdk::format_number(c.radius) + " m)");
  if (c.max_speed_error >= c.u_exp)
    sdk::bad_param("driving", "max_speed_error", c.max_speed_error,
                   "must be smaller than u_exp (" + sdk::format_number(c.u_exp) +
                       " m/s; the model needs u > 0)");
  if (c.initial_state) {
    const auto& s = *c.initial_state;
    if (s.size() != 5)
      sdk::bad_param("driving", "initial_state", std::to_string(s.size()) + " numbers",
                     "it needs 5: [rho - radius, psi, u - u_exp, v, omega]");
    if (!(std::abs(s[0]) < c.max_lateral_error) || !(std::abs(s[1]) < c.max_heading_error) ||
        !(std::abs(s[2]) < c.max_speed_error) || !std::isfinite(s[3]) || !std::isfinite(s[4])) {
      std::string text = "[";
      for (size_t i = 0; i < 5; ++i) text += (i > 0 ? ", " : "") + sdk::format_number(s[i]);
      sdk::bad_param("driving", "initial_state", text + "]",
                     "must start in the lane: |rho - radius| < max_lateral_error, |psi| < "
                     "max_heading_error, |u - u_exp| < max_speed_error, finite v and omega");
    }
  }
}

}  // namespace rl::driving
