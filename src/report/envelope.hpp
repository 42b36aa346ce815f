// The operating envelope: for each controller and sweep direction, the speed bands where the rotor runs
// synchronously, where it whirls non-synchronously, and where it strikes the stator — what a designer
// reads off a bifurcation study — and the bands where the two sweep directions disagree (hysteresis).
// Computed from the sweep grid alone; no band is stated that the run did not produce. With an attractor census the
// envelope also says what the machine does at each census speed, whatever the sweep's start rule.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/attractor_continuation.hpp"
#include "analysis/sweep.hpp"
#include "model/units.hpp"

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
  const SpeedBand* widest(Regime regime) const;  // the first of the widest; nullptr when the regime does not occur
};

struct HysteresisBand {  // consecutive grid speeds where the up and down sweeps differ in regime
  double from = 0.0, to = 0.0;
  Regime up = Regime::synchronous, down = Regime::synchronous;
};

// What the machine does, from the attractor census (docs/numerics.md): the census speeds grouped by verdict.
// Unlike the sweep's bands it does not depend on how a chain started.
struct CensusEnvelope {
  std::vector<EnvelopeBand> bands;  // ascending Ω, consecutive census speeds of one verdict
  int starts = 0;                   // sampled starts per speed
  double position_radius = 0.0, velocity_bound = 0.0;
  SafetyLimits limits;
  std::vector<double> speeds;             // the census speeds, ascending
  std::vector<EnvelopeVerdict> verdicts;  // one per speed
  // Runs of consecutive census speeds inside [from, to] where a safe attractor exists (safe or safe-if-reached):
  // only speeds the census ran, never the gaps between them.
  std::vector<SpeedBand> safe_within(double from, double to) const;
};

struct ControllerEnvelope {  // filled by report/envelope.cpp, one per controller
  std::string controller, label;
  std::vector<DirectionEnvelope> directions;  // in the study's sweep order
  std::vector<HysteresisBand> hysteresis;     // empty unless both directions were swept
  std::optional<CensusEnvelope> census;       // when the study has [attractors]
  const DirectionEnvelope* direction(Direction d) const;
};

DirectionEnvelope direction_envelope(const ChainResult& chain);
// Both chains on the same grid (as a study sweeps them); bands of speeds whose regimes differ.
std::vector<HysteresisBand> hysteresis_bands(const ChainResult& up, const ChainResult& down);
ControllerEnvelope controller_envelope(const std::string& controller, const std::string& label,
                                       const std::vector<ChainResult>& chains);
// The census bands of one verdict as text, "0.50–0.66, 1.52–2.00" ("—" when there are none; 2 decimals, 3 where
// 2 would make a band read X–X).
// With `units` each band has its rpm beside it: "0.50–0.66 (1,510–1,993 rpm)" (report/units_text.hpp).
std::string census_bands_text(const CensusEnvelope& census, EnvelopeVerdict verdict,
                              const std::optional<PhysicalUnits>& units = std::nullopt);
// A basin fraction with its interval in percent: "25% [16–37%]".
std::string basin_text(const BasinInterval& basin);
// The worst unsafe basin fraction over the safe-if-reached bands: "41% [29–54%] at Ω = 1.900", or "—".
std::string worst_unsafe_text(const CensusEnvelope& census, const std::optional<PhysicalUnits>& units = std::nullopt);
// For a sweep's struck bands: where the census finds a safe attractor inside them, "safe attractor coexists at
// 1.76–2.00" (empty when it finds none).
std::string coexisting_safe_text(const CensusEnvelope& census, const std::vector<SpeedBand>& struck,
                                 const std::optional<PhysicalUnits>& units = std::nullopt);

CensusEnvelope census_envelope(const std::vector<SpeedCensus>& speeds, const std::vector<EnvelopeBand>& bands,
                               const CensusSettings& settings, const SafetyLimits& limits);

}  // namespace whirl
