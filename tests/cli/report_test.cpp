// End to end: the whirl binary on reports/quick.toml, as a user and CI run it.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_whirl.hpp"

namespace fs = std::filesystem;
using whirl_test::Invocation;
using whirl_test::slurp;

namespace {

Invocation whirl(const std::string& arguments) {
  return whirl_test::run_captured(std::string(WHIRL_BINARY) + " " + arguments, "whirl-cli");
}

const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";

class ReportRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("whirl-report-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    first_ = new Invocation(whirl("report " + quick + " --out " + (root_ / "quick").string()));
    first_summary_ = slurp(root_ / "quick" / "summary.json");
    second_ = new Invocation(whirl("report " + quick + " --out " + (root_ / "quick").string()));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete second_;
    fs::remove_all(root_);
  }
  static fs::path root_;
  static Invocation* first_;
  static Invocation* second_;
  static std::string first_summary_;
};
fs::path ReportRun::root_;
Invocation* ReportRun::first_ = nullptr;
Invocation* ReportRun::second_ = nullptr;
std::string ReportRun::first_summary_;

TEST_F(ReportRun, WritesEveryOutputAndPrintsWhereItIs) {
  ASSERT_EQ(first_->status, 0) << first_->err;
  const fs::path dir = root_ / "quick";
  EXPECT_NE(first_->out.find((dir / "index.html").string()), std::string::npos);
  for (const char* f : {"index.html", "handout.pdf", "summary.json", "figures/pd-bifurcation-x.svg",
                        "figures/tvs-bifurcation-x.png", "figures/compare-regimes.svg", "figures/tvs-orbit-0.55.svg",
                        "data/pd-bifurcation-x.csv", "data/compare-contact.csv"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  // Nothing of the staging folder is left beside the report (only the report and the result cache).
  for (const auto& entry : fs::directory_iterator(root_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "quick" || name == ".whirl-cache") << entry.path();
  }
}

TEST_F(ReportRun, EveryDataFileHasAHeaderAndRowsOfData) {
  ASSERT_EQ(first_->status, 0);
  // A figure whose colours are its data (the Mathieu chart, the waterfall) exports the data, not only
  // its reference lines; no file is a header without rows, and no series is a nameless drawing.
  for (const auto& entry : fs::directory_iterator(root_ / "quick" / "data")) {
    std::istringstream in(slurp(entry.path()));
    std::string line, header;
    int rows = 0;
    while (std::getline(in, line)) {
      if (line.starts_with("#")) continue;
      if (header.empty())
        header = line;
      else
        ++rows;
      EXPECT_FALSE(line.starts_with("line-") || line.starts_with("scatter-")) << entry.path() << ": " << line;
    }
    EXPECT_NE(header.find(','), std::string::npos) << entry.path() << ": " << header;
    EXPECT_GT(rows, 0) << entry.path();
  }
  std::istringstream mathieu(slurp(root_ / "quick" / "data" / "tvs-mathieu.csv"));
  std::string line;
  while (std::getline(mathieu, line) && line.starts_with("#")) {
  }
  EXPECT_EQ(line, "omega,P2,max_multiplier_modulus,unstable");
}

TEST_F(ReportRun, TheSweepCommandPrintsTheReportsSweepTable) {
  // One writer for both: `whirl sweep --format csv` and data/<controller>-sweep-up.csv agree byte for byte.
  ASSERT_EQ(first_->status, 0);
  const Invocation sweep = whirl("sweep " + quick + " --controller tvs --direction up --format csv");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_EQ(sweep.out, slurp(root_ / "quick" / "data" / "tvs-sweep-up.csv"));
}

TEST_F(ReportRun, PageIsSelfContained) {
  ASSERT_EQ(first_->status, 0);
  const std::string html = slurp(root_ / "quick" / "index.html");
  EXPECT_EQ(html.find("http:"), std::string::npos);
  EXPECT_EQ(html.find("https:"), std::string::npos);
  // Plain scans: libstdc++'s std::regex recurses per character and overflows the stack on a 4 MB page.
  for (const char* attribute : {"src=\"//", "href=\"//", "src='//", "href='//", "url(//"})
    EXPECT_EQ(html.find(attribute), std::string::npos) << attribute;
  int images = 0;
  for (std::size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 4), ++images) {
    const std::size_t end = html.find('>', at);
    const std::size_t src = html.find("src=\"", at);
    ASSERT_LT(src, end) << "an <img> without src";
    EXPECT_EQ(html.compare(src + 5, 5, "data:"), 0) << html.substr(src, 60);
  }
  EXPECT_GT(images, 0);  // the 3D figures are raster
  EXPECT_NE(html.find("<svg"), std::string::npos);
}

TEST_F(ReportRun, SummaryOnsetsAreNumbersInRangeAndPdfHasItsPages) {
  ASSERT_EQ(first_->status, 0);
  const auto summary = nlohmann::json::parse(first_summary_);
  const double from = summary["sweep"]["from"], to = summary["sweep"]["to"];
  for (const char* c : {"pd", "tvs", "pd-mean"}) {
    const auto& onset = summary["controllers"][c]["onset"]["up"];
    ASSERT_TRUE(onset.is_number()) << c;
    EXPECT_GT(onset.get<double>(), from);
    EXPECT_LT(onset.get<double>(), to);
  }
  EXPECT_TRUE(summary["comparison"]["delay"].is_number());
  const int pages = summary["handout_pages"];
  EXPECT_GT(pages, 1);
  const std::string pdf = slurp(root_ / "quick" / "handout.pdf");
  int found = 0;
  for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
    if (pdf.compare(at, 12, "/Type /Pages") != 0) ++found;
  EXPECT_EQ(found, pages);
}

TEST_F(ReportRun, SecondRunReusesTheCacheAndGivesTheSameSummary) {
  ASSERT_EQ(first_->status, 0);
  ASSERT_EQ(second_->status, 0) << second_->err;
  // The first run computes everything, the second takes every chain and speed from the cache (counted, not
  // timed: a wall-time comparison fails on a loaded machine).
  EXPECT_NE(first_->err.find("(0 cached results reused)"), std::string::npos) << first_->err;
  EXPECT_EQ(second_->err.find("(0 cached results reused)"), std::string::npos) << second_->err;
  EXPECT_NE(second_->err.find(" cached results reused)"), std::string::npos) << second_->err;
  auto a = nlohmann::json::parse(first_summary_);
  auto b = nlohmann::json::parse(slurp(root_ / "quick" / "summary.json"));
  for (auto* s : {&a, &b}) {
    (*s)["provenance"].erase("date");
    (*s)["provenance"].erase("seconds");
  }
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(ReportInput, BadInputExitsTwoAndLeavesNoOutput) {
  const fs::path root = fs::temp_directory_path() / ("whirl-bad-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string out = " --out " + (root / "r").string();
  std::ofstream(root / "malformed.toml") << "[model\nU = 0.2\n";
  std::ofstream(root / "unknown.toml") << "[model]\nUU = 0.2\n[controller.pd]\nkind = \"pd\"\np = 1.3\nd = 0.05\n";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"report " + (root / "missing.toml").string() + out, "cannot read study file"},
      {"report " + (root / "malformed.toml").string() + out, "malformed.toml:1"},
      {"report " + (root / "unknown.toml").string() + out, "unknown.toml:2:1"},
      {"report " + quick + " --set sweep.count=0" + out, "sweep.count must be"},
      {"report " + quick + " --set model.nonsense=1" + out, "model.nonsense"},
      {"report " + quick + " --out /proc/whirl-cannot-write", "--out /proc/whirl-cannot-write"},
      {"orbit " + quick + " --controller nope --omega 0.5", "nope"},
      {"sweep " + quick + " --controller pd --omega 0.5:0.4:3", "--omega"},
  };
  for (const auto& c : cases) {
    const Invocation run = whirl(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
  }
  EXPECT_FALSE(fs::exists(root / "r"));
  for (const auto& entry : fs::directory_iterator(root))
    EXPECT_TRUE(entry.path().extension() == ".toml") << "left behind: " << entry.path();
  fs::remove_all(root);
}

TEST(ReportInput, FailedRunLeavesThePreviousReportUntouched) {
  const fs::path root = fs::temp_directory_path() / ("whirl-keep-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "r");
  std::ofstream(root / "r" / "index.html") << "previous report";
  const Invocation run =
      whirl("report " + quick + " --templates " + (root / "none").string() + " --out " + (root / "r").string());
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(slurp(root / "r" / "index.html"), "previous report");
  fs::remove_all(root);
}

TEST(OrbitCommand, PrintsTheDesignObject) {
  const Invocation run = whirl("orbit " + quick + " --controller pd --omega 0.35");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  for (const char* key : {"controller", "omega", "class", "period", "poincare", "multipliers", "lyapunov", "max_radius",
                          "contact_fraction", "struck_tau", "transient_periods", "peaks"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["class"], "period-1");
  EXPECT_EQ(j["peaks"][0]["label"], "Ω");
  EXPECT_NEAR(j["peaks"][0]["frequency"].get<double>(), 0.35, 1e-6);
}

TEST(SweepCommand, CsvHasOneRowPerSectionPoint) {
  const Invocation run =
      whirl("sweep " + quick + " --controller tvs --omega 0.3:0.6:3 --direction up --set sweep.section_points=4");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "omega,direction,class,period,x,y");
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 12);
}

}  // namespace

namespace {

TEST(ReportDeterminism, SameSummaryForOneAndTwoThreads) {
  const fs::path root = fs::temp_directory_path() / ("whirl-threads-" + std::to_string(getpid()));
  fs::remove_all(root);
  const std::string study = quick + " --no-cache --set sweep.count=24";
  ASSERT_EQ(whirl("report " + study + " --jobs 1 --out " + (root / "one").string()).status, 0);
  ASSERT_EQ(whirl("report " + study + " --jobs 2 --out " + (root / "two").string()).status, 0);
  auto one = nlohmann::json::parse(slurp(root / "one" / "summary.json"));
  auto two = nlohmann::json::parse(slurp(root / "two" / "summary.json"));
  EXPECT_EQ(one["provenance"]["threads"], 1);
  EXPECT_EQ(two["provenance"]["threads"], 2);
  for (auto* s : {&one, &two})
    for (const char* k : {"date", "seconds", "check_seconds", "threads"}) (*s)["provenance"].erase(k);
  EXPECT_EQ(one.dump(), two.dump());
  EXPECT_EQ(slurp(root / "one" / "data" / "pd-sweep-up.csv"), slurp(root / "two" / "data" / "pd-sweep-up.csv"));
  // The figures are drawn on the report's threads: every PNG and SVG the same bytes.
  int figures = 0;
  for (const auto& e : fs::directory_iterator(root / "one" / "figures")) {
    ++figures;
    EXPECT_TRUE(slurp(e.path()) == slurp(root / "two" / "figures" / e.path().filename())) << e.path().filename();
  }
  EXPECT_GT(figures, 40);
  fs::remove_all(root);
}

}  // namespace
