#include "output/report_figures.hpp"
#include "study/comparison_roles.hpp"
#include "study/map_study.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "../file_text.hpp"
#include "figure/naming.hpp"
#include "output/report.hpp"
#include "pipeline/machine_report.hpp"
#include "render/renderer3d.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

// Synthetic results whose coordinates cannot be mistaken for one another: at every section point
// x ∈ (0.3, 0.8), y = −1 − x, x′ = 2 + x, y′ = 3 + x; the TVS controller's points are shifted by +5. Each
// figure must plot the coordinate its kind names, of the data its kind names.
State point(double x) { return State(x, -1.0 - x, 2.0 + x, 3.0 + x); }

SpeedResult speed(double Omega, const std::string& cls, std::vector<State> section, double shift) {
  SpeedResult s;
  s.Omega = Omega;
  s.classification.response = parse_response_class(cls);
  for (State& p : section) p.array() += State(shift, -shift, shift, shift).array();
  s.section = std::move(section);
  s.max_radius = 0.2 + Omega + shift;
  s.contact_fraction = 0.1 * Omega + shift / 100;
  if (s.classification.response.kind == ResponseKind::periodic) {
    s.classification.orbit.converged = true;
    s.classification.orbit.max_multiplier = 0.9 - Omega / 10 - shift / 100;
  }
  return s;
}

ChainResult chain_for(const ControllerSpec& spec, double shift) {
  ChainResult c;
  c.spec = {spec.name, spec.gains, Direction::up, {0.40, 0.45, 0.50}};
  // A settled period-1 response repeats its point; a period-2 one alternates two; a struck speed has none.
  c.speeds = {speed(0.40, "period-1", {point(0.31), point(0.31), point(0.31), point(0.31)}, shift),
              speed(0.45, "period-2", {point(0.52), point(0.61), point(0.52), point(0.61)}, shift),
              speed(0.50, "struck-stator", {}, shift)};
  return c;
}

DetailResult detail_for(double shift) {
  DetailResult d;
  d.speed = speed(0.55, "quasi-periodic", {point(0.40), point(0.45), point(0.50), point(0.55), point(0.60)}, shift);
  for (int i = 0; i < 10; ++i) {
    d.speed.series_tau.push_back(0.1 * i);
    d.speed.series.push_back(State(0.01 * i + shift, -0.5 - 0.01 * i, 7.0 + i, 8.0));
  }
  Spectrum one_sided;
  for (int k = 0; k <= 20; ++k) {
    one_sided.frequency.push_back(0.1 * k);
    one_sided.power_db.push_back(-50.0 - k - shift);
  }
  one_sided.periods = 16;
  Spectrum full;
  for (int k = -10; k <= 10; ++k) {
    full.frequency.push_back(0.1 * k);
    full.power_db.push_back(-20.0 - 0.5 * k * k - shift);
  }
  full.periods = 16;
  full.full = true;
  d.spectrum = one_sided;
  d.full = full;
  return d;
}

struct Synthetic {
  Study study;
  StudyResults results;
};

Synthetic synthetic(PoincarePlane poincare_plane = PoincarePlane::x_y) {
  Synthetic s;
  ControllerSpec pd;
  pd.name = "pd";
  pd.label = "PD";
  ControllerSpec tvs;
  tvs.name = "tvs";
  tvs.label = "TVS";
  tvs.gains.kind = ControllerKind::tvs;
  s.study.controllers = {pd, tvs};
  s.study.roles = infer_roles(s.study.controllers);
  s.study.sweep.from = 0.40;
  s.study.sweep.to = 0.50;
  s.study.detail.speeds = {0.55};
  s.study.figures.formats = {"svg"};
  s.study.figures.poincare_plane = poincare_plane;
  for (const ControllerSpec& spec : s.study.controllers) {
    const double shift = spec.name == "tvs" ? 5.0 : 0.0;
    ControllerResults r;
    r.spec = spec;
    r.chains = {chain_for(spec, shift)};
    Onset onset;
    onset.found = true;
    onset.last_synchronous = 0.40;
    onset.first_grid = 0.45;
    onset.refined = 0.4321 + shift / 100;
    onset.after = parse_response_class("period-2");
    r.onsets = {onset};
    r.details = {detail_for(shift)};
    s.results.controllers.push_back(r);
  }
  return s;
}

struct Made {
  FigureSet set;
  const Figure& figure(const std::string& id) const {
    for (const ReportFigure& f : set.figures)
      if (f.id == id && f.figure) return *f.figure;
    throw std::out_of_range("no 2D figure " + id);
  }
};

Made make(const Synthetic& s) {
  const fs::path out = fs::temp_directory_path() / ("whirl-report-figures-" + std::to_string(getpid()));
  fs::remove_all(out);
  auto renderer = make_null_renderer();
  Made m{make_figures(s.study, s.results, out, *renderer)};
  fs::remove_all(out);
  return m;
}

using Points = std::multiset<std::pair<double, double>>;

Points scatter_points(const Axes& axes) {
  Points points;
  for (const Series& series : axes.series)
    if (const auto* s = std::get_if<ScatterSeries>(&series))
      for (std::size_t i = 0; i < s->x.size(); ++i) points.insert({s->x[i], s->y[i]});
  return points;
}

const LineSeries* line_labelled(const Axes& axes, const std::string& label) {
  for (const Series& series : axes.series)
    if (const auto* l = std::get_if<LineSeries>(&series))
      if (l->label == label) return l;
  return nullptr;
}

std::vector<double> marker_values(const Axes& axes) {
  std::vector<double> values;
  for (const Series& series : axes.series)
    if (const auto* m = std::get_if<MarkerLine>(&series))
      if (m->vertical) values.push_back(m->value);
  return values;
}

// The distinct section points of the chain, in the given coordinate, against Ω.
Points expected_section(double shift, int coordinate) {
  Points points;
  const auto add = [&](double Omega, double x) {
    State p = point(x);
    p.array() += State(shift, -shift, shift, shift).array();
    points.insert({Omega, p[coordinate]});
  };
  add(0.40, 0.31);
  add(0.45, 0.52);
  add(0.45, 0.61);
  return points;
}

TEST(ReportFigures, BifurcationXPlotsTheSectionXAndBifurcationYTheSectionY) {
  const Made m = make(synthetic());
  const Figure& x = m.figure("pd-bifurcation-x");
  const Figure& y = m.figure("pd-bifurcation-y");
  EXPECT_EQ(scatter_points(x.axes[0]), expected_section(0.0, 0));
  EXPECT_EQ(scatter_points(y.axes[0]), expected_section(0.0, 1));
  EXPECT_EQ(x.axes[0].y.key, "x");
  EXPECT_EQ(y.axes[0].y.key, "y");
  // The onset line is the refined onset, not the grid speed where the chain first left period-1.
  EXPECT_EQ(marker_values(x.axes[0]), std::vector<double>{0.4321});
  EXPECT_EQ(scatter_points(m.figure("tvs-bifurcation-x").axes[0]), expected_section(5.0, 0));
}

TEST(ReportFigures, ComparisonDiagramStacksEachControllersSectionX) {
  const Made m = make(synthetic());
  const Figure& c = m.figure("compare-bifurcation-x");
  ASSERT_EQ(c.axes.size(), 2u);
  EXPECT_EQ(scatter_points(c.axes[0]), expected_section(0.0, 0));
  EXPECT_EQ(scatter_points(c.axes[1]), expected_section(5.0, 0));
}

TEST(ReportFigures, OrbitPlotsTheTimeSeriesYAgainstXAndTheSectionPointsOnIt) {
  const Made m = make(synthetic());
  const Axes& orbit = m.figure("pd-orbit-0.55").axes[0];
  const LineSeries* path = line_labelled(orbit, "orbit");
  ASSERT_NE(path, nullptr);
  ASSERT_EQ(path->x.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(path->x[i], 0.01 * i);
    EXPECT_DOUBLE_EQ(path->y[i], -0.5 - 0.01 * i);
  }
  Points section;
  for (double x : {0.40, 0.45, 0.50, 0.55, 0.60}) section.insert({x, -1.0 - x});
  EXPECT_EQ(scatter_points(orbit), section);
}

TEST(ReportFigures, PoincarePlanesPlotYOrTheVelocityAgainstX) {
  Points xy, xxdot;
  for (double x : {0.40, 0.45, 0.50, 0.55, 0.60}) xy.insert({x, -1.0 - x}), xxdot.insert({x, 2.0 + x});
  EXPECT_EQ(scatter_points(make(synthetic(PoincarePlane::x_y)).figure("pd-poincare-0.55").axes[0]), xy);
  EXPECT_EQ(scatter_points(make(synthetic(PoincarePlane::x_xdot)).figure("pd-poincare-0.55").axes[0]), xxdot);
  const Figure both = make(synthetic(PoincarePlane::both)).figure("pd-poincare-0.55");
  ASSERT_EQ(both.axes.size(), 2u);
  EXPECT_EQ(scatter_points(both.axes[0]), xy);
  EXPECT_EQ(scatter_points(both.axes[1]), xxdot);
}

TEST(ReportFigures, SpectrumPlotsTheOneSidedSpectrumAndFullSpectrumTheFullOne) {
  const Made m = make(synthetic());
  const auto first_line = [](const Axes& axes) -> const LineSeries& {
    for (const Series& series : axes.series)
      if (const auto* l = std::get_if<LineSeries>(&series)) return *l;
    throw std::out_of_range("no line");
  };
  const LineSeries& one = first_line(m.figure("pd-spectrum-0.55").axes[0]);
  ASSERT_FALSE(one.x.empty());
  for (std::size_t i = 0; i < one.x.size(); ++i) {
    EXPECT_GE(one.x[i], 0.0);
    EXPECT_NEAR(one.y[i], -50.0 - std::round(one.x[i] / 0.1), 1e-9) << "bin at " << one.x[i];
  }
  const LineSeries& full = first_line(m.figure("pd-full-spectrum-0.55").axes[0]);
  ASSERT_FALSE(full.x.empty());
  EXPECT_LT(full.x.front(), 0.0) << "the full spectrum has the backward-whirl half";
  for (std::size_t i = 0; i < full.x.size(); ++i) {
    const double k = std::round(full.x[i] / 0.1);
    EXPECT_NEAR(full.y[i], -20.0 - 0.5 * k * k, 1e-9) << "bin at " << full.x[i];
  }
}

TEST(ReportFigures, RunupFigureDrawsEveryRampOfTheControllerOverItsOwnSweeps) {
  Synthetic s = synthetic();
  RunupRun up, down;
  up.spec.controller = down.spec.controller = s.results.controllers.front().spec.name;
  RampOutcome a;
  a.from = 0.1, a.to = 2.0, a.rate = 1e-3, a.strike_Omega = 0.56;
  a.envelope_Omega = {0.1, 0.3, 0.5}, a.envelope_radius = {0.01, 0.2, 0.9};
  RampOutcome b = a;
  b.from = 1.7, b.to = 0.1, b.rate = 0.2, b.strike_Omega = std::nan("");
  b.envelope_Omega = {1.7, 1.0}, b.envelope_radius = {0.25, 0.24};
  up.ramps = {a}, down.ramps = {b};
  s.results.transients.runups = {up, down};
  const Made m = make(s);
  const Figure& fig = m.figure(s.results.controllers.front().spec.name + "-runup");
  ASSERT_EQ(fig.axes.size(), 1u);
  ASSERT_GT(s.results.controllers.size(), 1u);
  const LineSeries* slow = line_labelled(fig.axes[0], "dΩ/dτ = 0.001");
  const LineSeries* coast = line_labelled(fig.axes[0], "dΩ/dτ = 0.2 ↓");
  ASSERT_NE(slow, nullptr);
  ASSERT_NE(coast, nullptr);
  EXPECT_EQ(slow->x, a.envelope_Omega);
  EXPECT_EQ(slow->y, a.envelope_radius);
  EXPECT_EQ(slow->style, LineStyle::solid);
  EXPECT_EQ(coast->x, b.envelope_Omega);
  EXPECT_EQ(coast->style, LineStyle::dashed) << "a coast-down is dashed";
  // The steady largest radius is the report's own chain, NaN where it struck the stator.
  const ChainResult& chain = s.results.controllers.front().chains.front();
  Points expected;
  for (const SpeedResult& speed : chain.speeds)
    if (speed.classification.response.kind != ResponseKind::struck_stator)
      expected.insert({speed.Omega, speed.max_radius});
  Points drawn;
  for (const Series& series : fig.axes[0].series)
    if (const auto* sc = std::get_if<ScatterSeries>(&series); sc && sc->data_label.starts_with("steady-")) {
      for (std::size_t i = 0; i < sc->x.size(); ++i)
        if (!std::isnan(sc->y[i])) drawn.insert({sc->x[i], sc->y[i]});
    }
  EXPECT_EQ(drawn, expected);
  for (const ReportFigure& f : m.set.figures) {
    EXPECT_NE(f.id, s.results.controllers.back().spec.name + "-runup") << "a controller without ramps has none";
    if (f.id.ends_with("-runup")) {
      EXPECT_EQ(f.section, FigureSection::transients);
    }
  }
}

TEST(ReportFigures, ContactPlotsRadiusAboveFractionWithGapsWhereTheRotorStruck) {
  const Made m = make(synthetic());
  const Figure& contact = m.figure("compare-contact");
  ASSERT_EQ(contact.axes.size(), 2u);
  const LineSeries* radius = line_labelled(contact.axes[0], "PD");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->x, (std::vector<double>{0.40, 0.45, 0.50}));
  EXPECT_DOUBLE_EQ(radius->y[0], 0.2 + 0.40);
  EXPECT_DOUBLE_EQ(radius->y[1], 0.2 + 0.45);
  EXPECT_TRUE(std::isnan(radius->y[2])) << "struck: no radius over recorded periods";
  const auto& fraction = contact.axes[1].series;
  const LineSeries* pd_fraction = nullptr;
  for (const Series& series : fraction)
    if (const auto* l = std::get_if<LineSeries>(&series); l && !pd_fraction) pd_fraction = l;
  ASSERT_NE(pd_fraction, nullptr);
  EXPECT_DOUBLE_EQ(pd_fraction->y[0], 0.1 * 0.40);
  EXPECT_DOUBLE_EQ(pd_fraction->y[1], 0.1 * 0.45);
  EXPECT_TRUE(std::isnan(pd_fraction->y[2]));
}

TEST(ReportFigures, MultipliersPlotTheRefinedOrbitsLargestModulusOnlyWherePeriodic) {
  const Made m = make(synthetic());
  for (const char* id : {"pd-multipliers", "compare-multipliers"}) {
    const LineSeries* pd = line_labelled(m.figure(id).axes[0], "PD");
    ASSERT_NE(pd, nullptr) << id;
    EXPECT_EQ(pd->x, (std::vector<double>{0.40, 0.45, 0.50})) << id;
    EXPECT_DOUBLE_EQ(pd->y[0], 0.9 - 0.040) << id;
    EXPECT_DOUBLE_EQ(pd->y[1], 0.9 - 0.045) << id;
    EXPECT_TRUE(std::isnan(pd->y[2])) << id << ": no periodic orbit where the rotor struck";
  }
}

TEST(ReportFigures, RegimeStripTilesTheSweepWithHalfWayBandsAndMarksTheRefinedOnset) {
  const Made m = make(synthetic());
  const auto it = std::find_if(m.set.figures.begin(), m.set.figures.end(),
                               [](const ReportFigure& f) { return f.id == "compare-regimes"; });
  ASSERT_NE(it, m.set.figures.end());
  // Each grid speed owns the half-way interval to its neighbours.
  EXPECT_NE(it->csv.find("pd,up,0.4,0.425,period-1\npd,up,0.425,0.475,period-2\npd,up,0.475,0.5,struck-stator\n"),
            std::string::npos)
      << it->csv;
  bool onset_line = false;
  for (const Series& series : it->figure->axes[0].series)
    if (const auto* l = std::get_if<LineSeries>(&series);
        l && l->x.size() == 2 && l->x[0] == 0.4321 && l->x[1] == 0.4321)
      onset_line = true;
  EXPECT_TRUE(onset_line) << "the PD row's onset mark at the refined 0.4321";
}

TEST(ReportFigures, StrikeFiguresPlotThePathToTheStrikeAndItsRadius) {
  Synthetic s = synthetic();
  DetailResult& d = s.results.controllers[0].details[0];
  d.speed = speed(0.55, "struck-stator", {}, 0.0);
  d.speed.end_tau = 12.5;
  StrikeTrace trace;
  for (int i = 0; i < 6; ++i) {
    trace.tau.push_back(2.0 * i);
    trace.states.push_back(State(0.1 * i, -0.15 * i, 9.0, 9.0));
  }
  trace.strike_tau = 12.5;
  d.strike = trace;
  d.spectrum.reset();
  d.full.reset();
  const Made m = make(s);
  const Axes& orbit = m.figure("pd-orbit-0.55").axes[0];
  const LineSeries* path = line_labelled(orbit, "orbit from the initial state");
  ASSERT_NE(path, nullptr);
  ASSERT_EQ(path->x.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(path->x[i], 0.1 * i);
    EXPECT_DOUBLE_EQ(path->y[i], -0.15 * i);
  }
  EXPECT_EQ(scatter_points(orbit), (Points{{0.5, -0.75}})) << "the last sample before the strike";
  const Axes& radius = m.figure("pd-radius-0.55").axes[0];
  const LineSeries* r = line_labelled(radius, "r = √(x² + y²)");
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->x.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(r->x[i], 2.0 * i);
    EXPECT_NEAR(r->y[i], std::hypot(0.1 * i, 0.15 * i), 1e-15);
  }
  EXPECT_EQ(marker_values(radius), std::vector<double>{12.5}) << "the strike time";
}

TEST(ReportFigures, MathieuChartShadesTheUnstableCellAtItsOmegaAndP2) {
  Synthetic s = synthetic();
  ControllerResults& tvs = s.results.controllers[1];
  tvs.spec.gains.P2 = 0.05;
  StabilityChart chart;
  chart.Omega = {0.4, 0.5, 0.6};
  chart.P2 = {0.0, 0.05, 0.1};
  chart.max_abs = {0.9, 0.9, 0.9,   //
                   0.9, 0.9, 0.9,   //
                   0.9, 0.9, 1.2};  // unstable only at P2 = 0.1, Ω = 0.6
  tvs.chart = chart;
  const Made m = make(s);
  const Axes& ax = m.figure("tvs-mathieu").axes[0];
  std::vector<Rect> shaded;
  for (const Series& series : ax.series)
    if (const auto* r = std::get_if<RectSeries>(&series)) shaded.insert(shaded.end(), r->rects.begin(), r->rects.end());
  ASSERT_EQ(shaded.size(), 1u);
  EXPECT_LT(shaded[0].x0, 0.6);
  EXPECT_GT(shaded[0].x1, 0.6);
  EXPECT_GT(shaded[0].x0, 0.5) << "the cell of Ω = 0.6 only";
  EXPECT_LT(shaded[0].y0, 0.1);
  EXPECT_GE(shaded[0].y1, 0.1);
  EXPECT_GT(shaded[0].y0, 0.05) << "the cell of P2 = 0.1 only";
  bool study_line = false;
  for (const Series& series : ax.series)
    if (const auto* l = std::get_if<MarkerLine>(&series); l && !l->vertical && l->value == 0.05) study_line = true;
  EXPECT_TRUE(study_line) << "the study's P2 drawn as a line";
}

TEST(ReportFigures, WaterfallIsDrawnFromTheFullSpectraWithTheirBackwardWhirl) {
  Synthetic s = synthetic();
  for (ControllerResults& r : s.results.controllers) {
    r.cascade.clear();
    for (double Omega : {0.40, 0.45, 0.50}) {
      DetailResult d = detail_for(0.0);
      r.cascade.push_back({Omega, d.spectrum, d.full});
    }
  }
  const Made m = make(s);
  double lowest = 0.0;
  for (const Series& series : m.figure("pd-waterfall").axes[0].series)
    if (const auto* r = std::get_if<RectSeries>(&series))
      for (const Rect& rect : r->rects) lowest = std::min(lowest, rect.y0);
  EXPECT_LT(lowest, -0.5) << "cells below ω = 0: the backward whirl only the full spectrum has";
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

MapResult synthetic_map(std::vector<Direction> directions) {
  MapResult map;
  map.spec.controller = "tvs";
  map.spec.param = parse_map_parameter("controller.tvs.P2");
  map.spec.directions = directions;
  map.spec.omegas = {0.5, 0.6};
  map.spec.onset_tol = 1e-3;
  for (double value : {0.0, 0.05}) {
    map.spec.rows.push_back({value, {}, {}, {}});
    for (Direction d : directions) {
      MapChain c;
      c.index = map.chains.size();
      c.value = value;
      c.direction = d;
      c.speeds = {{0.5, {ResponseKind::periodic, 1}, 0.25}, {0.6, {ResponseKind::struck_stator, 0}, 1.0}};
      c.onset.found = true;
      c.onset.refined = 0.55 + value;
      map.chains.push_back(c);
    }
  }
  return map;
}

// The series of a figure with a line style, each with what names it (legend label, data label, tag).
struct NamedStyle {
  std::string name;
  LineStyle style;
  bool line = false;  // a LineSeries (run-up ramps are lines named by their rate)
};
std::vector<NamedStyle> styled_series(const Figure& fig) {
  std::vector<NamedStyle> out;
  for (const Axes& axes : fig.axes)
    for (const Series& series : axes.series) {
      if (const auto* l = std::get_if<LineSeries>(&series))
        out.push_back({l->label + " | " + l->data_label, l->style, true});
      else if (const auto* m = std::get_if<MarkerLine>(&series))
        out.push_back({m->label + " | " + m->tag, m->style, false});
      else if (const auto* c = std::get_if<CircleSeries>(&series))
        out.push_back({c->label, c->style, false});
    }
  return out;
}

LineStyle style_of(const std::string& word) {
  if (word == "dashed") return LineStyle::dashed;
  if (word == "dotted") return LineStyle::dotted;
  if (word == "solid") return LineStyle::solid;
  return LineStyle::dash_dot;
}

// How a caption names a series beside its style: the phrase (its first group the style word) and which series it
// means. Every style word of every caption must be part of one of these phrases, so a new caption that names a style
// needs its rule here.
struct StyleRule {
  std::string phrase;
  std::function<bool(const NamedStyle&, const std::smatch&)> names;
};
bool has(const NamedStyle& s, const std::string& text) { return s.name.find(text) != std::string::npos; }
const std::vector<StyleRule>& style_rules() {
  static const std::vector<StyleRule> rules = {
      {"(solid|dashed|dotted|dash-dotted|dash-dot) line: onset",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "onset"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) where stable",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "period-1 branch, stable"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) where unstable",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "period-1 branch, unstable"); }},
      {"\\((solid|dashed|dotted|dash-dotted|dash-dot) stable",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "period-2 branch, stable"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) unstable\\)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "period-2 branch, unstable"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) vertical: the strike time",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "strike τ"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot): ω = ±Ω",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "±Ω"); }},
      {"onsets (solid|dashed|dotted|dash-dotted)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "onset"); }},
      {"clearance c \\(?(solid|dashed|dotted|dash-dotted|dash-dot)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "c/g₀") || has(s, "clearance"); }},
      {"clearance circle \\(?(solid|dashed|dotted|dash-dotted|dash-dot)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "c/g₀") || has(s, "clearance"); }},
      {"our onset \\(upward sweep\\) (solid|dashed|dotted|dash-dotted|dash-dot)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "onset (upward sweep)"); }},
      {"the paper's onset (solid|dashed|dotted|dash-dotted|dash-dot)",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "paper's onset"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot): run-up",  // the ramps are lines named by their rate; a coast-down's
                                                              // ends in ↓
       [](const NamedStyle& s, const std::smatch&) {
         return s.line && !s.name.empty() && std::isdigit(static_cast<unsigned char>(s.name[0])) && !has(s, "↓");
       }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) ↓: coast-down",
       [](const NamedStyle& s, const std::smatch&) { return s.line && has(s, " ↓ |"); }},
      {"(solid|dashed|dotted|dash-dotted|dash-dot) (up|down)\\b",
       [](const NamedStyle& s, const std::smatch& m) { return has(s, "onset, " + m[2].str() + " sweep"); }},
      {"(dash-dotted): the contact-free natural frequency",
       [](const NamedStyle& s, const std::smatch&) { return has(s, "natural_frequency"); }},
  };
  return rules;
}

// A caption's "dashed", "dotted", "solid" and "dash-dotted" come from the figure's own series: every style word of a
// caption belongs to a phrase that names a series, and the series it names are drawn in that style (issue 30:
// "onsets dashed" over dotted onsets, a dashed down-sweep line that a map with one direction does not draw).
void expect_styles_match_named_series(const ReportFigure& f, int& checked) {
  const std::vector<NamedStyle> series = styled_series(*f.figure);
  const std::string& caption = f.caption;
  std::vector<std::pair<std::size_t, std::size_t>> covered;  // caption spans of the style words a rule checked
  for (const StyleRule& rule : style_rules()) {
    const std::regex phrase(rule.phrase);
    for (auto it = std::sregex_iterator(caption.begin(), caption.end(), phrase); it != std::sregex_iterator(); ++it) {
      const std::smatch& m = *it;
      const LineStyle style = style_of(m[1].str());
      int named = 0;
      for (const NamedStyle& s : series) {
        if (!rule.names(s, m)) continue;
        ++named;
        EXPECT_EQ(s.style, style) << f.id << ": \"" << m.str() << "\" but the series \"" << s.name
                                  << "\" is drawn in another style";
      }
      EXPECT_GT(named, 0) << f.id << ": \"" << m.str() << "\" names no series the figure draws: " << caption;
      covered.push_back(
          {static_cast<std::size_t>(m.position(1)), static_cast<std::size_t>(m.position(1) + m.length(1))});
      ++checked;
    }
  }
  // Every style word is inside a checked phrase.
  const std::regex word("dash-dotted|dash-dot|dashed|dotted|solid");
  for (auto it = std::sregex_iterator(caption.begin(), caption.end(), word); it != std::sregex_iterator(); ++it) {
    const auto at = static_cast<std::size_t>(it->position());
    const bool in_rule =
        std::any_of(covered.begin(), covered.end(), [&](const auto& c) { return c.first <= at && at < c.second; });
    EXPECT_TRUE(in_rule) << f.id << ": the caption names the style \"" << it->str()
                         << "\" in a phrase no rule of this test knows: " << caption;
  }
}

TEST(ReportFigures, EveryLineStyleACaptionNamesIsTheStyleOfTheSeriesItNames) {
  Synthetic s = synthetic();
  s.results.maps = {synthetic_map({Direction::up})};
  const Made made = make(s);
  int checked = 0;
  for (const ReportFigure& f : made.set.figures)
    if (f.figure) expect_styles_match_named_series(f, checked);
  EXPECT_GT(checked, 5);
  // Both directions mapped: both styles are named, and each drawn by its own direction's onset line.
  s.results.maps = {synthetic_map({Direction::up, Direction::down})};
  const Made both = make(s);
  for (const ReportFigure& f : both.set.figures)
    if (f.section == FigureSection::maps) {
      EXPECT_NE(f.caption.find("dashed down"), std::string::npos) << f.caption;
      expect_styles_match_named_series(f, checked);
    }
}

// A report of a study with a [[runup]] table and a [drop] draws the run-up's radius against Ω per controller and the
// drop's orbit and r(τ) in the "transients" section, and states the drop in summary.json and on the page with
// the same sentence.
TEST(ReportFigures, ARunupTableAndADropGetTheirFiguresAndTheirSentence) {
  const fs::path root = fs::temp_directory_path() / ("whirl-transient-report-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path study_file = root / "transients.toml";
  std::ofstream(study_file) << whirl_test::slurp(fs::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml")
                            << "\n[[runup]]\ncontroller = \"pd\"\nfrom = 0.30\nto = 0.34\nrates = [1e-2, 2e-2]\n"
                               "samples_per_period = 4\n\n[drop]\ncontroller = \"tvs\"\nomega = 0.3\ntau = 5.0\n"
                               "duration = 20.0\nW = 0.05\n";
  const Study study =
      load_study(study_file, {"sweep.count=12", "figures.cascade_speeds=4", "stability.mathieu_grid=[8, 4]",
                              "figures.include=[\"bifurcation-x\", \"runup\", \"drop-orbit\", "
                              "\"drop-time\"]"});
  ReportOptions options;
  options.out = root / "r";
  options.use_cache = false;
  options.render_3d = false;
  write_report(study, options);
  const fs::path figures = root / "r" / "figures";
  for (const std::string& stem : {figure_stem("pd", FigureKind::runup), figure_stem("tvs", FigureKind::drop_orbit),
                                  figure_stem("tvs", FigureKind::drop_time)})
    for (const char* format : {".png", ".svg"}) EXPECT_TRUE(fs::exists(figures / (stem + format))) << stem << format;
  // No [[runup]] for TVS: no TVS run-up figure.
  EXPECT_FALSE(fs::exists(figures / (figure_stem("tvs", FigureKind::runup) + ".png")));
  const auto summary = nlohmann::json::parse(whirl_test::slurp(root / "r" / "summary.json"));
  ASSERT_TRUE(summary["transients"]["drop"].is_object()) << summary["transients"].dump();
  const std::string sentence = summary["transients"]["drop"]["sentence"];
  EXPECT_NE(sentence.find("under W = 0.05 (drop.W)"), std::string::npos) << sentence;
  EXPECT_EQ(summary["transients"]["ramps"].size(), 2u);
  const std::string html = whirl_test::slurp(root / "r" / "index.html");
  EXPECT_NE(html.find(figure_stem("tvs", FigureKind::drop_orbit)), std::string::npos);
  fs::remove_all(root);
}

TEST(FigureKinds, EveryKindHasABuilderAtAStageOfItsSections) {
  for (const FigureKindInfo& row : figure_kind_table) {
    int builders = 0;
    for (const FigureBuilder& b : figure_builders()) {
      if (b.kind != row.kind) continue;
      ++builders;
      EXPECT_NE(b.add, nullptr) << row.name;
      // The stage says which section its figures go to (the machine stage draws both kinds of figure).
      const FigureSection section = b.stage == FigureStage::comparison   ? FigureSection::compare
                                    : b.stage == FigureStage::transients ? FigureSection::transients
                                                                         : FigureSection::controller;
      if (b.stage != FigureStage::machine) {
        EXPECT_TRUE(row.filed_in(section)) << row.name;
      }
    }
    EXPECT_GE(builders, 1) << "figure kind " << row.name << " has no builder in output/report_figures.cpp";
  }
}

// Draws a blank image of the asked size: every 3D scene stays in the set, with its caption.
class BlankRenderer final : public Renderer3D {
 public:
  std::string name() const override { return "blank"; }
  Render3DResult render(const Scene3D&, int width, int height) override {
    RgbaImage image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4, 255)};
    return {std::move(image), {}};
  }
};

// The quick study (which draws every kind but the run-up and drop ones) with a [[runup]] table and a [drop], coarse.
TEST(FigureKinds, EveryKindIsDrawnWithACaptionInItsSections) {
  const fs::path root = fs::temp_directory_path() / ("whirl-figure-kinds-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path study_file = root / "every-kind.toml";
  std::ofstream(study_file) << whirl_test::slurp(fs::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml")
                            << "\n[[runup]]\ncontroller = \"pd\"\nfrom = 0.30\nto = 0.50\nrates = [1e-3]\n"
                               "samples_per_period = 16\n\n[drop]\ncontroller = \"tvs\"\nomega = 0.3\ntau = 5.0\n"
                               "duration = 20.0\nW = 0.05\n";
  std::string every_kind;  // figures.include naming every kind a study may ask for
  for (FigureKind k : figure_kinds)
    every_kind.append(every_kind.empty() ? "\"" : ", \"").append(kind_name(k)).append("\"");
  const Study study = load_study(study_file, {"sweep.count=12", "figures.cascade_speeds=4",
                                              "stability.mathieu_grid=[8, 4]", "figures.include=[" + every_kind + "]"});
  RunOptions run;
  run.threads = 2;
  const StudyResults results = run_study(study, run);
  const MachineReport machine = machine_report(study, results, 2);
  BlankRenderer renderer;
  const FigureSet set = make_figures(study, results, root / "r", renderer, 2, &machine);
  EXPECT_TRUE(set.missing.empty());
  for (const FigureKindInfo& row : figure_kind_table) {
    std::set<FigureSection> sections;
    for (const ReportFigure& f : set.figures) {
      if (f.kind != row.kind) continue;
      sections.insert(f.section);
      EXPECT_TRUE(row.filed_in(f.section)) << f.id << " in section " << section_name(f.section);
      EXPECT_EQ(f.figure.has_value(), row.drawing == FigureDrawing::plot) << f.id;
      EXPECT_TRUE(f.caption.size() > 20 && f.caption.ends_with(".")) << f.id << ": " << f.caption;
      const std::string stem =
          f.section == FigureSection::compare ? compare_stem(row.kind) : std::string("-").append(row.name);
      EXPECT_NE(f.id.find(stem), std::string::npos) << f.id << " is named after its kind " << row.name;
    }
    // Every section its row names: bifurcation-x and multipliers draw a controller's figure and the comparison's.
    for (const FigureSection s : {FigureSection::controller, FigureSection::compare, FigureSection::transients})
      EXPECT_EQ(sections.count(s), row.filed_in(s) ? 1u : 0u)
          << "figure kind " << row.name << " in section " << section_name(s);
  }
  fs::remove_all(root);
}

// A controller may be named like a shared section of the page ("compare" is refused: it prefixes the comparison's
// figures): one named "maps" or "transients" keeps its figures in its own section, numbered with its own, not in the
// maps or run-up section (both shown here: the study has a [[map]], and the run-up section lists what it holds).
TEST(ReportFigures, AControllerNamedLikeASharedSectionKeepsItsFiguresInItsOwnSection) {
  const fs::path root = fs::temp_directory_path() / ("whirl-section-names-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path study_file = root / "sections.toml";
  std::ofstream(study_file) << R"([report]
name = "sections"

[controller.maps]
kind = "pd"
label = "PD"
p = 1.255
d = 0.045

[controller.transients]
kind = "tvs"
label = "TVS"
P1 = 1.8
P2 = 0.05
d = 0.045

[simulation]
transient_periods = 40
section_points = 8
samples_per_period = 32
tolerance = 1e-6

[sweep]
from = 0.3
to = 0.5
count = 3
section_points = 8
onset_tol = 0.05

[detail]
speeds = [0.4]
spectrum_periods = 16

[figures]
dpi = 50
formats = ["svg"]
include = ["bifurcation-x", "orbit", "regimes"]

[stability]
mathieu_grid = [4, 4]
floquet = false

[[map]]
controller = "transients"
param = "controller.transients.P2=0:0.1:2"
omega = "0.3:0.5:3"
direction = "up"
)";
  const Study study = load_study(study_file);
  ReportOptions options;
  options.out = root / "r";
  options.use_cache = false;
  options.render_3d = false;
  write_report(study, options);
  const auto summary = nlohmann::json::parse(whirl_test::slurp(root / "r" / "summary.json"));
  const std::string html = whirl_test::slurp(root / "r" / "index.html");
  const std::vector<std::string> ids = summary["figures"];
  for (const std::string& id :
       {figure_stem("maps", FigureKind::bifurcation_x), figure_stem("maps", FigureKind::orbit, 0.4),
        figure_stem("transients", FigureKind::bifurcation_x), figure_stem("transients", FigureKind::orbit, 0.4)}) {
    ASSERT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
    // Once on the page: under its controller, not again in the maps or run-up section.
    const std::string anchor = "id=\"fig-" + id + "\"";
    std::size_t shown = 0;
    for (std::size_t at = html.find(anchor); at != std::string::npos; at = html.find(anchor, at + 1)) ++shown;
    EXPECT_EQ(shown, 1u) << id;
  }
  // Numbered as the page shows them: the comparison's regime strip first, then each controller's in study order.
  RunOptions run;
  const StudyResults results = run_study(study, run);
  auto renderer = make_null_renderer();
  const FigureSet set = make_figures(study, results, root / "figures", *renderer);
  std::vector<std::string> numbered(set.figures.size());
  for (const ReportFigure& f : set.figures) {
    EXPECT_EQ(f.section == FigureSection::compare, f.id.starts_with("compare-")) << f.id;
    if (f.section == FigureSection::controller) {
      EXPECT_TRUE(f.id.starts_with(f.controller + "-")) << f.id;
    }
    const std::size_t number = std::stoul(f.number.substr(1));
    ASSERT_TRUE(number >= 1 && number <= numbered.size()) << f.number;
    numbered[number - 1] = f.id;
  }
  EXPECT_EQ(numbered, (std::vector<std::string>{"compare-bifurcation-x", "compare-regimes", "transients-map-P2",
                                                "maps-bifurcation-x", "maps-orbit-0.4", "transients-bifurcation-x",
                                                "transients-orbit-0.4"}));
  fs::remove_all(root);
}

}  // namespace
}  // namespace whirl
