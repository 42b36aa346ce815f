#include "figure/figure_csv.hpp"

#include <cmath>
#include <cstdio>

#include "figure/markup.hpp"

namespace whirl {
namespace {

std::string key_of(const Axis& axis, const char* fallback) { return axis.key.empty() ? fallback : axis.key; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::vector<SeriesTable> figure_tables(const Figure& fig) {
  std::vector<SeriesTable> tables;
  for (std::size_t i = 0; i < fig.axes.size(); ++i) {
    const Axes& ax = fig.axes[i];
    std::string panel = ax.title.empty() ? "panel-" + std::to_string(i + 1) : markup_plain(ax.title);
    std::string xk = key_of(ax.x, "x"), yk = key_of(ax.y, "y");
    for (std::size_t j = 0; j < ax.series.size(); ++j) {
      SeriesTable t;
      t.panel = panel;
      auto name = [&](const std::string& label, const char* kind) {
        return label.empty() ? std::string(kind) + "-" + std::to_string(j + 1) : markup_plain(label);
      };
      bool keep = std::visit(
          [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, LineSeries> || std::is_same_v<T, ScatterSeries>) {
              t.series = name(s.label, std::is_same_v<T, LineSeries> ? "line" : "scatter");
              t.columns = {xk, yk};
              for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) t.rows.push_back({s.x[k], s.y[k]});
            } else if constexpr (std::is_same_v<T, BandSeries>) {
              t.series = name(s.label, "band");
              t.columns = {xk, yk + "_low", yk + "_high"};
              for (std::size_t k = 0; k < s.x.size() && k < s.y_low.size() && k < s.y_high.size(); ++k)
                t.rows.push_back({s.x[k], s.y_low[k], s.y_high[k]});
            } else if constexpr (std::is_same_v<T, RectSeries>) {
              t.series = name(s.label, "rects");
              t.columns = {xk + "_from", xk + "_to", yk + "_from", yk + "_to"};
              for (const auto& r : s.rects) t.rows.push_back({r.x0, r.x1, r.y0, r.y1});
            } else if constexpr (std::is_same_v<T, CircleSeries>) {
              t.series = name(s.label, "circle");
              t.columns = {xk + "_centre", yk + "_centre", "radius"};
              t.rows.push_back({s.cx, s.cy, s.r});
            } else if constexpr (std::is_same_v<T, MarkerLine>) {
              t.series = name(s.label.empty() ? s.tag : s.label, "marker");
              t.columns = {s.vertical ? xk : yk};
              t.rows.push_back({s.value});
            } else {
              return false;
            }
            return true;
          },
          ax.series[j]);
      if (keep) tables.push_back(std::move(t));
    }
  }
  return tables;
}

std::string figure_csv(const Figure& fig) {
  std::string xk = "x", yk = "y";
  if (!fig.axes.empty()) xk = key_of(fig.axes[0].x, "x"), yk = key_of(fig.axes[0].y, "y");
  std::string out = "panel,series," + xk + "," + yk + "," + xk + "_end," + yk + "_end\n";
  auto row = [&](const SeriesTable& t, double x, double y, double xe, double ye) {
    out += csv_field(t.panel) + "," + csv_field(t.series) + "," + number(x) + "," + number(y) + "," +
           number(xe) + "," + number(ye) + "\n";
  };
  const double none = std::nan("");
  for (const auto& t : figure_tables(fig)) {
    for (const auto& r : t.rows) {
      if (t.columns.size() == 2) row(t, r[0], r[1], none, none);
      else if (t.columns.size() == 3 && t.columns[2] == "radius") row(t, r[0], r[1], r[2], none);
      else if (t.columns.size() == 3) row(t, r[0], r[1], none, r[2]);
      else if (t.columns.size() == 4) row(t, r[0], r[2], r[1], r[3]);
      else if (t.columns.size() == 1 && t.columns[0] == xk) row(t, r[0], none, none, none);
      else if (t.columns.size() == 1) row(t, none, r[0], none, none);
    }
  }
  return out;
}

}  // namespace whirl
