#include "model/forces.hpp"

#include <cmath>

namespace whirl {

namespace {

CoilClip clip_of(double current, const Saturation& saturation) {
  if (!saturation.enabled) return CoilClip::none;
  if (current <= 0.0) return CoilClip::low;
  if (current >= saturation.i_max) return CoilClip::high;
  return CoilClip::none;
}

}  // namespace

double proportional_gain(const ControllerGains& gains, double Omega, double tau) {
  return proportional_gain_at(gains, time_varying(gains.kind) ? std::cos(Omega * tau) : 1.0);  // PD: no cosine
}

ControlCurrents control_currents(const ControllerGains& gains, double Omega, double tau, const State& s) {
  return control_currents(gains, proportional_gain(gains, Omega, tau), s);
}

ForceMode force_mode_at(const RotorParams& rotor, const ControlCurrents& currents, const State& s) {
  ForceMode mode;
  mode.set_contact(penetration(rotor, s) > 0.0);
  const auto coils = coil_currents(currents);
  for (int k = 0; k < 4; ++k) mode.set_coil(k, clip_of(coils[k], rotor.saturation));
  return mode;
}

Eigen::Matrix<double, 2, 4> magnet_force_jacobian(const RotorParams& rotor, const ControllerGains& gains,
                                                  const ControlCurrents& currents, const State& s,
                                                  const ForceMode& mode) {
  const auto raw = coil_currents(currents);
  const double x = s[0], y = s[1];
  // Per coil: value F = ¼(a/g)², and dF/d(position) and dF/d(velocity) along its own axis.
  // a1 = 1 + Kp q + d q' (da = (Kp, d)), gap 1 + q; a2 = 1 − Kp q − d q' (da = (−Kp, −d)), gap 1 − q.
  struct CoilDerivative {
    double F, dq, dv;
  };
  auto coil = [&](int k, double q) -> CoilDerivative {
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;  // x1/y1: +, x2/y2: −
    const double a = detail::clipped(raw[k], mode.coil(k), rotor.saturation.i_max);
    const double g = 1.0 + sign * q;
    const bool linear = mode.coil(k) == CoilClip::none;
    const double da_dq = linear ? sign * currents.Kp : 0.0;
    const double da_dv = linear ? sign * gains.d : 0.0;
    const double ratio = a / g;
    // dF = ½ (a/g) (da·g − a·dg) / g²,  dg/dq = sign
    return {0.25 * ratio * ratio, 0.5 * ratio * (da_dq * g - a * sign) / (g * g), 0.5 * ratio * da_dv / g};
  };
  const CoilDerivative x1 = coil(coil_x1, x), x2 = coil(coil_x2, x);
  const CoilDerivative y1 = coil(coil_y1, y), y2 = coil(coil_y2, y);
  const double alpha = rotor.alpha;
  Eigen::Matrix<double, 2, 4> J;
  // Fx = F2x − F1x + α x (F1y + F2y)
  J(0, 0) = x2.dq - x1.dq + alpha * (y1.F + y2.F);
  J(0, 1) = alpha * x * (y1.dq + y2.dq);
  J(0, 2) = x2.dv - x1.dv;
  J(0, 3) = alpha * x * (y1.dv + y2.dv);
  // Fy = F2y − F1y + α y (F1x + F2x)
  J(1, 0) = alpha * y * (x1.dq + x2.dq);
  J(1, 1) = y2.dq - y1.dq + alpha * (x1.F + x2.F);
  J(1, 2) = alpha * y * (x1.dv + x2.dv);
  J(1, 3) = y2.dv - y1.dv;
  return J;
}

Vec2 contact_force(const RotorParams& rotor, const State& s) {
  return contact_force(rotor, s, penetration(rotor, s) > 0.0);
}

Eigen::Matrix2d contact_force_jacobian(const RotorParams& rotor, const State& s, bool engaged) {
  if (!engaged) return Eigen::Matrix2d::Zero();
  const double x = s[0], y = s[1];
  const double r = std::sqrt(x * x + y * y);
  const double f = rotor.Kc * (1.0 - rotor.clearance / r);
  const double df = rotor.Kc * rotor.clearance / (r * r * r);  // d f / d x = df·x
  const double mu = rotor.mu;
  const Eigen::Vector2d direction(-x + mu * y, -y - mu * x);
  Eigen::Matrix2d J;
  J << -f, f * mu, -f * mu, -f;
  J += direction * Eigen::RowVector2d(df * x, df * y);
  return J;
}

}  // namespace whirl
