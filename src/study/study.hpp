// A study: everything a report needs to know, read from a TOML file (reports/*.toml) plus `--set`
// overrides, validated once (docs/interfaces.md) and plain data afterwards. The study layer (src/study) is
// the only part of whirl that reads TOML; a bad value is reported as `file:line:column: key must be … (got …)`.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/attractor_census.hpp"
#include "analysis/response_class.hpp"
#include "analysis/sweep.hpp"
#include "figure/figure.hpp"  // Preset
#include "figure/naming.hpp"  // FigureKind
#include "figure/poincare_plane.hpp"
#include "integrate/stroboscope.hpp"
#include "model/params.hpp"
#include "model/units.hpp"
#include "study/standards_spec.hpp"
#include "study/study_error.hpp"
#include "study/transient_spec.hpp"

namespace whirl {

struct ControllerSpec {
  std::string name;        // the table name: [controller.NAME], lowercase letters, digits, '-'
  std::string label;       // display name, default NAME upper-cased
  ControllerGains gains;   // validated with the study's rotor
  bool calibrated = true;  // the gains are ours, not the paper's (docs/model.md, docs/calibration.md)
};

// [comparison]: which controller plays which part of the comparison, by [controller.NAME] name, resolved once
// at load (study/comparison_roles.hpp gives the rule for a role the table leaves out). Empty: no controller plays
// it, and what needs the role is not stated.
struct ComparisonRoles {
  std::string baseline;   // the constant-gain PD controller the onset delay is measured from
  std::string modulated;  // the time-varying-stiffness (TVS) controller
  std::string mean_gain;  // PD at the modulated controller's mean gain p = P1 (same d): the control case
  bool declared = false;  // the study has a [comparison] table
};

struct SweepSpec {
  double from = 0.1;
  double to = 2.0;
  int count = 200;
  std::vector<Direction> directions{Direction::up};  // up and/or down, distinct, file order
  int section_points = 256;                          // per sweep speed (default: simulation.section_points)
  double onset_tol = 1e-4;                           // bisection tolerance on Ω

  // The count speeds from..to, evenly spaced, ascending; the ends are exactly from and to.
  std::vector<double> omegas() const;
};

struct DetailSpec {
  std::vector<double> speeds{0.55};  // distinct, > 0, file order; may be empty
  std::vector<std::string> reasons;  // why each speed is shown ("PD's only period-5 window"): empty or one per speed
  int spectrum_periods = 128;        // forcing periods in each spectrum
};

// Every figure kind a study may ask for ([figures] include, by kind_name), in report order: the requestable rows of
// figure/figure_kinds.hpp's table. The 3D orbit and r(τ) come with the orbit.
inline constexpr const auto& figure_kinds = requestable_figure_kinds;

struct FigureSpec {
  Preset preset = Preset::screen;   // "screen" | "journal-column" | "journal-page"
  int width_pt = 0, height_pt = 0;  // size = [w, h] in points: overrides the preset's size (0: the preset's)
  int dpi = 200;                    // 50 … 1200
  std::string font = "DejaVu Sans";
  std::vector<std::string> formats{"png", "svg"};                             // of "png", "svg", "pdf"; distinct
  std::vector<FigureKind> include{figure_kinds.begin(), figure_kinds.end()};  // of figure_kinds
  int cascade_speeds = 60;                                                    // spectra in a cascade
  // Zoom windows [Ω_from, Ω_to] inside the sweep: each adds a panel to every bifurcation diagram.
  std::vector<std::array<double, 2>> windows;
  PoincarePlane poincare_plane = PoincarePlane::x_y;  // "x-y", "x-xdot" (x against dx/dτ) or "both" (two panels)
  // The paper figure set: figures/paper/ with the journal-column and journal-page counterparts of [[paper.figures]]
  // (PDF and PNG), each controller's bifurcation diagrams zoomed to its onset's window (windows[0] if none holds it).
  // Needs both (checked on load).
  bool paper_set = false;

  bool wants(FigureKind kind) const;  // include names it, or the kind it comes with (its requested_by)
  bool wants_format(std::string_view format) const;
};

struct StabilitySpec {
  double mathieu_P2_max = 0.15;  // the Mathieu chart's P2 axis runs 0 … this
  int mathieu_omega_count = 160;
  int mathieu_P2_count = 60;
  bool floquet = true;  // Floquet multipliers of refined orbits
};

// One regime the paper states, e.g. PD period-2 for 0.42 < Ω < 0.46 (Fig. 3).
struct PaperInterval {
  std::string controller;  // a controller name of the study
  double from = 0.0;
  double to = 0.0;
  ResponseClass cls;   // period-n, quasi-periodic, chaotic or struck-stator ("synchronous" in the file: period-1)
  std::string source;  // where the paper says it ("Fig. 3"), may be empty
};

// One of the paper's figures ([[paper.figures]]), so the report can answer it with its own.
enum class PaperFigureShows { bifurcation, orbit, spectrum, poincare };
const char* to_string(PaperFigureShows shows);

struct PaperFigure {
  std::string number;  // the paper's numbering: "3a", "4", …
  PaperFigureShows shows = PaperFigureShows::bifurcation;
  std::string controller;            // a controller name of the study
  std::optional<double> omega;       // the speed of an orbit, spectrum or Poincaré figure: one of detail.speeds
  std::optional<ResponseClass> cls;  // what the paper reads off it (period-5, period-1), if it says
  std::string caption;               // what the paper's figure shows, in a few words
};

// A claim the study expects to fail ([[paper.expected_failures]]): `whirl report --check` accepts its failure,
// and refuses the report when it passes ("fixed: remove it from expected_failures"), like a strict xfail.
struct ExpectedFailure {
  std::string id;      // a check id: "onset.tvs", "delay", "regime.pd.period-2.0.420-0.460"
  std::string reason;  // why it fails, for people (non-empty)
};

struct PaperClaims {
  std::map<std::string, double> onset;             // controller name → claimed onset speed
  std::optional<double> delay;                     // claimed onset delay (TVS − PD)
  std::vector<PaperInterval> intervals;            // file order
  std::vector<PaperFigure> figures;                // file order
  double onset_tolerance = 0.01;                   // |ours − paper| an onset check passes within (report --check)
  double delay_tolerance = 0.02;                   // the same for the delay; default twice onset_tolerance
  std::vector<ExpectedFailure> expected_failures;  // file order, each id one of paper_check_ids()
};

// The stable id of a regime claim's check: "regime.pd.period-2.0.420-0.460" (class label, Ω to 3 decimals).
std::string regime_claim_id(const std::string& controller, const std::string& cls, double from, double to);

// A two-parameter map ([[map]], the fields of `whirl map`): the sweep over Ω repeated for each value of a
// numeric study key. Validated against the study by study/map_study.cpp.
struct MapRequest {
  std::string controller;                            // a controller of the study
  std::string param;                                 // "KEY=FROM:TO:COUNT"
  std::string omega;                                 // "FROM:TO:COUNT", empty: the study's [sweep]
  std::optional<std::vector<Direction>> directions;  // up, down or both (up then down); unset: sweep.directions
  std::string where;  // file:line:column of the [[map]] (or the command line), for errors
};

enum class PaperSize { a4, letter };

// [attractors]: the attractor census the report runs (docs/numerics.md, "Attractor census"). Absent: none.
struct AttractorSpec {
  bool enabled = false;        // the study has an [attractors] table
  CensusSettings census;       // starts, position_radius, velocity_bound, match_tol
  std::vector<double> speeds;  // ascending, within [sweep.from, sweep.to]: `speeds`, or the grid from/to/count
  SafetyLimits limits;         // radius_limit, contact_limit: when an attractor counts as safe
};

struct HandoutSpec {
  PaperSize paper = PaperSize::a4;  // [report] handout_paper = "a4" | "letter"
  int max_pages = 8;                // [report] handout_pages: figures that do not fit are left out (and listed)
  double width_pt() const { return paper == PaperSize::a4 ? 595.276 : 612.0; }
  double height_pt() const { return paper == PaperSize::a4 ? 841.89 : 792.0; }
};

struct Study {
  std::filesystem::path path;  // as given to load_study
  std::string name;            // [report] name, default the file stem: output goes to reports/<name>/
  std::string title;           // default: name
  std::string description;
  std::string notice;                  // [report] notice: a caveat every reader must see first (a banner), may be empty
  std::string author;                  // [report] author: the handout PDF's Author, may be empty
  std::string text;                    // the study file verbatim
  std::vector<std::string> overrides;  // the applied `KEY=VALUE` overrides, in order

  RotorParams rotor;
  std::vector<ControllerSpec> controllers;        // at least one, file order (override-created ones last)
  ComparisonRoles roles;                          // [comparison], else inferred
  SimulationSettings simulation;                  // solver: rtol = tolerance, atol = tolerance / 100
  ChainStart restart = ChainStart::continuation;  // simulation.restart: "continue" or "rest" (initial_state)
  SweepSpec sweep;
  DetailSpec detail;
  FigureSpec figures;
  StabilitySpec stability;
  PaperClaims paper;
  HandoutSpec handout;
  std::vector<MapRequest> maps;  // [[map]], file order
  AttractorSpec attractors;
  std::vector<RunupSpec> runups;       // [[runup]], file order
  std::optional<DropSpec> drop;        // [drop]
  std::optional<PhysicalUnits> units;  // [units]: none, the report stays nondimensional
  StandardsSpec standards;             // [standards]: ISO 14839-2/-3 zone limits
  int jobs = 0;                        // worker threads, 0 = all cores

  const ControllerSpec* find_controller(std::string_view wanted) const;  // nullptr when absent
};

// The ids of the checks the study's [paper] claims give, in the order `report --check` lists them:
// "onset.NAME" per paper onset (controller order), "delay" when a delay is claimed, one per interval.
std::vector<std::string> paper_check_ids(const Study& study);

// Every key a study file's text sets, dotted ("controller.pd.p"; tables of arrays indexed:
// "paper.intervals[1].to"), each with its value as written (format_node). For `whirl diff`, which compares
// the study.toml of two reports; throws StudyError naming `file` when the text is not TOML.
std::map<std::string, std::string> study_file_keys(const std::string& text, const std::string& file);

// Read, override, validate. Throws StudyError for any bad input (missing or malformed file, unknown key,
// wrong type, out-of-range or physically invalid value, bad override). Each override is
// `dotted.key=VALUE` with VALUE a TOML value (a bare word is taken as a string).
Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

// Why `name` is not a valid controller name (it names files: lowercase letters, digits and '-', starting with
// a letter, at most 64 characters, not "compare"), or nothing. The one rule for a study's names and for names
// read back from any whirl output (whirl diff's summary.json).
std::optional<std::string> controller_name_problem(const std::string& name);

}  // namespace whirl
