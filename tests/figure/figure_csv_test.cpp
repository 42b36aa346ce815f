#include "figure/figure_csv.hpp"

#include <gtest/gtest.h>

#include "figure/builders.hpp"

namespace whirl {
namespace {

TEST(FigureCsv, TablesNameColumnsFromAxisKeys) {
  BifurcationInput in{.controller = controller_look(0, "PD"), .omega = {0.3, 0.4}, .value = {0.1, 0.2},
                      .response_class = {"period-1", "period-1"}};
  auto tables = figure_tables(bifurcation_figure(in));
  ASSERT_EQ(tables.size(), 1u);
  EXPECT_EQ(tables[0].series, "period-1");
  EXPECT_EQ(tables[0].columns, (std::vector<std::string>{"omega", "x"}));
  ASSERT_EQ(tables[0].rows.size(), 2u);
  EXPECT_DOUBLE_EQ(tables[0].rows[1][0], 0.4);
}

TEST(FigureCsv, LongFormatHasOneRowPerPointWithExactValues) {
  BifurcationInput in{.controller = controller_look(0, "PD"), .omega = {0.3, 0.4}, .value = {0.1, 0.2},
                      .response_class = {"period-1", "quasi-periodic"}, .onset = 0.35};
  std::string csv = figure_csv(bifurcation_figure(in));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "panel,series,omega,x,omega_end,x_end");
  EXPECT_NE(csv.find("panel-1,period-1,0.29999999999999999,0.10000000000000001,,"), std::string::npos);
  EXPECT_NE(csv.find("quasi-periodic,0.40000000000000002,0.20000000000000001"), std::string::npos);
  EXPECT_NE(csv.find("onset,0.34999999999999998,,,"), std::string::npos);
}

TEST(FigureCsv, AnnotationsAreNotData) {
  SpectrumInput in{.controller = controller_look(0, "PD"), .omega = 0.55, .frequency = {0.5, 0.55}, .power_db = {-50, -3},
                   .peaks = {{0.55, -3, "Ω"}}};
  for (const auto& t : figure_tables(spectrum_figure(in))) EXPECT_NE(t.series, "Ω");
}

}  // namespace
}  // namespace whirl
