// Every caption of the report's figures, from plain facts: what is plotted, how it was computed, at which
// parameters. The figures' code gathers the facts; the wording lives here and nowhere else, so two figures
// that say the same thing say it the same way.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "figure/builders.hpp"
#include "model/units.hpp"

namespace whirl {

// The sweep a controller's sweep figures show (its main chain).
struct SweepFacts {
  std::string label;  // "PD"
  Direction direction = Direction::up;
  std::size_t speeds = 0;              // speeds in the chain
  int section_points = 0;              // section points recorded per speed
  std::optional<double> onset;         // the refined onset of non-synchronous response, when found
  bool continued = false;              // the period-1 branch was continued by pseudo-arclength (stability pass ran)
  bool doubled = false;                // … and a period-2 branch followed off a period doubling
  bool continued_points = false;       // … and has points (the multiplier curve goes on past the onset)
  std::string params;                  // "U = 0.2, …, α = 0.1; PD p = 1.3, d = 0.05": the rotor and the gains
  std::optional<PhysicalUnits> units;  // with the study's [units]: the onset in rpm beside Ω
};

// One detail speed with a steady orbit: the tail every detail caption ends with.
struct DetailFacts {
  std::string label;  // "PD"
  double omega = 0;   // Ω
  ResponseClass response_class;
  int transient_periods = 0;
  std::string params;
  std::optional<PhysicalUnits> units;  // with the study's [units]: the speed in rpm beside Ω
};

// A line style in a caption: "solid", "dashed", "dotted", "dash-dotted". Captions that name a style take it from
// the series the figure draws (report_figures.cpp), never from a word written beside the builder.
const char* style_word(LineStyle style);

std::string bifurcation_caption(const SweepFacts& s, SectionCoordinate coordinate);
std::string multipliers_caption(const SweepFacts& s);
std::string mathieu_caption(const std::string& label, double P1, double d, double alpha, double P2);

std::string orbit_caption(const DetailFacts& d, std::size_t periods);
std::string spectrum_caption(const DetailFacts& d, int periods);
std::string full_spectrum_caption(const DetailFacts& d);
std::string poincare_caption(const DetailFacts& d, std::size_t points, PoincarePlane plane);
std::string orbit_3d_caption(const std::string& label, double omega, std::size_t periods, const std::string& params,
                             const std::optional<PhysicalUnits>& units = std::nullopt);

// A detail speed with no steady orbit (it struck the stator, or diverged): the page's note.
std::string undrawn_detail_note(const std::string& label, double omega, const ResponseClass& response_class,
                                const std::string& evidence, bool strike,
                                const std::optional<PhysicalUnits>& units = std::nullopt);
// The two figures of a struck detail speed; `periods_skipped` earlier forcing periods are not drawn.
struct StrikeFacts {
  std::string label;
  double omega = 0;
  double strike_tau = 0;
  int periods_skipped = 0;
  std::string params;
  std::optional<PhysicalUnits> units;  // with the study's [units]: rpm beside Ω, seconds beside τ
};
std::string strike_orbit_caption(const StrikeFacts& s);
std::string strike_radius_caption(const StrikeFacts& s);

std::string cascade_caption(const std::string& label, std::size_t speeds, const std::string& params);
std::string waterfall_caption(const std::string& label, std::size_t speeds, int levels, double dynamic_range_db,
                              const std::string& params);

// The comparison figures; `params` is the rotor's parameters only.
// `onset_style`: the style of the onset lines the figure draws (none drawn: not mentioned).
std::string compare_bifurcation_caption(const std::string& params, std::optional<LineStyle> onset_style);
std::string regimes_caption(const std::vector<Direction>& directions, bool paper_intervals, const std::string& params);
std::string contact_caption(const std::string& params);
// The attractor census's basin-fraction chart of one controller, and its basin slice at a detail speed.
std::string basins_caption(const std::string& label, int starts, double position_radius, double velocity_bound,
                           bool onset, bool paper_onset, const std::string& params);
// `velocity`: the second panel's y′ (0: one panel, at rest).
std::string basin_slice_caption(const std::string& label, double omega, int starts, double radius, double velocity,
                                const std::string& params, const std::optional<PhysicalUnits>& units = std::nullopt);
std::string compare_multipliers_caption(const std::string& params);
// The machine's figures (output/machine_figures.cpp): the ISO 14839-3 sensitivity, with the harmonic (lifted)
// sensitivity of the controllers labelled in `lifted` over ±`harmonics` harmonics; the bearing loads, the amplifier's
// limit drawn `limit_style` ("dashed", …); a detail speed's coil currents over its last `periods` forcing periods.
std::string sensitivity_caption(const std::vector<std::string>& lifted, int harmonics);
std::string loads_caption(const std::string& limit_style);
std::string currents_caption(const std::string& label, double omega, int periods,
                             const std::optional<PhysicalUnits>& units = std::nullopt);
// A controller's [[runup]] ramps over its sweeps (`coast_down`: one of them runs from high to low speed), and the
// [drop]'s orbit and time histories; `omega`, `tau_drop`, `W` as the drop ran, `bias_on` per drop.bias.
std::string runup_caption(const std::string& label, bool coast_down, const std::string& params);
// The spectrogram of one ramp: `ramp` is "run-up" or "coast-down", `rate` and the speeds already formatted
// (with units when the study has them); the window rule of analysis/runup.hpp's SpectrogramSettings.
std::string runup_spectrogram_caption(const std::string& label, const std::string& ramp, const std::string& rate,
                                      const std::string& from, const std::string& to, int min_periods, int max_periods,
                                      int levels, double range_db, const std::string& params);
std::string drop_orbit_caption(const std::string& label, const std::string& omega, const std::string& tau_drop,
                               bool bias_on, double W, const std::string& settled, const std::string& params);
std::string drop_time_caption(const std::string& label, const std::string& omega, const std::string& tau_drop,
                              const std::string& params);

// A [[map]]'s regime chart.
struct MapFacts {
  std::string label;  // the controller's
  std::string key;    // "controller.tvs.P2"
  std::size_t values = 0;
  double value_from = 0, value_to = 0;
  std::size_t speeds = 0;
  double onset_tol = 0;
  bool natural_frequency = false;  // the dash-dotted curve is drawn
  // The onset curves the figure draws, each with its style (from the figure's series).
  std::vector<std::pair<Direction, LineStyle>> onset_lines;
  bool mathieu_checked = false;   // the Mathieu veil was computed
  bool mathieu_unstable = false;  // … and some cell is unstable
  std::string gains;              // gains_text
};
std::string map_caption(const MapFacts& m);

}  // namespace whirl
