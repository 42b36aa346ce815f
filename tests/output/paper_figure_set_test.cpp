// The paper figure set (output/paper_figure_set.cpp, figures.paper_set): the file stems lettered per paper figure
// from the figures we drew, and a report run's figures/paper/ with a column (3.5 in) and a page (7.16 in) file of
// each, as PDF and as PNG at ≥ 300 dpi; nothing when the study does not ask for the set.
#include "output/paper_figure_set.hpp"

#include <unistd.h>

#include <filesystem>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "../file_text.hpp"
#include "../render/png_phys.hpp"
#include "output/report.hpp"
#include "render/renderer3d.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

PaperFigureAnswer answer(const std::string& number, PaperFigureShows shows, std::vector<std::string> ids) {
  PaperFigureAnswer a;
  a.figure.number = number;
  a.figure.shows = shows;
  a.figure.controller = "pd";
  a.figure_ids = std::move(ids);
  return a;
}

// Several answering figures are lettered a, b, … after the paper's number ("3a–c" → fig3a-…); one keeps the bare
// number; a bifurcation figure brings the controller's multipliers and a spectrum its waterfall; a figure we did
// not draw, or one listed twice, is left out.
TEST(PaperFigureSet, StemsAreLetteredPerPaperFigureFromTheFiguresDrawn) {
  const std::vector<PaperFigureAnswer> answers = {
      answer("3a–c", PaperFigureShows::bifurcation, {"pd-bifurcation-x", "pd-bifurcation-y", "pd-bifurcation-x"}),
      answer("4", PaperFigureShows::orbit, {"pd-orbit-0.55"}),
      answer("5", PaperFigureShows::spectrum, {"pd-spectrum-0.55", "pd-not-drawn"})};
  const std::vector<std::string> drawn = {"pd-bifurcation-x", "pd-bifurcation-y", "pd-multipliers", "pd-orbit-0.55",
                                          "pd-spectrum-0.55"};
  const std::vector<PaperSetFile> files = paper_set_files(answers, drawn);
  std::vector<std::string> stems;
  for (const PaperSetFile& f : files) stems.push_back(f.stem);
  // No waterfall was drawn, so Fig. 5 has one figure and no letter.
  EXPECT_EQ(stems, (std::vector<std::string>{"fig3a-pd-bifurcation-x", "fig3b-pd-bifurcation-y", "fig3c-pd-multipliers",
                                             "fig4-pd-orbit-0.55", "fig5-pd-spectrum-0.55"}));
  EXPECT_EQ(files[0].paper, "3a–c");
  EXPECT_EQ(files[0].id, "pd-bifurcation-x");
  EXPECT_TRUE(paper_set_files(answers, {}).empty());
}

TEST(PaperFigureSet, NothingIsWrittenWhenTheStudyDoesNotAskForIt) {
  Study study = load_study(fs::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml");
  ASSERT_FALSE(study.figures.paper_set);
  const fs::path out = fs::temp_directory_path() / ("whirl-no-paper-set-" + std::to_string(getpid()));
  fs::remove_all(out);
  auto renderer = make_null_renderer();
  const std::vector<PaperFigureAnswer> answers = {answer("4", PaperFigureShows::orbit, {"pd-orbit-0.55"})};
  EXPECT_TRUE(write_paper_figure_set(study, StudyResults{}, answers, out, *renderer, 1).empty());
  study.figures.paper_set = true;  // asked for, but without a zoom window to show
  study.figures.windows.clear();
  EXPECT_TRUE(write_paper_figure_set(study, StudyResults{}, answers, out, *renderer, 1).empty());
  EXPECT_FALSE(fs::exists(out / "figures" / "paper"));
}

// The MediaBox width of a one-page PDF, in points.
double pdf_width(const std::string& pdf) {
  const std::size_t at = pdf.find("/MediaBox");
  if (at == std::string::npos) return 0;
  std::istringstream in(pdf.substr(pdf.find('[', at) + 1, 80));
  double x0 = 0, y0 = 0, x1 = 0;
  in >> x0 >> y0 >> x1;
  return x1 - x0;
}

TEST(PaperFigureSet, AReportWritesAColumnAndAPageFileOfEachInPdfAndPng) {
  const fs::path root = fs::temp_directory_path() / ("whirl-paper-set-" + std::to_string(getpid()));
  fs::remove_all(root);
  const Study study = load_study(fs::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml",
                                 {"sweep.count=12", "figures.cascade_speeds=4", "stability.mathieu_grid=[8, 4]",
                                  "figures.paper_set=true", "figures.windows=[[0.38, 0.8]]", "figures.dpi=150"});
  ReportOptions options;
  options.out = root / "r";
  options.use_cache = false;
  options.render_3d = false;
  write_report(study, options);
  const fs::path folder = root / "r" / "figures" / "paper";
  ASSERT_TRUE(fs::is_directory(folder));
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  std::set<std::string> stems;
  for (const std::string& name : names)
    if (name.size() > 4 && name.ends_with(".pdf") && !name.ends_with("-page.pdf"))
      stems.insert(name.substr(0, name.size() - 4));
  // quick.toml's [[paper.figures]]: 3a–c (PD's diagrams and multipliers), 4–6 (PD at Ω = 0.55), 7 and more.
  EXPECT_TRUE(stems.contains("fig3a-pd-bifurcation-x")) << *names.begin();
  EXPECT_TRUE(stems.contains("fig4-pd-orbit-0.55") || stems.contains("fig4a-pd-orbit-0.55"));
  EXPECT_EQ(names.size(), 4 * stems.size());  // each stem: column and page, PDF and PNG, nothing else
  for (const std::string& stem : stems) {
    ASSERT_TRUE(names.contains(stem + ".png") && names.contains(stem + "-page.pdf") &&
                names.contains(stem + "-page.png"))
        << stem;
    const std::string column = whirl_test::slurp(folder / (stem + ".pdf"));
    const std::string page = whirl_test::slurp(folder / (stem + "-page.pdf"));
    EXPECT_EQ(column.rfind("%PDF", 0), 0u) << stem;
    EXPECT_NEAR(pdf_width(column), 3.5 * 72, 0.5) << stem;  // a journal column
    EXPECT_NEAR(pdf_width(page), 7.16 * 72, 0.5) << stem;   // a journal page (figure/figure.hpp)
    // figures.dpi = 150 is raised to the journals' 300 dpi.
    const std::optional<double> dpi = test::png_dpi(whirl_test::slurp(folder / (stem + ".png")));
    ASSERT_TRUE(dpi) << stem;
    EXPECT_NEAR(*dpi, 300.0, 0.5) << stem;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace whirl
