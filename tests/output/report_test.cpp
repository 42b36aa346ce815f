#include "output/report.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "../file_text.hpp"

#include "../render/png_phys.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

using whirl_test::slurp;

// Without an OpenGL context (the null renderer) every 2D figure is still drawn, and the report says which
// 3D figures are missing and why.
TEST(Report, WithoutThreeDRenderingKeepsTheTwoDFiguresAndSaysWhatIsMissing) {
  const fs::path root = fs::temp_directory_path() / ("whirl-null3d-" + std::to_string(getpid()));
  fs::remove_all(root);
  const Study study = load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml",
                                 {"sweep.count=12", "figures.cascade_speeds=4", "stability.mathieu_grid=[8, 4]"});
  ReportOptions options;
  options.out = root / "r";
  options.use_cache = false;
  options.render_3d = false;
  write_report(study, options);
  const auto summary = nlohmann::json::parse(slurp(root / "r" / "summary.json"));
  bool cascade_missing = false;
  for (const auto& m : summary["missing_figures"])
    if (m["file"] == "pd-cascade.png") {
      cascade_missing = true;
      EXPECT_NE(m["reason"].get<std::string>().find("null renderer"), std::string::npos);
    }
  EXPECT_TRUE(cascade_missing);
  EXPECT_FALSE(fs::exists(root / "r" / "figures" / "pd-cascade.png"));
  EXPECT_TRUE(fs::exists(root / "r" / "figures" / "pd-bifurcation-x.svg"));
  const std::string html = slurp(root / "r" / "index.html");
  EXPECT_NE(html.find("pd-cascade.png"), std::string::npos);
  EXPECT_NE(html.find("null renderer"), std::string::npos);
  fs::remove_all(root);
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

// A journal author's run: every figure kind in every requested format, or a stated reason; PNGs at the
// preset's resolution and saying so; PDFs exactly a column wide.
TEST(Report, JournalColumnRunHasEveryKindInEveryFormatOrAReason) {
  const fs::path root = fs::temp_directory_path() / ("whirl-journal-" + std::to_string(getpid()));
  fs::remove_all(root);
  const Study study = load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml",
                                 {"sweep.count=12", "figures.cascade_speeds=4", "stability.mathieu_grid=[8, 4]",
                                  "figures.preset=journal-column", "figures.formats=[\"pdf\", \"png\", \"svg\"]",
                                  "figures.windows=[[0.38, 0.8]]", "controller.pd.label=\"Lee-gain PD\""});
  ReportOptions options;
  options.out = root / "r";
  options.use_cache = false;
  options.render_3d = false;  // 3D kinds then need their reason
  write_report(study, options);
  const auto summary = nlohmann::json::parse(slurp(root / "r" / "summary.json"));
  const std::string html = slurp(root / "r" / "index.html");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(root / "r" / "figures")) files.push_back(e.path().filename().string());
  for (FigureKind kind : figure_kinds) {
    // The run-up and drop figures draw the study's [[runup]] and [drop] tables, which quick.toml has none of.
    if ((kind == FigureKind::runup || kind == FigureKind::runup_spectrogram) && study.runups.empty()) continue;
    if ((kind == FigureKind::drop_orbit || kind == FigureKind::drop_time) && !study.drop) continue;
    const std::string_view kind_view = kind_name(kind);
    const std::string dash_kind = "-" + std::string(kind_view);
    for (const std::string format : {"pdf", "png", "svg"}) {
      const std::string dot_format = "." + format;
      bool found = false;
      for (const std::string& f : files)
        found |= f.ends_with(dash_kind + dot_format) ||
                 (f.find(dash_kind + "-") != std::string::npos && f.ends_with(dot_format));
      bool reason = false;
      for (const auto& m : summary["missing_figures"])
        reason |= m["file"].get<std::string>().find(dash_kind) != std::string::npos &&
                  !m["reason"].get<std::string>().empty();
      EXPECT_TRUE(found || reason) << kind_view << dot_format;
      if (!found && format != "png") {
        EXPECT_NE(html.find("PNG only"), std::string::npos) << kind_view << dot_format;
      }
    }
  }
  int pngs = 0, pdfs = 0;
  for (const std::string& f : files) {
    const std::string bytes = slurp(root / "r" / "figures" / f);
    if (f.ends_with(".png")) {
      ++pngs;
      ASSERT_TRUE(test::png_dpi(bytes)) << f;
      EXPECT_GE(*test::png_dpi(bytes), 299.9) << f;
    } else if (f.ends_with(".pdf")) {
      ++pdfs;
      EXPECT_NEAR(pdf_width(bytes), 252.0, 0.01) << f;
    } else if (f.starts_with("compare-") && f.ends_with(".svg")) {
      // Journal figures leave titles to the caption; the comparisons still name every controller.
      EXPECT_NE(bytes.find("Lee-gain PD"), std::string::npos) << f;
    }
  }
  EXPECT_GT(pngs, 10);
  EXPECT_EQ(pngs, pdfs);  // no 3D PNGs here (null renderer): every 2D figure in both
  fs::remove_all(root);
}

TEST(Report, MissingTemplatesAreBadInput) {
  EXPECT_THROW(find_templates(fs::path("/nonexistent-templates")), ReportInputError);
  EXPECT_NO_THROW(find_templates(std::nullopt));
}

}  // namespace
}  // namespace whirl
