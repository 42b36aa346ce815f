#include "output/figure_writer.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "../file_text.hpp"

#include "figure/figure_csv.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

using whirl_test::slurp;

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
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  writer.add(set, line_figure(), {.id = "pd-test", .controller = "pd", .omega = 0.55}, "a caption", true);
  EXPECT_FALSE(fs::exists(dir.path / "figures" / "pd-test.svg")) << "described, not drawn yet";
  writer.render(set, 1);
  ASSERT_EQ(set.figures.size(), 1u);
  const ReportFigure& f = set.figures[0];
  EXPECT_EQ(f.id, "pd-test");
  EXPECT_EQ(f.section, FigureSection::controller);
  EXPECT_EQ(f.controller, "pd");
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
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  writer.add(set, line_figure(), {.id = "compare-test", .section = FigureSection::compare}, "c", false,
             "omega,class\n0.5,period-1\n");
  writer.render(set, 2);
  EXPECT_EQ(slurp(dir.path / "data" / "compare-test.csv"), "omega,class\n0.5,period-1\n");
  EXPECT_TRUE(slurp(dir.path / "figures" / "compare-test.png").starts_with("\x89PNG"));
}

TEST(FigureWriter, WritesATableIntoDataWhenItRenders) {
  TempDir dir;
  Study study;
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  writer.add_table("pd-sweep-up.csv", [] { return std::string("omega,direction\n0.5,up\n"); });
  EXPECT_FALSE(fs::exists(dir.path / "data" / "pd-sweep-up.csv"));
  writer.render(set, 2);
  EXPECT_EQ(slurp(dir.path / "data" / "pd-sweep-up.csv"), "omega,direction\n0.5,up\n");
  EXPECT_TRUE(set.figures.empty()) << "a table is no figure";
}

TEST(FigureWriter, ListsEveryTableItWroteWithItsSizeAndTheTextOfSmallOnes) {
  TempDir dir;
  Study study;
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  const std::string large(max_embedded_csv + 1, 'x');  // one byte too many to embed in the page
  writer.add_table("pd-sweep-up.csv", [] { return std::string("omega\n0.5\n"); });
  writer.add_table("pd-sweep-down.csv", [&large] { return large; });
  writer.render(set, 2);
  ASSERT_EQ(set.tables.size(), 2u);
  EXPECT_EQ(set.tables[0].file, "pd-sweep-up.csv");  // in the order they were added
  EXPECT_EQ(set.tables[0].bytes, 10u);
  EXPECT_EQ(set.tables[0].text, "omega\n0.5\n");
  const DataTable* down = set.find_table("pd-sweep-down.csv");
  ASSERT_NE(down, nullptr);
  EXPECT_EQ(down->bytes, fs::file_size(dir.path / "data" / "pd-sweep-down.csv"));
  EXPECT_EQ(down->bytes, max_embedded_csv + 1);
  EXPECT_TRUE(down->text.empty()) << "a table that stays beside the page is not kept in memory";
  EXPECT_EQ(set.find_table("tvs-sweep-up.csv"), nullptr);
}

TEST(FigureWriter, TheStudysSizeAndFontApplyToSinglePanelFiguresOnly) {
  TempDir dir;
  Study study;
  study.figures.formats = {"svg"};
  study.figures.width_pt = 300;
  study.figures.height_pt = 200;
  study.figures.font = "DejaVu Serif";
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  writer.add(set, line_figure(1), {.id = "one", .controller = "pd"}, "", false);
  const Figure stacked = line_figure(2);
  writer.add(set, stacked, {.id = "two", .controller = "pd"}, "", false);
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
  auto renderer = make_null_renderer();
  EXPECT_EQ(FigureWriter(study, dir.path, *renderer).options().dpi, 150) << "screen keeps the study's resolution";
  study.figures.preset = Preset::journal_column;
  const FigureWriter journal(study, dir.path, *renderer);
  EXPECT_EQ(journal.preset(), Preset::journal_column);
  EXPECT_EQ(journal.options().dpi, journal_min_dpi);
  study.figures.dpi = 600;
  EXPECT_EQ(FigureWriter(study, dir.path, *renderer).options().dpi, 600);
}

TEST(FigureWriter, ScenesTheRendererCannotDrawLeaveTheFiguresInOrderAndAreListedWithTheReason) {
  TempDir dir;
  Study study;
  study.figures.formats = {"svg"};
  auto renderer = make_null_renderer();
  FigureWriter writer(study, dir.path, *renderer);
  FigureSet set;
  writer.add(set, line_figure(), {.id = "pd-a", .controller = "pd"}, "", false);
  const Scene3D scene;
  writer.add_scene(set, scene, {.id = "pd-cascade", .controller = "pd"}, "c", true);
  writer.add(set, line_figure(), {.id = "pd-b", .controller = "pd"}, "", false);
  writer.add_scene(set, scene, {.id = "tvs-cascade", .controller = "tvs"}, "c", true);
  writer.render(set, 2);
  ASSERT_EQ(set.figures.size(), 2u);
  EXPECT_EQ(set.figures[0].id, "pd-a");
  EXPECT_EQ(set.figures[1].id, "pd-b");
  ASSERT_EQ(set.missing.size(), 2u);
  EXPECT_EQ(set.missing[0].file, "pd-cascade.png");
  EXPECT_EQ(set.missing[1].file, "tvs-cascade.png");
  EXPECT_NE(set.missing[0].reason.find("null renderer"), std::string::npos) << set.missing[0].reason;
  EXPECT_FALSE(fs::exists(dir.path / "figures" / "pd-cascade.png"));
  EXPECT_TRUE(fs::exists(dir.path / "figures" / "pd-b.svg"));
}

// Figures with text, markup, lines and a scatter dense enough to be rasterised inside the SVG and PDF.
std::vector<Figure> varied_figures() {
  std::vector<Figure> figures;
  for (int k = 0; k < 6; ++k) {
    Figure fig = line_figure(1 + k % 2);
    fig.title = "Ω = 0." + std::to_string(40 + k) + ", x_{" + std::to_string(k) + "}";
    ScatterSeries dense;
    dense.label = "section";
    for (int i = 0; i < 5000 + 100 * k; ++i) {
      dense.x.push_back(std::sin(0.37 * i + k));
      dense.y.push_back(std::cos(0.11 * i * (k + 1)));
    }
    fig.axes[0].series.push_back(dense);
    fig.axes[0].x.label = "Ω";
    fig.axes[0].y.label = "x/g_0";
    figures.push_back(fig);
  }
  return figures;
}

// Every file the writer wrote, by name; a PDF without its /CreationDate (Cairo stamps the current second).
std::map<std::string, std::string> written(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::string bytes = slurp(e.path());
      if (e.path().extension() == ".pdf")
        bytes = std::regex_replace(bytes, std::regex(R"(/CreationDate \(D:[0-9]+Z\))"), "");
      files[fs::relative(e.path(), dir).string()] = bytes;
    }
  return files;
}

TEST(FigureWriter, WritesTheSameBytesOnOneAndTwoThreads) {
  Study study;
  study.figures.formats = {"png", "svg", "pdf"};
  auto renderer = make_null_renderer();
  std::map<std::string, std::string> files[2];
  std::vector<std::string> svgs[2];
  for (int threads : {1, 2}) {
    TempDir dir;
    FigureWriter writer(study, dir.path, *renderer);
    FigureSet set;
    int k = 0;
    for (Figure& fig : varied_figures()) {
      std::string id = "f";
      id += std::to_string(k++);
      writer.add(set, fig, {.id = id, .controller = "pd"}, "", false);
    }
    writer.render(set, threads);
    files[threads - 1] = written(dir.path);
    for (const ReportFigure& f : set.figures) svgs[threads - 1].push_back(f.svg);
  }
  EXPECT_EQ(files[0].size(), 6u * 4u) << "PNG, SVG, PDF and CSV of each";
  ASSERT_EQ(files[0].size(), files[1].size());
  for (const auto& [name, bytes] : files[0]) EXPECT_TRUE(files[1].at(name) == bytes) << name << " differs";
  EXPECT_EQ(svgs[0], svgs[1]);
}

}  // namespace
}  // namespace whirl
