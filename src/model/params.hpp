// What a study says about the rotor and its controller, in the paper's nondimensional form (docs/model.md).
// Built once by the study loader, validated, and shared read-only by every integrator and analysis.
#pragma once

#include <stdexcept>
#include <string>

namespace whirl {

// Amplifier saturation: each coil current (1 ∓ i) is clipped to [0, i_max] before squaring.
struct Saturation {
  bool enabled = false;
  double i_max = 3.0;
};

struct RotorParams {
  double U = 0.2;          // imbalance eccentricity / g0
  double Kc = 0.2;         // auxiliary-bearing contact stiffness k / (m ω_n²)
  double mu = 0.3;         // Coulomb friction coefficient of the auxiliary bearing
  double clearance = 0.5;  // c, auxiliary-bearing radial clearance / g0
  double alpha = 0.15;     // α, geometric coupling between the x and y magnet pairs
  double W = 0.0;          // gravity g / (g0 ω_n²), acts along −y
  Saturation saturation;
};

enum class ControllerKind { pd, tvs };

// PD uses p; TVS uses Kp(τ) = P1 + P2 cos Ωτ. Both use the derivative gain d.
struct ControllerGains {
  ControllerKind kind = ControllerKind::pd;
  double p = 1.255;
  double P1 = 1.80;
  double P2 = 0.05;
  double d = 0.045;

  // The time-average of Kp: p for PD, P1 for TVS.
  double mean_gain() const { return kind == ControllerKind::pd ? p : P1; }
};

// Nondimensional stiffness left after the magnets' negative stiffness: k = Kp − 1 − α/2 (linearised, docs/model.md).
inline double linear_stiffness(const RotorParams& rotor, double Kp) { return Kp - 1.0 - rotor.alpha / 2.0; }

// A parameter that makes no physical sense; the message names the parameter and its value. The parts are kept
// apart, so that the study loader can point at the key in the file and quote the value as the user wrote it.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, double value, std::string requirement);
  const std::string& key() const { return key_; }  // "model.clearance", "controller.P1"
  double value() const { return value_; }
  const std::string& requirement() const { return requirement_; }  // "in (0, 1)", "≥ 0", "finite"

 private:
  std::string key_;
  double value_;
  std::string requirement_;
};

// Throw ParameterError for the first parameter that is non-finite or out of range. Keys use the study
// file's names (model.U, controller.P1, …) so the loader can point at the line.
void validate(const RotorParams& rotor);
void validate(const RotorParams& rotor, const ControllerGains& gains);

const char* to_string(ControllerKind kind);

}  // namespace whirl
