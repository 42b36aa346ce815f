// Bifurcation diagrams: section points against Ω, one scatter layer per response class.
#include <algorithm>
#include <cmath>
#include <map>

#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/plot_layout.hpp"
#include "figure/ticks.hpp"

namespace whirl {

std::string resolve_title(const std::string& given, const std::string& fallback, Preset preset) {
  if (given == "-") return "";
  if (!given.empty()) return given;
  return is_journal(preset) ? "" : fallback;
}

int class_rank(const ResponseClass& c) {
  switch (c.kind) {
    case ResponseKind::periodic: return c.period > 0 ? c.period : 99;
    case ResponseKind::quasi_periodic: return 100;
    case ResponseKind::chaotic: return 101;
    case ResponseKind::struck_stator: return 102;
    case ResponseKind::diverged: return 103;
    case ResponseKind::unresolved: break;
  }
  return 200;
}

const char* to_string(SectionCoordinate coordinate) { return coordinate == SectionCoordinate::x ? "x" : "y"; }

int state_index(SectionCoordinate coordinate) { return coordinate == SectionCoordinate::x ? 0 : 1; }

std::string branch_label(const BifurcationBranch& branch) {
  return "period-" + std::to_string(branch.period) + " branch, " + (branch.stable ? "stable" : "unstable");
}

namespace {

// Smallest positive gap between distinct speeds: the width of one sweep step.
double grid_step(std::vector<double> omega) {
  std::sort(omega.begin(), omega.end());
  double step = 0;
  for (std::size_t i = 1; i < omega.size(); ++i) {
    double d = omega[i] - omega[i - 1];
    if (d > 1e-12 && (step == 0 || d < step)) step = d;
  }
  return step > 0 ? step : 0.01;
}

bool inside(const std::optional<Extent>& window, double omega) {
  return !window || (omega >= window->lo && omega <= window->hi);
}

// The range of the plotted values (section points and unstable branches) inside the window.
Extent value_range(const BifurcationInput& in, const std::optional<Extent>& window) {
  double lo = INFINITY, hi = -INFINITY;
  const std::size_t n = std::min({in.omega.size(), in.value.size(), in.response_class.size()});
  for (std::size_t i = 0; i < n; ++i)
    if (inside(window, in.omega[i]) && std::isfinite(in.value[i]))
      lo = std::min(lo, in.value[i]), hi = std::max(hi, in.value[i]);
  for (const auto& branch : in.branches)
    for (std::size_t i = 0; i < std::min(branch.omega.size(), branch.value.size()); ++i)
      if (inside(window, branch.omega[i]) && std::isfinite(branch.value[i]))
        lo = std::min(lo, branch.value[i]), hi = std::max(hi, branch.value[i]);
  if (!(hi >= lo)) lo = -0.5, hi = 0.5;
  return {lo, hi};
}

// A panel's plot box as the layout gives it (figure/plot_layout.hpp): the label band's rows are placed in points.
struct PanelGeometry {
  double plot_width_pt = 400, plot_height_pt = 200;
  double font_size = 10;
  bool operator==(const PanelGeometry&) const = default;
};

// One tag above the data: text starting at omega, on one of the label band's rows.
struct Tag {
  double omega;
  std::string text;
};

// The onset and located bifurcations as one list of tags: a bifurcation within 1 % of the range from the
// onset shares its tag, so the onset is labelled once.
std::vector<Tag> tags_of(const BifurcationInput& in, Extent range) {
  std::vector<Tag> tags;
  const double near = 0.01 * (range.hi - range.lo);
  bool onset_tagged = false;
  for (const auto& b : in.bifurcations) {
    if (b.omega < range.lo || b.omega > range.hi) continue;
    if (in.onset && !onset_tagged && std::fabs(b.omega - *in.onset) <= near) {
      tags.push_back({*in.onset, b.name + " onset " + format_omega(std::round(*in.onset * 1000) / 1000)});
      onset_tagged = true;
    } else {
      tags.push_back({b.omega, b.name + " " + format_omega(std::round(b.omega * 1000) / 1000)});
    }
  }
  if (in.onset && !onset_tagged && *in.onset >= range.lo && *in.onset <= range.hi)
    tags.push_back({*in.onset, "onset " + format_omega(std::round(*in.onset * 1000) / 1000)});
  std::sort(tags.begin(), tags.end(), [](const Tag& a, const Tag& b) { return a.omega < b.omega; });
  return tags;
}

// The section points, one scatter layer per class, drawn in reverse rank; `layer_classes`, when given,
// receives each layer's class in the order of ax.series. Returns the Ω range shown.
Extent add_class_layers(Axes& ax, const BifurcationInput& in, const std::optional<Extent>& window,
                        std::vector<ResponseClass>* layer_classes) {
  std::map<int, std::pair<ResponseClass, ScatterSeries>> layers;  // by class_rank
  std::size_t n = std::min({in.omega.size(), in.value.size(), in.response_class.size()});
  double wlo = INFINITY, whi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    if (!inside(window, in.omega[i])) continue;
    wlo = std::min(wlo, in.omega[i]), whi = std::max(whi, in.omega[i]);
    if (!std::isfinite(in.value[i])) continue;
    const ResponseClass& c = in.response_class[i];
    auto& [cls, layer] = layers[class_rank(c)];
    cls = c;
    layer.x.push_back(in.omega[i]);
    layer.y.push_back(in.value[i]);
  }
  const Extent range = window ? *window : Extent{wlo, whi > wlo ? whi : wlo + 1};
  std::size_t total = 0;
  for (auto& [rank, layer] : layers) total += layer.second.x.size();
  double size = total > 50000 ? 0.7 : total > 5000 ? 0.9 : 1.2;
  // Drawn in reverse rank: a period-5 window lies on top of the quasi-periodic cloud around it.
  for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
    auto& [cls, layer] = it->second;
    if (layer_classes) layer_classes->push_back(cls);
    layer.label = cls.label();
    layer.colour = class_colour(cls);
    layer.size_scale = size;
    layer.shape = total > 5000 ? MarkerShape::square : MarkerShape::disc;
    ax.series.push_back(std::move(layer));
  }
  return range;
}

// The continued branches over the points, one legend entry per kind of branch.
void add_branches(Axes& ax, const BifurcationInput& in, const std::optional<Extent>& window) {
  for (const auto& branch : in.branches) {
    // Four looks that stay apart in greyscale: solid / dashed for the period-1 branch, dash-dot / dotted
    // (and heavier) for a doubled one.
    const bool doubled = branch.period > 1;
    LineSeries line{.label = "",
                    .x = {},
                    .y = {},
                    .colour = branch.stable ? palette::black : palette::dark_grey,
                    .width_scale = doubled ? 1.2 : (branch.stable ? 0.7 : 0.9),
                    .style = doubled ? (branch.stable ? LineStyle::dash_dot : LineStyle::dotted)
                                     : (branch.stable ? LineStyle::solid : LineStyle::dashed),
                    .data_label = "",
                    .in_data = true};
    for (std::size_t i = 0; i < std::min(branch.omega.size(), branch.value.size()); ++i)
      if (inside(window, branch.omega[i])) line.x.push_back(branch.omega[i]), line.y.push_back(branch.value[i]);
    if (line.x.empty()) continue;
    line.label = branch_label(branch);
    line.data_label = line.label;  // kept when a later segment's legend entry is dropped
    ax.series.push_back(std::move(line));
  }
  // One legend entry per kind of branch however many segments it has.
  std::vector<std::string> listed;
  for (auto& s : ax.series)
    if (auto* l = std::get_if<LineSeries>(&s)) {
      if (std::find(listed.begin(), listed.end(), l->label) != listed.end())
        l->label.clear();
      else
        listed.push_back(l->label);
    }
}

// The census's attractors over the sweep's points: one marker for all of them, drawn small and hollow-looking
// (a white diamond under a smaller black one would hide the classes beneath), in the legend once.
void add_census_points(Axes& ax, const BifurcationInput& in, const std::optional<Extent>& window) {
  ScatterSeries points{.label = "attractors found by the census",
                       .x = {},
                       .y = {},
                       .colour = palette::black,
                       .size_scale = 2.2,
                       .shape = MarkerShape::diamond,
                       .data_label = "census",
                       .in_data = true};
  for (std::size_t i = 0; i < std::min(in.census_omega.size(), in.census_value.size()); ++i)
    if (inside(window, in.census_omega[i]) && std::isfinite(in.census_value[i]))
      points.x.push_back(in.census_omega[i]), points.y.push_back(in.census_value[i]);
  if (!points.x.empty()) ax.series.push_back(std::move(points));
}

// The onset and bifurcation tags in a band above the data; sets the y range to make room for it.
void add_label_band(Axes& ax, const BifurcationInput& in, Extent range, Extent values, const PanelGeometry& geometry) {
  const double plot_width_pt = geometry.plot_width_pt;
  // The label band: rows of tags above the data, staggered where neighbours would touch.
  const std::vector<Tag> tags = tags_of(in, range);
  const double tag_fs = 0.85 * geometry.font_size;
  std::vector<int> row_of(tags.size(), 0);
  std::vector<bool> on_left(tags.size(),
                            false);  // a tag that would run past the plot's right edge goes left of its line
  std::vector<std::vector<std::pair<double, double>>> row_spans;  // the tags' extents on each row, in points
  for (std::size_t t = 0; t < tags.size(); ++t) {
    const double at = (tags[t].omega - range.lo) / (range.hi - range.lo) * plot_width_pt;
    const double width = estimate_text_width(tags[t].text, tag_fs) + 4;
    on_left[t] = at + 2 + width > plot_width_pt && at - 2 - width >= 0;
    const double x0 = on_left[t] ? at - 2 - width : at + 2, x1 = x0 + width;
    std::size_t r = 0;
    auto free = [&](std::size_t row) {
      for (const auto& [a, b] : row_spans[row])
        if (x0 < b && x1 > a) return false;
      return true;
    };
    while (r < row_spans.size() && !free(r)) ++r;
    if (r == row_spans.size()) row_spans.emplace_back();
    row_spans[r].push_back({x0, x1});
    row_of[t] = static_cast<int>(r);
  }
  const double rows = static_cast<double>(row_spans.size());
  const double pad = 0.06 * std::max(values.hi - values.lo, 1e-3);
  const double data_lo = values.lo - pad, data_hi = values.hi + pad;
  // The band takes k of the plot height: solve band = k (data span + band).
  const double k = std::min(0.45, rows * 1.35 * tag_fs / std::max(geometry.plot_height_pt, 40.0));
  const double band = k / (1 - k) * (data_hi - data_lo);
  ax.y.min = data_lo, ax.y.max = data_hi + band;
  for (std::size_t t = 0; t < tags.size(); ++t) {
    const double y = data_hi + band * (rows - row_of[t] - 0.5) / std::max(rows, 1.0);
    ax.series.push_back(TextAnnotation{.text = tags[t].text,
                                       .x = tags[t].omega,
                                       .y = y,
                                       .dx_pt = on_left[t] ? -2.0 : 2.0,
                                       .dy_pt = 0,
                                       .anchor = on_left[t] ? Anchor::centre_right : Anchor::centre_left,
                                       .colour = palette::black,
                                       .size_scale = 0.85});
  }
}

// The onset (dotted, black) and the bifurcations away from it (grey) as vertical lines.
void add_marker_lines(Axes& ax, const BifurcationInput& in, const std::optional<Extent>& window, Extent range) {
  if (in.onset && inside(window, *in.onset))
    ax.series.push_back(MarkerLine{.label = "onset",
                                   .vertical = true,
                                   .value = *in.onset,
                                   .colour = palette::black,
                                   .width_scale = 1.0,
                                   .style = LineStyle::dotted,
                                   .tag = ""});
  for (const auto& b : in.bifurcations)
    if (inside(window, b.omega) && !(in.onset && std::fabs(b.omega - *in.onset) <= 0.01 * (range.hi - range.lo)))
      ax.series.push_back(MarkerLine{.label = "",
                                     .vertical = true,
                                     .value = b.omega,
                                     .colour = palette::grey,
                                     .width_scale = 0.6,
                                     .style = LineStyle::dotted,
                                     .tag = ""});
}

// Runs that struck the stator (or diverged) leave no section points: mark them as a rug along the bottom.
void add_rugs(Axes& ax, const BifurcationInput& in, const std::optional<Extent>& window) {
  const std::size_t n = std::min({in.omega.size(), in.value.size(), in.response_class.size()});
  const double step = grid_step(in.omega);
  std::map<int, RectSeries> rugs;  // by class_rank
  const double y0 = *ax.y.min, y1 = *ax.y.min + 0.035 * (*ax.y.max - *ax.y.min);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(in.value[i]) || !inside(window, in.omega[i])) continue;
    auto& rug = rugs[class_rank(in.response_class[i])];
    rug.label = in.response_class[i].label();
    Colour col = class_colour(in.response_class[i]);
    if (!rug.rects.empty() && std::fabs(rug.rects.back().x1 - (in.omega[i] - 0.5 * step)) < 1e-9) {
      rug.rects.back().x1 = in.omega[i] + 0.5 * step;
    } else if (rug.rects.empty() || in.omega[i] + 0.5 * step > rug.rects.back().x1 + 1e-9) {
      rug.rects.push_back({in.omega[i] - 0.5 * step, in.omega[i] + 0.5 * step, y0, y1, col});
    }
  }
  // Listed after the periodic layers (the legend is read in reverse): rugs go first.
  std::vector<Series> ordered;
  for (auto& [rank, rug] : rugs) ordered.push_back(std::move(rug));
  for (auto& s : ax.series) ordered.push_back(std::move(s));
  ax.series = std::move(ordered);
}

// `layer_classes`, when given, receives the class of each scatter layer in the order of ax.series.
Axes bifurcation_axes(const BifurcationInput& in, const std::optional<Extent>& window, Extent values,
                      const PanelGeometry& geometry, std::vector<ResponseClass>* layer_classes = nullptr) {
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  const std::string coordinate = to_string(in.coordinate);
  ax.y = make_axis(coordinate + "/g₀", coordinate);
  ax.legend.position = LegendPosition::above;
  ax.legend.reversed = true;

  const Extent range = add_class_layers(ax, in, window, layer_classes);
  add_branches(ax, in, window);
  add_census_points(ax, in, window);
  add_label_band(ax, in, range, values, geometry);
  add_marker_lines(ax, in, window, range);
  add_rugs(ax, in, window);
  if (window) ax.x.min = window->lo, ax.x.max = window->hi;
  return ax;
}

// Builds a figure whose panels place labels in points: first with each panel's whole grid cell as its plot box,
// then again with the boxes the layout gives the figure just built, until the boxes stop changing (at most three
// builds; the boxes depend on the tick labels, which depend on the limits the labels set).
template <class Build>
Figure built_in_its_layout(const Figure& blank, std::size_t panels, const Build& build) {
  const int rows = std::max(blank.rows, 1), cols = std::max(blank.cols, 1);
  std::vector<PanelGeometry> geometry(
      panels, PanelGeometry{blank.width_pt / cols, blank.height_pt / rows, blank.style.font_size});
  Figure fig = build(geometry);
  for (int pass = 0; pass < 2; ++pass) {
    const FigureLayout layout = estimated_layout(fig);
    std::vector<PanelGeometry> laid_out;
    for (const AxesLayout& a : layout.axes) laid_out.push_back({a.plot.w, a.plot.h, blank.style.font_size});
    if (laid_out == geometry) break;
    geometry = std::move(laid_out);
    fig = build(geometry);
  }
  return fig;
}

std::string panel_letter(std::size_t i) { return std::string("(") + static_cast<char>('a' + i % 26) + ")"; }

Figure bifurcation_panels(Figure fig, const BifurcationInput& in, const std::vector<Extent>& windows,
                          const std::vector<PanelGeometry>& geometry) {
  Axes full = bifurcation_axes(in, in.zoom, value_range(in, in.zoom), geometry[0]);
  if (!windows.empty()) {
    full.title = panel_letter(0);
    RectSeries shade{.label = "", .rects = {}};
    for (const Extent& w : windows) shade.rects.push_back({w.lo, w.hi, *full.y.min, *full.y.max, rgb_hex(0xEEEEEE)});
    full.series.insert(full.series.begin(), std::move(shade));
  }
  fig.axes.push_back(std::move(full));
  for (std::size_t i = 0; i < windows.size(); ++i) {
    Axes zoom = bifurcation_axes(in, windows[i], value_range(in, windows[i]), geometry[i + 1]);
    zoom.title = panel_letter(i + 1) + " " + format_omega(windows[i].lo) + " ≤ Ω ≤ " + format_omega(windows[i].hi);
    zoom.legend.position = LegendPosition::none;  // the classes are listed once, on panel (a)
    fig.axes.push_back(std::move(zoom));
  }
  return fig;
}

Figure comparison_panels(Figure fig, const std::vector<BifurcationInput>& ins,
                         const std::vector<PanelGeometry>& geometry) {
  // Shared axes: one speed range and one value range for every panel.
  double lo = INFINITY, hi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
  for (const auto& in : ins) {
    for (double w : in.omega) lo = std::min(lo, w), hi = std::max(hi, w);
    const Extent v = value_range(in, in.zoom);
    vlo = std::min(vlo, v.lo), vhi = std::max(vhi, v.hi);
  }
  const std::optional<Extent> common = hi > lo ? std::optional<Extent>(Extent{lo, hi}) : std::nullopt;
  // The label band's height depends on the tags; the tallest band sets everyone's y range.
  std::vector<Axes> panels;
  std::vector<std::vector<ResponseClass>> panel_classes(ins.size());  // per panel, its scatter layers' classes
  double ymax = -INFINITY;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    const BifurcationInput& in = ins[i];
    panels.push_back(bifurcation_axes(in, in.zoom ? in.zoom : common, {vlo, vhi}, geometry[i], &panel_classes[i]));
    ymax = std::max(ymax, *panels.back().y.max);
  }
  std::map<int, std::pair<ResponseClass, const ScatterSeries*>> classes;  // every panel's, by class_rank
  for (std::size_t i = 0; i < panels.size(); ++i) {
    std::size_t k = 0;
    for (const auto& s : panels[i].series)
      if (const auto* sc = std::get_if<ScatterSeries>(&s); sc && k < panel_classes[i].size()) {
        // The class layers come first; a later scatter (the census's attractors) is no class layer.
        const ResponseClass& cls = panel_classes[i][k++];
        classes.emplace(class_rank(cls), std::pair{cls, sc});
      }
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Axes& ax = panels[i];
    ax.y.max = ymax;
    ax.title = panel_letter(i) + " " + ins[i].controller.label;
    if (i + 1 < ins.size()) ax.x.tick_labels = false, ax.x.label.clear();
    if (i > 0) ax.legend.position = LegendPosition::none;
  }
  // One legend, on the top panel, listing every class of every panel: classes the top panel lacks get an
  // empty layer of their own (drawn as nothing).
  if (!panels.empty()) {
    std::vector<ResponseClass>& top = panel_classes[0];  // in step with panels[0]'s scatter layers
    std::vector<std::pair<ResponseClass, Series>> missing;
    for (auto it = classes.rbegin(); it != classes.rend(); ++it) {
      const auto& [cls, sc] = it->second;
      if (std::find(top.begin(), top.end(), cls) == top.end())
        missing.push_back({cls, ScatterSeries{.label = cls.label(),
                                              .x = {},
                                              .y = {},
                                              .colour = sc->colour,
                                              .size_scale = sc->size_scale,
                                              .shape = sc->shape,
                                              .data_label = "",
                                              .in_data = true}});
    }
    // Keep the reversed-legend order: insert each at its rank position among the scatter layers.
    for (auto& [cls, m] : missing) {
      const int rank = class_rank(cls);
      auto& series = panels[0].series;
      std::size_t pos = 0, after_last = 0, layer = 0;  // layer: the scatter layers before pos
      for (; pos < series.size(); ++pos) {
        if (!std::holds_alternative<ScatterSeries>(series[pos])) continue;
        if (layer >= top.size()) {  // past the class layers
          pos = series.size();
          break;
        }
        if (class_rank(top[layer]) < rank) break;
        after_last = pos + 1, ++layer;
      }
      if (pos == series.size()) pos = after_last;
      series.insert(series.begin() + static_cast<std::ptrdiff_t>(pos), std::move(m));
      top.insert(top.begin() + static_cast<std::ptrdiff_t>(layer), cls);
    }
  }
  for (auto& ax : panels) fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace

Figure bifurcation_figure(const BifurcationInput& in, Preset preset, const std::vector<Extent>& windows) {
  Figure fig;
  fig.rows = 1 + static_cast<int>(windows.size());
  apply_preset(fig, preset);
  if (fig.rows > 1) fig.height_pt *= 0.75;
  fig.title = resolve_title(
      in.title, in.controller.label + ": bifurcation diagram (" + to_string(in.coordinate) + " at the section)",
      preset);
  return built_in_its_layout(fig, 1 + windows.size(), [&](const std::vector<PanelGeometry>& geometry) {
    return bifurcation_panels(fig, in, windows, geometry);
  });
}

Figure comparison_bifurcation_figure(const std::vector<BifurcationInput>& ins, Preset preset) {
  Figure fig;
  fig.rows = std::max<int>(1, static_cast<int>(ins.size()));
  apply_preset(fig, preset);
  if (fig.rows > 1) fig.height_pt *= 0.7;  // stacked panels need less height each
  fig.title = resolve_title(ins.empty() ? "" : ins.front().title, "Bifurcation diagrams on one speed axis", preset);
  return built_in_its_layout(
      fig, std::max<std::size_t>(1, ins.size()),
      [&](const std::vector<PanelGeometry>& geometry) { return comparison_panels(fig, ins, geometry); });
}

}  // namespace whirl
