#include "report/report.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace whirl {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

TEST(Report, MissingTemplatesAreBadInput) {
  EXPECT_THROW(find_templates(fs::path("/nonexistent-templates")), ReportInputError);
  EXPECT_NO_THROW(find_templates(std::nullopt));
}

}  // namespace
}  // namespace whirl
