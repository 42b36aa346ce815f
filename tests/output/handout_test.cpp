// The quick study run once, then what a design review reads from it: the findings, the operating envelope,
// the paper's figures answered, PD's struck detail speed drawn, and a handout of one page size, numbered,
// within its page limit.
#include "output/handout.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "output/report_figures.hpp"
#include "output/summary.hpp"
#include "pipeline/runs.hpp"
#include "render/renderer3d.hpp"
#include "report/comparison.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

class QuickStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    study_ = new Study(
        load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml", {"sweep.directions=[\"up\", \"down\"]"}));
    RunOptions options;
    options.threads = 2;
    // ctest runs each test in its own process: share the computed speeds through a cache in the test's
    // working directory (keys cover every result-affecting input and the numerics revision).
    options.cache_directory = fs::current_path() / ".whirl-test-cache";
    results_ = new StudyResults(run_study(*study_, options));
    comparison_ = new Comparison(compare_with_paper(*study_, *results_));
    dir_ = fs::temp_directory_path() / ("whirl-handout-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    auto renderer = make_null_renderer();
    figures_ = new FigureSet(make_figures(*study_, *results_, dir_, *renderer));
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete figures_;
    delete comparison_;
    delete results_;
    delete study_;
  }
  static const ReportFigure* figure(const std::string& id) {
    for (const ReportFigure& f : figures_->figures)
      if (f.id == id) return &f;
    return nullptr;
  }
  static Study* study_;
  static StudyResults* results_;
  static Comparison* comparison_;
  static FigureSet* figures_;
  static fs::path dir_;
};
Study* QuickStudy::study_ = nullptr;
StudyResults* QuickStudy::results_ = nullptr;
Comparison* QuickStudy::comparison_ = nullptr;
FigureSet* QuickStudy::figures_ = nullptr;
fs::path QuickStudy::dir_;

// The census's operating envelope first (the quick study has [attractors]), then the delay.
TEST_F(QuickStudy, FindingsAreRankedSentencesWithTheEnvelopeThenTheDelayFirst) {
  const auto& findings = comparison_->findings;
  ASSERT_GE(findings.size(), 4u);
  ASSERT_LE(findings.size(), 6u);
  EXPECT_EQ(findings[0].id, "operating-envelope");
  EXPECT_EQ(findings[1].id, "onset-delay");
  for (const Finding& f : findings) {
    EXPECT_FALSE(f.sentence.empty()) << f.id;
    EXPECT_EQ(f.sentence.back(), '.') << f.sentence;
  }
  const auto mean =
      std::find_if(findings.begin(), findings.end(), [](const Finding& f) { return f.id == "mean-gain"; });
  ASSERT_NE(mean, findings.end());
  ASSERT_TRUE(mean->numbers["share_mean_gain"].is_number());
  EXPECT_TRUE(std::isfinite(mean->numbers["share_mean_gain"].get<double>()));
  EXPECT_DOUBLE_EQ(mean->numbers["share_mean_gain"].get<double>(), comparison_->split->share_mean_gain);
  // The summary carries the same list, in the same order, shaped {id, status, sentence, numbers}.
  const auto summary = summary_json(*study_, *results_, *comparison_, *figures_, Provenance{}, 0);
  ASSERT_EQ(summary["findings"].size(), findings.size());
  for (std::size_t i = 0; i < findings.size(); ++i) {
    EXPECT_EQ(summary["findings"][i]["id"], findings[i].id);
    EXPECT_EQ(summary["findings"][i].size(), 4u);
    for (const char* key : {"id", "status", "sentence", "numbers"}) EXPECT_TRUE(summary["findings"][i].contains(key));
  }
}

TEST_F(QuickStudy, EnvelopeHasBandsForEveryControllerAndDirection) {
  ASSERT_EQ(comparison_->envelope.size(), study_->controllers.size());
  for (const ControllerEnvelope& e : comparison_->envelope) {
    ASSERT_EQ(e.directions.size(), 2u) << e.label;
    for (const DirectionEnvelope& d : e.directions) {
      ASSERT_FALSE(d.synchronous.empty()) << e.label;
      EXPECT_DOUBLE_EQ(d.synchronous.front().from, study_->sweep.from) << "every controller starts synchronous";
      // The bands tile the grid: every speed is in exactly one.
      int speeds = 0;
      for (Regime r : {Regime::synchronous, Regime::non_synchronous, Regime::struck})
        for (const SpeedBand& b : d.bands(r)) speeds += b.speeds;
      EXPECT_EQ(speeds, study_->sweep.count) << e.label;
    }
    // Each controller strikes the stator somewhere in its upward sweep at these soft-bearing gains.
    EXPECT_FALSE(e.direction(Direction::up)->struck.empty()) << e.label;
  }
}

TEST_F(QuickStudy, EveryPaperFigureHasARowAnsweredByOurFigures) {
  ASSERT_EQ(comparison_->paper_figures.size(), study_->paper.figures.size());
  for (const PaperFigureAnswer& a : comparison_->paper_figures) {
    int drawn = 0;
    for (const std::string& id : a.figure_ids) drawn += figure(id) != nullptr;
    EXPECT_GE(drawn, 1) << "paper Fig. " << a.figure.number << " has no figure of ours";
  }
}

TEST_F(QuickStudy, PdsStruckDetailSpeedHasTheOrbitToTheStrikeAndTheRadius) {
  const DetailResult& d = results_->controllers.front().details.front();
  ASSERT_EQ(d.speed.classification.response.kind, ResponseKind::struck_stator);
  ASSERT_TRUE(d.strike.has_value());
  EXPECT_DOUBLE_EQ(d.strike->strike_tau, d.speed.end_tau) << "the trace is the same run";
  for (const char* id : {"pd-orbit-0.55", "pd-radius-0.55"}) {
    const ReportFigure* f = figure(id);
    ASSERT_NE(f, nullptr) << id;
    EXPECT_FALSE(f->number.empty());
    EXPECT_TRUE(fs::exists(dir_ / "figures" / (std::string(id) + ".svg"))) << id;
  }
  // The paper's Figs 4–6 (PD at 0.55) are answered by these two.
  for (const PaperFigureAnswer& a : comparison_->paper_figures)
    if (a.figure.controller == "pd" && a.figure.omega) {
      EXPECT_EQ(a.figure_ids, (std::vector<std::string>{"pd-orbit-0.55", "pd-radius-0.55"}));
    }
}

TEST_F(QuickStudy, FiguresAreNumberedRInPageOrderComparisonFirst) {
  ASSERT_FALSE(figures_->figures.empty());
  std::vector<int> compare, others;
  for (const ReportFigure& f : figures_->figures) {
    ASSERT_EQ(f.number.front(), 'R') << f.id;
    (f.section == FigureSection::compare ? compare : others).push_back(std::stoi(f.number.substr(1)));
  }
  ASSERT_FALSE(compare.empty());
  EXPECT_LT(*std::max_element(compare.begin(), compare.end()), *std::min_element(others.begin(), others.end()));
}

TEST_F(QuickStudy, HandoutPagesAreOneSizeNumberedAndWithinTheLimit) {
  std::vector<PdfDocument::PageRecord> pages;
  const fs::path pdf = dir_ / "handout.pdf";
  const int count = write_handout(pdf, *study_, *comparison_, *figures_, "2026-01-01", "abc", &pages);
  ASSERT_EQ(static_cast<int>(pages.size()), count);
  EXPECT_LE(count, study_->handout.max_pages);
  EXPECT_GE(count, 3) << "a front sheet and figure pages";
  for (std::size_t i = 0; i < pages.size(); ++i) {
    EXPECT_NEAR(pages[i].width_pt, 595.276, 1e-3) << "A4, page " << i + 1;
    EXPECT_NEAR(pages[i].height_pt, 841.89, 1e-3) << "A4, page " << i + 1;
    EXPECT_EQ(pages[i].label, "page " + std::to_string(i + 1));
  }
  // The file says the same: every page's MediaBox is A4.
  std::ifstream in(pdf, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  int boxes = 0;
  for (std::size_t at = text.find("/MediaBox"); at != std::string::npos; at = text.find("/MediaBox", at + 1)) {
    ++boxes;
    EXPECT_NE(text.substr(at, 40).find("595.27"), std::string::npos) << text.substr(at, 40);
  }
  EXPECT_GE(boxes, count);
  // Each handout figure once, the comparison first.
  const auto shown = handout_figures(*study_, *comparison_, *figures_);
  ASSERT_FALSE(shown.empty());
  EXPECT_EQ(shown.front()->section, FigureSection::compare);
  for (std::size_t i = 0; i < shown.size(); ++i)
    for (std::size_t j = i + 1; j < shown.size(); ++j) EXPECT_NE(shown[i]->id, shown[j]->id);
  // US Letter by a study key.
  Study letter = *study_;
  letter.handout.paper = PaperSize::letter;
  write_handout(dir_ / "letter.pdf", letter, *comparison_, *figures_, "2026-01-01", "abc", &pages);
  for (const auto& p : pages) EXPECT_NEAR(p.height_pt, 792.0, 1e-9);
}

// A figure of the given height/width ratio with a one-line caption, for the page-packing tests.
ReportFigure figure_of(const std::string& id, double aspect) {
  ReportFigure f;
  f.id = id;
  f.caption = "A caption of about one line.";
  f.figure = make_figure();
  f.figure->height_pt = f.figure->width_pt * aspect;
  return f;
}

TEST(HandoutPages, ShortFiguresShareAPageAndATallOneStandsAlone) {
  const std::vector<ReportFigure> figures{figure_of("a", 0.45), figure_of("b", 0.45), figure_of("c", 1.6),
                                          figure_of("d", 0.6),  figure_of("e", 0.6),  figure_of("f", 0.45),
                                          figure_of("g", 0.45)};
  std::vector<const ReportFigure*> in;
  for (const ReportFigure& f : figures) in.push_back(&f);
  const auto pages = handout_pages(in, 595.276, 841.89);
  std::vector<std::vector<std::string>> ids;
  for (const auto& page : pages) {
    ids.emplace_back();
    for (const ReportFigure* f : page) ids.back().push_back(f->id);
  }
  // a+b fit (2 × ≈ 250 pt of ≈ 715 pt), c is taller than a page's share and stands alone, then d+e and
  // f+g in order; never more than three on a page.
  const std::vector<std::vector<std::string>> expected{{"a", "b"}, {"c"}, {"d", "e"}, {"f", "g"}};
  EXPECT_EQ(ids, expected);
}

// Issue 30: pages half empty. A landscape figure before a tall one used to stand alone on a page about half
// full; now no page but the last is more than a third empty when the next figure fits beside it shrunk.
TEST(HandoutPages, NoPageButTheLastIsMoreThanAThirdEmpty) {
  const std::vector<ReportFigure> figures{figure_of("regimes", 0.72), figure_of("contact", 0.9),
                                          figure_of("tall", 1.3),     figure_of("wide", 0.5),
                                          figure_of("taller", 1.35),  figure_of("last", 0.5)};
  std::vector<const ReportFigure*> in;
  for (const ReportFigure& f : figures) in.push_back(&f);
  const auto pages = handout_pages(in, 595.276, 841.89);
  std::vector<std::string> order;
  for (std::size_t i = 0; i < pages.size(); ++i) {
    if (i + 1 < pages.size()) {
      EXPECT_GE(handout_page_fill(pages[i], 595.276, 841.89), 2.0 / 3.0) << "page " << i + 1;
    }
    EXPECT_LE(pages[i].size(), 3u);
    for (const ReportFigure* f : pages[i]) order.push_back(f->id);
  }
  EXPECT_EQ(order, (std::vector<std::string>{"regimes", "contact", "tall", "wide", "taller", "last"}));  // in order
  EXPECT_EQ(pages.front().size(), 2u);  // regimes and contact share the first page
}

TEST(HandoutPages, OverBudgetTheLowestPriorityFiguresLeaveFirst) {
  // Each 1.6-tall figure fills a page: six figures, six pages, a budget of four.
  std::vector<ReportFigure> figures;
  for (const char* id : {"compare", "asked", "other-1", "map", "other-2", "asked-2"})
    figures.push_back(figure_of(id, 1.6));
  std::vector<const ReportFigure*> in;
  for (const ReportFigure& f : figures) in.push_back(&f);
  const std::vector<int> priority{0, 0, 2, 1, 2, 0};
  std::vector<const ReportFigure*> left_out;
  const auto pages = fit_handout(in, priority, 4, 595.276, 841.89, left_out);
  std::vector<std::string> kept, dropped;
  for (const auto& page : pages)
    for (const ReportFigure* f : page) kept.push_back(f->id);
  for (const ReportFigure* f : left_out) dropped.push_back(f->id);
  EXPECT_EQ(kept, (std::vector<std::string>{"compare", "asked", "map", "asked-2"}));
  EXPECT_EQ(dropped, (std::vector<std::string>{"other-1", "other-2"}));  // in the page's order
  // One page fewer: the map goes next, before anything the paper asks about.
  fit_handout(in, priority, 3, 595.276, 841.89, left_out);
  ASSERT_EQ(left_out.size(), 3u);
  EXPECT_EQ(left_out[1]->id, "map");
  // Within budget nothing leaves.
  EXPECT_EQ(fit_handout(in, priority, 6, 595.276, 841.89, left_out).size(), 6u);
  EXPECT_TRUE(left_out.empty());
}

}  // namespace
}  // namespace whirl
