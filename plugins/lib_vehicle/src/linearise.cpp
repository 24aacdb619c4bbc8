#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>
#include <vehicle/linearise.hpp>

namespace rl::vehicle {

Vector5 observation_of(const State& x, const VehicleParams& p) {
  Vector5 z;
  z << x.d_rho, x.psi, x.u - p.u_exp, x.v, x.omega;
  return z;
}

namespace {

State state_of(const Vector5& z, const VehicleParams& p) {
  State x;
  x.d_rho = z(0);
  x.psi = z(1);
  x.u = z(2) + p.u_exp;
  x.v = z(3);
  x.omega = z(4);
  return x;
}

Vector5 rhs(const BicycleModel& model, const Vector5& z, const Input& w) {
  const State dx = model.derivative(state_of(z, model.params()), model.hold(w, {}));
  Vector5 f;
  f << dx.d_rho, dx.psi, dx.u, dx.v, dx.omega;
  return f;
}

}  // namespace

LinearModel linearise(const VehicleParams& p, const SteadyState& ss) {
  const BicycleModel model(p);
  const Vector5 z0 = observation_of(ss.x, p);
  LinearModel lin;
  for (int j = 0; j < 5; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(z0(j)));
    Vector5 zp = z0, zm = z0;
    zp(j) += h;
    zm(j) -= h;
    lin.a.col(j) = (rhs(model, zp, ss.input) - rhs(model, zm, ss.input)) / (2.0 * h);
  }
  for (int j = 0; j < 2; ++j) {
    Input wp = ss.input, wm = ss.input;
    double& up = j == 0 ? wp.delta : wp.a_x;
    double& um = j == 0 ? wm.delta : wm.a_x;
    const double h = 1e-6 * std::max(1.0, std::abs(up));
    up += h;
    um -= h;
    lin.b.col(j) = (rhs(model, z0, wp) - rhs(model, z0, wm)) / (2.0 * h);
  }
  return lin;
}

LinearModel discretise(const LinearModel& c, double dt) {
  Eigen::Matrix<double, 7, 7> m = Eigen::Matrix<double, 7, 7>::Zero();
  m.topLeftCorner<5, 5>() = c.a * dt;
  m.topRightCorner<5, 2>() = c.b * dt;
  const Eigen::Matrix<double, 7, 7> e = m.exp();
  return {e.topLeftCorner<5, 5>(), e.topRightCorner<5, 2>()};
}

}  // namespace rl::vehicle
