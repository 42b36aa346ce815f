#include "output/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "base/number_text.hpp"
#include "figure/builders.hpp"
#include "figure/census_figures.hpp"
#include "figure/map_figures.hpp"
#include "figure/naming.hpp"
#include "figure/scene3d.hpp"
#include "figure/strike_figures.hpp"
#include "figure/transient_figures.hpp"
#include "output/census_output.hpp"
#include "output/figure_writer.hpp"
#include "output/machine_figures.hpp"
#include "output/map_output.hpp"
#include "output/report_csv.hpp"
#include "pipeline/transient_stage.hpp"
#include "report/bifurcation_text.hpp"
#include "report/figure_captions.hpp"
#include "report/units_text.hpp"
#include "study/map_study.hpp"

namespace whirl {

namespace {

// The style of the first line the figure draws under this legend label (a line with points, or a marker line).
std::optional<LineStyle> line_style_of(const Figure& fig, const std::string& label) {
  for (const Axes& axes : fig.axes)
    for (const Series& series : axes.series) {
      if (const auto* l = std::get_if<LineSeries>(&series); l && l->label == label && l->x.size() >= 2) return l->style;
      if (const auto* m = std::get_if<MarkerLine>(&series); m && m->label == label) return m->style;
    }
  return std::nullopt;
}

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

std::string parameters_text(const Study& study) {
  const RotorParams& r = study.rotor;
  return "U = " + decimal_text(r.U) + ", Kc = " + decimal_text(r.Kc) + ", μ = " + decimal_text(r.mu) +
         ", W = " + decimal_text(r.W) + ", c = " + decimal_text(r.clearance) + ", α = " + decimal_text(r.alpha);
}

// The located bifurcations of the continued branch, tagged on the diagram above the data.
std::vector<BifurcationMark> bifurcation_marks(const ControllerResults& r) {
  std::vector<BifurcationMark> marks;
  if (r.stability)
    for (const Bifurcation& b : r.stability->bifurcations) marks.push_back({b.Omega, bifurcation_type_name(b.type)});
  return marks;
}

// A controller's label, colour, dash and marker, by its place in the study.
ControllerLook look_of(const Study& study, const ControllerSpec& spec) {
  for (std::size_t i = 0; i < study.controllers.size(); ++i)
    if (study.controllers[i].name == spec.name) return controller_look(i, spec.label);
  return controller_look(study.controllers.size(), spec.label);
}

// The paper's stated intervals for one controller, as regime bands.
std::vector<RegimeBand> paper_bands(const Study& study, const std::string& controller) {
  std::vector<RegimeBand> bands;
  for (const PaperInterval& p : study.paper.intervals)
    if (p.controller == controller) bands.push_back({p.from, p.to, p.cls});
  return bands;
}

BifurcationInput bifurcation_input(const Study& study, const ControllerResults& r, const ChainResult& chain,
                                   const Onset* onset, SectionCoordinate coordinate) {
  BifurcationInput in;
  in.controller = look_of(study, r.spec);
  in.bifurcations = bifurcation_marks(r);
  in.coordinate = coordinate;
  const int index = state_index(coordinate);
  for (const SpeedResult& s : chain.speeds) {
    const ResponseClass& cls = s.classification.response;
    if (s.section.empty()) {
      in.omega.push_back(s.Omega);
      in.value.push_back(nan_value);
      in.response_class.push_back(cls);
    }
    // A settled period-n response repeats its n points: plot (and export) each distinct point once, where
    // distinct means more than 1e-6 apart — far below a pixel, far above the settle tolerance.
    std::vector<double> plotted;
    for (const State& p : s.section) {
      const double v = p[index];
      if (std::any_of(plotted.begin(), plotted.end(), [&](double q) { return std::abs(q - v) < 1e-6; })) continue;
      plotted.push_back(v);
      in.omega.push_back(s.Omega);
      in.value.push_back(v);
      in.response_class.push_back(cls);
    }
  }
  if (onset && onset->found) in.onset = onset->refined;
  // The census's attractors at its speeds: a periodic one's refined points, a cloud's first 16 points. The census
  // cuts at Ωτ ≡ 0: drawn only when the sweep's section is there too.
  if (r.census && study.simulation.section_phase == 0.0)
    for (const SpeedCensus& c : r.census->speeds)
      for (const CensusAttractor& a : c.attractors) {
        const std::vector<State>& points = a.orbit.empty() ? a.cloud : a.orbit;
        for (std::size_t k = 0; k < points.size() && k < 16; ++k) {
          in.census_omega.push_back(c.Omega);
          in.census_value.push_back(points[k][index]);
        }
      }
  // The continued branches, one segment per run of one stability (neighbouring runs share their end point).
  if (r.stability && r.stability->ran) {
    auto add = [&](const ContinuedBranch& branch) {
      BifurcationBranch segment;
      for (const BranchPoint& p : branch.points) {
        if (!segment.omega.empty() && p.stable != segment.stable) {
          segment.omega.push_back(p.Omega);
          segment.value.push_back(p.point[index]);
          in.branches.push_back(segment);
          segment = BifurcationBranch{};
        }
        if (segment.omega.empty()) segment.stable = p.stable, segment.period = branch.period;
        segment.omega.push_back(p.Omega);
        segment.value.push_back(p.point[index]);
      }
      if (segment.omega.size() > 1) in.branches.push_back(segment);
    };
    add(r.stability->branch);
    for (const ContinuedBranch& doubled : r.stability->doubled) add(doubled);
  }
  return in;
}

// What the figures of one controller share: its results, its main sweep and the parameters its captions name.
struct ControllerContext {
  const Study& study;
  const ControllerResults& r;
  const ChainResult* chain;  // the main sweep (the paper's diagrams are upward sweeps), or null
  const Onset* onset;        // its onset, or null
  std::string params;        // the rotor's parameters; the controller's label and gains

  ControllerContext(const Study& s, const ControllerResults& results)
      : study(s),
        r(results),
        chain(results.main_chain()),
        onset(chain ? results.onset(chain->spec.direction) : nullptr),
        params(parameters_text(s) + "; " + results.spec.label + " " + gains_text(results.spec)) {}

  const std::string& name() const { return r.spec.name; }
  ControllerLook look() const { return look_of(study, r.spec); }

  SweepFacts sweep() const {
    SweepFacts s;
    s.label = r.spec.label;
    s.direction = chain->spec.direction;
    s.speeds = chain->speeds.size();
    s.section_points = study.sweep.section_points;
    if (onset && onset->found) s.onset = onset->refined;
    s.continued = r.stability && r.stability->ran;
    s.doubled = s.continued && !r.stability->doubled.empty();
    s.continued_points = s.continued && !r.stability->branch.points.empty();
    s.params = params;
    s.units = study.units;
    return s;
  }

  DetailFacts detail(const DetailResult& d) const {
    return {r.spec.label, d.speed.Omega, d.speed.classification.response, d.speed.transient_periods,
            params,       study.units};
  }

  // The key detail speed's figures are candidates for the handout.
  bool key_speed(double Omega) const { return Omega == study.detail.speeds.front(); }
};

}  // namespace

// What a builder draws from: the study and its results, and at the per-controller stages one controller (and one of
// its detail results, or one of the study's detail speeds).
struct FigureInputs {
  const Study& study;
  const StudyResults& results;
  const MachineReport* machine = nullptr;         // stage machine
  const ControllerContext* controller = nullptr;  // stages sweep, detail, detail_speed, after_details
  const DetailResult* detail = nullptr;           // stage detail
  double speed = 0;                               // stage detail_speed
};

namespace {

// The largest multiplier modulus of the sweep's Newton-refined periodic orbits; NaN where there is none.
MultiplierCurve sweep_multiplier_curve(const Study& study, const ControllerResults& r, const ChainResult& chain) {
  MultiplierCurve curve;
  curve.controller = look_of(study, r.spec);
  for (const SpeedResult& s : chain.speeds) {
    curve.omega.push_back(s.Omega);
    const bool periodic = s.classification.response.kind == ResponseKind::periodic && s.classification.orbit.converged;
    curve.max_modulus.push_back(periodic ? s.classification.orbit.max_multiplier : nan_value);
  }
  return curve;
}

// Its last `periods` forcing periods of a detail speed's time series: the index of the first sample kept.
std::size_t tail_start(const DetailResult& d, std::size_t periods, int samples_per_period) {
  const std::size_t keep = std::min<std::size_t>(d.speed.series.size(), periods * samples_per_period);
  return d.speed.series.size() - keep;
}

void add_bifurcation_figure(const ControllerContext& c, SectionCoordinate coordinate, FigureWriter& writer,
                            FigureSet& set) {
  const FigureKind kind = coordinate == SectionCoordinate::x ? FigureKind::bifurcation_x : FigureKind::bifurcation_y;
  if (!c.chain) return;
  const BifurcationInput in = bifurcation_input(c.study, c.r, *c.chain, c.onset, coordinate);
  // Its own onset region when a window holds its onset, else every window of the study.
  std::vector<Extent> windows;
  const std::optional<double> onset = c.onset && c.onset->found ? std::optional(c.onset->refined) : std::nullopt;
  if (const std::optional<Extent> own = onset_window(c.study.figures.windows, onset))
    windows.push_back(*own);
  else
    for (const auto& w : c.study.figures.windows) windows.push_back({w[0], w[1]});
  writer.add(set, bifurcation_figure(in, writer.preset(), windows), controller_place(c.name(), kind),
             bifurcation_caption(c.sweep(), coordinate),
             false);  // the handout shows the comparison diagram instead
}

void add_bifurcation_x_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  add_bifurcation_figure(c, SectionCoordinate::x, writer, set);
}

void add_bifurcation_y_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  add_bifurcation_figure(c, SectionCoordinate::y, writer, set);
}

void add_multipliers_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  if (!c.chain) return;
  MultipliersInput in;
  if (is_journal(writer.preset())) in.clip = 1.5;  // the unit circle at two thirds of the height, whatever the branch
  in.curves.push_back(sweep_multiplier_curve(c.study, c.r, *c.chain));
  const SweepFacts sweep = c.sweep();
  // The continued period-1 branch carries the modulus on through 1 where the sweep has no stable orbit.
  if (sweep.continued_points) {
    MultiplierCurve continued;
    continued.controller = c.look();
    continued.continued = true;
    for (const BranchPoint& p : c.r.stability->branch.points) {
      continued.omega.push_back(p.Omega);
      continued.max_modulus.push_back(p.max_multiplier);
    }
    in.curves.push_back(continued);
  }
  writer.add(set, multipliers_figure(in, writer.preset()), controller_place(c.name(), FigureKind::multipliers),
             multipliers_caption(sweep), false);
}

void add_mathieu_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  if (!c.r.chart) return;
  MathieuInput in;
  in.controller = c.look();
  in.omega = c.r.chart->Omega;
  in.p2 = c.r.chart->P2;
  in.max_multiplier = c.r.chart->max_abs;
  in.study_p2 = c.r.spec.gains.P2;
  const ControllerGains& g = c.r.spec.gains;
  const std::string caption = mathieu_caption(c.r.spec.label, g.P1, g.d, c.study.rotor.alpha, g.P2);
  writer.add(set, mathieu_figure(in, writer.preset()), controller_place(c.name(), FigureKind::mathieu), caption, true,
             mathieu_csv(in, caption));
}

// A detail speed where the rotor strikes the stator: how it gets there, from the initial state (its orbit, and its
// r(τ) as kind radius).
StrikeInput strike_input(const ControllerContext& c, const DetailResult& d) {
  const StrikeTrace& trace = *d.strike;
  StrikeInput in;
  in.controller = c.look();
  in.omega = d.speed.Omega;
  in.clearance = c.study.rotor.clearance;
  in.strike_tau = trace.strike_tau;
  in.tau = trace.tau;
  for (const State& s : trace.states) {
    in.x.push_back(s[0]);
    in.y.push_back(s[1]);
  }
  return in;
}

StrikeFacts strike_facts(const ControllerContext& c, const DetailResult& d) {
  return {c.r.spec.label, d.speed.Omega, d.strike->strike_tau, d.strike->periods_skipped, c.params, c.study.units};
}

// A struck detail speed's r(τ) up to the strike; a steady one has none.
void add_radius_figure(const ControllerContext& c, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  if (!d.speed.series.empty() || !d.strike) return;
  writer.add(set, strike_radius_figure(strike_input(c, d), writer.preset()),
             controller_place(c.name(), FigureKind::radius, d.speed.Omega), strike_radius_caption(strike_facts(c, d)),
             c.key_speed(d.speed.Omega));
}

// A detail speed's steady orbit, or, when it struck the stator, its path to the strike.
void add_orbit_figure(const ControllerContext& c, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  if (d.speed.series.empty()) {
    if (d.strike)
      writer.add(set, strike_orbit_figure(strike_input(c, d), writer.preset()),
                 controller_place(c.name(), FigureKind::orbit, d.speed.Omega), strike_orbit_caption(strike_facts(c, d)),
                 c.key_speed(d.speed.Omega));
    return;
  }
  const int samples = c.study.simulation.samples_per_period;
  OrbitInput in;
  in.controller = c.look();
  in.omega = d.speed.Omega;
  in.clearance = c.study.rotor.clearance;
  in.response_class = d.speed.classification.response;
  const std::size_t first = tail_start(d, 64, samples);
  for (std::size_t i = first; i < d.speed.series.size(); ++i) {
    in.x.push_back(d.speed.series[i][0]);
    in.y.push_back(d.speed.series[i][1]);
  }
  for (const State& p : d.speed.section) {
    in.section_x.push_back(p[0]);
    in.section_y.push_back(p[1]);
  }
  writer.add(set, orbit_figure(in, writer.preset()), controller_place(c.name(), FigureKind::orbit, d.speed.Omega),
             orbit_caption(c.detail(d), (d.speed.series.size() - first) / samples), c.key_speed(d.speed.Omega));
}

SpectrumInput spectrum_input(const ControllerContext& c, const DetailResult& d, const Spectrum& spectrum,
                             const std::vector<Peak>& peaks) {
  SpectrumInput in;
  in.controller = c.look();
  in.omega = d.speed.Omega;
  in.frequency = spectrum.frequency;
  in.power_db = spectrum.power_db;
  for (const Peak& p : peaks) in.peaks.push_back({p.frequency, p.power_db, p.label});
  return in;
}

void add_spectrum_figure(const ControllerContext& c, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  if (d.speed.series.empty() || !d.spectrum) return;
  const SpectrumInput in = spectrum_input(c, d, *d.spectrum, d.peaks);
  writer.add(set, spectrum_figure(in, writer.preset()), controller_place(c.name(), FigureKind::spectrum, d.speed.Omega),
             spectrum_caption(c.detail(d), d.spectrum->periods), c.key_speed(d.speed.Omega));
}

void add_full_spectrum_figure(const ControllerContext& c, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  if (d.speed.series.empty() || !d.full) return;
  const SpectrumInput in = spectrum_input(c, d, *d.full, d.full_peaks);
  writer.add(set, full_spectrum_figure(in, writer.preset()),
             controller_place(c.name(), FigureKind::full_spectrum, d.speed.Omega), full_spectrum_caption(c.detail(d)),
             false);
}

void add_poincare_figure(const ControllerContext& c, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  if (d.speed.series.empty()) return;
  PoincareInput in;
  in.controller = c.look();
  in.omega = d.speed.Omega;
  in.clearance = c.study.rotor.clearance;
  in.response_class = d.speed.classification.response;
  in.plane = c.study.figures.poincare_plane;
  for (const State& p : d.speed.section) {
    in.x.push_back(p[0]);
    in.y.push_back(p[1]);
    in.xdot.push_back(p[2]);
  }
  writer.add(set, poincare_figure(in, writer.preset()), controller_place(c.name(), FigureKind::poincare, d.speed.Omega),
             poincare_caption(c.detail(d), d.speed.section.size(), in.plane), false);
}

// The cascades look alike: the handout shows one, of the modulated controller (else the first controller).
std::string handout_cascade(const Study& study) {
  if (!study.roles.modulated.empty()) return study.roles.modulated;
  return study.controllers.empty() ? "" : study.controllers.front().name;
}

// One slice per cascade speed, of its power spectrum (&CascadeSpectrum::spectrum) or its full spectrum. A speed
// where the rotor struck the stator has none: its empty slice sits on the floor, so the surface drops there
// instead of bridging the gap between its neighbours.
std::vector<CascadeSlice> cascade_slices(const ControllerResults& r, std::optional<Spectrum> CascadeSpectrum::*which) {
  std::vector<CascadeSlice> slices;
  for (const CascadeSpectrum& s : r.cascade) {
    const std::optional<Spectrum>& spectrum = s.*which;
    slices.push_back(spectrum ? CascadeSlice{s.Omega, spectrum->frequency, spectrum->power_db}
                              : CascadeSlice{s.Omega, {}, {}});
  }
  return slices;
}

void add_cascade_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  if (c.r.cascade.empty()) return;
  CascadeInput in;
  in.controller = c.look();
  in.slices = cascade_slices(c.r, &CascadeSpectrum::spectrum);
  if (in.slices.size() < 2) return;
  writer.add_scene(set, cascade_scene(in, writer.preset()), controller_place(c.name(), FigureKind::cascade),
                   cascade_caption(c.r.spec.label, in.slices.size(), c.params), c.name() == handout_cascade(c.study));
}

void add_waterfall_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  if (c.r.cascade.empty()) return;
  WaterfallInput in;
  in.controller = c.look();
  in.slices = cascade_slices(c.r, &CascadeSpectrum::full);
  if (in.slices.size() < 2) return;
  const std::string caption =
      waterfall_caption(c.r.spec.label, in.slices.size(), in.levels, in.dynamic_range_db, c.params);
  Figure fig = waterfall_figure(in, writer.preset());
  const double shown = fig.axes.front().y.max.value_or(INFINITY);
  std::string csv = waterfall_csv(in, shown, caption);
  writer.add(set, std::move(fig), controller_place(c.name(), FigureKind::waterfall), caption, false, std::move(csv));
}

// One 3D orbit per controller: the first detail speed with a steady orbit.
void add_orbit_3d_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  const auto d = std::find_if(c.r.details.begin(), c.r.details.end(),
                              [](const DetailResult& detail) { return !detail.speed.series.empty(); });
  if (d == c.r.details.end()) return;
  const int samples = c.study.simulation.samples_per_period;
  Orbit3DInput in;
  in.controller = c.look();
  in.omega = d->speed.Omega;
  in.clearance = c.study.rotor.clearance;
  const std::size_t first = tail_start(*d, 12, samples);
  for (std::size_t i = first; i < d->speed.series.size(); ++i) {
    in.tau.push_back(d->speed.series_tau[i]);
    in.x.push_back(d->speed.series[i][0]);
    in.y.push_back(d->speed.series[i][1]);
  }
  writer.add_scene(set, orbit_3d_scene(in, writer.preset()),
                   controller_place(c.name(), FigureKind::orbit_3d, d->speed.Omega),
                   orbit_3d_caption(c.r.spec.label, d->speed.Omega, (d->speed.series.size() - first) / samples,
                                    c.params, c.study.units),
                   false);
}

// Layers of a census's attractors: absorbing outcomes first (bottom), then by class; attractors of one class at one
// speed told apart by radius (smallest first), each (class, rank) one layer across the speeds.
struct CensusLayers {
  std::vector<BasinLayer> layers;
  std::vector<std::vector<int>> layer_of;  // per census, per attractor
};

CensusLayers census_layers(const std::vector<const SpeedCensus*>& censuses) {
  using LayerKey = std::tuple<int, int, int>;  // (absorbing first, class rank, radius rank): bottom to top
  std::map<LayerKey, BasinLayer> layers;       // each key's layer, as its first attractor describes it
  std::vector<std::vector<LayerKey>> keys;     // per census, per attractor
  for (const SpeedCensus* c : censuses) {
    std::vector<LayerKey>& key = keys.emplace_back(c->attractors.size());
    std::map<int, std::vector<std::size_t>> by_class;
    for (std::size_t a = 0; a < c->attractors.size(); ++a) by_class[class_rank(c->attractors[a].response)].push_back(a);
    for (auto& [rank, members] : by_class) {
      std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
        return c->attractors[a].max_radius < c->attractors[b].max_radius;
      });
      for (std::size_t k = 0; k < members.size(); ++k) {
        const CensusAttractor& attractor = c->attractors[members[k]];
        const int shade = static_cast<int>(std::min<std::size_t>(k, 2));
        key[members[k]] = {attractor.absorbing() ? 0 : 1, rank, shade};
        BasinLayer l;
        l.response = attractor.response;
        l.shade = shade;
        l.label = attractor.response.label() + (shade == 0   ? std::string()
                                                : shade == 1 ? " (a second one)"
                                                             : " (a third or more)");
        layers.try_emplace(key[members[k]], std::move(l));
      }
    }
  }
  CensusLayers out;
  std::map<LayerKey, int> position;
  for (const auto& [key, layer] : layers) {
    position[key] = static_cast<int>(out.layers.size());
    out.layers.push_back(layer);
  }
  for (const auto& census_keys : keys) {
    std::vector<int>& layer_of = out.layer_of.emplace_back();
    for (const LayerKey& key : census_keys) layer_of.push_back(position.at(key));
  }
  return out;
}

void add_basins_figure(const ControllerContext& c, FigureWriter& writer, FigureSet& set) {
  if (!c.r.census) return;
  const CensusResult& census = *c.r.census;
  std::vector<const SpeedCensus*> speeds;
  for (const SpeedCensus& s : census.speeds) speeds.push_back(&s);
  CensusLayers layers = census_layers(speeds);
  BasinChartInput in;
  in.controller = c.look();
  for (BasinLayer& l : layers.layers) l.fraction.assign(census.speeds.size(), 0.0);
  for (std::size_t i = 0; i < census.speeds.size(); ++i) {
    in.omegas.push_back(census.speeds[i].Omega);
    for (std::size_t a = 0; a < census.speeds[i].attractors.size(); ++a)
      layers.layers[layers.layer_of[i][a]].fraction[i] += census.speeds[i].attractors[a].basin.fraction;
  }
  // The figure's data: every layer's fraction at every census speed (the stacked rectangles' heights).
  std::string csv = "# " + c.r.spec.label +
                    ": the fraction of the census's sampled starts that reach each attractor layer, per census speed "
                    "omega = Ω = ω/ω_n. " +
                    c.params + ".\nomega,layer,class,fraction\n";
  for (std::size_t i = 0; i < in.omegas.size(); ++i)
    for (const BasinLayer& l : layers.layers)
      if (l.fraction[i] > 0.0)
        csv += round_trip_text(in.omegas[i]) + "," + l.label + "," + l.response.label() + "," +
               round_trip_text(l.fraction[i]) + "\n";
  in.layers = std::move(layers.layers);
  if (c.onset && c.onset->found) in.onset = c.onset->refined;
  if (const auto paper = c.study.paper.onset.find(c.name()); paper != c.study.paper.onset.end())
    in.paper_onset = paper->second;
  writer.add(set, basin_chart_figure(in, writer.preset()), controller_place(c.name(), FigureKind::basins),
             basins_caption(c.r.spec.label, census.settings.starts, census.settings.position_radius,
                            census.settings.velocity_bound, in.onset.has_value(), in.paper_onset.has_value(), c.params),
             true, csv);
}

// The basin slices of one detail speed (at rest, and with the census's velocity bound) as one figure.
void add_basin_slice_figure(const ControllerContext& c, double Omega, FigureWriter& writer, FigureSet& set) {
  std::vector<const BasinSlice*> slices;
  std::vector<const SpeedCensus*> censuses;
  for (const BasinSlice& s : c.r.slices)
    if (s.Omega == Omega && !s.census.starts.empty()) slices.push_back(&s), censuses.push_back(&s.census);
  if (slices.empty()) return;
  CensusLayers layers = census_layers(censuses);
  BasinSliceInput in;
  in.controller = c.look();
  in.Omega = Omega;
  in.x = slices[0]->x;
  in.y = slices[0]->y;
  in.clearance = c.study.rotor.clearance;
  for (std::size_t k = 0; k < slices.size(); ++k) {
    BasinSlicePanel panel;
    panel.velocity_x = slices[k]->velocity_x;
    panel.velocity_y = slices[k]->velocity_y;
    for (int start : slices[k]->start)
      panel.attractor.push_back(start < 0 ? -1 : layers.layer_of[k][slices[k]->census.results[start].attractor]);
    in.panels.push_back(std::move(panel));
  }
  // The figure's data: every start of every panel, with the attractor it reached.
  std::string csv = "# " + c.r.spec.label + " at Ω = " + format_omega(Omega) +
                    ": each start of the basin slice (x, y in units of g0, velocity x', y') and the attractor it "
                    "reaches. " +
                    c.params + ".\nx_over_g0,y_over_g0,vx,vy,attractor,class\n";
  for (std::size_t k = 0; k < slices.size(); ++k)
    for (std::size_t cell = 0; cell < slices[k]->start.size(); ++cell) {
      const int start = slices[k]->start[cell];
      if (start < 0) continue;
      const State& s0 = slices[k]->census.starts[start].state;
      const BasinLayer& l = layers.layers[layers.layer_of[k][slices[k]->census.results[start].attractor]];
      csv += round_trip_text(s0[0]) + "," + round_trip_text(s0[1]) + "," + round_trip_text(s0[2]) + "," +
             round_trip_text(s0[3]) + "," + l.label + "," + l.response.label() + "\n";
    }
  in.layers = std::move(layers.layers);
  const double radius = slices[0]->x.back() + (slices[0]->x[1] - slices[0]->x[0]) / 2;
  writer.add(set, basin_slice_figure(in, writer.preset()), controller_place(c.name(), FigureKind::basin_slice, Omega),
             basin_slice_caption(c.r.spec.label, Omega, static_cast<int>(slices[0]->census.starts.size()), radius,
                                 slices.size() > 1 ? slices[1]->velocity_y : 0.0, c.params, c.study.units),
             c.key_speed(Omega), csv);
}

void add_compare_bifurcation_figure(const Study& study, const StudyResults& results, FigureWriter& writer,
                                    FigureSet& set) {
  std::vector<BifurcationInput> ins;
  for (const ControllerResults& r : results.controllers)
    if (const ChainResult* chain = r.main_chain())
      ins.push_back(bifurcation_input(study, r, *chain, r.onset(chain->spec.direction), SectionCoordinate::x));
  if (ins.size() < 2) return;
  Figure fig = comparison_bifurcation_figure(ins, writer.preset());
  const std::optional<LineStyle> onset = line_style_of(fig, "onset");
  writer.add(set, std::move(fig), compare_place(FigureKind::bifurcation_x),
             compare_bifurcation_caption(parameters_text(study), onset), true);
}

void add_regimes_figure(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set,
                        std::optional<Extent> zoom = std::nullopt) {
  const std::string params = parameters_text(study);
  RegimeStripInput in;
  for (const ControllerResults& r : results.controllers)
    for (std::size_t i = 0; i < r.chains.size(); ++i) {
      RegimeRow row;
      row.controller = look_of(study, r.spec);
      row.direction = r.chains[i].spec.direction;
      row.intervals = bands_of(r.chains[i]);
      if (r.onsets[i].found) row.onset = r.onsets[i].refined;
      in.rows.push_back(row);
      in.paper.push_back(i == 0 ? paper_bands(study, r.spec.name) : std::vector<RegimeBand>{});
    }
  in.omega_range = zoom ? *zoom : Extent{study.sweep.from, study.sweep.to};
  writer.add(set, regime_strip_figure(in, writer.preset()), compare_place(FigureKind::regimes),
             regimes_caption(study.sweep.directions, !study.paper.intervals.empty(), params), true,
             regimes_csv(results, params));
}

void add_contact_figure(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  ContactInput in;
  in.clearance = study.rotor.clearance;
  for (const ControllerResults& r : results.controllers) {
    const ChainResult* chain = r.main_chain();
    if (!chain) continue;
    ContactCurve curve;
    curve.controller = look_of(study, r.spec);
    for (const SpeedResult& s : chain->speeds) {
      const bool struck = s.section.empty();
      curve.omega.push_back(s.Omega);
      curve.max_radius.push_back(struck ? nan_value : s.max_radius);
      curve.contact_fraction.push_back(struck ? nan_value : s.contact_fraction);
    }
    in.curves.push_back(curve);
  }
  for (double z : study.standards.vibration_zones) in.zone_radii.push_back(z * study.rotor.clearance);
  writer.add(set, contact_figure(in, writer.preset()), compare_place(FigureKind::contact),
             contact_caption(parameters_text(study)) +
                 " Dotted: the ISO 14839-2 zone limits A/B, B/C, C/D (fractions of c, [standards]).",
             true);
}

void add_compare_multipliers_figure(const Study& study, const StudyResults& results, FigureWriter& writer,
                                    FigureSet& set) {
  MultipliersInput in;
  for (const ControllerResults& r : results.controllers)
    if (const ChainResult* chain = r.main_chain()) in.curves.push_back(sweep_multiplier_curve(study, r, *chain));
  writer.add(set, multipliers_figure(in, writer.preset()), compare_place(FigureKind::multipliers),
             compare_multipliers_caption(parameters_text(study)), false);
}

// data/<controller>-sweep-<dir>.csv for every sweep, data/<controller>-branch.csv for every stability pass.
void add_sweep_tables(const Study& study, const StudyResults& results, FigureWriter& writer) {
  const PhysicalUnits* units = study.units ? &*study.units : nullptr;  // physical columns beside the others
  for (const ControllerResults& r : results.controllers) {
    for (const ChainResult& chain : r.chains)
      writer.add_table(sweep_table_stem(r.spec.name, to_string(chain.spec.direction)) + ".csv",
                       [&chain, units] { return sweep_table_csv(chain, true, units); });
    if (r.stability && r.stability->ran)
      writer.add_table(branch_table_stem(r.spec.name) + ".csv",
                       [&pass = *r.stability] { return branch_table_csv(pass); });
    if (r.census)
      writer.add_table(r.spec.name + "-attractors.csv", [&census = *r.census] { return census_csv(census); });
  }
}

MapFacts map_facts(const MapResult& map, const ControllerSpec& c, const Figure& fig) {
  const MapSpec& s = map.spec;
  MapFacts m;
  m.label = c.label;
  m.key = s.param.key;
  m.values = s.rows.size();
  m.value_from = s.rows.front().value;
  m.value_to = s.rows.back().value;
  m.speeds = s.omegas.size();
  m.onset_tol = s.onset_tol;
  m.natural_frequency = !map.natural_frequency.empty();
  m.mathieu_checked = !map.mathieu_unstable.empty();
  m.mathieu_unstable =
      std::find(map.mathieu_unstable.begin(), map.mathieu_unstable.end(), true) != map.mathieu_unstable.end();
  m.gains = gains_text(c);
  for (const Direction d : map.spec.directions)
    if (const auto style = line_style_of(fig, std::string("onset, ") + to_string(d) + " sweep"))
      m.onset_lines.push_back({d, *style});
  return m;
}

// The run-up figure of each controller with [[runup]] tables: every ramp of its tables over its own sweeps' largest
// radius in both directions (section "transients", the page's Run-up section).
void add_runup_figures(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  for (const ControllerResults& r : results.controllers) {
    RunupRadiusInput in;
    in.controller = look_of(study, r.spec);
    in.clearance = study.rotor.clearance;
    bool coast_down = false;
    for (const RunupRun& run : results.transients.runups) {
      if (run.spec.controller != r.spec.name) continue;
      for (const RampOutcome& o : run.ramps) {
        in.ramps.push_back({o.rate, o.envelope_Omega, o.envelope_radius, o.strike_Omega, o.from > o.to});
        coast_down = coast_down || o.from > o.to;
      }
    }
    if (in.ramps.empty()) continue;
    for (const ChainResult& chain : r.chains) {
      SteadyRadius s;
      s.direction = to_string(chain.spec.direction);
      for (const SpeedResult& speed : chain.speeds) {
        s.omega.push_back(speed.Omega);
        s.radius.push_back(speed.classification.response.kind == ResponseKind::struck_stator ? nan_value
                                                                                             : speed.max_radius);
      }
      in.steady.push_back(std::move(s));
    }
    writer.add(set, runup_radius_figure(in, writer.preset()), transient_place(r.spec.name, FigureKind::runup),
               runup_caption(r.spec.label, coast_down, parameters_text(study)), false);
  }
}

// The spectrogram of each controller's slowest ramp of its first run-up table (a coast-down table when it has no
// run-up): the ramp the transient stage kept the short-time spectra of (section "transients").
void add_runup_spectrogram_figures(const Study& study, const StudyResults& results, FigureWriter& writer,
                                   FigureSet& set) {
  for (const ControllerResults& r : results.controllers) {
    const RunupRun* chosen = nullptr;
    for (const RunupRun& run : results.transients.runups)
      if (run.spec.controller == r.spec.name &&
          (!chosen || (chosen->spec.from > chosen->spec.to && run.spec.from < run.spec.to)))
        chosen = &run;
    if (!chosen || chosen->ramps.empty()) continue;
    const RampOutcome& ramp = chosen->ramps[slowest_ramp(chosen->spec)];
    if (ramp.spectrogram.empty()) continue;  // struck at its start, or too short for one window
    SpectrogramInput in;
    in.controller = look_of(study, r.spec);
    in.rate = ramp.rate;
    // Magnets acting per axis give a circular orbit a backward third harmonic (cos³ and sin³ of Ωτ make
    // e^{−3iΩτ}/4 in x + i·y); TVS's modulation at Ω adds 2Ω.
    in.orders = {-3, -1, 1, 2};
    for (const ShortTimeSpectrum& c : ramp.spectrogram)
      in.max_frequency = std::max(in.max_frequency, 3.3 * c.omega_mid);
    in.columns = spectrogram_columns(ramp.spectrogram);
    const SpectrogramSettings windows;
    const std::string caption = runup_spectrogram_caption(
        r.spec.label, ramp.from > ramp.to ? "coast-down" : "run-up", rate_text(ramp.rate, study.units),
        speed_text(ramp.from, study.units), speed_text(ramp.to, study.units), windows.min_periods, windows.max_periods,
        in.levels, in.range_db, parameters_text(study));
    writer.add(set, runup_spectrogram_figure(in, writer.preset()),
               transient_place(r.spec.name, FigureKind::runup_spectrogram), caption, false);
  }
}

// The [drop]'s figures (section transients): its orbit (drop-orbit), and its r(τ) and contact force (drop-time).
struct DropFigureInput {
  const ControllerSpec* spec = nullptr;  // the dropped rotor's controller
  DropInput in;
  std::string omega, tau, params;  // as the captions write them
};

std::optional<DropFigureInput> drop_figure_input(const Study& study, const StudyResults& results) {
  const std::optional<DropOutcome>& drop = results.transients.drop;
  if (!drop || !study.drop || drop->history.empty()) return std::nullopt;
  DropFigureInput d;
  d.spec = study.find_controller(study.drop->controller);
  if (!d.spec) d.spec = &study.controllers.front();
  DropInput& in = d.in;
  in.controller = look_of(study, *d.spec);
  in.omega = drop->Omega;
  in.clearance = study.rotor.clearance;
  in.tau_drop = drop->tau_drop;
  in.settled = drop->settled_state;
  in.whirl_frequency = drop->whirl_frequency;
  for (const HistorySample& h : drop->history) {
    in.tau.push_back(h.tau);
    in.x.push_back(h.s[0]);
    in.y.push_back(h.s[1]);
    in.contact_force.push_back(h.contact_force);
  }
  d.omega = speed_text(drop->Omega, study.units);
  d.tau = time_text(drop->tau_drop, study.units);
  d.params = parameters_text(study);
  return d;
}

void add_drop_orbit_figure(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  const std::optional<DropFigureInput> d = drop_figure_input(study, results);
  if (!d) return;
  writer.add(set, drop_orbit_figure(d->in, writer.preset()), transient_place(d->spec->name, FigureKind::drop_orbit),
             drop_orbit_caption(d->spec->label, d->omega, d->tau, study.drop->bias_on, results.transients.drop_W,
                                results.transients.drop->settled_state, d->params),
             false);
}

void add_drop_time_figure(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  const std::optional<DropFigureInput> d = drop_figure_input(study, results);
  if (!d) return;
  writer.add(set, drop_time_figure(d->in, writer.preset()), transient_place(d->spec->name, FigureKind::drop_time),
             drop_time_caption(d->spec->label, d->omega, d->tau, d->params), false);
}

// The builders' signatures by stage, each adapted to the one make_figures calls.
template <void (*add)(const ControllerContext&, FigureWriter&, FigureSet&)>
void per_controller(const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  add(*in.controller, writer, set);
}

template <void (*add)(const ControllerContext&, const DetailResult&, FigureWriter&, FigureSet&)>
void per_detail(const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  add(*in.controller, *in.detail, writer, set);
}

template <void (*add)(const ControllerContext&, double, FigureWriter&, FigureSet&)>
void per_detail_speed(const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  add(*in.controller, in.speed, writer, set);
}

template <void (*add)(const Study&, const StudyResults&, FigureWriter&, FigureSet&)>
void per_study(const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  add(in.study, in.results, writer, set);
}

template <void (*add)(const Study&, const StudyResults&, const MachineReport&, FigureWriter&, FigureSet&)>
void per_machine(const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  add(in.study, in.results, *in.machine, writer, set);
}

void add_regimes_over_the_sweep(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  add_regimes_figure(study, results, writer, set);
}

// Every kind's builders, in the order make_figures runs them within a stage (the order of the page and of
// summary.json's figures). A new figure kind adds its builder here; FigureKinds.EveryKindHasABuilder checks the table.
constexpr FigureBuilder builders[] = {
    {FigureKind::bifurcation_x, FigureStage::sweep, per_controller<add_bifurcation_x_figure>},
    {FigureKind::bifurcation_y, FigureStage::sweep, per_controller<add_bifurcation_y_figure>},
    {FigureKind::multipliers, FigureStage::sweep, per_controller<add_multipliers_figure>},
    {FigureKind::mathieu, FigureStage::sweep, per_controller<add_mathieu_figure>},
    {FigureKind::basins, FigureStage::sweep, per_controller<add_basins_figure>},
    {FigureKind::orbit, FigureStage::detail, per_detail<add_orbit_figure>},
    {FigureKind::radius, FigureStage::detail, per_detail<add_radius_figure>},
    {FigureKind::spectrum, FigureStage::detail, per_detail<add_spectrum_figure>},
    {FigureKind::full_spectrum, FigureStage::detail, per_detail<add_full_spectrum_figure>},
    {FigureKind::poincare, FigureStage::detail, per_detail<add_poincare_figure>},
    {FigureKind::basin_slice, FigureStage::detail_speed, per_detail_speed<add_basin_slice_figure>},
    {FigureKind::cascade, FigureStage::after_details, per_controller<add_cascade_figure>},
    {FigureKind::waterfall, FigureStage::after_details, per_controller<add_waterfall_figure>},
    {FigureKind::orbit_3d, FigureStage::after_details, per_controller<add_orbit_3d_figure>},
    {FigureKind::bifurcation_x, FigureStage::comparison, per_study<add_compare_bifurcation_figure>},
    {FigureKind::regimes, FigureStage::comparison, per_study<add_regimes_over_the_sweep>},
    {FigureKind::contact, FigureStage::comparison, per_study<add_contact_figure>},
    {FigureKind::multipliers, FigureStage::comparison, per_study<add_compare_multipliers_figure>},
    {FigureKind::sensitivity, FigureStage::machine, per_machine<add_sensitivity_figure>},
    {FigureKind::loads, FigureStage::machine, per_machine<add_loads_figure>},
    {FigureKind::currents, FigureStage::machine, per_machine<add_current_histories>},
    {FigureKind::runup, FigureStage::transients, per_study<add_runup_figures>},
    {FigureKind::runup_spectrogram, FigureStage::transients, per_study<add_runup_spectrogram_figures>},
    {FigureKind::drop_orbit, FigureStage::transients, per_study<add_drop_orbit_figure>},
    {FigureKind::drop_time, FigureStage::transients, per_study<add_drop_time_figure>},
};

// Every builder of `stage` whose kind the study wants (figures.include names it or the kind it comes with).
void run_stage(FigureStage stage, const FigureInputs& in, FigureWriter& writer, FigureSet& set) {
  for (const FigureBuilder& b : builders)
    if (b.stage == stage && in.study.figures.wants(b.kind)) b.add(in, writer, set);
}

// One detail speed: its orbit, spectra and Poincaré map, or, with no steady orbit, a note (and the strike).
void add_detail_figures(FigureInputs in, const DetailResult& d, FigureWriter& writer, FigureSet& set) {
  const ControllerContext& c = *in.controller;
  if (d.speed.series.empty())
    set.notes.push_back(undrawn_detail_note(c.r.spec.label, d.speed.Omega, d.speed.classification.response,
                                            d.speed.classification.evidence, d.strike.has_value(), c.study.units));
  in.detail = &d;
  run_stage(FigureStage::detail, in, writer, set);
}

// Number the figures "R1", "R2", … in the order the page shows them: the comparison first, then the maps,
// then each controller's sweep figures and its detail speeds in study order.
void number_figures(FigureSet& set, const Study& study) {
  int next = 0;
  auto give = [&](auto&& belongs) {
    for (ReportFigure& f : set.figures)
      if (f.number.empty() && belongs(f))
        f.number.append("R").append(std::to_string(++next));  // append: GCC 12 -Wrestrict
  };
  give([](const ReportFigure& f) { return f.section == FigureSection::compare; });
  give(
      [](const ReportFigure& f) { return f.section == FigureSection::maps; });  // they answer the comparison's question
  for (const ControllerSpec& c : study.controllers) {
    give([&](const ReportFigure& f) { return f.filed_under(c.name) && !f.omega; });
    for (double omega : study.detail.speeds)
      give([&](const ReportFigure& f) { return f.filed_under(c.name) && f.omega && *f.omega == omega; });
  }
  give([](const ReportFigure&) { return true; });
}

}  // namespace

std::span<const FigureBuilder> figure_builders() { return builders; }

std::optional<Extent> onset_window(const std::vector<std::array<double, 2>>& windows, std::optional<double> onset) {
  std::optional<Extent> best;
  if (!onset) return best;
  for (const auto& w : windows)
    if (w[0] <= *onset && *onset <= w[1] && (!best || w[1] - w[0] < best->hi - best->lo)) best = Extent{w[0], w[1]};
  return best;
}

FigureSet journal_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                          Renderer3D& renderer3d, Preset preset, Extent zoom) {
  // The same builders at the journal preset: the study's size override and zoom panels left out, every kind wanted.
  Study journal = study;
  journal.figures.preset = preset;
  journal.figures.width_pt = journal.figures.height_pt = 0;
  journal.figures.windows.clear();
  journal.figures.include.assign(figure_kinds.begin(), figure_kinds.end());
  FigureWriter writer(journal, out, renderer3d);  // never rendered: the figures are only described
  FigureSet set;
  for (const ControllerResults& r : results.controllers) {
    const ControllerContext c(journal, r);
    if (c.chain)
      for (const SectionCoordinate coordinate : {SectionCoordinate::x, SectionCoordinate::y}) {
        BifurcationInput in = bifurcation_input(journal, r, *c.chain, c.onset, coordinate);
        in.zoom = onset_window(study.figures.windows, in.onset).value_or(zoom);
        // The paper's diagram is the sweep's: the census's diamonds would hide its narrow periodic windows (PD's
        // period-5 at a single speed, Ω ≈ 0.4747), and the page keeps them.
        in.census_omega.clear();
        in.census_value.clear();
        const FigureKind kind =
            coordinate == SectionCoordinate::x ? FigureKind::bifurcation_x : FigureKind::bifurcation_y;
        writer.add(set, bifurcation_figure(in, preset), controller_place(c.name(), kind),
                   bifurcation_caption(c.sweep(), coordinate), false);
      }
    add_multipliers_figure(c, writer, set);
    for (const DetailResult& d : r.details) add_detail_figures({journal, results, nullptr, &c}, d, writer, set);
    add_waterfall_figure(c, writer, set);
  }
  add_regimes_figure(journal, results, writer, set, zoom);
  return set;
}

FigureSet make_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                       Renderer3D& renderer3d, int threads, const MachineReport* machine) {
  FigureSet set;
  FigureWriter writer(study, out, renderer3d);
  add_sweep_tables(study, results, writer);
  for (const ControllerResults& r : results.controllers) {
    const ControllerContext c(study, r);
    FigureInputs in{study, results, machine, &c};
    run_stage(FigureStage::sweep, in, writer, set);
    for (const DetailResult& d : r.details) add_detail_figures(in, d, writer, set);
    for (double omega : study.detail.speeds) {
      in.speed = omega;
      run_stage(FigureStage::detail_speed, in, writer, set);
    }
    run_stage(FigureStage::after_details, in, writer, set);
  }
  const FigureInputs all{study, results, machine};
  run_stage(FigureStage::comparison, all, writer, set);
  if (machine) run_stage(FigureStage::machine, all, writer, set);
  run_stage(FigureStage::transients, all, writer, set);
  for (const MapResult& map : results.maps) {  // docs/maps.md
    const ControllerSpec& c = *study.find_controller(map.spec.controller);
    Figure fig = regime_map_figure(regime_map_input(map, look_of(study, c)), writer.preset());
    const std::string caption = map_caption(map_facts(map, c, fig));
    writer.add(set, std::move(fig), map_place(c.name, map.spec.param.field), caption, true, map_csv(map));
  }
  writer.render(set, threads);
  // Every kind in every requested format, or the reason why not: 3D scenes are rasters.
  std::vector<std::string> raster_only;
  for (const ReportFigure& f : set.figures)
    if (!f.figure && !f.png.empty()) raster_only.push_back(f.id);
  for (const MissingFigure& m : set.missing)  // not drawn at all: the reason is listed with it, PNG or not
    if (m.file.ends_with(".png")) raster_only.push_back(m.file.substr(0, m.file.size() - 4));
  std::vector<std::string> vector_formats;
  for (const char* format : {"svg", "pdf"})
    if (study.figures.wants_format(format)) vector_formats.push_back(format);
  if (!raster_only.empty() && !vector_formats.empty()) {
    std::string ids;
    for (const std::string& id : raster_only) ids += (ids.empty() ? "" : ", ") + id;
    set.notes.push_back("3D figures (" + ids + ") are OSMesa rasters: PNG only, not " +
                        (vector_formats.size() == 2        ? std::string("SVG or PDF")
                         : vector_formats.front() == "svg" ? "SVG"
                                                           : "PDF") +
                        (study.figures.wants(FigureKind::waterfall)
                             ? "; each cascade's vector companion is <controller>-waterfall."
                             : "."));
  }
  number_figures(set, study);
  return set;
}

}  // namespace whirl
