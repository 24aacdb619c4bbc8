#include <cmath>
#include <vehicle/bicycle_model.hpp>
#include <vehicle/fiala.hpp>

namespace rl::vehicle {

BicycleModel::BicycleModel(const VehicleParams& p) : p_(p), f_z1_(p.f_z1()), f_z2_(p.f_z2()) {}

BicycleModel::Held BicycleModel::hold(const Input& in, const Disturbance& d) const {
  Held h{};
  h.cos_delta = std::cos(in.delta);
  h.tan_delta = std::tan(in.delta);
  if (p_.combined_slip) {
    // Each axle carries the share F_Z / (m g) of m a_x.
    h.friction_1 = available_friction(p_.mu, f_z1_, in.a_x * f_z1_ / p_.g);
    h.friction_2 = available_friction(p_.mu, f_z2_, in.a_x * f_z2_ / p_.g);
  } else {
    h.friction_1 = p_.mu * f_z1_;
    h.friction_2 = p_.mu * f_z2_;
  }
  h.a_x = in.a_x;
  h.a_noise = d.a_noise;
  h.f_ramp = d.f_ramp;
  return h;
}

void BicycleModel::body_accelerations(double u, double v, double omega, const Held& h,
                                      double& u_dot, double& v_dot, double& omega_dot) const {
  // tan(alpha_1) = tan(atan(z) - delta) = (z - tan delta) / (1 + z tan delta);
  // a non-positive denominator means |alpha_1| >= pi/2: saturated, sign of z.
  const double z = (v + p_.a * omega) / u;
  const double den = 1.0 + z * h.tan_delta;
  const double f_y1 = den > 0.0 ? fiala_force_tan(p_.c_1, h.friction_1, (z - h.tan_delta) / den)
                                : -std::copysign(h.friction_1, z);
  const double f_y2 = fiala_force_tan(p_.c_2, h.friction_2, (v - p_.b * omega) / u);
  const double f_front = f_y1 * h.cos_delta;
  u_dot = h.a_x + h.a_noise + v * omega;
  v_dot = (f_front + f_y2 + h.f_ramp) / p_.m - u * omega;
  omega_dot = (p_.a * f_front - p_.b * f_y2) / p_.i_zz;
}

State BicycleModel::derivative(const State& x, const Held& h) const {
  const double s = std::sin(x.psi), c = std::cos(x.psi);
  const double rho = p_.radius + x.d_rho;
  State dx;
  dx.d_rho = -x.u * s - x.v * c;
  dx.theta = (x.u * c - x.v * s) / rho;
  dx.psi = x.omega - dx.theta;
  body_accelerations(x.u, x.v, x.omega, h, dx.u, dx.v, dx.omega);
  return dx;
}

namespace {

State axpy(const State& x, double k, const State& d) {
  return {x.d_rho + k * d.d_rho, x.psi + k * d.psi,     x.u + k * d.u,
          x.v + k * d.v,         x.omega + k * d.omega, x.theta + k * d.theta};
}

}  // namespace

State BicycleModel::step(const State& x0, const Input& in, const Disturbance& d, double dt,
                         int substeps) const {
  const Held held = hold(in, d);
  const double h = dt / substeps;
  State x = x0;
  for (int i = 0; i < substeps; ++i) {
    // Classical RK4: x + h/6 (k1 + 2 k2 + 2 k3 + k4).
    const State k1 = derivative(x, held);
    const State k2 = derivative(axpy(x, 0.5 * h, k1), held);
    const State k3 = derivative(axpy(x, 0.5 * h, k2), held);
    const State k4 = derivative(axpy(x, h, k3), held);
    x.d_rho += h / 6.0 * (k1.d_rho + 2.0 * k2.d_rho + 2.0 * k3.d_rho + k4.d_rho);
    x.psi += h / 6.0 * (k1.psi + 2.0 * k2.psi + 2.0 * k3.psi + k4.psi);
    x.u += h / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u);
    x.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    x.omega += h / 6.0 * (k1.omega + 2.0 * k2.omega + 2.0 * k3.omega + k4.omega);
    x.theta += h / 6.0 * (k1.theta + 2.0 * k2.theta + 2.0 * k3.theta + k4.theta);
  }
  return x;
}

TyreForces BicycleModel::tyre_forces(const State& x, const Input& in) const {
  const Held h = hold(in, {});
  TyreForces t{};
  t.alpha_1 = std::atan((x.v + p_.a * x.omega) / x.u) - in.delta;
  t.alpha_2 = std::atan((x.v - p_.b * x.omega) / x.u);
  t.friction_1 = h.friction_1;
  t.friction_2 = h.friction_2;
  t.f_y1 = fiala_force(p_.c_1, h.friction_1, t.alpha_1);
  t.f_y2 = fiala_force(p_.c_2, h.friction_2, t.alpha_2);
  return t;
}

}  // namespace rl::vehicle
