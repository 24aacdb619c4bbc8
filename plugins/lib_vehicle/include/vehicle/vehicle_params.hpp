// Parameters of the vehicle and the road, shared by the `driving` environment
// and the `lqr` agent: one set of schema rows (kVehicleRows) over the base
// struct VehicleParams that both plugins' Configs inherit, so the same names,
// bounds, docs and defaults in both.
#pragma once

#include <numbers>
#include <rl/sdk.hpp>
#include <string_view>

namespace rl::vehicle {

struct VehicleParams {
  // Road and task.
  double radius;  // m, centre line of the circular road
  double u_exp;   // m/s, expected longitudinal speed
  double dt;      // s, one environment step
  // Vehicle (single-track "bicycle" model).
  double m;     // kg
  double i_zz;  // kg m^2, yaw inertia
  double a;     // m, front axle to centre of mass
  double b;     // m, rear axle to centre of mass
  double c_1;   // N/rad, front cornering stiffness
  double c_2;   // N/rad, rear cornering stiffness
  double mu;    // tyre-road friction coefficient
  double g;     // m/s^2
  bool combined_slip;
  // Action scaling: action in [-1, 1]^2 -> (delta, a_x).
  double max_steer_deg;  // the parameter max_steer, in degrees (max_steer() in rad)
  double max_accel;      // m/s^2

  // The steering angle at action[0] = 1, in rad.
  double max_steer() const { return max_steer_deg * std::numbers::pi / 180.0; }
  // Static axle loads.
  double f_z1() const { return m * g * b / (a + b); }
  double f_z2() const { return m * g * a / (a + b); }
};

// The schema rows of the parameters above (names as in the scenario file).
inline constexpr auto kVehicleRows = sdk::rows(
    sdk::param("radius", &VehicleParams::radius, 100.0)
        .min(5.0)
        .doc("Radius of the circular road's centre line in m; the car drives counter-clockwise."),
    sdk::param("u_exp", &VehicleParams::u_exp, 15.0)
        .range(1.0, 60.0)
        .doc("Expected longitudinal speed in m/s."),
    sdk::param("dt", &VehicleParams::dt, 0.05)
        .range(1e-4, 1.0)
        .doc("Time step of one environment step (and of the LQR's discretisation) in s."),
    sdk::param("m", &VehicleParams::m, 1500.0).min(1.0).doc("Vehicle mass in kg."),
    sdk::param("i_zz", &VehicleParams::i_zz, 2420.0)
        .min(1.0)
        .doc("Yaw moment of inertia in kg m^2."),
    sdk::param("a", &VehicleParams::a, 1.14)
        .min(0.05)
        .doc("Distance from the front axle to the centre of mass in m."),
    sdk::param("b", &VehicleParams::b, 1.40)
        .min(0.05)
        .doc("Distance from the rear axle to the centre of mass in m."),
    sdk::param("c_1", &VehicleParams::c_1, 88000.0)
        .min(100.0)
        .doc("Front axle cornering stiffness C_1 in N/rad."),
    sdk::param("c_2", &VehicleParams::c_2, 95000.0)
        .min(100.0)
        .doc("Rear axle cornering stiffness C_2 in N/rad."),
    sdk::param("mu", &VehicleParams::mu, 1.0)
        .range(0.05, 3.0)
        .doc("Tyre-road friction coefficient."),
    sdk::param("g", &VehicleParams::g, 9.81).min(0.1).doc("Gravitational acceleration in m/s^2."),
    sdk::param("combined_slip", &VehicleParams::combined_slip, true)
        .doc("Shrink each axle's available lateral friction by its share of the longitudinal "
             "force."),
    sdk::param("max_steer", &VehicleParams::max_steer_deg, 20.0)
        .range(0.1, 60.0)
        .doc("Steering angle at action[0] = 1, in degrees."),
    sdk::param("max_accel", &VehicleParams::max_accel, 1.0)
        .min(0.01)
        .doc("Longitudinal acceleration at action[1] = 1, in m/s^2."));

// The vehicle's rows alone: VehicleParams with every default (for tests and
// the model's own users), and its checks.
inline constexpr auto kVehicleSchema = sdk::schema<VehicleParams>(kVehicleRows);

// Checks each parameter against its row, then the rules between them; throws
// rl::sdk::invalid_argument naming `plugin` and the parameter.
void validate(const VehicleParams& p, std::string_view plugin);

}  // namespace rl::vehicle
