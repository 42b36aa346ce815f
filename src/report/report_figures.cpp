#include "report/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "figure/builders.hpp"
#include "figure/figure_csv.hpp"
#include "figure/map_figures.hpp"
#include "figure/naming.hpp"
#include "figure/scene3d.hpp"
#include "figure/strike_figures.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "report/bifurcation_text.hpp"
#include "report/map_output.hpp"
#include "report/map_study.hpp"

namespace whirl {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

std::string csv_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The chart's data are its grid, not the shaded cells: one row per (Ω, P2) with the largest multiplier.
std::string mathieu_csv(const MathieuInput& in, const std::string& caption) {
  std::string csv =
      "# " + caption + "\n# omega is the speed ratio Ω = ω/ω_n; P2 the modulation depth of the stiffness\n";
  if (in.study_p2) csv += "# study P2 = " + csv_number(*in.study_p2) + "\n";
  csv += "omega,P2,max_multiplier_modulus,unstable\n";
  const std::size_t nx = in.omega.size();
  for (std::size_t j = 0; j < in.p2.size(); ++j)
    for (std::size_t i = 0; i < nx && j * nx + i < in.max_multiplier.size(); ++i) {
      const double m = in.max_multiplier[j * nx + i];
      const bool unstable = j * nx + i < in.unstable.size() ? in.unstable[j * nx + i] : m > 1.0;
      csv += csv_number(in.omega[i]) + "," + csv_number(in.p2[j]) + "," + csv_number(m) + "," + (unstable ? "1" : "0") +
             "\n";
    }
  return csv;
}

// The waterfall's data are the spectra it colours, inside its frequency window; a struck speed has one row
// with empty frequency and power.
std::string waterfall_csv(const WaterfallInput& in, double max_frequency, const std::string& caption) {
  std::string csv = "# " + caption +
                    "\n# omega is the speed ratio Ω = ω/ω_n; frequency in units of ω_n, signed "
                    "(forward whirl > 0); power in dB re g0²; rows only for |frequency| <= " +
                    csv_number(max_frequency) + " (the plotted window)\nomega,frequency_over_omega_n,power_db\n";
  for (const CascadeSlice& s : in.slices) {
    if (s.frequency.empty()) {
      csv += csv_number(s.omega) + ",,\n";
      continue;
    }
    for (std::size_t k = 0; k < std::min(s.frequency.size(), s.power_db.size()); ++k)
      if (std::fabs(s.frequency[k]) <= max_frequency && std::isfinite(s.power_db[k]))
        csv += csv_number(s.omega) + "," + csv_number(s.frequency[k]) + "," + csv_number(s.power_db[k]) + "\n";
  }
  return csv;
}

std::string parameters_text(const Study& study) {
  const RotorParams& r = study.rotor;
  return "U = " + format_omega(r.U) + ", Kc = " + format_omega(r.Kc) + ", μ = " + format_omega(r.mu) +
         ", W = " + format_omega(r.W) + ", c = " + format_omega(r.clearance) + ", α = " + format_omega(r.alpha);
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
    if (p.controller == controller)
      bands.push_back({p.from, p.to, p.cls == "period-n" ? "period-" + std::to_string(p.period) : p.cls});
  return bands;
}

BifurcationInput bifurcation_input(const Study& study, const ControllerResults& r, const ChainResult& chain,
                                   const Onset* onset, const std::string& coordinate) {
  BifurcationInput in;
  in.controller = look_of(study, r.spec);
  in.bifurcations = bifurcation_marks(r);
  in.coordinate = coordinate;
  const int index = coordinate == "x" ? 0 : 1;
  for (const SpeedResult& s : chain.speeds) {
    const std::string label = s.classification.response.label();
    if (s.section.empty()) {
      in.omega.push_back(s.Omega);
      in.value.push_back(nan_value);
      in.response_class.push_back(label);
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
      in.response_class.push_back(label);
    }
  }
  if (onset && onset->found) in.onset = onset->refined;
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

std::vector<RegimeBand> bands_of(const ChainResult& chain) {
  std::vector<RegimeBand> bands;
  const auto& speeds = chain.speeds;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    // Each speed owns the half-way interval to its neighbours, so bands tile the swept range.
    const double lo = i == 0 ? speeds[i].Omega : 0.5 * (speeds[i - 1].Omega + speeds[i].Omega);
    const double hi = i + 1 == speeds.size() ? speeds[i].Omega : 0.5 * (speeds[i].Omega + speeds[i + 1].Omega);
    const std::string label = speeds[i].classification.response.label();
    if (!bands.empty() && bands.back().response_class == label)
      bands.back().to = hi;
    else
      bands.push_back({lo, hi, label});
  }
  return bands;
}

class FigureWriter {
 public:
  FigureWriter(const Study& study, const std::filesystem::path& out) : study_(study), out_(out) {
    std::filesystem::create_directories(out / "figures");
    std::filesystem::create_directories(out / "data");
    preset_ = preset_from_name(study.figures.preset).value_or(Preset::screen);
    // Journals ask for rasters of at least 300 dpi; a study's finer resolution is kept.
    options_.dpi = is_journal(preset_) ? std::max<double>(study.figures.dpi, journal_min_dpi) : study.figures.dpi;
  }
  Preset preset() const { return preset_; }

  // Render a 2D figure in the requested formats, keep its SVG for the page and its series as CSV.
  void add(FigureSet& set, Figure fig, std::string id, std::string section, std::optional<double> omega,
           std::string caption, bool handout, std::optional<std::string> csv = std::nullopt) {
    fig.style.font_family = study_.figures.font;
    // A study's own size applies to single-panel figures; stacked comparisons keep their proportions.
    if (study_.figures.width_pt > 0 && fig.rows * fig.cols == 1) {
      fig.width_pt = study_.figures.width_pt;
      fig.height_pt = study_.figures.height_pt;
    }
    ReportFigure f;
    f.id = std::move(id);
    f.section = std::move(section);
    f.omega = omega;
    f.caption = std::move(caption);
    f.svg = render_svg(fig, options_);
    f.csv = csv ? *csv : figure_csv(fig, {"figure " + f.id + ": " + f.caption});
    if (study_.figures.wants_format("svg")) write_file(out_ / "figures" / (f.id + ".svg"), f.svg);
    if (study_.figures.wants_format("png")) write_file(out_ / "figures" / (f.id + ".png"), render_png(fig, options_));
    if (study_.figures.wants_format("pdf")) write_file(out_ / "figures" / (f.id + ".pdf"), render_pdf(fig, options_));
    write_file(out_ / "data" / (f.id + ".csv"), f.csv);
    f.figure = std::move(fig);
    f.handout = handout;
    set.figures.push_back(std::move(f));
  }

  void add_scene(FigureSet& set, const Scene3D& scene, Renderer3D& renderer, std::string id, std::string section,
                 std::optional<double> omega, std::string caption, bool handout) {
    const ScenePng png = render_scene_png(scene, renderer, options_.dpi);
    if (!png.ok()) {
      set.missing.push_back({id + ".png", png.reason});
      return;
    }
    ReportFigure f;
    f.id = std::move(id);
    f.section = std::move(section);
    f.omega = omega;
    f.caption = std::move(caption);
    f.png = png.png;
    write_file(out_ / "figures" / (f.id + ".png"), f.png);
    f.handout = handout;
    set.figures.push_back(std::move(f));
  }

 private:
  const Study& study_;
  std::filesystem::path out_;
  Preset preset_ = Preset::screen;
  RenderOptions options_;
};

// The paper's detail speed where our rotor strikes the stator: how it gets there, from the initial state.
void strike_figures(const Study& study, const ControllerResults& r, const DetailResult& d, const std::string& params,
                    FigureWriter& writer, FigureSet& set) {
  const StrikeTrace& trace = *d.strike;
  StrikeInput in;
  in.controller = look_of(study, r.spec);
  in.omega = d.speed.Omega;
  in.clearance = study.rotor.clearance;
  in.strike_tau = trace.strike_tau;
  in.tau = trace.tau;
  for (const State& s : trace.states) {
    in.x.push_back(s[0]);
    in.y.push_back(s[1]);
  }
  const std::string at = format_omega(d.speed.Omega);
  const std::string from = trace.periods_skipped > 0
                               ? "over the last forcing periods before the strike (" +
                                     std::to_string(trace.periods_skipped) + " earlier periods not drawn)"
                               : "from the initial state at τ = 0";
  const std::string when = r.spec.label + " at Ω = " + at +
                           ", started from the initial state; the run meets the strike test (|x| or |y| ≥ 0.98, the "
                           "rotor on the pole face) at τ = " +
                           fixed(trace.strike_tau, 2) + ", so there is no steady orbit, spectrum or Poincaré map. " +
                           params + ".";
  const bool key = d.speed.Omega == study.detail.speeds.front();
  writer.add(set, strike_orbit_figure(in, writer.preset()), figure_stem(r.spec.name, FigureKind::orbit, d.speed.Omega),
             r.spec.name, d.speed.Omega,
             "Whirl orbit y against x " + from +
                 " up to the strike, with the auxiliary-bearing clearance circle r = c and the pole face r = 1; dot: "
                 "the last sample before the strike. " +
                 when,
             key);
  writer.add(set, strike_radius_figure(in, writer.preset()),
             figure_stem(r.spec.name, FigureKind::radius, d.speed.Omega), r.spec.name, d.speed.Omega,
             "Orbit radius r(τ) and max(|x|, |y|) " + from +
                 " against the clearance c and the strike level 0.98; dashed vertical: the strike time. " + when,
             key);
}

// The cascades look alike: the handout shows one, of the first TVS controller (else the first controller).
std::string handout_cascade(const Study& study) {
  for (const ControllerSpec& c : study.controllers)
    if (c.gains.kind == ControllerKind::tvs) return c.name;
  return study.controllers.empty() ? "" : study.controllers.front().name;
}

void controller_figures(const Study& study, const ControllerResults& r, FigureWriter& writer, Renderer3D& renderer,
                        FigureSet& set) {
  const std::string& name = r.spec.name;
  const std::string params = parameters_text(study) + "; " + r.spec.label + " " + gains_text(r.spec);
  const ChainResult* chain = r.main_chain();
  const Onset* onset = chain ? r.onset(chain->spec.direction) : nullptr;
  const std::string direction = chain ? std::string(to_string(chain->spec.direction)) : "";
  const std::string sweep_text =
      chain ? std::to_string(chain->speeds.size()) + " speeds, " + direction + "ward continuation sweep" : "";
  for (const std::string coordinate : {"x", "y"}) {
    const std::string kind = "bifurcation-" + coordinate;
    if (!chain || !study.figures.wants(kind)) continue;
    const BifurcationInput in = bifurcation_input(study, r, *chain, onset, coordinate);
    std::vector<Extent> windows;
    for (const auto& w : study.figures.windows) windows.push_back({w[0], w[1]});
    Figure fig = bifurcation_figure(in, writer.preset(), windows);
    writer.add(set, std::move(fig),
               figure_stem(name, coordinate == "x" ? FigureKind::bifurcation_x : FigureKind::bifurcation_y), name,
               std::nullopt,
               r.spec.label + ": stroboscopic section " + coordinate + "(τ_k), τ_k = 2πk/Ω, against Ω (" + sweep_text +
                   ", " + std::to_string(study.sweep.section_points) +
                   " section points per speed after the transient), coloured by response class" +
                   (onset && onset->found
                        ? "; dashed line: onset of non-synchronous response at Ω = " + fixed(onset->refined, 4)
                        : std::string()) +
                   (r.stability && r.stability->ran
                        ? "; lines: the period-1 orbit continued by pseudo-arclength, solid where stable, dashed where "
                          "unstable" +
                              std::string(r.stability->doubled.empty()
                                              ? ""
                                              : ", and the period-2 branch off its period doubling (dash-dot "
                                                "stable, dotted unstable)")
                        : "") +
                   ". " + params + ".",
               false);  // the handout shows the comparison diagram instead
  }
  if (chain && study.figures.wants("multipliers")) {
    MultipliersInput in;
    MultiplierCurve curve;
    curve.controller = look_of(study, r.spec);
    for (const SpeedResult& s : chain->speeds) {
      curve.omega.push_back(s.Omega);
      const bool periodic =
          s.classification.response.kind == ResponseKind::periodic && s.classification.orbit.converged;
      curve.max_modulus.push_back(periodic ? s.classification.orbit.max_multiplier : nan_value);
    }
    in.curves.push_back(curve);
    // The continued period-1 branch carries the modulus on through 1 where the sweep has no stable orbit.
    const bool branch = r.stability && r.stability->ran && !r.stability->branch.points.empty();
    if (branch) {
      MultiplierCurve continued;
      continued.controller = look_of(study, r.spec);
      continued.continued = true;
      for (const BranchPoint& p : r.stability->branch.points) {
        continued.omega.push_back(p.Omega);
        continued.max_modulus.push_back(p.max_multiplier);
      }
      in.curves.push_back(continued);
    }
    writer.add(
        set, multipliers_figure(in, writer.preset()), figure_stem(name, FigureKind::multipliers), name, std::nullopt,
        r.spec.label + ": largest |Floquet multiplier| of the Newton-refined period-n orbit at each speed of the " +
            direction + "ward sweep (gaps: no stable periodic orbit)" +
            (branch
                 ? "; continued past the onset along the period-1 branch by pseudo-arclength, through |μ| = 1 at the "
                   "bifurcation"
                 : "") +
            ". " + params + ".",
        false);
  }
  if (r.chart && study.figures.wants("mathieu")) {
    MathieuInput in;
    in.controller = look_of(study, r.spec);
    in.omega = r.chart->Omega;
    in.p2 = r.chart->P2;
    in.max_multiplier = r.chart->max_abs;
    in.study_p2 = r.spec.gains.P2;
    const std::string caption =
        r.spec.label +
        ": stability of the linearised contact-free system (damped Mathieu equation) over Ω × P2 at P1 = " +
        format_omega(r.spec.gains.P1) + ", d = " + format_omega(r.spec.gains.d) +
        ", α = " + format_omega(study.rotor.alpha) +
        "; shaded: largest |Floquet multiplier| > 1; line: the study's P2 = " + format_omega(r.spec.gains.P2) + ".";
    writer.add(set, mathieu_figure(in, writer.preset()), figure_stem(name, FigureKind::mathieu), name, std::nullopt,
               caption, true, mathieu_csv(in, caption));
  }
  for (const DetailResult& d : r.details) {
    const double Omega = d.speed.Omega;
    const std::string at = format_omega(Omega);
    const std::string cls = d.speed.classification.response.label();
    if (d.speed.series.empty()) {
      set.notes.push_back(r.spec.label + " at Ω = " + at + ": " + cls + " (" + d.speed.classification.evidence +
                          "); no steady orbit, spectrum or Poincaré map to draw" +
                          (d.strike ? ": the orbit up to the strike and r(τ) show what happens instead." : "."));
      if (d.strike && study.figures.wants("orbit")) strike_figures(study, r, d, params, writer, set);
      continue;
    }
    const std::string when = r.spec.label + " at Ω = " + at + " (" + cls + "), after " +
                             std::to_string(d.speed.transient_periods) + " transient periods from the initial state; " +
                             params + ".";
    if (study.figures.wants("orbit")) {
      OrbitInput in;
      in.controller = look_of(study, r.spec);
      in.omega = Omega;
      in.clearance = study.rotor.clearance;
      in.response_class = cls;
      const std::size_t keep = std::min<std::size_t>(d.speed.series.size(), 64u * study.simulation.samples_per_period);
      for (std::size_t i = d.speed.series.size() - keep; i < d.speed.series.size(); ++i) {
        in.x.push_back(d.speed.series[i][0]);
        in.y.push_back(d.speed.series[i][1]);
      }
      for (const State& p : d.speed.section) {
        in.section_x.push_back(p[0]);
        in.section_y.push_back(p[1]);
      }
      writer.add(set, orbit_figure(in, writer.preset()), figure_stem(name, FigureKind::orbit, Omega), name, Omega,
                 "Whirl orbit y against x over the last " + std::to_string(keep / study.simulation.samples_per_period) +
                     " forcing periods, with the auxiliary-bearing clearance circle r = c and the pole face r = 1; "
                     "dots: section points. " +
                     when,
                 Omega == study.detail.speeds.front());
    }
    if (d.spectrum && study.figures.wants("spectrum")) {
      SpectrumInput in;
      in.controller = look_of(study, r.spec);
      in.omega = Omega;
      in.frequency = d.spectrum->frequency;
      in.power_db = d.spectrum->power_db;
      for (const Peak& p : d.peaks) in.peaks.push_back({p.frequency, p.power_db, p.label});
      writer.add(set, spectrum_figure(in, writer.preset()), figure_stem(name, FigureKind::spectrum, Omega), name, Omega,
                 "Power spectrum of x(τ) (Hann window, " + std::to_string(d.spectrum->periods) +
                     " forcing periods, one-sided power in dB of the mean square) against ω/ω_n; peaks labelled as "
                     "multiples of Ω. " +
                     when,
                 Omega == study.detail.speeds.front());
    }
    if (d.full && study.figures.wants("full-spectrum")) {
      SpectrumInput in;
      in.controller = look_of(study, r.spec);
      in.omega = Omega;
      in.frequency = d.full->frequency;
      in.power_db = d.full->power_db;
      for (const Peak& p : d.full_peaks) in.peaks.push_back({p.frequency, p.power_db, p.label});
      writer.add(set, full_spectrum_figure(in, writer.preset()), figure_stem(name, FigureKind::full_spectrum, Omega),
                 name, Omega,
                 "Full spectrum of x + i·y: forward whirl at positive, backward whirl at negative ω/ω_n. " + when,
                 false);
    }
    if (study.figures.wants("poincare")) {
      PoincareInput in;
      in.controller = look_of(study, r.spec);
      in.omega = Omega;
      in.clearance = study.rotor.clearance;
      in.response_class = cls;
      in.plane = study.figures.poincare_plane == "x-xdot" ? PoincarePlane::x_xdot
                 : study.figures.poincare_plane == "both" ? PoincarePlane::both
                                                          : PoincarePlane::x_y;
      for (const State& p : d.speed.section) {
        in.x.push_back(p[0]);
        in.y.push_back(p[1]);
        in.xdot.push_back(p[2]);
      }
      const std::string plane = in.plane == PoincarePlane::x_y      ? "(x, y)"
                                : in.plane == PoincarePlane::x_xdot ? "(x, x′), x′ = dx/dτ"
                                                                    : "(a) (x, y) and (b) (x, x′), x′ = dx/dτ";
      writer.add(set, poincare_figure(in, writer.preset()), figure_stem(name, FigureKind::poincare, Omega), name, Omega,
                 "Poincaré map: " + std::to_string(d.speed.section.size()) + " stroboscopic section points " + plane +
                     " at τ_k = 2πk/Ω. " + when,
                 false);
    }
  }
  if (!r.cascade.empty() && study.figures.wants("cascade")) {
    CascadeInput in;
    in.controller = look_of(study, r.spec);
    // A speed where the rotor struck the stator has no spectrum: an empty slice sits on the floor, so the
    // surface drops there instead of bridging the gap between its neighbours.
    for (const CascadeSpectrum& c : r.cascade)
      in.slices.push_back(c.spectrum ? CascadeSlice{c.Omega, c.spectrum->frequency, c.spectrum->power_db}
                                     : CascadeSlice{c.Omega, {}, {}});
    if (in.slices.size() >= 2)
      writer.add_scene(
          set, cascade_scene(in, writer.preset()), renderer, figure_stem(name, FigureKind::cascade), name, std::nullopt,
          r.spec.label + ": cascade of power spectra of x (dB) against ω/ω_n, one per speed (" +
              std::to_string(in.slices.size()) +
              " speeds continued from the upward sweep; speeds where the rotor struck the stator are black strips on "
              "the floor); the red line marks ω = Ω; the frequency axis ends past the highest content. " +
              params + ".",
          name == handout_cascade(study));
  }
  if (!r.cascade.empty() && study.figures.wants("waterfall")) {
    WaterfallInput in;
    in.controller = look_of(study, r.spec);
    for (const CascadeSpectrum& c : r.cascade)
      in.slices.push_back(c.full ? CascadeSlice{c.Omega, c.full->frequency, c.full->power_db}
                                 : CascadeSlice{c.Omega, {}, {}});
    if (in.slices.size() >= 2) {
      const std::string caption =
          r.spec.label + ": full spectra of x + i·y against Ω (" + std::to_string(in.slices.size()) +
          " speeds continued from the upward sweep), power in " + std::to_string(in.levels) + " levels of " +
          format_omega(in.dynamic_range_db / in.levels) +
          " dB; forward whirl above, backward whirl below ω = 0; dashed: ω = ±Ω; hatched: the rotor struck "
          "the stator. The vector companion of the 3D cascade. " +
          params + ".";
      Figure fig = waterfall_figure(in, writer.preset());
      const double shown = fig.axes.front().y.max.value_or(INFINITY);
      std::string csv = waterfall_csv(in, shown, caption);
      writer.add(set, std::move(fig), figure_stem(name, FigureKind::waterfall), name, std::nullopt, caption, false,
                 std::move(csv));
    }
  }
  for (const DetailResult& d : r.details) {
    if (d.speed.series.empty() || !study.figures.wants("orbit")) continue;
    Orbit3DInput in;
    in.controller = look_of(study, r.spec);
    in.omega = d.speed.Omega;
    in.clearance = study.rotor.clearance;
    const std::size_t keep = std::min<std::size_t>(d.speed.series.size(), 12u * study.simulation.samples_per_period);
    for (std::size_t i = d.speed.series.size() - keep; i < d.speed.series.size(); ++i) {
      in.tau.push_back(d.speed.series_tau[i]);
      in.x.push_back(d.speed.series[i][0]);
      in.y.push_back(d.speed.series[i][1]);
    }
    writer.add_scene(set, orbit_3d_scene(in, writer.preset()), renderer,
                     figure_stem(name, FigureKind::orbit_3d, d.speed.Omega), name, d.speed.Omega,
                     r.spec.label + ": the whirl orbit unrolled along τ over the last " +
                         std::to_string(keep / study.simulation.samples_per_period) +
                         " forcing periods at Ω = " + format_omega(d.speed.Omega) + ". " + params + ".",
                     false);
    break;  // one 3D orbit per controller: the first detail speed with a steady orbit
  }
}

void comparison_figures(const Study& study, const StudyResults& results, FigureWriter& writer, FigureSet& set) {
  const std::string params = parameters_text(study);
  if (study.figures.wants("bifurcation-x")) {
    std::vector<BifurcationInput> ins;
    for (const ControllerResults& r : results.controllers)
      if (const ChainResult* chain = r.main_chain())
        ins.push_back(bifurcation_input(study, r, *chain, r.onset(chain->spec.direction), "x"));
    if (ins.size() >= 2)
      writer.add(set, comparison_bifurcation_figure(ins, writer.preset()), compare_stem(FigureKind::bifurcation_x),
                 "compare", std::nullopt,
                 "Bifurcation diagrams of every controller on one speed axis (section x against Ω, upward sweeps, "
                 "onsets dashed). " +
                     params + ".",
                 true);
  }
  if (study.figures.wants("regimes")) {
    RegimeStripInput in;
    for (const ControllerResults& r : results.controllers)
      for (std::size_t i = 0; i < r.chains.size(); ++i) {
        RegimeRow row;
        row.controller = look_of(study, r.spec);
        row.direction = to_string(r.chains[i].spec.direction);
        row.intervals = bands_of(r.chains[i]);
        if (r.onsets[i].found) row.onset = r.onsets[i].refined;
        in.rows.push_back(row);
        in.paper.push_back(i == 0 ? paper_bands(study, r.spec.name) : std::vector<RegimeBand>{});
      }
    in.omega_range = Extent{study.sweep.from, study.sweep.to};
    // The strip's data are its intervals, not the drawn rows: one row per regime run of each sweep.
    std::string csv =
        "# Response class against the speed ratio omega = Ω = ω/ω_n, per controller and sweep direction.\n"
        "# Each grid speed owns the half-way interval to its neighbours. " +
        params +
        ".\n"
        "controller,direction,omega_from,omega_to,class\n";
    for (const ControllerResults& r : results.controllers)
      for (const ChainResult& chain : r.chains)
        for (const RegimeBand& b : bands_of(chain))
          csv += r.spec.name + "," + to_string(chain.spec.direction) + "," + format_omega(b.from) + "," +
                 format_omega(b.to) + "," + b.response_class + "\n";
    writer.add(
        set, regime_strip_figure(in, writer.preset()), compare_stem(FigureKind::regimes), "compare", std::nullopt,
        "Response class against Ω for every controller and sweep direction (rows in study order: " +
            std::string(study.sweep.directions.size() > 1 ? "up then down" : study.sweep.directions.front()) +
            " per controller, ↑ upward, ↓ downward sweep), onsets marked" +
            (study.paper.intervals.empty() ? std::string() : "; the bar above a band: the paper's stated intervals") +
            ". " + params + ".",
        true, csv);
  }
  if (study.figures.wants("contact")) {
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
    writer.add(set, contact_figure(in, writer.preset()), compare_stem(FigureKind::contact), "compare", std::nullopt,
               "Contact metrics against Ω over the recorded periods of the upward sweeps: largest orbit radius (the "
               "clearance c dashed) and the fraction of time in contact with the auxiliary bearing; gaps: the rotor "
               "struck the stator. " +
                   params + ".",
               true);
  }
  if (study.figures.wants("multipliers")) {
    MultipliersInput in;
    for (const ControllerResults& r : results.controllers) {
      const ChainResult* chain = r.main_chain();
      if (!chain) continue;
      MultiplierCurve curve;
      curve.controller = look_of(study, r.spec);
      for (const SpeedResult& s : chain->speeds) {
        curve.omega.push_back(s.Omega);
        const bool periodic =
            s.classification.response.kind == ResponseKind::periodic && s.classification.orbit.converged;
        curve.max_modulus.push_back(periodic ? s.classification.orbit.max_multiplier : nan_value);
      }
      in.curves.push_back(curve);
    }
    writer.add(
        set, multipliers_figure(in, writer.preset()), compare_stem(FigureKind::multipliers), "compare", std::nullopt,
        "Largest |Floquet multiplier| of the refined periodic orbit against Ω for every controller (upward sweeps). " +
            params + ".",
        false);
  }
}

}  // namespace

// Every section point of one sweep, in `whirl sweep --format csv` form.
std::string sweep_table_csv(const ChainResult& chain, bool header) {
  std::ostringstream csv;
  csv.precision(10);  // Ω and the section points alike: 10 significant digits
  if (header) csv << "omega,direction,class,period,x,y\n";
  for (const SpeedResult& s : chain.speeds) {
    const ResponseClass& c = s.classification.response;
    std::ostringstream head;
    head.precision(10);
    head << s.Omega << ',' << to_string(chain.spec.direction) << ',' << c.label() << ','
         << (c.kind == ResponseKind::periodic ? std::to_string(c.period) : std::string());
    if (s.section.empty()) csv << head.str() << ",,\n";  // struck the stator: no section points
    for (const State& p : s.section) csv << head.str() << ',' << p[0] << ',' << p[1] << '\n';
  }
  return csv.str();
}

std::string branch_table_csv(const StabilityPass& pass) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "branch,period,omega,x,y,max_multiplier,stable\n";
  auto rows = [&](const ContinuedBranch& branch, int index) {
    for (const BranchPoint& p : branch.points)
      csv << index << ',' << branch.period << ',' << p.Omega << ',' << p.point[0] << ',' << p.point[1] << ','
          << p.max_multiplier << ',' << (p.stable ? 1 : 0) << '\n';
  };
  rows(pass.branch, 0);
  for (std::size_t i = 0; i < pass.doubled.size(); ++i) rows(pass.doubled[i], static_cast<int>(i) + 1);
  return csv.str();
}

namespace {

// data/<controller>-sweep-<dir>.csv for every sweep, data/<controller>-branch.csv for every stability pass.
void write_sweep_tables(const StudyResults& results, const std::filesystem::path& out) {
  for (const ControllerResults& r : results.controllers) {
    for (const ChainResult& chain : r.chains)
      write_output_file(out / "data" / (sweep_table_stem(r.spec.name, to_string(chain.spec.direction)) + ".csv"),
                        sweep_table_csv(chain));
    if (r.stability && r.stability->ran)
      write_output_file(out / "data" / (branch_table_stem(r.spec.name) + ".csv"), branch_table_csv(*r.stability));
  }
}

std::string map_caption(const MapResult& map, const ControllerSpec& c) {
  const MapSpec& s = map.spec;
  std::string text = c.label + ": the response class over Ω × " + s.key + " (" + std::to_string(s.rows.size()) +
                     " values " + format_omega(s.rows.front().value) + "–" + format_omega(s.rows.back().value) + ", " +
                     std::to_string(s.omegas.size()) +
                     " speeds each, one continuation chain per value and direction); "
                     "black: the rotor struck the stator; lines: the onset of non-synchronous whirl, bisected to " +
                     format_omega(s.onset_tol) + " (solid up, dashed down)";
  if (!map.natural_frequency.empty()) text += "; dash-dotted: the contact-free natural frequency √(gain − 1 − α/2)";
  const bool any_unstable =
      std::find(map.mathieu_unstable.begin(), map.mathieu_unstable.end(), true) != map.mathieu_unstable.end();
  if (any_unstable)
    text += "; yellow veil: Mathieu-unstable cells (contact-free, linearised)";
  else if (!map.mathieu_unstable.empty())
    text += "; no cell is Mathieu-unstable (contact-free, linearised)";
  return text + ". " + gains_text(c) + ".";
}

}  // namespace

FigureSet make_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                       Renderer3D& renderer3d) {
  FigureSet set;
  FigureWriter writer(study, out);
  write_sweep_tables(results, out);
  for (const ControllerResults& r : results.controllers) controller_figures(study, r, writer, renderer3d, set);
  comparison_figures(study, results, writer, set);
  for (const MapResult& map : results.maps) {  // docs/maps.md
    const ControllerSpec& c = *study.find_controller(map.spec.controller);
    writer.add(set, regime_map_figure(regime_map_input(map, look_of(study, c)), writer.preset()),
               c.name + "-map-" + map_param_name(map.spec.key), "maps", std::nullopt, map_caption(map, c), true,
               map_csv(map));
  }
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
    set.notes.push_back(
        "3D figures (" + ids + ") are OSMesa rasters: PNG only, not " +
        (vector_formats.size() == 2        ? std::string("SVG or PDF")
         : vector_formats.front() == "svg" ? "SVG"
                                           : "PDF") +
        (study.figures.wants("waterfall") ? "; each cascade's vector companion is <controller>-waterfall." : "."));
  }
  number_figures(set, study);
  return set;
}

void number_figures(FigureSet& set, const Study& study) {
  int next = 0;
  auto give = [&](auto&& belongs) {
    for (ReportFigure& f : set.figures)
      if (f.number.empty() && belongs(f))
        f.number.append("R").append(std::to_string(++next));  // append: GCC 12 -Wrestrict
  };
  give([](const ReportFigure& f) { return f.section == "compare"; });
  give([](const ReportFigure& f) { return f.section == "maps"; });  // they answer the comparison's question
  for (const ControllerSpec& c : study.controllers) {
    give([&](const ReportFigure& f) { return f.section == c.name && !f.omega; });
    for (double omega : study.detail.speeds)
      give([&](const ReportFigure& f) { return f.section == c.name && f.omega && *f.omega == omega; });
  }
  give([](const ReportFigure&) { return true; });
}

}  // namespace whirl
