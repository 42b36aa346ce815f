// One builder per figure kind: plain input structs (filled by the report from analysis results) in,
// a Figure out. Response classes come typed (ResponseClass); their labels are only the legend text. A
// controller comes as its ControllerLook (the study's label, colour, dash and marker by study order). An empty title
// asks the builder for its default title — none under a journal preset, whose caption carries it; "-" asks for none.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/direction.hpp"
#include "analysis/response_class.hpp"
#include "figure/figure.hpp"
#include "figure/poincare_plane.hpp"
#include "figure/scene3d.hpp"  // CascadeSlice

namespace whirl {

// --- bifurcation diagram (paper figs. 3, 7) -------------------------------------------------------
struct BifurcationBranch {  // a run of one stability along a continued branch, in arc order
  std::vector<double> omega, value;
  bool stable = false;  // solid (stable) or dashed (unstable); a period-2 branch dash-dotted or dotted
  int period = 1;       // 1: the period-1 branch; 2: a branch off a period doubling
};
// "period-1 branch, unstable", …: its legend entry and its name in the figure's data file.
std::string branch_label(const BifurcationBranch& branch);
struct BifurcationMark {  // a located bifurcation of the continued branch
  double omega = 0;
  std::string name;  // "Neimark–Sacker", "period-doubling", …
};
// Which coordinate of the section points a bifurcation diagram plots.
enum class SectionCoordinate { x, y };
const char* to_string(SectionCoordinate coordinate);  // "x", "y"
int state_index(SectionCoordinate coordinate);        // its index in the state (x, y, x′, y′): 0, 1

struct BifurcationInput {
  ControllerLook controller;
  SectionCoordinate coordinate = SectionCoordinate::x;
  std::vector<double> omega;                  // one entry per section point
  std::vector<double> value;                  // the point's coordinate; NaN for speeds without points (struck-stator)
  std::vector<ResponseClass> response_class;  // one per point
  std::optional<double> onset;                // drawn as a dashed vertical line
  std::optional<Extent> zoom;                 // Ω range to show; unset: all
  std::vector<BifurcationBranch> branches;    // continued branches drawn over the section points
  std::vector<BifurcationMark> bifurcations;  // tagged above the data, merged with the onset tag when close
  // The attractor census's attractors (every one found at a census speed, whichever start reached it): their
  // section points, drawn as open diamonds over the sweep's points, so coexisting attractors show.
  std::vector<double> census_omega, census_value;
  std::string title;
};
// Periodic windows are drawn over the quasi-periodic and chaotic clouds; the legend still reads period-1
// first. Labels sit in a band above the data, never on it. Each zoom window adds a panel below the full
// range ((a) full, (b) first window, …), and the full panel shades the windows.
Figure bifurcation_figure(const BifurcationInput& in, Preset preset = Preset::screen,
                          const std::vector<Extent>& windows = {});
// Several controllers stacked as panels (a), (b), … on one speed axis with one y range and one legend
// (compare-bifurcation-x).
Figure comparison_bifurcation_figure(const std::vector<BifurcationInput>& ins, Preset preset = Preset::screen);

// --- whirl orbit (figs. 4, 8) ----------------------------------------------------------------------
struct OrbitInput {
  ControllerLook controller;
  double omega = 0;
  std::vector<double> x, y;                     // trajectory after the transient
  double clearance = 0.5;                       // auxiliary bearing clearance c (units of g0)
  double pole_face = 1.0;                       // the magnet pole face (|r| = 1); ≤ 0 hides it
  std::vector<double> section_x, section_y;     // optional Poincaré points drawn on the orbit
  std::optional<ResponseClass> response_class;  // shown in the default title
  std::string title;
};
Figure orbit_figure(const OrbitInput& in, Preset preset = Preset::screen);

// --- power spectrum (figs. 5, 9) and full spectrum ---------------------------------------------------
struct SpectrumPeak {
  double frequency = 0;  // ω/ω_n (signed for a full spectrum: < 0 backward whirl)
  double power_db = 0;
  std::string label;  // "Ω", "2Ω/5", …
};
struct SpectrumInput {
  ControllerLook controller;
  double omega = 0;
  std::vector<double> frequency, power_db;  // one-sided, or signed for the full spectrum
  std::vector<SpectrumPeak> peaks;          // labelled
  std::optional<double> max_frequency;      // |ω/ω_n| shown; unset: 5Ω capped by the data
  double dynamic_range_db = 100;            // the plot's floor is this far below the highest point
  std::string title;
};
Figure spectrum_figure(const SpectrumInput& in, Preset preset = Preset::screen);
Figure full_spectrum_figure(const SpectrumInput& in, Preset preset = Preset::screen);

// --- full-spectrum waterfall: Ω × signed ω/ω_n colour map (vector companion of the 3D cascade) --------
struct WaterfallInput {
  ControllerLook controller;
  std::vector<CascadeSlice> slices;     // increasing Ω; signed frequencies; no points: struck stator
  std::optional<double> max_frequency;  // |ω/ω_n| shown; unset: trimmed to the content
  double dynamic_range_db = 80;         // the lowest colour level is this far below the highest point
  int levels = 8;                       // colour levels, each a legend entry
  std::size_t bins = 240;               // frequency cells over [−max, max]
  std::string title;
};
Figure waterfall_figure(const WaterfallInput& in, Preset preset = Preset::screen);

// --- Poincaré map (fig. 6) ---------------------------------------------------------------------------
struct PoincareInput {
  ControllerLook controller;
  double omega = 0;
  std::vector<double> x, y, xdot;  // section points; xdot = dx/dτ, needed for the x–x′ plane
  PoincarePlane plane = PoincarePlane::x_y;
  std::optional<double> clearance;              // drawn in the x–y plane
  std::optional<ResponseClass> response_class;  // shown in the default title
  std::string title;
};
Figure poincare_figure(const PoincareInput& in, Preset preset = Preset::screen);

// --- regime strip: one band per controller against Ω --------------------------------------------------
struct RegimeBand {
  double from = 0, to = 0;
  ResponseClass response_class;
};
struct RegimeRow {
  ControllerLook controller;
  std::optional<Direction> direction;  // the row reads "PD ↑" / "PD ↓"; unset: just the label
  std::vector<RegimeBand> intervals;
  std::optional<double> onset;
};
struct RegimeStripInput {
  std::vector<RegimeRow> rows;  // top to bottom
  // The paper's stated intervals, per row (same order; may be shorter): drawn as a bar over the row's band.
  std::vector<std::vector<RegimeBand>> paper;
  std::optional<Extent> omega_range;
  std::string title;
};
Figure regime_strip_figure(const RegimeStripInput& in, Preset preset = Preset::screen);

// --- contact metrics against Ω -----------------------------------------------------------------------
struct ContactCurve {
  ControllerLook controller;
  std::vector<double> omega, max_radius, contact_fraction;  // NaN breaks the line (struck-stator)
};
struct ContactInput {
  std::vector<ContactCurve> curves;
  double clearance = 0.5;
  std::vector<double> zone_radii;  // ISO 14839-2 limits A/B, B/C, C/D as radii / g0, drawn dotted (none: not drawn)
  std::string title;
};
Figure contact_figure(const ContactInput& in, Preset preset = Preset::screen);

// --- Mathieu stability chart over Ω × P2 --------------------------------------------------------------
struct MathieuInput {
  ControllerLook controller;
  std::vector<double> omega;           // nx grid speeds, increasing
  std::vector<double> p2;              // ny grid modulation depths, increasing
  std::vector<double> max_multiplier;  // ny × nx, row-major by P2: largest |Floquet multiplier|
  std::vector<bool> unstable;          // optional ny × nx; else unstable where max_multiplier > 1
  std::optional<double> study_p2;      // the study's P2, drawn as a line
  std::string title;
};
Figure mathieu_figure(const MathieuInput& in, Preset preset = Preset::screen);

// --- largest Floquet multiplier against Ω ------------------------------------------------------------
struct MultiplierCurve {
  ControllerLook controller;
  bool continued = false;                  // the Newton-continued period-1 branch (drawn dotted), not the swept orbits
  std::vector<double> omega, max_modulus;  // NaN breaks the line
};
struct MultipliersInput {
  std::vector<MultiplierCurve> curves;
  // The y axis's top, so that the unit circle (|μ_F| = 1) keeps its place: a continued branch above it is clipped,
  // a triangle marks where it leaves the axis and a tag gives its largest modulus. Unset: up to the data (≤ 11.2).
  std::optional<double> clip;
  std::string title;
};
Figure multipliers_figure(const MultipliersInput& in, Preset preset = Preset::screen);

// The title to use: the input's, none for "-", else the default — which journal presets leave out.
std::string resolve_title(const std::string& given, const std::string& fallback, Preset preset);
// Canonical order of response classes for legends (period-1, period-2, …, quasi-periodic, chaotic, …).
int class_rank(const ResponseClass& response_class);

}  // namespace whirl
