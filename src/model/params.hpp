// What a study says about the rotor and its controller, in the paper's nondimensional form (docs/model.md).
// Built once by the study loader, validated, and shared read-only by every integrator and analysis.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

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

// Every `switch` on the kind lives in src/model, without a default: -Wswitch then lists each place a new
// kind must be added. Other layers ask the functions below instead of comparing kinds.
enum class ControllerKind { pd, tvs };

// PD uses p; TVS uses Kp(τ) = P1 + P2 cos Ωτ. Both use the derivative gain d.
struct ControllerGains {
  ControllerKind kind = ControllerKind::pd;
  double p = 1.255;
  double P1 = 1.80;
  double P2 = 0.05;
  double d = 0.045;

  // The time-average of Kp: p for PD, P1 for TVS.
  double mean_gain() const {
    switch (kind) {
      case ControllerKind::pd: return p;
      case ControllerKind::tvs: return P1;
    }
    return P1;  // not reached: every kind is a case
  }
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

const char* to_string(ControllerKind kind);  // the study's name: "pd", "tvs"
// The kind in words, for a reader: "proportional-derivative", "time-varying stiffness".
const char* kind_description(ControllerKind kind);
// Whether Kp varies over a forcing period (TVS): the Mathieu check and the modulation's harmonics apply.
bool time_varying(ControllerKind kind);
// The amplitude of Kp's modulation: P2 for TVS, 0 for PD.
double modulation_amplitude(const ControllerGains& gains);
// The largest |Kp| over a period: |p| for PD, |P1| + |P2| for TVS.
double peak_gain_magnitude(const ControllerGains& gains);

struct StudyGain {   // one gain as the study names it
  const char* name;  // "p", "P1", "P2", "d"
  double value;
};
// The gains a study gives this kind, in the study's order: p, d for PD; P1, P2, d for TVS.
std::vector<StudyGain> study_gains(const ControllerGains& gains);

}  // namespace whirl
