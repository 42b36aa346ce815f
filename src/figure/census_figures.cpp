#include "figure/census_figures.hpp"

#include <algorithm>

#include "base/number_text.hpp"
#include "figure/builders.hpp"
#include "figure/naming.hpp"

namespace whirl {

Colour basin_colour(const ResponseClass& response, int shade) {
  const Colour base = class_colour(response);
  const double t = std::min(0.75, 0.3 * shade);  // mix towards white
  return {base.r + (1.0 - base.r) * t, base.g + (1.0 - base.g) * t, base.b + (1.0 - base.b) * t, 1.0};
}

namespace {

std::string legend_text(const BasinLayer& layer) {
  return layer.response.kind == ResponseKind::struck_stator ? std::string("struck the stator") : layer.label;
}

}  // namespace

Figure basin_chart_figure(const BasinChartInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, in.controller.label + ": basin fractions of the attractors against Ω", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis("fraction of starts", "fraction");
  ax.y.min = 0.0;
  ax.y.max = 1.0;
  ax.legend.position = LegendPosition::above;
  const std::vector<double> edges = cell_edges(in.omegas);
  std::vector<double> bottom(in.omegas.size(), 0.0);
  for (const BasinLayer& layer : in.layers) {
    RectSeries series{.label = legend_text(layer), .rects = {}};
    const Colour colour = basin_colour(layer.response, layer.shade);
    for (std::size_t i = 0; i < in.omegas.size() && i < layer.fraction.size(); ++i) {
      if (layer.fraction[i] <= 0.0) continue;
      series.rects.push_back({edges[i], edges[i + 1], bottom[i], bottom[i] + layer.fraction[i], colour});
      bottom[i] += layer.fraction[i];
    }
    if (!series.rects.empty()) ax.series.push_back(std::move(series));
  }
  // A white casing under each line keeps it readable over any layer, the struck black included.
  auto mark = [&](double at, const char* label, Colour colour, LineStyle style) {
    ax.series.push_back(MarkerLine{.label = "",
                                   .vertical = true,
                                   .value = at,
                                   .colour = palette::white,
                                   .width_scale = 3.4,
                                   .style = LineStyle::solid,
                                   .tag = ""});
    ax.series.push_back(MarkerLine{.label = label,
                                   .vertical = true,
                                   .value = at,
                                   .colour = colour,
                                   .width_scale = 1.4,
                                   .style = style,
                                   .tag = ""});
  };
  if (in.onset) mark(*in.onset, "onset (upward sweep)", palette::black, LineStyle::dotted);
  if (in.paper_onset) mark(*in.paper_onset, "paper's onset", palette::dark_grey, LineStyle::dashed);
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure basin_slice_figure(const BasinSliceInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, in.controller.label + ": basins at Ω = " + format_omega(in.Omega), preset);
  fig.cols = std::max<int>(1, static_cast<int>(in.panels.size()));
  if (!is_journal(preset) && fig.cols > 1) fig.width_pt *= 1.5;  // a journal figure keeps its column
  const std::vector<double> xe = cell_edges(in.x), ye = cell_edges(in.y);
  const std::size_t nx = in.x.size(), ny = in.y.size();
  for (std::size_t p = 0; p < in.panels.size(); ++p) {
    const BasinSlicePanel& panel = in.panels[p];
    Axes ax;
    ax.title = (in.panels.size() > 1 ? std::string("(") + static_cast<char>('a' + p) + ") " : std::string()) +
               "starts with (x′, y′) = (" + decimal_text(panel.velocity_x) + ", " + decimal_text(panel.velocity_y) +
               ")";
    ax.x = make_axis("x/g₀", "x");
    ax.y = make_axis("y/g₀", "y", p == 0);
    ax.aspect_equal = true;
    ax.legend.position = p == 0 ? LegendPosition::above : LegendPosition::none;
    std::vector<RectSeries> by_layer(in.layers.size());
    for (std::size_t a = 0; a < in.layers.size(); ++a) by_layer[a].label = legend_text(in.layers[a]);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx;) {  // runs of one attractor along x merge into one rectangle
        const int a = panel.attractor[j * nx + i];
        const std::size_t start = i;
        while (i < nx && panel.attractor[j * nx + i] == a) ++i;
        if (a < 0 || a >= static_cast<int>(in.layers.size())) continue;
        by_layer[a].rects.push_back(
            {xe[start], xe[i], ye[j], ye[j + 1], basin_colour(in.layers[a].response, in.layers[a].shade)});
      }
    for (RectSeries& s : by_layer)
      if (!s.rects.empty()) ax.series.push_back(std::move(s));
    ax.series.push_back(CircleSeries{.label = p == 0 ? "clearance c" : "",
                                     .cx = 0.0,
                                     .cy = 0.0,
                                     .r = in.clearance,
                                     .colour = palette::black,
                                     .width_scale = 1.4,
                                     .style = LineStyle::dashed,
                                     .fill = std::nullopt});
    fig.axes.push_back(std::move(ax));
  }
  return fig;
}

}  // namespace whirl
