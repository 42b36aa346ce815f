#include "figure/figure_csv.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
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

std::string number(double v) { return std::isnan(v) ? "" : full_precision_text(v); }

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
              if (!s.in_data) return false;
              t.series =
                  name(s.label.empty() ? s.data_label : s.label, std::is_same_v<T, LineSeries> ? "line" : "scatter");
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

namespace {

std::string column_name(const std::string& key) {
  // Lengths are in units of the air gap g0, frequencies of ω_n, time τ = ω_n t: say so in the name.
  static const std::vector<std::pair<std::string, std::string>> units{{"x", "x_over_g0"},
                                                                      {"y", "y_over_g0"},
                                                                      {"xdot", "xdot_over_g0_omega_n"},
                                                                      {"r", "r_over_g0"},
                                                                      {"max_radius", "max_radius_over_g0"},
                                                                      {"frequency", "frequency_over_omega_n"},
                                                                      {"max_multiplier", "max_multiplier_modulus"}};
  for (const auto& [k, name] : units)
    if (k == key) return name;
  return key;
}

// The physical column a nondimensional one gains with the study's [units]: its name and the factor.
struct PhysicalColumn {
  std::string name;
  double scale = 0.0;
};
std::optional<PhysicalColumn> physical_column(const std::string& column, const PhysicalUnits& u) {
  if (column == "omega") return PhysicalColumn{"omega_rpm", u.rpm_scale()};
  if (column == "tau") return PhysicalColumn{"t_s", u.time_scale()};
  if (column == "frequency_over_omega_n") return PhysicalColumn{"frequency_hz", u.hz_scale()};
  for (const char* length : {"x", "y", "r", "max_radius"})
    if (column == std::string(length) + "_over_g0")
      return PhysicalColumn{std::string(length) + "_um", u.micrometre_scale()};
  return std::nullopt;
}

}  // namespace

std::string figure_csv(const Figure& fig, const std::vector<std::string>& comments,
                       const std::optional<PhysicalUnits>& units) {
  std::string out;
  if (!fig.title.empty()) out += "# " + markup_plain(fig.title) + "\n";
  for (const std::string& c : comments) out += "# " + c + "\n";
  out += "# omega is the speed ratio Ω = ω/ω_n; lengths are in units of the air gap g0; tau = ω_n t\n";
  if (units) out += "# with the study's [units]: *_rpm, *_um, *_hz and t_s repeat those columns in rpm, µm, Hz and s\n";
  std::vector<SeriesTable> data;
  for (SeriesTable& t : figure_tables(fig)) {
    const bool marker = t.columns.size() == 1;
    const bool geometry = t.columns.size() == 3 && t.columns[2] == "radius";
    const bool rects = t.columns.size() == 4;
    if (marker) {  // an onset line or a threshold: a parameter of the plot, not a data row
      out += "# " + t.series + ": " + column_name(t.columns[0]) + " = " + number(t.rows.front()[0]) + "\n";
      continue;
    }
    if (geometry || rects) continue;  // circles and filled cells are drawing, not data
    data.push_back(std::move(t));
  }
  std::vector<std::string> columns;
  bool panels = false;
  for (const SeriesTable& t : data) {
    panels = panels || t.panel != data.front().panel;
    for (const std::string& c : t.columns)
      if (std::find(columns.begin(), columns.end(), column_name(c)) == columns.end()) columns.push_back(column_name(c));
  }
  // With units, each column with a physical counterpart gains one after the nondimensional ones (the
  // nondimensional columns keep their names and places).
  std::vector<std::pair<std::size_t, PhysicalColumn>> physical;
  if (units)
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (auto p = physical_column(columns[k], *units)) physical.emplace_back(k, *p);
  out += panels ? "panel,series" : "series";
  for (const std::string& c : columns) out += "," + c;
  for (const auto& [k, p] : physical) out += "," + p.name;
  out += "\n";
  for (const SeriesTable& t : data) {
    std::vector<std::size_t> where;
    for (const std::string& c : t.columns)
      where.push_back(
          static_cast<std::size_t>(std::find(columns.begin(), columns.end(), column_name(c)) - columns.begin()));
    for (const auto& r : t.rows) {
      std::vector<std::string> cells(columns.size() + physical.size());
      std::vector<std::optional<double>> values(columns.size());
      for (std::size_t k = 0; k < r.size(); ++k) {
        cells[where[k]] = number(r[k]);
        values[where[k]] = r[k];
      }
      for (std::size_t j = 0; j < physical.size(); ++j)
        if (values[physical[j].first])
          cells[columns.size() + j] = number(*values[physical[j].first] * physical[j].second.scale);
      out += panels ? csv_field(t.panel) + "," + csv_field(t.series) : csv_field(t.series);
      for (const std::string& c : cells) out += "," + c;
      out += "\n";
    }
  }
  return out;
}

}  // namespace whirl
