#include "figure/figure_csv.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "figure/builders.hpp"

namespace whirl {

namespace {

std::vector<ResponseClass> classes(std::initializer_list<const char*> labels) {
  std::vector<ResponseClass> out;
  for (const char* l : labels) out.push_back(parse_response_class(l));
  return out;
}

TEST(FigureCsv, TablesNameColumnsFromAxisKeys) {
  BifurcationInput in{.controller = controller_look(0, "PD"),
                      .omega = {0.3, 0.4},
                      .value = {0.1, 0.2},
                      .response_class = classes({"period-1", "period-1"})};
  auto tables = figure_tables(bifurcation_figure(in));
  ASSERT_EQ(tables.size(), 1u);
  EXPECT_EQ(tables[0].series, "period-1");
  EXPECT_EQ(tables[0].columns, (std::vector<std::string>{"omega", "x"}));
  ASSERT_EQ(tables[0].rows.size(), 2u);
  EXPECT_DOUBLE_EQ(tables[0].rows[1][0], 0.4);
}

// The lines that are not `#` comments: the header, then the data rows.
std::vector<std::string> data_lines(const std::string& csv) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < csv.size()) {
    const std::size_t end = csv.find('\n', at);
    const std::string line = csv.substr(at, end - at);
    if (!line.starts_with("#")) lines.push_back(line);
    at = end == std::string::npos ? csv.size() : end + 1;
  }
  return lines;
}

// With a machine (g0 = 0.5 mm, ω_n = 100 rad/s: Ω = 1 is 954.93 rpm, x/g0 = 1 is 500 µm) the nondimensional
// columns keep their names and places and each physical one follows, the value times its scale.
TEST(FigureCsv, WithUnitsEachColumnGainsItsPhysicalCounterpart) {
  BifurcationInput in{.controller = controller_look(0, "PD"),
                      .omega = {0.3, 0.4},
                      .value = {0.1, 0.2},
                      .response_class = classes({"period-1", "period-1"})};
  const Figure fig = bifurcation_figure(in);
  const PhysicalUnits u{0.5e-3, 10.0, 2.0, 100.0};
  const std::string plain = figure_csv(fig), physical = figure_csv(fig, {}, u);
  EXPECT_NE(plain.find("series,omega,x_over_g0\nperiod-1,0.29999999999999999,0.10000000000000001\n"), std::string::npos)
      << plain;
  EXPECT_EQ(plain.find("_rpm"), std::string::npos);
  EXPECT_NE(physical.find("series,omega,x_over_g0,omega_rpm,x_um\n"), std::string::npos) << physical;
  // 0.4 × 100 · 60/(2π) = 381.97 rpm; 0.2 × 500 µm = 100 µm.
  EXPECT_NE(physical.find("period-1,0.40000000000000002,0.20000000000000001,381.97186342054886,100\n"),
            std::string::npos)
      << physical;
}

TEST(FigureCsv, TidyTableHasOneHeaderWithUnitsAndParametersInComments) {
  BifurcationInput in{.controller = controller_look(0, "PD"),
                      .omega = {0.3, 0.4},
                      .value = {0.1, 0.2},
                      .response_class = classes({"period-1", "quasi-periodic"}),
                      .onset = 0.35};
  const std::string csv = figure_csv(bifurcation_figure(in), {"U = 0.2, Kc = 0.2"});
  EXPECT_TRUE(csv.starts_with("# "));
  EXPECT_NE(csv.find("# U = 0.2, Kc = 0.2\n"), std::string::npos);
  // The onset is a parameter of the plot: in the comment block, not a data row.
  EXPECT_NE(csv.find("# onset: omega = 0.34999999999999998\n"), std::string::npos);
  const auto lines = data_lines(csv);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "series,omega,x_over_g0");
  // One row per point, in the figure's drawing order (periodic windows are drawn over the clouds).
  const std::vector<std::string> rows(lines.begin() + 1, lines.end());
  EXPECT_NE(std::find(rows.begin(), rows.end(), "period-1,0.29999999999999999,0.10000000000000001"), rows.end());
  EXPECT_NE(std::find(rows.begin(), rows.end(), "quasi-periodic,0.40000000000000002,0.20000000000000001"), rows.end());
}

TEST(FigureCsv, PlotGeometryIsNotData) {
  OrbitInput in{.controller = controller_look(0, "PD"), .omega = 0.55, .x = {0.1, 0.2}, .y = {0.0, 0.1}};
  const auto lines = data_lines(figure_csv(orbit_figure(in)));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "series,x_over_g0,y_over_g0");
  EXPECT_EQ(lines.size(), 3u);  // two orbit points; no clearance or pole-face circle rows
  for (const auto& l : lines) EXPECT_EQ(l.find("radius"), std::string::npos);
}

TEST(FigureCsv, AnnotationsAreNotData) {
  SpectrumInput in{.controller = controller_look(0, "PD"),
                   .omega = 0.55,
                   .frequency = {0.5, 0.55},
                   .power_db = {-50, -3},
                   .peaks = {{0.55, -3, "Ω"}}};
  for (const auto& t : figure_tables(spectrum_figure(in))) EXPECT_NE(t.series, "Ω");
}

TEST(FigureCsv, UnlabelledSeriesKeepTheirDataNameAndDrawingOnlyLinesAreLeftOut) {
  // A spectrum whose peak label is raised far above it gets a leader line: drawing, not data.
  SpectrumInput in{.controller = controller_look(0, "PD"),
                   .omega = 0.55,
                   .frequency = {0.5, 0.55, 0.56, 1.1},
                   .power_db = {-60, -3, -4, -5},
                   .peaks = {{0.55, -3, "Ω"}, {0.56, -4, "1.02Ω"}, {1.1, -5, "2Ω"}}};
  const Figure fig = spectrum_figure(in);
  std::size_t leaders = 0;
  for (const Series& s : fig.axes[0].series)
    if (const auto* l = std::get_if<LineSeries>(&s); l && !l->in_data) ++leaders;
  EXPECT_GE(leaders, 1u) << "the crowded labels need at least one leader";
  const auto tables = figure_tables(fig);
  for (const auto& t : tables) EXPECT_FALSE(t.series.starts_with("line-")) << t.series;
  const auto spectrum =
      std::find_if(tables.begin(), tables.end(), [](const SeriesTable& t) { return t.series.starts_with("spectrum"); });
  ASSERT_NE(spectrum, tables.end());
  EXPECT_EQ(spectrum->rows.size(), 4u);
  const auto peaks =
      std::find_if(tables.begin(), tables.end(), [](const SeriesTable& t) { return t.series == "labelled peaks"; });
  ASSERT_NE(peaks, tables.end());
  EXPECT_EQ(peaks->rows.size(), 3u);
}

}  // namespace
}  // namespace whirl
