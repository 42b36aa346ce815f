#include "report/figure_captions.hpp"

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

// What every caption of a detail speed ends with: where the orbit was taken and at which parameters.
std::string detail_tail(const DetailFacts& d) {
  return d.label + " at Ω = " + omega_text(d.omega, d.units) + " (" + d.response_class.label() + "), after " +
         std::to_string(d.transient_periods) + " transient periods from the initial state; " + d.params + ".";
}

std::string strike_from(const StrikeFacts& s) {
  return s.periods_skipped > 0 ? "over the last forcing periods before the strike (" +
                                     std::to_string(s.periods_skipped) + " earlier periods not drawn)"
                               : "from the initial state at τ = 0";
}

std::string strike_tail(const StrikeFacts& s) {
  return s.label + " at Ω = " + omega_text(s.omega, s.units) +
         ", started from the initial state; the run meets the strike test (|x| or |y| ≥ " +
         length_text(0.98, s.units, 2) + ", the rotor on the pole face) at τ = " + time_text(s.strike_tau, s.units, 2) +
         ", so there is no steady orbit, spectrum or Poincaré map. " + s.params + ".";
}

std::string plane_text(PoincarePlane plane) {
  switch (plane) {
    case PoincarePlane::x_y: return "(x, y)";
    case PoincarePlane::x_xdot: return "(x, x′), x′ = dx/dτ";
    case PoincarePlane::both: return "(a) (x, y) and (b) (x, x′), x′ = dx/dτ";
  }
  return "(x, y)";
}

}  // namespace

std::string bifurcation_caption(const SweepFacts& s, SectionCoordinate coordinate) {
  std::string text = s.label + ": stroboscopic section " + to_string(coordinate) + "(τ_k), τ_k = 2πk/Ω, against Ω (" +
                     std::to_string(s.speeds) + " speeds, " + to_string(s.direction) + "ward continuation sweep, " +
                     std::to_string(s.section_points) +
                     " section points per speed after the transient), coloured by response class";
  if (s.onset) text += "; dotted line: onset of non-synchronous response at Ω = " + speed_text(*s.onset, s.units, 4);
  if (s.continued)
    text += "; lines: the period-1 orbit continued by pseudo-arclength, solid where stable, dashed where unstable";
  if (s.doubled) text += ", and the period-2 branch off its period doubling (dash-dot stable, dotted unstable)";
  return text + ". " + s.params + ".";
}

std::string multipliers_caption(const SweepFacts& s) {
  std::string text = s.label +
                     ": largest |Floquet multiplier| of the Newton-refined period-n orbit at each speed of the " +
                     to_string(s.direction) + "ward sweep (gaps: no stable periodic orbit)";
  if (s.continued_points)
    text +=
        "; continued past the onset along the period-1 branch by pseudo-arclength, through |μ| = 1 at the "
        "bifurcation";
  return text + ". " + s.params + ".";
}

std::string mathieu_caption(const std::string& label, double P1, double d, double alpha, double P2) {
  return label + ": stability of the linearised contact-free system (damped Mathieu equation) over Ω × P2 at P1 = " +
         decimal_text(P1) + ", d = " + decimal_text(d) + ", α = " + decimal_text(alpha) +
         "; shaded: largest |Floquet multiplier| > 1; line: the study's P2 = " + decimal_text(P2) + ".";
}

std::string orbit_caption(const DetailFacts& d, std::size_t periods) {
  return "Whirl orbit y against x over the last " + std::to_string(periods) +
         " forcing periods, with the auxiliary-bearing clearance circle r = c and the pole face r = 1; dots: section "
         "points. " +
         detail_tail(d);
}

std::string spectrum_caption(const DetailFacts& d, int periods) {
  return "Power spectrum of x(τ) (Hann window, " + std::to_string(periods) +
         " forcing periods, one-sided power in dB of the mean square) against ω/ω_n; peaks labelled as multiples of "
         "Ω. " +
         detail_tail(d);
}

std::string full_spectrum_caption(const DetailFacts& d) {
  return "Full spectrum of x + i·y: forward whirl at positive, backward whirl at negative ω/ω_n. " + detail_tail(d);
}

std::string poincare_caption(const DetailFacts& d, std::size_t points, PoincarePlane plane) {
  return "Poincaré map: " + std::to_string(points) + " stroboscopic section points " + plane_text(plane) +
         " at τ_k = 2πk/Ω. " + detail_tail(d);
}

std::string orbit_3d_caption(const std::string& label, double omega, std::size_t periods, const std::string& params,
                             const std::optional<PhysicalUnits>& units) {
  return label + ": the whirl orbit unrolled along τ over the last " + std::to_string(periods) +
         " forcing periods at Ω = " + omega_text(omega, units) + ". " + params + ".";
}

std::string undrawn_detail_note(const std::string& label, double omega, const ResponseClass& response_class,
                                const std::string& evidence, bool strike, const std::optional<PhysicalUnits>& units) {
  return label + " at Ω = " + omega_text(omega, units) + ": " + response_class.label() + " (" + evidence +
         "); no steady orbit, spectrum or Poincaré map to draw" +
         (strike ? ": the orbit up to the strike and r(τ) show what happens instead." : ".");
}

std::string strike_orbit_caption(const StrikeFacts& s) {
  return "Whirl orbit y against x " + strike_from(s) +
         " up to the strike, with the auxiliary-bearing clearance circle r = c and the pole face r = 1; dot: the last "
         "sample before the strike. " +
         strike_tail(s);
}

std::string strike_radius_caption(const StrikeFacts& s) {
  return "Orbit radius r(τ) and max(|x|, |y|) " + strike_from(s) +
         " against the clearance c and the strike level 0.98; dashed vertical: the strike time. " + strike_tail(s);
}

std::string cascade_caption(const std::string& label, std::size_t speeds, const std::string& params) {
  return label + ": cascade of power spectra of x (dB) against ω/ω_n, one per speed (" + std::to_string(speeds) +
         " speeds continued from the upward sweep; speeds where the rotor struck the stator are black strips on the "
         "floor); the red line marks ω = Ω; the frequency axis ends past the highest content. " +
         params + ".";
}

std::string waterfall_caption(const std::string& label, std::size_t speeds, int levels, double dynamic_range_db,
                              const std::string& params) {
  return label + ": full spectra of x + i·y against Ω (" + std::to_string(speeds) +
         " speeds continued from the upward sweep), power in " + std::to_string(levels) + " levels of " +
         decimal_text(dynamic_range_db / levels) +
         " dB; forward whirl above, backward whirl below ω = 0; dashed: ω = ±Ω; hatched: the rotor struck the "
         "stator. The vector companion of the 3D cascade. " +
         params + ".";
}

std::string compare_bifurcation_caption(const std::string& params, std::optional<LineStyle> onset_style) {
  return "Bifurcation diagrams of every controller on one speed axis (section x against Ω, upward sweeps" +
         (onset_style ? std::string(", onsets ") + style_word(*onset_style) : std::string()) + "). " + params + ".";
}

std::string regimes_caption(const std::vector<Direction>& directions, bool paper_intervals, const std::string& params) {
  return "Response class against Ω for every controller and sweep direction (rows in study order: " +
         (directions.size() > 1 ? std::string("up then down") : std::string(to_string(directions.front()))) +
         " per controller, ↑ upward, ↓ downward sweep), onsets marked" +
         (paper_intervals ? "; the bar above a band: the paper's stated intervals" : "") + ". " + params + ".";
}

std::string contact_caption(const std::string& params) {
  return "Contact metrics against Ω over the recorded periods of the upward sweeps: (a) the largest orbit radius (the "
         "clearance c dashed) and (b) the fraction of time in contact with the auxiliary bearing; gaps: the rotor "
         "struck the stator. " +
         params + ".";
}

std::string basins_caption(const std::string& label, int starts, double position_radius, double velocity_bound,
                           bool onset, bool paper_onset, const std::string& params) {
  std::string marks;
  if (onset) marks = "our onset (upward sweep) dotted";
  if (paper_onset) marks += std::string(marks.empty() ? "" : ", ") + "the paper's onset dashed";
  return label + ": the fraction of " + std::to_string(starts) + " starts per speed (positions r ≤ " +
         fixed(position_radius, 2) + ", velocities |v| ≤ " + fixed(velocity_bound, 2) +
         ") that reach each attractor, stacked; the strikes at the bottom. Attractors of one class at one speed are "
         "told apart by radius, the larger lighter. Where a safe layer is present the machine can run there, however "
         "the sweep arrived" +
         (marks.empty() ? std::string() : "; " + marks) + ". " + params + ".";
}

std::string basin_slice_caption(const std::string& label, double omega, int starts, double radius, double velocity,
                                const std::string& params, const std::optional<PhysicalUnits>& units) {
  const std::string panels =
      velocity > 0.0 ? " (a) at rest and (b) with (x′, y′) = (0, " + decimal_text(velocity) + ")," : " at rest";
  return label + " at Ω = " + speed_text(omega, units, 3) + ": each of " + std::to_string(starts) +
         " starts in the disc r ≤ " + fixed(radius, 2) + panels +
         " coloured by the attractor it reaches (the clearance circle dashed). " + params + ".";
}

std::string runup_caption(const std::string& label, bool coast_down, const std::string& params) {
  return label +
         ": the largest radius in each forcing period of every ramp of the study's [[runup]] tables against "
         "the speed Ω(τ) at its start (one line per rate, darker the slower" +
         std::string(coast_down ? "; solid: run-up, dashed ↓: coast-down" : "") +
         "; a square: the stator strike that ended it), over the largest radius of the report's own steady sweeps "
         "(grey discs upward, dark triangles downward; gaps: struck the stator), the clearance c dashed. " +
         params + ".";
}

std::string runup_spectrogram_caption(const std::string& label, const std::string& ramp, const std::string& rate,
                                      const std::string& from, const std::string& to, int min_periods, int max_periods,
                                      int levels, double range_db, const std::string& params) {
  return label + ": short-time full spectra of x + i·y along its slowest " + ramp + " (dΩ/dτ = " + rate +
         ", Ω = " + from + " → " + to +
         "), forward whirl above zero and backward below. Each column is a window of N forcing periods read at its "
         "middle speed, N = Ω/√(2π dΩ/dτ) within " +
         std::to_string(min_periods) + "–" + std::to_string(max_periods) +
         " (the frequency resolution Ω/N equals the speed change across the window), a new window every quarter "
         "window; colour in " +
         std::to_string(levels) + " levels of " + decimal_text(range_db / levels) +
         " dB down from the strongest line (dB re g₀², below that white); dotted: ω = nΩ for the orders the legend "
         "lists (−3Ω: magnets that act on each axis alone give a circular orbit a backward third harmonic). " +
         params + ".";
}

std::string drop_orbit_caption(const std::string& label, const std::string& omega, const std::string& tau_drop,
                               bool bias_on, double W, const std::string& settled, const std::string& params) {
  return label + " dropped at Ω = " + omega + ": at τ_d = " + tau_drop + " the " +
         (bias_on ? "control current is cut (the bias stays on)" : "control and bias currents are cut") +
         " and the rotor falls under W = " + decimal_text(W) +
         " onto the auxiliary bearing; its orbit in the clearance circle (dashed) coloured from early (dark) to late "
         "(light), the settled state " +
         settled + ". " + params + ".";
}

std::string drop_time_caption(const std::string& label, const std::string& omega, const std::string& tau_drop,
                              const std::string& params) {
  return label + " dropped at Ω = " + omega +
         ": the radius r(τ) against the clearance c (dashed) and the normal "
         "contact force against τ, the drop at τ_d = " +
         tau_drop + " marked. " + params + ".";
}

std::string compare_multipliers_caption(const std::string& params) {
  return "Largest |Floquet multiplier| of the refined periodic orbit against Ω for every controller (upward "
         "sweeps). " +
         params + ".";
}

std::string sensitivity_caption(const std::vector<std::string>& lifted, int harmonics) {
  std::string text =
      "Sensitivity |S(jω)| = |1/(1 + G C)| of each controller's loop linearised about the centre (plant "
      "1/(s² − (1 + α/2)), law Kp + d s with the mean gain), against the ISO 14839-3 zone limits.";
  for (const std::string& label : lifted)
    text += " The dash-dotted curve is " + label +
            "'s harmonic (lifted) sensitivity, its largest singular value over ±" + std::to_string(harmonics) +
            " harmonics, at the sweep speed where its peak is largest.";
  return text;
}

std::string loads_caption(const std::string& limit_style) {
  return "Bearing loads against speed: the peak demanded coil current along the main sweep (lines, over a short run "
         "from each speed's first section point) and at each detail speed (markers), with the amplifier's limit "
         "model.saturation.i_max " +
         limit_style +
         "; and the peak auxiliary-bearing contact force Kc (r − c) √(1 + μ²) along the main sweep (lines, from each "
         "speed's largest radius; gaps: struck the stator) and at the detail speeds (markers, from the time series).";
}

std::string currents_caption(const std::string& label, double omega, int periods,
                             const std::optional<PhysicalUnits>& units) {
  return "The demanded coil currents 1 ∓ i_x, 1 ∓ i_y of " + label + " at Ω = " + omega_text(omega, units) +
         " over the last " + std::to_string(periods) +
         " recorded forcing periods (before any clipping), with 0 and i_max: a unipolar amplifier gives only currents "
         "in between.";
}

const char* style_word(LineStyle style) {
  switch (style) {
    case LineStyle::solid: return "solid";
    case LineStyle::dashed: return "dashed";
    case LineStyle::dotted: return "dotted";
    case LineStyle::dash_dot: break;
  }
  return "dash-dotted";
}

std::string map_caption(const MapFacts& m) {
  std::string text = m.label + ": the response class over Ω × " + m.key + " (" + std::to_string(m.values) + " values " +
                     decimal_text(m.value_from) + "–" + decimal_text(m.value_to) + ", " + std::to_string(m.speeds) +
                     " speeds each, one continuation chain per value and direction); black: the rotor struck the "
                     "stator; lines: the onset of non-synchronous whirl, bisected to " +
                     decimal_text(m.onset_tol);
  std::string lines;
  for (const auto& [direction, style] : m.onset_lines)
    lines += (lines.empty() ? "" : ", ") + std::string(style_word(style)) + " " + to_string(direction);
  if (!lines.empty()) text += " (" + lines + ")";
  if (m.natural_frequency) text += "; dash-dotted: the contact-free natural frequency √(gain − 1 − α/2)";
  if (m.mathieu_unstable)
    text += "; yellow veil: Mathieu-unstable cells (contact-free, linearised)";
  else if (m.mathieu_checked)
    text += "; no cell is Mathieu-unstable (contact-free, linearised)";
  return text + ". " + m.gains + ".";
}

}  // namespace whirl
