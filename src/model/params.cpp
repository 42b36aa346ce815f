#include "model/params.hpp"

#include <cmath>

#include "base/number_text.hpp"

namespace whirl {

namespace {

std::string describe(const std::string& key, double value, const std::string& requirement) {
  return key + " must be " + requirement + " (got " + full_precision_text(value) + ")";
}

void require_finite(const char* key, double value) {
  if (!std::isfinite(value)) throw ParameterError(key, value, "finite");
}

void require_non_negative(const char* key, double value) {
  require_finite(key, value);
  if (value < 0.0) throw ParameterError(key, value, "≥ 0");
}

}  // namespace

ParameterError::ParameterError(std::string key, double value, std::string requirement)
    : std::invalid_argument(describe(key, value, requirement)),
      key_(std::move(key)),
      value_(value),
      requirement_(std::move(requirement)) {}

void validate(const RotorParams& rotor) {
  require_non_negative("model.U", rotor.U);
  require_non_negative("model.Kc", rotor.Kc);
  require_non_negative("model.mu", rotor.mu);
  require_finite("model.clearance", rotor.clearance);
  // The auxiliary bearing must sit inside the magnet gap, or contact can never happen before the pole face.
  if (rotor.clearance <= 0.0 || rotor.clearance >= 1.0)
    throw ParameterError("model.clearance", rotor.clearance, "in (0, 1)");
  require_non_negative("model.alpha", rotor.alpha);
  require_non_negative("model.W", rotor.W);
  if (rotor.saturation.enabled) {
    require_finite("model.saturation.i_max", rotor.saturation.i_max);
    // Below the bias current (1) even the centred rotor's coils would be clipped.
    if (rotor.saturation.i_max <= 1.0)
      throw ParameterError("model.saturation.i_max", rotor.saturation.i_max, "> 1 (the bias current)");
  }
}

void validate(const RotorParams& rotor, const ControllerGains& gains) {
  validate(rotor);
  const double static_limit = 1.0 + rotor.alpha / 2.0;
  const std::string limit_text =
      "> 1 + alpha/2 = " + fixed(static_limit, 6) + " (otherwise the centred rotor is statically unstable)";
  require_non_negative("controller.d", gains.d);
  switch (gains.kind) {
    case ControllerKind::pd:
      require_finite("controller.p", gains.p);
      if (gains.p <= static_limit) throw ParameterError("controller.p", gains.p, limit_text);
      break;
    case ControllerKind::tvs:
      require_finite("controller.P1", gains.P1);
      require_finite("controller.P2", gains.P2);
      if (gains.P1 <= static_limit) throw ParameterError("controller.P1", gains.P1, limit_text);
      // P2 may be negative (a half-period phase shift), but the gain must stay positive all period.
      if (gains.P1 - std::abs(gains.P2) <= 0.0)
        throw ParameterError("controller.P2", gains.P2, "smaller in magnitude than P1 (Kp(τ) must stay > 0)");
      break;
  }
}

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::pd: return "pd";
    case ControllerKind::tvs: return "tvs";
  }
  return "tvs";  // not reached: every kind is a case
}

const char* kind_description(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::pd: return "proportional-derivative";
    case ControllerKind::tvs: return "time-varying stiffness";
  }
  return "time-varying stiffness";  // not reached
}

bool time_varying(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::pd: return false;
    case ControllerKind::tvs: return true;
  }
  return true;  // not reached
}

double modulation_amplitude(const ControllerGains& gains) {
  switch (gains.kind) {
    case ControllerKind::pd: return 0.0;
    case ControllerKind::tvs: return gains.P2;
  }
  return gains.P2;  // not reached
}

double peak_gain_magnitude(const ControllerGains& gains) {
  switch (gains.kind) {
    case ControllerKind::pd: return std::abs(gains.p);
    case ControllerKind::tvs: return std::abs(gains.P1) + std::abs(gains.P2);
  }
  return std::abs(gains.P1) + std::abs(gains.P2);  // not reached
}

std::vector<StudyGain> study_gains(const ControllerGains& gains) {
  switch (gains.kind) {
    case ControllerKind::pd: return {{"p", gains.p}, {"d", gains.d}};
    case ControllerKind::tvs: return {{"P1", gains.P1}, {"P2", gains.P2}, {"d", gains.d}};
  }
  return {};  // not reached
}

}  // namespace whirl
