// The operating envelope: for each controller and sweep direction, the speed bands where the rotor runs
// synchronously, where it whirls non-synchronously, and where it strikes the stator — what a designer
// reads off a bifurcation study — and the bands where the two sweep directions disagree (hysteresis).
// Computed from the sweep grid alone; no band is stated that the run did not produce.
#pragma once

#include <string>
#include <vector>

#include "analysis/sweep.hpp"

namespace whirl {

// The three regimes a machine cares about; "struck" includes a diverged run (the rotor left the gap).
enum class Regime { synchronous, non_synchronous, struck };
const char* to_string(Regime regime);  // "synchronous", "non-synchronous", "struck-stator"

struct SpeedBand {              // a run of consecutive grid speeds in one regime
  double from = 0.0, to = 0.0;  // first and last grid speed of the run
  int speeds = 0;               // grid speeds in the run
};

struct DirectionEnvelope {  // filled by report/envelope.cpp, one per sweep direction
  Direction direction = Direction::up;
  double grid_step = 0.0;                                       // spacing of the sweep grid (0 for a single speed)
  std::vector<SpeedBand> synchronous, non_synchronous, struck;  // ascending Ω
  const std::vector<SpeedBand>& bands(Regime regime) const;
  // Total width of a regime's bands: each grid speed owns one grid step, so a single speed counts.
  double width(Regime regime) const;
  const SpeedBand* widest(Regime regime) const;  // nullptr when the regime does not occur
};

struct HysteresisBand {  // consecutive grid speeds where the up and down sweeps differ in regime
  double from = 0.0, to = 0.0;
  Regime up = Regime::synchronous, down = Regime::synchronous;
};

struct ControllerEnvelope {  // filled by report/envelope.cpp, one per controller
  std::string controller, label;
  std::vector<DirectionEnvelope> directions;  // in the study's sweep order
  std::vector<HysteresisBand> hysteresis;     // empty unless both directions were swept
  const DirectionEnvelope* direction(Direction d) const;
};

DirectionEnvelope direction_envelope(const ChainResult& chain);
// Both chains on the same grid (as a study sweeps them); bands of speeds whose regimes differ.
std::vector<HysteresisBand> hysteresis_bands(const ChainResult& up, const ChainResult& down);
ControllerEnvelope controller_envelope(const std::string& controller, const std::string& label,
                                       const std::vector<ChainResult>& chains);

}  // namespace whirl
