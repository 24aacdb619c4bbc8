#include <vehicle/vehicle_params.hpp>

namespace rl::vehicle {

void validate(const VehicleParams& p, std::string_view plugin) {
  kVehicleSchema.check(p, plugin);
  // With combined slip, an axle's longitudinal share m a_x F_Z/(m g) must stay
  // below its friction limit mu F_Z, i.e. a_x < mu g.
  if (p.combined_slip && p.max_accel >= p.mu * p.g)
    sdk::bad_param(plugin, "max_accel", p.max_accel,
                   "uses up all tyre friction (mu g = " + sdk::format_number(p.mu * p.g) +
                       " m/s^2); with combined_slip it must be below mu * g");
}

}  // namespace rl::vehicle
