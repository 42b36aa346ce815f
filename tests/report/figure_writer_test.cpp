#include "report/figure_writer.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "figure/figure_csv.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A one-panel line figure with a known series: y = 2x at x = 0, 1, 2.
Figure line_figure(int rows = 1) {
  Figure fig = make_figure(Preset::screen);
  fig.rows = rows;
  fig.axes.resize(rows);
  LineSeries line;
  line.label = "y = 2x";
  line.x = {0.0, 1.0, 2.0};
  line.y = {0.0, 2.0, 4.0};
  for (Axes& axes : fig.axes) axes.series.push_back(line);
  return fig;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("whirl-figure-writer-" + std::to_string(getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(FigureWriter, WritesEveryRequestedFormatAndTheSeriesAndKeepsTheSvgForThePage) {
  TempDir dir;
  Study study;
  study.figures.formats = {"svg", "pdf"};
  const FigureWriter writer(study, dir.path);
  FigureSet set;
  writer.add(set, line_figure(), "pd-test", "pd", 0.55, "a caption", true);
  ASSERT_EQ(set.figures.size(), 1u);
  const ReportFigure& f = set.figures[0];
  EXPECT_EQ(f.id, "pd-test");
  EXPECT_EQ(f.section, "pd");
  EXPECT_EQ(f.omega, 0.55);
  EXPECT_TRUE(f.handout);
  ASSERT_TRUE(f.figure);
  EXPECT_EQ(slurp(dir.path / "figures" / "pd-test.svg"), f.svg) << "the page embeds the file's markup";
  EXPECT_TRUE(slurp(dir.path / "figures" / "pd-test.pdf").starts_with("%PDF"));
  EXPECT_FALSE(fs::exists(dir.path / "figures" / "pd-test.png")) << "PNG was not asked for";
  EXPECT_EQ(f.csv, figure_csv(*f.figure, {"figure pd-test: a caption"}));
  EXPECT_EQ(slurp(dir.path / "data" / "pd-test.csv"), f.csv);
  EXPECT_NE(f.csv.find(",2,4\n"), std::string::npos) << f.csv << "the series' last point, x = 2, y = 4";
}

TEST(FigureWriter, AGivenTableReplacesTheFiguresOwnSeries) {
  TempDir dir;
  Study study;
  study.figures.formats = {"png"};
  const FigureWriter writer(study, dir.path);
  FigureSet set;
  writer.add(set, line_figure(), "compare-test", "compare", std::nullopt, "c", false, "omega,class\n0.5,period-1\n");
  EXPECT_EQ(slurp(dir.path / "data" / "compare-test.csv"), "omega,class\n0.5,period-1\n");
  EXPECT_TRUE(slurp(dir.path / "figures" / "compare-test.png").starts_with("\x89PNG"));
}

TEST(FigureWriter, TheStudysSizeAndFontApplyToSinglePanelFiguresOnly) {
  TempDir dir;
  Study study;
  study.figures.formats = {"svg"};
  study.figures.width_pt = 300;
  study.figures.height_pt = 200;
  study.figures.font = "DejaVu Serif";
  const FigureWriter writer(study, dir.path);
  FigureSet set;
  writer.add(set, line_figure(1), "one", "pd", std::nullopt, "", false);
  const Figure stacked = line_figure(2);
  writer.add(set, stacked, "two", "pd", std::nullopt, "", false);
  EXPECT_EQ(set.figures[0].figure->width_pt, 300);
  EXPECT_EQ(set.figures[0].figure->height_pt, 200);
  EXPECT_EQ(set.figures[1].figure->width_pt, stacked.width_pt) << "a stacked comparison keeps its proportions";
  EXPECT_EQ(set.figures[1].figure->height_pt, stacked.height_pt);
  EXPECT_EQ(set.figures[0].figure->style.font_family, "DejaVu Serif");
  EXPECT_EQ(set.figures[1].figure->style.font_family, "DejaVu Serif");
}

TEST(FigureWriter, JournalPresetsRaiseTheRasterResolutionTo300DpiAndKeepAFinerOne) {
  TempDir dir;
  Study study;
  study.figures.dpi = 150;
  EXPECT_EQ(FigureWriter(study, dir.path).options().dpi, 150) << "screen keeps the study's resolution";
  study.figures.preset = "journal-column";
  const FigureWriter journal(study, dir.path);
  EXPECT_EQ(journal.preset(), Preset::journal_column);
  EXPECT_EQ(journal.options().dpi, journal_min_dpi);
  study.figures.dpi = 600;
  EXPECT_EQ(FigureWriter(study, dir.path).options().dpi, 600);
}

TEST(FigureWriter, ASceneTheRendererCannotDrawIsListedMissingWithTheReason) {
  TempDir dir;
  Study study;
  const FigureWriter writer(study, dir.path);
  FigureSet set;
  auto renderer = make_null_renderer();
  const Scene3D scene;
  writer.add_scene(set, scene, *renderer, "pd-cascade", "pd", std::nullopt, "c", true);
  EXPECT_TRUE(set.figures.empty());
  ASSERT_EQ(set.missing.size(), 1u);
  EXPECT_EQ(set.missing[0].file, "pd-cascade.png");
  EXPECT_NE(set.missing[0].reason.find("null renderer"), std::string::npos) << set.missing[0].reason;
  EXPECT_FALSE(fs::exists(dir.path / "figures" / "pd-cascade.png"));
}

}  // namespace
}  // namespace whirl
