#include "study/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "analysis/classify.hpp"
#include "base/check.hpp"
#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "model/rotor_system.hpp"
#include "study/comparison_roles.hpp"
#include "study/overrides.hpp"
#include "study/run_settings.hpp"
#include "study/schema_reader.hpp"
#include "study/toml_reader.hpp"
#include "study/transient_study.hpp"
#include "study/units_reader.hpp"

namespace whirl {

namespace {

using namespace toml_reader;

// Stated maxima of the counts: far beyond any useful study, well short of what exhausts memory or time.
constexpr int max_periods = 1000000;      // transient periods
constexpr int max_points = 100000;        // section points per speed
constexpr int max_sweep_speeds = 100000;  // sweep.count
constexpr std::size_t max_controller_name = 64;

// validate() names keys as model.X / controller.X; point at the study key and its value.
[[noreturn]] void report_parameter_error(const Section& top, const ParameterError& e, const std::string& controller,
                                         const toml::node* fallback) {
  std::string key = e.key();
  const std::string generic = "controller.";
  if (key.starts_with(generic)) key = "controller." + controller + "." + key.substr(generic.size());
  const toml::node* n = find_path(*top.table(), key);
  top.fail(n ? n : fallback, key,
           key + " must be " + e.requirement() + " (got " + (n ? format_node(*n) : round_trip_text(e.value())) + ")");
}

bool is_controller_name(std::string_view s) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string name = path.string();
  if (!std::filesystem::exists(path, ec)) throw StudyError(name, "", "cannot read study file (no such file)");
  if (std::filesystem::is_directory(path, ec)) throw StudyError(name, "", "cannot read study file (it is a directory)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw StudyError(name, "", "cannot read study file");
  return text.str();
}

void read_model(const Section& top, Study& study) {
  const Section m = top.sub("model");
  schema::allow(m);
  RotorParams& r = study.rotor;
  const RotorParams defaults;
  r.U = schema::number(m, "U", defaults.U);
  r.Kc = schema::number(m, "Kc", defaults.Kc);
  r.mu = schema::number(m, "mu", defaults.mu);
  r.clearance = schema::number(m, "clearance", defaults.clearance);
  r.alpha = schema::number(m, "alpha", defaults.alpha);
  r.W = schema::number(m, "W", defaults.W);
  const Section s = m.sub("saturation");
  schema::allow(s);
  r.saturation.enabled = schema::boolean(s, "enabled", defaults.saturation.enabled);
  r.saturation.i_max = schema::number(s, "i_max", defaults.saturation.i_max);
  try {
    validate(r);
  } catch (const ParameterError& e) {
    report_parameter_error(top, e, "", m.table() ? static_cast<const toml::node*>(m.table()) : nullptr);
  }
}

void read_controllers(const Section& top, Study& study) {
  const Section all = top.sub("controller");
  if (!all.table() || all.table()->empty())
    throw StudyError(all.table() ? where(all.table()->source(), all.file()) : all.file(), "controller",
                     "a study needs at least one [controller.NAME] table (got none)");
  std::vector<std::pair<std::tuple<int, unsigned, unsigned>, ControllerSpec>> found;
  for (const auto& [k, v] : *all.table()) {
    const std::string name(k.str());
    const std::string key = "controller." + name;
    if (const auto problem = controller_name_problem(name))
      throw StudyError(where(has_position(k.source()) ? k.source() : sourced(&v)->source(), all.file()), key, *problem);
    if (!v.is_table()) all.fail_value(&v, key, "a table");
    const Section c(all.file(), v.as_table(), &v, key);
    schema::allow(c);
    if (!c.has("kind")) c.fail_missing("kind", "\"pd\" or \"tvs\"");
    ControllerSpec spec;
    spec.name = name;
    const bool pd = c.to_choice(c.node("kind"), c.key("kind"), {"pd", "tvs"}) == "pd";
    const std::vector<std::string_view> own =
        pd ? std::vector<std::string_view>{"p", "d"} : std::vector<std::string_view>{"P1", "P2", "d"};
    const std::string takes = pd ? "a \"pd\" controller takes p and d" : "a \"tvs\" controller takes P1, P2 and d";
    for (std::string_view gain : {"p", "P1", "P2"})
      if (c.has(gain) && std::find(own.begin(), own.end(), gain) == own.end())
        c.fail(c.node(gain), c.key(gain), c.key(gain) + " does not belong to this controller (" + takes + ")");
    spec.gains.kind = pd ? ControllerKind::pd : ControllerKind::tvs;
    if (pd) {
      spec.gains.p = schema::required_number(c, "p", takes);
    } else {
      spec.gains.P1 = schema::required_number(c, "P1", takes);
      spec.gains.P2 = schema::required_number(c, "P2", takes);
    }
    spec.gains.d = schema::required_number(c, "d", takes);
    spec.label = c.string("label", upper(name), true);
    spec.calibrated = schema::boolean(c, "calibrated", true);
    try {
      validate(study.rotor, spec.gains);
    } catch (const ParameterError& e) {
      report_parameter_error(top, e, name, &v);
    }
    found.emplace_back(order_of(sourced(&v) ? sourced(&v)->source() : v.source()), std::move(spec));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, spec] : found) {
    for (const ControllerSpec& before : study.controllers)
      if (before.label == spec.label) {
        const std::string key = "controller." + spec.name + ".label";
        const toml::node* at = find_path(*top.table(), key);
        top.fail(at ? at : find_path(*top.table(), "controller." + spec.name), key,
                 key + " must differ from controller." + before.name + "'s label (got " + quote(spec.label) + ")");
      }
    study.controllers.push_back(std::move(spec));
  }
  // Figure and data files are named <controller>-<kind>[-<Ω>]: refuse names that would make two coincide.
  std::vector<std::string> names;
  for (const ControllerSpec& c : study.controllers) names.push_back(c.name);
  if (const auto clash = figure_name_collision(names)) {
    const std::string key = "controller." + clash->second;
    const toml::node* at = find_path(*top.table(), key);
    top.fail(at, key,
             "controller name " + quote(clash->second) + " must not make figure names ambiguous: it and " +
                 (clash->first == section_name(FigureSection::compare) ? std::string("the comparison figures")
                                                                       : "controller " + quote(clash->first)) +
                 " would both write " + quote(clash->stem + "[-Ω].*") + "; rename one of them");
  }
}

void read_simulation(const Section& top, Study& study) {
  const Section s = top.sub("simulation");
  schema::allow(s);
  SimulationSettings& sim = study.simulation;
  if (const toml::array* a = s.array("initial_state", "an array of 4 numbers [x, y, x', y']")) {
    if (a->size() != 4)
      s.fail_value(s.node("initial_state"), s.key("initial_state"), "an array of 4 numbers [x, y, x', y']");
    for (std::size_t i = 0; i < 4; ++i) {
      // x and y inside the magnet gap, the velocities within the schema's bound.
      sim.initial_state[static_cast<Eigen::Index>(i)] =
          schema::to_number(s, a->get(i), s.key("initial_state") + "[" + std::to_string(i) + "]");
    }
  }
  sim.section_phase = schema::number(s, "section_phase", sim.section_phase);
  sim.transient_periods = schema::integer(s, "transient_periods", sim.transient_periods);
  sim.min_transient_periods = schema::integer(s, "min_transient_periods", sim.min_transient_periods);
  if (sim.min_transient_periods > sim.transient_periods) {
    const bool cap_given = s.has("transient_periods") && !s.has("min_transient_periods");
    const std::string key = s.key(cap_given ? "transient_periods" : "min_transient_periods");
    const std::string requirement =
        cap_given ? "≥ simulation.min_transient_periods = " + std::to_string(sim.min_transient_periods)
                  : "≤ simulation.transient_periods = " + std::to_string(sim.transient_periods);
    s.fail_value(s.node(cap_given ? "transient_periods" : "min_transient_periods"), key, requirement);
  }
  sim.settle_tol = schema::number(s, "settle_tol", sim.settle_tol);
  // 0 turns the cloud settle test off; at 0.1 and above the two windows' statistics would pass on noise.
  sim.settle_cloud_tol = schema::number(s, "settle_cloud_tol", sim.settle_cloud_tol);
  sim.section_points = schema::integer(s, "section_points", sim.section_points);
  sim.samples_per_period = schema::integer(s, "samples_per_period", sim.samples_per_period);
  // Below 1e-13 the error target is under double rounding of the state: the step size collapses.
  const double tolerance = schema::number(s, "tolerance", sim.solver.rtol);
  sim.solver.rtol = tolerance;
  sim.solver.atol = tolerance / 100.0;
  const std::string method = schema::choice(s, "method", to_string(sim.solver.method));
  sim.solver.method = method == "rk4" ? Method::rk4 : method == "dop853" ? Method::dop853 : Method::dopri5;
  sim.solver.steps_per_period = schema::integer(s, "steps_per_period", sim.solver.steps_per_period);
  sim.solver.step_budget = schema::integer(s, "step_budget", static_cast<int>(sim.solver.step_budget));
  study.restart =
      schema::choice(s, "restart", "continue") == "rest" ? ChainStart::initial_state : ChainStart::continuation;
}

void read_sweep(const Section& top, Study& study) {
  const Section s = top.sub("sweep");
  schema::allow(s);
  SweepSpec& sw = study.sweep;
  sw.from = schema::number(s, "from", sw.from);
  sw.to = schema::number(s, "to", sw.to);
  if (!(sw.to > sw.from)) {
    if (s.has("to")) s.fail_value(s.node("to"), s.key("to"), "> sweep.from = " + round_trip_text(sw.from));
    s.fail_value(s.node("from"), s.key("from"), "< sweep.to = " + round_trip_text(sw.to));
  }
  sw.count = schema::integer(s, "count", sw.count);
  const std::vector<std::string> names = schema::choices(s, "directions", direction_names(sw.directions), true);
  sw.directions.clear();
  for (const std::string& name : names) {
    const std::optional<Direction> d = direction_named(name);
    WHIRL_ASSERT(d, "choices() admits only up and down");
    sw.directions.push_back(*d);
  }
  sw.section_points = schema::integer(s, "section_points", study.simulation.section_points);
  // Below 1e-9 in Ω the bisection resolves nothing a sweep can tell apart (its classes change by the
  // transient, not by 1e-9 of speed), and near 1e-16 its ends become adjacent doubles.
  sw.onset_tol = schema::number(s, "onset_tol", sw.onset_tol);
}

void read_detail(const Section& top, Study& study) {
  const Section s = top.sub("detail");
  schema::allow(s);
  if (const toml::array* a = s.array("speeds", "an array of speeds Ω > 0")) {
    study.detail.speeds.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = s.key("speeds") + "[" + std::to_string(i) + "]";
      const double omega = schema::to_number(s, a->get(i), key);
      if (std::find(study.detail.speeds.begin(), study.detail.speeds.end(), omega) != study.detail.speeds.end())
        s.fail_value(a->get(i), key, "distinct from the speeds before it");
      study.detail.speeds.push_back(omega);
    }
  }
  if (const toml::array* a = s.array("reasons", "an array of strings, one per detail speed")) {
    if (a->size() != study.detail.speeds.size())
      s.fail_value(
          s.node("reasons"), s.key("reasons"),
          "an array of " + std::to_string(study.detail.speeds.size()) + " strings, one per detail.speeds entry");
    study.detail.reasons.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      study.detail.reasons.push_back(s.to_string(a->get(i), s.key("reasons") + "[" + std::to_string(i) + "]", false));
  }
  study.detail.spectrum_periods = schema::integer(s, "spectrum_periods", study.detail.spectrum_periods);
}

// Raster figures must fit Cairo's image surfaces (32767 pixels a side) and memory: checked before any
// computation, not discovered when the first PNG is encoded. The comparison figure stacks one panel row
// per controller.
void check_pixel_size(const Section& s, const Study& study) {
  const FigureSpec& f = study.figures;
  const Figure sized = make_figure(f.preset);  // one panel: the preset's own size
  const double preset_w = sized.width_pt, preset_h = sized.height_pt;
  const double rows = std::max<double>(2, static_cast<double>(study.controllers.size()));
  const double scale = f.dpi / 72.0;
  const double w = std::ceil((f.width_pt > 0 ? f.width_pt : preset_w) * scale);
  const double h = std::ceil((f.height_pt > 0 ? f.height_pt : preset_h) * rows * scale);
  constexpr double max_side = 32767, max_pixels = 1e8;
  if (w <= max_side && h <= max_side && w * h <= max_pixels) return;
  const toml::node* at = s.has("dpi") ? s.node("dpi") : s.node("size");
  const std::string key = s.has("dpi") ? s.key("dpi") : s.key("size");
  s.fail(at, key,
         "figures.dpi = " + std::to_string(f.dpi) + " at this size makes raster figures of up to " +
             round_trip_text(w) + " × " + round_trip_text(h) + " pixels; at most " + round_trip_text(max_side) +
             " pixels a side and " + round_trip_text(max_pixels) +
             " pixels in all (lower figures.dpi or figures.size)");
}

template <typename Kinds>
std::vector<std::string> kind_names(const Kinds& kinds) {
  std::vector<std::string> names;
  for (FigureKind k : kinds) names.emplace_back(kind_name(k));
  return names;
}

std::vector<std::string_view> kind_name_views(const std::vector<std::string>& names) {
  return {names.begin(), names.end()};
}

std::vector<FigureKind> figure_kinds_named(const std::vector<std::string>& names) {
  std::vector<FigureKind> kinds;
  for (const std::string& name : names) {
    const std::optional<FigureKind> k = figure_kind_named(name);
    WHIRL_ASSERT(k, "choices() admits only the names of figure_kinds");
    kinds.push_back(*k);
  }
  return kinds;
}

void read_figures(const Section& top, Study& study) {
  const Section s = top.sub("figures");
  schema::allow(s);
  FigureSpec& f = study.figures;
  const std::string size = "an array of 2 integers [width, height] in points";
  if (const toml::array* a = s.array("size", size)) {
    if (a->size() != 2) s.fail_value(s.node("size"), s.key("size"), size);
    f.width_pt = schema::to_integer(s, a->get(0), s.key("size") + "[0]");
    f.height_pt = schema::to_integer(s, a->get(1), s.key("size") + "[1]");
  }
  const std::optional<Preset> preset = preset_from_name(schema::choice(s, "preset", "screen"));
  WHIRL_ASSERT(preset, "choice() admits only the preset names");
  f.preset = *preset;
  f.dpi = schema::integer(s, "dpi", f.dpi);
  f.font = s.string("font", f.font, true);
  f.formats = schema::choices(s, "formats", f.formats, true);
  const std::vector<std::string> includable = kind_names(figure_kinds);
  f.include = figure_kinds_named(s.choices("include", kind_names(f.include), kind_name_views(includable), false));
  f.cascade_speeds = schema::integer(s, "cascade_speeds", f.cascade_speeds);
  const std::string plane = schema::choice(s, "poincare_plane", "x-y");
  f.poincare_plane = plane == "x-xdot" ? PoincarePlane::x_xdot
                     : plane == "both" ? PoincarePlane::both
                                       : PoincarePlane::x_y;
  const std::string window = "an array of windows [[from, to], …] inside the sweep";
  if (const toml::array* a = s.array("windows", window)) {
    const Range in_sweep{study.sweep.from, study.sweep.to, false, false};
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = s.key("windows") + "[" + std::to_string(i) + "]";
      const toml::array* w = a->get(i)->as_array();
      if (!w || w->size() != 2) s.fail_value(a->get(i), key, "an array [from, to] of two speeds (Ω_from < Ω_to)");
      const double from = s.to_number(w->get(0), key + "[0]", in_sweep);
      const double to = s.to_number(w->get(1), key + "[1]", in_sweep);
      if (!(to > from)) s.fail_value(w->get(1), key + "[1]", "> " + key + "[0] = " + round_trip_text(from));
      f.windows.push_back({from, to});
    }
  }
  f.paper_set = schema::boolean(s, "paper_set", f.paper_set);
  check_pixel_size(s, study);
}

// A paper figure set (figures.paper_set) draws the paper's figures ([[paper.figures]]) with its bifurcation
// diagrams zoomed to the first of figures.windows: both are needed, and checked before any computation.
void check_paper_set(const Section& top, const Study& study) {
  const Section s = top.sub("figures");
  if (!study.figures.paper_set) return;
  if (study.figures.windows.empty())
    s.fail_missing("windows",
                   "figures.paper_set = true zooms the paper's bifurcation diagrams to the first of figures.windows: "
                   "give the onset region's speeds, e.g. windows = [[0.38, 0.80]]");
  if (study.paper.figures.empty())
    s.fail(s.node("paper_set"), "paper.figures",
           "figures.paper_set = true draws the paper's figures, and paper.figures is missing: add [[paper.figures]] "
           "entries (number, shows, controller, and omega, one of detail.speeds, for an orbit, spectrum or "
           "Poincaré figure)");
}

void read_stability(const Section& top, Study& study) {
  const Section s = top.sub("stability");
  schema::allow(s);
  StabilitySpec& st = study.stability;
  st.mathieu_P2_max = schema::number(s, "mathieu_P2_max", st.mathieu_P2_max);
  const std::string grid = "an array of 2 integers [nOmega, nP2]";
  if (const toml::array* a = s.array("mathieu_grid", grid)) {
    if (a->size() != 2) s.fail_value(s.node("mathieu_grid"), s.key("mathieu_grid"), grid);
    st.mathieu_omega_count = schema::to_integer(s, a->get(0), s.key("mathieu_grid") + "[0]");
    st.mathieu_P2_count = schema::to_integer(s, a->get(1), s.key("mathieu_grid") + "[1]");
  }
  st.floquet = schema::boolean(s, "floquet", st.floquet);
}

// The classes a paper states: "period-n" (n ≥ 1, "synchronous" is period-1) and the named classes.
std::optional<ResponseClass> paper_class(const toml::node* n) {
  if (!n->is_string()) return std::nullopt;
  ResponseClass c;
  try {
    c = parse_response_class(n->as_string()->get());
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  if (c.kind == ResponseKind::diverged || c.kind == ResponseKind::unresolved) return std::nullopt;
  return c;
}

// The class of a [[paper.intervals]] or [[paper.figures]] entry.
ResponseClass read_paper_class(const Section& t) {
  const toml::node* n = t.node("class");
  const std::optional<ResponseClass> c = paper_class(n);
  if (!c)
    t.fail_value(n, t.key("class"),
                 "one of \"period-n\" (n ≥ 1), \"synchronous\", \"quasi-periodic\", \"chaotic\", \"struck-stator\"");
  return *c;
}

// The `controller` key of a [[paper.*]] or [[map]] entry: required, and one of the study's.
std::string read_controller_name(const Section& t, const Study& study, const std::string& why,
                                 const std::string& requirement) {
  std::string name = t.required_string("controller", why);
  if (!study.find_controller(name)) t.fail_value(t.node("controller"), t.key("controller"), requirement);
  return name;
}

PaperFigure read_paper_figure(const Section& t, const Study& study, const std::string& known) {
  schema::allow(t);
  const std::string why = "a paper figure needs number, shows and controller";
  PaperFigure figure;
  figure.number = t.required_string("number", why);
  for (const PaperFigure& before : study.paper.figures)
    if (before.number == figure.number)
      t.fail_value(t.node("number"), t.key("number"), "distinct from the figures before it");
  if (!t.has("shows")) t.fail_missing("shows", why);
  const std::string shows = schema::to_choice(t, t.node("shows"), t.key("shows"));
  figure.shows = shows == "orbit"      ? PaperFigureShows::orbit
                 : shows == "spectrum" ? PaperFigureShows::spectrum
                 : shows == "poincare" ? PaperFigureShows::poincare
                                       : PaperFigureShows::bifurcation;
  figure.controller = read_controller_name(t, study, why, known);
  if (figure.shows != PaperFigureShows::bifurcation) {
    if (!t.has("omega")) t.fail_missing("omega", "an " + shows + " figure is at one speed, one of detail.speeds");
    const double omega = schema::to_number(t, t.node("omega"), t.key("omega"));
    if (std::find(study.detail.speeds.begin(), study.detail.speeds.end(), omega) == study.detail.speeds.end())
      t.fail_value(t.node("omega"), t.key("omega"), "one of detail.speeds");
    figure.omega = omega;
  } else if (t.has("omega")) {
    t.fail(t.node("omega"), t.key("omega"),
           t.key("omega") + " does not belong to a bifurcation figure (it spans the sweep)");
  }
  if (t.has("class")) figure.cls = read_paper_class(t);
  figure.caption = t.string("caption", "");
  return figure;
}

PaperInterval read_paper_interval(const Section& t, const Study& study, const std::string& known) {
  schema::allow(t);
  const std::string why = "an interval needs controller, from, to and class";
  PaperInterval interval;
  interval.controller = read_controller_name(t, study, why, known);
  interval.from = schema::required_number(t, "from", why);
  interval.to = t.required_number("to", why, above(interval.from));
  if (!t.has("class")) t.fail_missing("class", why);
  interval.cls = read_paper_class(t);
  interval.source = t.string("source", "");
  return interval;
}

// [[paper.expected_failures]] (or `expected_failures = [{id = …, reason = …}, …]`), read after the claims.
void read_expected_failures(const Section& s, Study& study) {
  const std::vector<std::string> ids = paper_check_ids(study);
  s.for_each_table("expected_failures", "an array of tables {id = \"…\", reason = \"…\"}", [&](const Section& t) {
    schema::allow(t);
    const std::string why = "an expected failure needs id (a check of the study's claims) and reason";
    ExpectedFailure expected;
    expected.id = t.required_string("id", why);
    if (std::find(ids.begin(), ids.end(), expected.id) == ids.end())
      t.fail_value(t.node("id"), t.key("id"), "the id of a check of the study's claims (" + join(ids, ", ") + ")");
    for (const ExpectedFailure& before : study.paper.expected_failures)
      if (before.id == expected.id) t.fail_value(t.node("id"), t.key("id"), "distinct from the ids before it");
    expected.reason = t.required_string("reason", why);
    study.paper.expected_failures.push_back(std::move(expected));
  });
}

void read_paper(const Section& top, Study& study) {
  const Section s = top.sub("paper");
  schema::allow(s);
  study.paper.onset_tolerance = schema::number(s, "onset_tolerance", study.paper.onset_tolerance);
  study.paper.delay_tolerance = schema::number(s, "delay_tolerance", 2.0 * study.paper.onset_tolerance);
  std::vector<std::string> names;
  for (const auto& c : study.controllers) names.push_back(c.name);
  const std::string known = "a controller of the study (" + join(names, ", ") + ")";
  const Section onset = s.sub("onset");
  if (onset.table())
    for (const auto& [k, v] : *onset.table()) {
      const std::string key = onset.key(k.str());
      if (!study.find_controller(k.str()))
        throw StudyError(where(has_position(k.source()) ? k.source() : sourced(&v)->source(), s.file()), key,
                         key + " must name " + known + " (got " + quote(k.str()) + ")");
      study.paper.onset[std::string(k.str())] = schema::to_number(onset, &v, key);
    }
  if (s.has("delay")) study.paper.delay = schema::number(s, "delay", 0.0);
  s.for_each_table("figures", "an array of tables ([[paper.figures]])",
                   [&](const Section& t) { study.paper.figures.push_back(read_paper_figure(t, study, known)); });
  s.for_each_table("intervals", "an array of tables ([[paper.intervals]])",
                   [&](const Section& t) { study.paper.intervals.push_back(read_paper_interval(t, study, known)); });
  read_expected_failures(s, study);
}

// [[map]] tables: their fields as strings; study/map_study.cpp checks them against the study.
void read_maps(const Section& top, Study& study) {
  top.for_each_table("map", "an array of tables ([[map]])", [&](const Section& t) {
    schema::allow(t);
    const std::string why = "a map needs controller and param = \"KEY=FROM:TO:COUNT\"";
    MapRequest map;
    map.controller = read_controller_name(t, study, why, "a controller of the study");
    map.param = t.required_string("param", why);
    map.omega = t.string("omega", "");
    if (const std::string d = schema::choice(t, "direction", ""); !d.empty()) {
      map.directions = requested_directions(d, {});
      WHIRL_ASSERT(map.directions, "choice() admits only up, down and both");
    }
    const toml::node* at = sourced(t.node("param"));
    map.where = at ? where(at->source(), top.file()) : top.file();
    study.maps.push_back(std::move(map));
  });
}

// A plain folder name whirl may create: not ".", "..", the cache's name or hidden, at most 100 characters.
// [attractors] after [sweep] and [model]: its speeds lie within the sweep's range and its default position
// radius is the clearance.
void read_attractors(const Section& top, Study& study) {
  const Section s = top.sub("attractors");
  schema::allow(s);
  AttractorSpec& a = study.attractors;
  a.enabled = s.table() != nullptr;
  CensusSettings& c = a.census;
  c.starts = schema::integer(s, "starts", c.starts);
  c.position_radius = schema::number(s, "position_radius", study.rotor.clearance);
  c.velocity_bound = schema::number(s, "velocity_bound", c.velocity_bound);
  c.match_tol = schema::number(s, "match_tol", c.match_tol);
  a.limits.radius_limit = schema::number(s, "radius_limit", a.limits.radius_limit);
  a.limits.contact_limit = schema::number(s, "contact_limit", a.limits.contact_limit);
  const Range within{study.sweep.from, study.sweep.to, false, false};
  if (const toml::array* list = s.array("speeds", "an array of speeds Ω within [sweep.from, sweep.to]")) {
    if (s.has("from") || s.has("to") || s.has("count"))
      s.fail_value(s.node("speeds"), s.key("speeds"), "given without attractors.from, to and count (one or the other)");
    if (list->empty()) s.fail_value(s.node("speeds"), s.key("speeds"), "a non-empty array");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string key = s.key("speeds") + "[" + std::to_string(i) + "]";
      const double omega = s.to_number(list->get(i), key, within);
      if (!a.speeds.empty() && !(omega > a.speeds.back())) s.fail_value(list->get(i), key, "above the speed before it");
      a.speeds.push_back(omega);
    }
    return;
  }
  const double from = s.number("from", study.sweep.from, within);
  const double to = s.number("to", study.sweep.to, within);
  if (!(to > from))
    s.fail_value(s.node(s.has("to") ? "to" : "from"), s.key(s.has("to") ? "to" : "from"),
                 "with attractors.from < attractors.to");
  const int count = schema::integer(s, "count", std::min(study.sweep.count, 200));
  a.speeds = GridRange{from, to, count}.values();
}

bool is_report_name(std::string_view s) {
  return !s.empty() && s.size() <= 100 && s.front() != '.' && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}
constexpr const char* report_name_rule =
    "a folder name of at most 100 letters, digits, '-', '_' and '.', not starting with '.' (so not \".\", \"..\" or "
    "\".whirl-cache\")";

}  // namespace

std::vector<double> SweepSpec::omegas() const {
  std::vector<double> out(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i)
    out[static_cast<std::size_t>(i)] = i == count - 1 ? to : from + (to - from) * i / (count - 1);
  return out;
}

bool FigureSpec::wants(FigureKind kind) const {
  return std::find(include.begin(), include.end(), figure_kind_info(kind).requested_by) != include.end();
}

bool FigureSpec::wants_format(std::string_view format) const {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

const ControllerSpec* Study::find_controller(std::string_view wanted) const {
  for (const ControllerSpec& c : controllers)
    if (c.name == wanted) return &c;
  return nullptr;
}

std::string regime_claim_id(const std::string& controller, const std::string& cls, double from, double to) {
  return "regime." + controller + "." + cls + "." + fixed(from, 3) + "-" + fixed(to, 3);
}

std::vector<std::string> paper_check_ids(const Study& study) {
  std::vector<std::string> ids;
  for (const ControllerSpec& c : study.controllers)
    if (study.paper.onset.count(c.name)) ids.push_back("onset." + c.name);
  if (study.paper.delay) ids.push_back("delay");
  for (const PaperInterval& i : study.paper.intervals)
    ids.push_back(regime_claim_id(i.controller, i.cls.label(), i.from, i.to));
  return ids;
}

const char* to_string(PaperFigureShows shows) {
  switch (shows) {
    case PaperFigureShows::orbit: return "orbit";
    case PaperFigureShows::spectrum: return "spectrum";
    case PaperFigureShows::poincare: return "poincare";
    case PaperFigureShows::bifurcation: break;
  }
  return "bifurcation";
}

namespace {

void flatten_keys(const toml::node& n, const std::string& key, std::map<std::string, std::string>& out) {
  if (const toml::table* t = n.as_table()) {
    for (const auto& [k, v] : *t)
      flatten_keys(v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), out);
  } else if (const toml::array* a = n.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten_keys(*a->get(i), key + "[" + std::to_string(i) + "]", out);
  } else {
    out[key] = format_node(n);
  }
}

}  // namespace

std::map<std::string, std::string> study_file_keys(const std::string& text, const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw StudyError(where(e.source(), file), "", std::string(e.description()));
  }
  std::map<std::string, std::string> keys;
  flatten_keys(root, "", keys);
  return keys;
}

std::optional<std::string> controller_name_problem(const std::string& name) {
  if (name.size() > max_controller_name)
    return "controller name " + quote(name.substr(0, 20) + "…") + " is " + std::to_string(name.size()) +
           " characters long; at most " + std::to_string(max_controller_name) + " (it names figure files)";
  if (!is_controller_name(name) || name == section_name(FigureSection::compare))
    return "controller name " + quote(name) +
           " must be lowercase letters, digits and '-', starting with a letter, and not \"compare\"";
  return std::nullopt;
}

Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  Study study;
  study.path = path;
  study.text = read_file(path);
  const std::string file = path.string();

  check_toml_shape(study.text, file);
  toml::table root;
  try {
    root = toml::parse(study.text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw StudyError(where(e.source(), file), "", std::string(e.description()));
  }
  for (const std::string& o : overrides) apply_override(root, o);
  study.overrides = overrides;

  const Section top(file, &root, &root, "");
  schema::allow(top);
  const Section report = top.sub("report");
  schema::allow(report);
  study.name = path.stem().string();
  if (const toml::node* n = report.node("name")) {
    study.name = report.to_string(n, report.key("name"), true);
    if (!is_report_name(study.name)) report.fail_value(n, report.key("name"), report_name_rule);
  } else if (!is_report_name(study.name)) {
    throw StudyError(file, "report.name",
                     "report.name defaults to the file's stem " + quote(study.name) + ", which must be " +
                         report_name_rule + "; set [report] name");
  }
  study.jobs = schema::integer(report, "jobs", 0);
  study.notice = report.string("notice", "");
  study.author = report.string("author", "");
  study.handout.paper = schema::choice(report, "handout_paper", "a4") == "letter" ? PaperSize::letter : PaperSize::a4;
  study.handout.max_pages = schema::integer(report, "handout_pages", study.handout.max_pages);
  study.title = top.string("title", study.name);
  study.description = top.string("description", "");

  read_model(top, study);
  read_controllers(top, study);
  read_comparison(top, study);
  read_simulation(top, study);
  read_sweep(top, study);
  read_detail(top, study);
  read_figures(top, study);
  read_stability(top, study);
  read_paper(top, study);
  check_paper_set(top, study);
  read_maps(top, study);
  read_attractors(top, study);
  read_units(top, study);  // before the run-ups: a rate may be given in rpm/s
  read_runups(top, study);
  read_drop(top, study);
  read_standards(top, study);
  return study;
}

}  // namespace whirl
