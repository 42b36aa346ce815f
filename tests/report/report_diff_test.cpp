#include "report/report_diff.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace whirl {
namespace {

namespace fs = std::filesystem;

constexpr const char* header = "omega,direction,class,period,x,y\n";

nlohmann::json summary(double pd_up, std::optional<double> tvs_up, double delay, const std::string& verdict) {
  return {{"status", {{"onset_tolerance", 0.01}}},
          {"controllers",
           {{"pd", {{"label", "PD"}, {"onset", {{"up", pd_up}, {"down", nullptr}}}}},
            {"tvs",
             {{"label", "TVS"},
              {"onset", {{"up", tvs_up ? nlohmann::json(*tvs_up) : nlohmann::json()}, {"down", nullptr}}}}}}},
          {"comparison",
           {{"delay", delay},
            {"claims",
             {{{"controller", "pd"}, {"from", 0.42}, {"to", 0.46}, {"class", "period-2"}, {"verdict", verdict}}}}}}};
}

ReportSide side(const std::string& name, nlohmann::json s, std::vector<SweepTable> sweeps = {}) {
  ReportSide r;
  r.path = name;
  r.summary = std::move(s);
  r.has_sweeps = !sweeps.empty();
  r.sweeps = std::move(sweeps);
  return r;
}

SweepTable pd_sweep(double shift, const std::string& class_at_3) {
  SweepTable t{"pd", Direction::up, {}};
  t.speeds.push_back({0.1, parse_response_class("period-1"), {{0.01 + shift, 0.0}}});
  t.speeds.push_back({0.2, parse_response_class("period-1"), {{0.05 + shift, 0.01}}});
  t.speeds.push_back({0.3, parse_response_class(class_at_3), {{0.2, 0.1}, {0.3, 0.1}}});
  t.speeds.push_back({0.4, parse_response_class(class_at_3), {{0.25, 0.1}, {0.35, 0.1}}});
  t.speeds.push_back({0.5, parse_response_class("struck-stator"), {}});
  return t;
}

TEST(ReportDiff, SameReportIsEmptyAndWithinTolerance) {
  const ReportSide a = side("a", summary(0.4251, 0.728, 0.3029, "not found"), {pd_sweep(0, "period-2")});
  const ReportDiff d = diff_reports(a, a, 0.01);
  EXPECT_TRUE(d.empty());
  EXPECT_FALSE(d.beyond_tolerance());
  EXPECT_EQ(d.compared_speeds, 5);
  EXPECT_NE(diff_markdown(d).find("No differences"), std::string::npos);
  EXPECT_TRUE(diff_json(d)["empty"].get<bool>());
}

TEST(ReportDiff, OnsetDriftBeyondTheToleranceIsNamedAndSmallDriftIsNot) {
  const ReportSide a = side("a", summary(0.4251, 0.728, 0.3029, "not found"));
  const ReportDiff small = diff_reports(a, side("b", summary(0.4301, 0.728, 0.2979, "not found")), 0.01);
  ASSERT_EQ(small.onsets.size(), 1u);
  EXPECT_FALSE(small.onsets[0].beyond);
  EXPECT_FALSE(small.beyond_tolerance());
  const ReportDiff big = diff_reports(a, side("b", summary(0.4130, 0.728, 0.3150, "not found")), 0.01);
  ASSERT_EQ(big.onsets.size(), 1u);
  EXPECT_TRUE(big.onsets[0].beyond);
  EXPECT_TRUE(big.delay && big.delay->beyond);
  EXPECT_TRUE(big.beyond_tolerance());
  const std::string md = diff_markdown(big);
  EXPECT_NE(md.find("PD onset (up) 0.4251 → 0.4130 (-0.0121)"), std::string::npos) << md;
  // The same drift passes a looser tolerance.
  EXPECT_FALSE(diff_reports(a, side("b", summary(0.4130, 0.728, 0.3150, "not found")), 0.02).beyond_tolerance());
}

TEST(ReportDiff, OnsetThatVanishesIsDriftAndAChangedVerdictIsListed) {
  const ReportSide a = side("a", summary(0.4251, 0.728, 0.3029, "not found"));
  const ReportDiff d = diff_reports(a, side("b", summary(0.4251, std::nullopt, 0.3029, "reproduced")), 0.01);
  ASSERT_EQ(d.onsets.size(), 1u);
  EXPECT_EQ(d.onsets[0].controller, "tvs");
  EXPECT_FALSE(d.onsets[0].new_onset.has_value());
  EXPECT_TRUE(d.beyond_tolerance());
  ASSERT_EQ(d.verdicts.size(), 1u);
  EXPECT_EQ(d.verdicts[0].old_verdict, "not found");
  EXPECT_EQ(d.verdicts[0].new_verdict, "reproduced");
}

TEST(ReportDiff, ClassChangesAreRangesAndPointDriftIsMeasuredAmongEqualClasses) {
  const auto s = summary(0.4251, 0.728, 0.3029, "not found");
  const ReportDiff d =
      diff_reports(side("a", s, {pd_sweep(0, "period-2")}), side("b", s, {pd_sweep(0.02, "quasi-periodic")}), 0.01);
  ASSERT_EQ(d.classes.size(), 1u);
  EXPECT_DOUBLE_EQ(d.classes[0].from, 0.3);
  EXPECT_DOUBLE_EQ(d.classes[0].to, 0.4);
  EXPECT_EQ(d.classes[0].speeds, 2);
  EXPECT_EQ(d.classes[0].old_class.label(), "period-2");
  ASSERT_EQ(d.points.size(), 1u);  // only the period-1 speeds had equal classes and points
  EXPECT_NEAR(d.points[0].distance, 0.02, 1e-12);
  EXPECT_TRUE(d.points[0].periodic);
  EXPECT_TRUE(d.points[0].beyond);
  EXPECT_TRUE(d.beyond_tolerance());  // the onsets did not move, the period-1 orbit did
  EXPECT_FALSE(diff_reports(side("a", s, {pd_sweep(0, "period-2")}), side("b", s, {pd_sweep(0.005, "period-2")}), 0.01)
                   .beyond_tolerance());
}

TEST(ReportDiff, NonPeriodicPointDriftIsReportedButNotGated) {
  const auto s = summary(0.4251, 0.728, 0.3029, "not found");
  SweepTable moved = pd_sweep(0, "quasi-periodic");
  moved.speeds[2].points[0][0] += 0.5;
  const ReportDiff d = diff_reports(side("a", s, {pd_sweep(0, "quasi-periodic")}), side("b", s, {moved}), 0.01);
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_FALSE(d.points[0].periodic);
  EXPECT_NEAR(d.points[0].distance, 0.4, 1e-12);  // (0.7, 0.1) is nearest to (0.3, 0.1)
  EXPECT_FALSE(d.beyond_tolerance());
}

TEST(ReportDiff, BareSummarySaysItHasNoSweepData) {
  const auto s = summary(0.4251, 0.728, 0.3029, "not found");
  const ReportDiff d = diff_reports(side("ref.json", s), side("b", s, {pd_sweep(0, "period-2")}), 0.01);
  EXPECT_TRUE(d.empty());
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("OLD (ref.json) has no sweep tables"), std::string::npos);
  EXPECT_NE(diff_markdown(d).find("has no sweep tables"), std::string::npos);
}

TEST(ReportDiff, ParsesTheSweepCsvAndNamesTheLineOfABadRow) {
  const SweepTable t = parse_sweep_csv(std::string(header) +
                                           "0.1,up,period-1,1,0.01,0.02\n0.1,up,period-1,1,0.011,0.021\n"
                                           "0.5,up,struck-stator,,,\n",
                                       "t.csv");
  ASSERT_EQ(t.speeds.size(), 2u);
  EXPECT_EQ(t.speeds[0].points.size(), 2u);
  EXPECT_TRUE(t.speeds[1].points.empty());
  EXPECT_EQ(t.speeds[1].response_class, (ResponseClass{ResponseKind::struck_stator}));
  EXPECT_EQ(t.direction, Direction::up);
  const auto error_of = [](const std::string& text) {
    try {
      parse_sweep_csv(text, "t.csv");
    } catch (const DiffInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("omega,x\n"),
            "t.csv:1: not a sweep table (the header must read omega,direction,class,period,x,y)");
  EXPECT_EQ(error_of(std::string(header) + "0.1,up,period-1,1,0.01,0.02\nabc,up,period-1,1,0,0\n"),
            "t.csv:3: omega must be a number > 0 (got abc)");
  EXPECT_EQ(error_of(std::string(header) + "0.1,up,period-1,1,0.01\n"),
            "t.csv:2: expected 6 fields (omega,direction,class,period,x,y), got 5");
  EXPECT_EQ(error_of(std::string(header) + "0.1,up,period-1,1,0.01,nan\n"),
            "t.csv:2: x and y must be numbers (got 0.01, nan)");
  EXPECT_EQ(error_of(std::string(header) + "0.1,up,period-1,1,0.01,0.02\n0.2,up,period-0,1,0.01,0.02\n"),
            "t.csv:3: class period-0 is not a response class (period-n, quasi-periodic, chaotic, struck-stator, "
            "diverged, unresolved)");
}

TEST(ReportDiff, LoadsAFolderOrASummaryAndRejectsWhatIsNotAReport) {
  const fs::path root = fs::temp_directory_path() / ("whirl-diff-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "r" / "data");
  std::ofstream(root / "r" / "summary.json") << summary(0.4251, 0.728, 0.3029, "not found").dump();
  std::ofstream(root / "r" / "data" / "pd-sweep-up.csv") << header << "0.1,up,period-1,1,0.01,0.02\n";
  std::ofstream(root / "not-whirl.json") << "{\"a\": 1}";
  std::ofstream(root / "broken.json") << "{\"controllers\": ";
  const ReportSide folder = load_report_side(root / "r");
  EXPECT_TRUE(folder.has_sweeps);
  ASSERT_EQ(folder.sweeps.size(), 1u);
  EXPECT_EQ(folder.sweeps[0].controller, "pd");
  const ReportSide bare = load_report_side(root / "r" / "summary.json");
  EXPECT_FALSE(bare.has_sweeps);
  EXPECT_DOUBLE_EQ(default_tolerance(bare, folder), 0.01);
  for (const char* bad : {"missing", "not-whirl.json", "broken.json"}) {
    try {
      load_report_side(root / bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const DiffInputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace whirl
