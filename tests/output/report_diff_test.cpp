#include "output/report_diff.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "report/status.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

constexpr const char* header = "omega,direction,class,period,x,y\n";

// A summary with every compared kind, small: two controllers, one envelope band list, a check, a map
// row, a detail speed and a finding.
nlohmann::json summary(double pd_up, std::optional<double> tvs_up, double delay, const std::string& claim_status) {
  nlohmann::json s = nlohmann::json::parse(R"({
    "schema_version": 1,
    "status": {"onset_tolerance": 0.01, "checks": [{"id": "regime.pd.period-2.0.420-0.460", "name": "PD period-2",
               "status": ")" + claim_status +
                                           R"("}]},
    "study": {"name": "quick", "file": "quick.toml", "overrides": []},
    "parameters": [{"key": "controller.pd.p", "value": "1.255"}],
    "sweep": {"count": 60},
    "provenance": {"version": "0.1.0", "commit": "abc", "numerics_revision": 8},
    "envelope": {"pd": {"directions": {"up": {"struck-stator": [{"from": 0.5186, "to": 0.6475, "speeds": 5}]}},
                        "hysteresis": []}},
    "maps": [{"controller": "tvs", "key": "controller.tvs.P2",
              "onset": {"up": [{"value": 0.0, "onset": {"omega": 0.7281}}, {"value": 0.05, "onset": null}]}}],
    "paper_figures": [{"number": "4", "verdict": "not found", "our_class": "struck-stator"}],
    "onset_attribution": {"verdict": "mean gain"},
    "findings": [{"id": "onset-delay", "status": "partly reproduced"}]
  })");
  s.update({{"controllers",
             {{"pd",
               {{"label", "PD"},
                {"onset", {{"up", pd_up}, {"down", nullptr}}},
                {"details",
                 {{{"omega", 0.55},
                   {"class", "period-1"},
                   {"period", 1},
                   {"multipliers", {{0.5, 0.1}, {0.5, -0.1}}},
                   {"max_radius", 0.3}}}}}},
              {"tvs",
               {{"label", "TVS"},
                {"onset", {{"up", tvs_up ? nlohmann::json(*tvs_up) : nlohmann::json()}, {"down", nullptr}}}}}}},
            {"comparison", {{"delay", delay}}}});
  return s;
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

const nlohmann::json base = summary(0.4251, 0.728, 0.3029, "expected-fail");

// The ids of the kinds that changed between the base summary and one edited by `edit`.
std::vector<std::string> changed_by(const std::function<void(nlohmann::json&)>& edit, double tolerance = 0.01) {
  nlohmann::json s = base;
  edit(s);
  return diff_reports(side("a", base), side("b", s), tolerance).changed_kinds();
}

using Kinds = std::vector<std::string>;

TEST(ReportDiff, SameReportHasARowPerKindAndNoChange) {
  const ReportSide a = side("a", base, {pd_sweep(0, "period-2")});
  const ReportDiff d = diff_reports(a, a, 0.01, "OLD's status.onset_tolerance");
  EXPECT_FALSE(d.changed());
  EXPECT_TRUE(d.inputs.empty());
  EXPECT_EQ(d.compared_speeds, 5);
  ASSERT_EQ(d.kinds.size(), diff_kind_ids().size());
  for (const DiffKind& k : d.kinds) EXPECT_EQ(k.state(), DiffState::same) << k.id;
  const std::string md = diff_markdown(d);
  EXPECT_NE(md.find("**✅ No change** in the 10 compared kinds (tolerance 0.0100, from OLD's status.onset_tolerance)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| envelope | "), std::string::npos) << md;
  EXPECT_NE(md.find("| ✅ no change |"), std::string::npos) << md;
  EXPECT_NE(md.find("No change in the inputs"), std::string::npos) << md;
  const nlohmann::json j = diff_json(d);
  EXPECT_FALSE(j["changed"].get<bool>());
  ASSERT_EQ(j["kinds"].size(), 10u);
  EXPECT_EQ(j["kinds"][2]["kind"], "envelope");
  EXPECT_EQ(j["kinds"][2]["state"], "no change");
}

// Each kind, changed alone, is named alone.
TEST(ReportDiff, EachKindChangedAloneIsTheOnlyChangedKind) {
  EXPECT_EQ(changed_by([](auto& s) { s["controllers"]["pd"]["onset"]["up"] = 0.4130; }), Kinds{"onsets"});
  EXPECT_EQ(changed_by([](auto& s) { s["comparison"]["delay"] = 0.3200; }), Kinds{"delay"});
  // The issue's example: the struck band's upper end moved.
  EXPECT_EQ(changed_by([](auto& s) { s["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["to"] = 0.9; }),
            Kinds{"envelope"});
  EXPECT_EQ(changed_by([](auto& s) { s["status"]["checks"][0]["status"] = "unexpected-pass"; }), Kinds{"claims"});
  EXPECT_EQ(changed_by([](auto& s) { s["maps"][0]["onset"]["up"][1]["onset"] = {{"omega", 0.75}}; }), Kinds{"maps"});
  EXPECT_EQ(changed_by([](auto& s) { s["controllers"]["pd"]["details"][0]["period"] = 2; }), Kinds{"details"});
  EXPECT_EQ(changed_by([](auto& s) { s["controllers"]["pd"]["details"][0]["multipliers"][0][0] = 0.6; }),
            Kinds{"details"});
  EXPECT_EQ(changed_by([](auto& s) { s["controllers"]["pd"]["details"][0]["max_radius"] = 0.35; }), Kinds{"details"});
  EXPECT_EQ(changed_by([](auto& s) { s["paper_figures"][0]["verdict"] = "reproduced"; }), Kinds{"paper-figures"});
  EXPECT_EQ(changed_by([](auto& s) { s["onset_attribution"] = {{"verdict", "modulation"}}; }), Kinds{"paper-figures"});
  EXPECT_EQ(changed_by([](auto& s) { s["findings"][0]["status"] = "reproduced"; }), Kinds{"findings"});
  // Within the tolerance a difference is listed, not a change.
  nlohmann::json near = base;
  near["controllers"]["pd"]["onset"]["up"] = 0.4301;
  const ReportDiff d = diff_reports(side("a", base), side("b", near), 0.01);
  EXPECT_FALSE(d.changed());
  EXPECT_EQ(d.kind("onsets")->state(), DiffState::within);
  EXPECT_NE(diff_markdown(d).find("| PD | up | 0.4251 | 0.4301 | +0.0050 | within 0.0100 |"), std::string::npos)
      << diff_markdown(d);
  EXPECT_TRUE(changed_by([](auto& s) { s["controllers"]["pd"]["onset"]["up"] = 0.4130; }, 0.02).empty());
}

// The documented rule (docs/interfaces.md, --tolerance): T is the largest drift that passes, inclusive, to a
// relative tolerance_slack. Onsets 0.4251 → 0.4351 differ by 0.01 as printed but by a hair more in binary;
// a tolerance whose slackened bound is the drift exactly passes, the next smaller one fails.
TEST(ReportDiff, ADriftEqualToTheTolerancePassesAndTheLeastMoreFails) {
  nlohmann::json moved = base;
  moved["controllers"]["pd"]["onset"]["up"] = 0.4351;
  const double drift = 0.4351 - 0.4251;
  ASSERT_GT(drift, 0.01);  // the binary drift exceeds the printed tolerance
  const auto onsets_at = [&](double tolerance) {
    return diff_reports(side("a", base), side("b", moved), tolerance).kind("onsets")->state();
  };
  EXPECT_EQ(onsets_at(0.01), DiffState::within);  // equal as printed: within
  EXPECT_EQ(onsets_at(0.0099), DiffState::changed);
  EXPECT_EQ(onsets_at(drift), DiffState::within);  // equal in binary: within
  // The edge of the slack: the tolerance t with t·(1 + slack) == drift.
  double edge = drift / (1.0 + tolerance_slack);
  for (int k = 0; k < 8 && edge * (1.0 + tolerance_slack) != drift; ++k)
    edge = std::nextafter(edge, edge * (1.0 + tolerance_slack) < drift ? 1.0 : 0.0);
  ASSERT_EQ(edge * (1.0 + tolerance_slack), drift);
  EXPECT_EQ(onsets_at(edge), DiffState::within) << "a drift exactly at the slackened tolerance is within";
  double below = std::nextafter(edge, 0.0);
  while (below * (1.0 + tolerance_slack) >= drift) below = std::nextafter(below, 0.0);
  EXPECT_EQ(onsets_at(below), DiffState::changed) << "the least drift beyond it is a change";
  EXPECT_EQ(onsets_at(0.01 * (1.0 - 1e-6)), DiffState::changed);
  // The delay and a detail's largest radius are judged by the same rule.
  nlohmann::json delayed = base;
  delayed["comparison"]["delay"] = 0.3029 + 0.0100;
  EXPECT_FALSE(diff_reports(side("a", base), side("b", delayed), 0.01).changed());
  EXPECT_TRUE(diff_reports(side("a", base), side("b", delayed), 0.0099).changed());
}

// Fields a band gains later (basin fractions of an attractor census) are compared without new code.
TEST(ReportDiff, EnvelopeBandsAreComparedFieldByField) {
  nlohmann::json a = base, b = base;
  a["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["basin"] = 0.25;
  b["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["basin"] = 0.255;
  EXPECT_FALSE(diff_reports(side("a", a), side("b", b), 0.01).changed());
  b["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["basin"] = 0.4;
  const ReportDiff d = diff_reports(side("a", a), side("b", b), 0.01);
  EXPECT_EQ(d.changed_kinds(), Kinds{"envelope"});
  ASSERT_EQ(d.kind("envelope")->rows.size(), 1u);
  EXPECT_EQ(d.kind("envelope")->rows[0].json["path"], "directions.up.struck-stator[1].basin");
  // A count of speeds is an integer: exact.
  b = a;
  b["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["speeds"] = 6;
  EXPECT_TRUE(diff_reports(side("a", a), side("b", b), 0.5).changed());
  // A band more or less is a change of the list, shown band by band.
  b = a;
  b["envelope"]["pd"]["directions"]["up"]["struck-stator"].push_back({{"from", 1.0}, {"to", 1.2}, {"speeds", 3}});
  const ReportDiff more = diff_reports(side("a", a), side("b", b), 0.01);
  ASSERT_EQ(more.kind("envelope")->rows.size(), 1u);
  EXPECT_EQ(more.kind("envelope")->rows[0].cells[3],
            "0.5186–0.6475 (basin 0.2500, speeds 5); 1.0000–1.2000 (speeds 3)");
  EXPECT_EQ(more.kind("envelope")->rows[0].cells[0], "PD");  // the controller's label
}

// An envelope row says where in words ("directions.up.struck-stator[1].closed" reads "up, struck-stator band 1,
// closed") and shows a value that is neither number nor text, a flag, as it is written in summary.json.
TEST(ReportDiff, AnEnvelopeRowSaysWhereInWordsAndShowsAFlagAsWritten) {
  nlohmann::json a = base, b = base;
  a["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["closed"] = false;
  b["envelope"]["pd"]["directions"]["up"]["struck-stator"][0]["closed"] = true;
  const ReportDiff d = diff_reports(side("a", a), side("b", b), 0.01);
  EXPECT_EQ(d.changed_kinds(), Kinds{"envelope"});
  ASSERT_EQ(d.kind("envelope")->rows.size(), 1u);
  EXPECT_EQ(d.kind("envelope")->rows[0].cells,
            (std::vector<std::string>{"PD", "up, struck-stator band 1, closed", "false", "true", "—", "❌ changed"}));
}

// Speeds one sweep has and the other lacks are counted per side, also the last speed of either sweep (the
// walk over both sorted speed lists ends only when both are used up).
TEST(ReportDiff, ASpeedOnlyOneSweepHasIsCountedOnItsSideUpToTheLast) {
  const auto only_in = [](const SweepTable& old_sweep, const SweepTable& new_sweep) {
    const ReportDiff d = diff_reports(side("a", base, {old_sweep}), side("b", base, {new_sweep}), 0.01);
    const DiffKind& classes = *d.kind("classes");
    EXPECT_EQ(d.compared_speeds, 5);
    EXPECT_EQ(classes.rows.size(), 1u);
    return classes.rows.empty() ? std::pair{-1, -1}
                                : std::pair{classes.rows.back().json["only_in_old"].get<int>(),
                                            classes.rows.back().json["only_in_new"].get<int>()};
  };
  SweepTable longer = pd_sweep(0, "period-2");
  longer.speeds.push_back({0.6, parse_response_class("struck-stator"), {}});
  EXPECT_EQ(only_in(longer, pd_sweep(0, "period-2")), (std::pair{1, 0}));
  EXPECT_EQ(only_in(pd_sweep(0, "period-2"), longer), (std::pair{0, 1}));
  SweepTable first = pd_sweep(0, "period-2");
  first.speeds.insert(first.speeds.begin(), {0.05, parse_response_class("period-1"), {{0.0, 0.0}}});
  EXPECT_EQ(only_in(first, longer), (std::pair{1, 1}));
  const ReportDiff same = diff_reports(side("a", base, {longer}), side("b", base, {longer}), 0.01);
  EXPECT_EQ(same.compared_speeds, 6);
  EXPECT_TRUE(same.kind("classes")->rows.empty());
}

TEST(ReportDiff, OnsetThatVanishesIsAChange) {
  const ReportDiff d =
      diff_reports(side("a", base), side("b", summary(0.4251, std::nullopt, 0.3029, "expected-fail")), 0.01);
  EXPECT_EQ(d.changed_kinds(), Kinds{"onsets"});
  ASSERT_EQ(d.kind("onsets")->rows.size(), 1u);
  EXPECT_EQ(d.kind("onsets")->rows[0].json["controller"], "tvs");
  EXPECT_TRUE(d.kind("onsets")->rows[0].json["new"].is_null());
}

TEST(ReportDiff, ClassChangesAreBandsAndPointDriftIsMeasuredAmongEqualClasses) {
  const ReportDiff d = diff_reports(side("a", base, {pd_sweep(0, "period-2")}),
                                    side("b", base, {pd_sweep(0.02, "quasi-periodic")}), 0.01);
  EXPECT_EQ(d.changed_kinds(), (Kinds{"classes", "section-points"}));
  const DiffKind& classes = *d.kind("classes");
  ASSERT_EQ(classes.rows.size(), 1u);
  EXPECT_EQ(classes.rows[0].cells,
            (std::vector<std::string>{"PD", "up", "0.3000–0.4000", "2", "period-2", "quasi-periodic"}));
  const DiffKind& points = *d.kind("section-points");
  ASSERT_EQ(points.rows.size(), 1u);  // only the period-1 speeds had equal classes and points
  EXPECT_NEAR(points.rows[0].json["distance"].get<double>(), 0.02, 1e-12);
  EXPECT_TRUE(points.rows[0].beyond);
  // A class change alone is a change of classes only.
  EXPECT_EQ(diff_reports(side("a", base, {pd_sweep(0, "period-2")}), side("b", base, {pd_sweep(0, "period-3")}), 0.01)
                .changed_kinds(),
            Kinds{"classes"});
  EXPECT_FALSE(
      diff_reports(side("a", base, {pd_sweep(0, "period-2")}), side("b", base, {pd_sweep(0.005, "period-2")}), 0.01)
          .changed());
}

TEST(ReportDiff, NonPeriodicPointDriftIsListedButNotGated) {
  SweepTable moved = pd_sweep(0, "quasi-periodic");
  moved.speeds[2].points[0][0] += 0.5;
  const ReportDiff d = diff_reports(side("a", base, {pd_sweep(0, "quasi-periodic")}), side("b", base, {moved}), 0.01);
  ASSERT_EQ(d.kind("section-points")->rows.size(), 1u);
  EXPECT_FALSE(d.kind("section-points")->rows[0].json["periodic"].get<bool>());
  EXPECT_NEAR(d.kind("section-points")->rows[0].json["distance"].get<double>(), 0.4, 1e-12);
  EXPECT_FALSE(d.changed());
}

TEST(ReportDiff, BareSummarySaysWhatItCouldNotCompare) {
  const ReportDiff d = diff_reports(side("ref.json", base), side("b", base, {pd_sweep(0, "period-2")}), 0.01);
  EXPECT_FALSE(d.changed());
  EXPECT_EQ(d.kind("classes")->state(), DiffState::not_compared);
  EXPECT_EQ(d.kind("section-points")->state(), DiffState::not_compared);
  EXPECT_EQ(d.kind("envelope")->state(), DiffState::same);
  EXPECT_NE(d.kind("classes")->note.find("OLD (ref.json) has no sweep tables"), std::string::npos);
  // Not "no change": what could not be compared makes the diff incomplete (whirl diff exits 4).
  EXPECT_EQ(d.uncompared(), (std::vector<std::string>{"classes", "section-points"}));
  const std::string md = diff_markdown(d);
  EXPECT_EQ(md.find("No change**"), std::string::npos) << md;
  EXPECT_NE(md.find("**❌ Not compared: classes, section-points**"), std::string::npos) << md;
  EXPECT_EQ(diff_json(d)["not_compared_kinds"], nlohmann::json({"classes", "section-points"}));
  EXPECT_NE(md.find("| classes | "), std::string::npos);
  EXPECT_NE(md.find("➖ not compared: OLD (ref.json) has no sweep tables"), std::string::npos) << md;
}

// The Mathieu verdict is compared (it was not): stable exactly, the largest multiplier within T.
TEST(ReportDiff, TheMathieuVerdictIsComparedInDetails) {
  nlohmann::json a = base, b = base;
  a["controllers"]["pd"]["mathieu"] = {{"stable", true}, {"max_multiplier", 0.95}};
  b["controllers"]["pd"]["mathieu"] = {{"stable", true}, {"max_multiplier", 0.955}};
  EXPECT_EQ(diff_reports(side("a", a), side("b", b), 0.01).kind("details")->state(), DiffState::within);
  b["controllers"]["pd"]["mathieu"] = {{"stable", false}, {"max_multiplier", 1.2}};
  const ReportDiff d = diff_reports(side("a", a), side("b", b), 0.01);
  EXPECT_EQ(d.kind("details")->state(), DiffState::changed);
  EXPECT_EQ(d.kind("details")->changes(), 2);
  b["controllers"]["pd"].erase("mathieu");
  const std::vector<std::string> uncompared = diff_reports(side("a", a), side("b", b), 0.01).uncompared();
  EXPECT_NE(std::find(uncompared.begin(), uncompared.end(), "details"), uncompared.end());
}

// The causes first: an override, a study key, the numerics revision, the commit.
TEST(ReportDiff, InputsThatDifferAreListedFirstAndNotGated) {
  nlohmann::json b = base;
  b["study"]["overrides"] = {"controller.pd.p=1.30"};
  b["parameters"][0]["value"] = "1.3";
  b["provenance"]["commit"] = "def";
  b["provenance"]["numerics_revision"] = 9;
  ReportSide a_side = side("a", base), b_side = side("b", b);
  a_side.study_text = "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.045\n";
  b_side.study_text = "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.05\n";
  const ReportDiff d = diff_reports(a_side, b_side, 0.01);
  EXPECT_FALSE(d.changed());  // causes are listed; only their consequences gate
  std::vector<std::string> inputs;
  for (const InputChange& i : d.inputs) inputs.push_back(i.input + ": " + i.old_value + " → " + i.new_value);
  EXPECT_EQ(inputs, (std::vector<std::string>{
                        "study key controller.pd.d: 0.045 → 0.05", "overrides: none → --set controller.pd.p=1.30",
                        "parameter controller.pd.p: 1.255 → 1.3", "numerics revision: 8 → 9", "commit: abc → def"}));
  const std::string md = diff_markdown(d);
  EXPECT_LT(md.find("### Inputs"), md.find("### Verdicts")) << md;
  EXPECT_NE(md.find("| overrides | none | --set controller.pd.p=1.30 |"), std::string::npos) << md;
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
  std::ofstream(root / "r" / "summary.json") << base.dump();
  std::ofstream(root / "r" / "study.toml") << "[controller.pd]\nkind = \"pd\"\n";
  std::ofstream(root / "r" / "data" / "pd-sweep-up.csv") << header << "0.1,up,period-1,1,0.01,0.02\n";
  std::ofstream(root / "not-whirl.json") << "{\"a\": 1}";
  std::ofstream(root / "broken.json") << "{\"controllers\": ";
  nlohmann::json other = base;
  other["schema_version"] = 2;
  std::ofstream(root / "schema-2.json") << other.dump();
  const ReportSide folder = load_report_side(root / "r");
  EXPECT_TRUE(folder.has_sweeps);
  ASSERT_EQ(folder.sweeps.size(), 1u);
  EXPECT_EQ(folder.sweeps[0].controller, "pd");
  ASSERT_TRUE(folder.study_text.has_value());
  const ReportSide bare = load_report_side(root / "r" / "summary.json");
  EXPECT_FALSE(bare.has_sweeps);
  EXPECT_FALSE(bare.study_text.has_value());
  EXPECT_DOUBLE_EQ(default_tolerance(bare), 0.01);
  nlohmann::json loose = base;
  loose["status"]["onset_tolerance"] = 0.05;
  EXPECT_DOUBLE_EQ(default_tolerance(side("old", loose)), 0.05);  // OLD's, the reference's
  for (const char* bad : {"missing", "not-whirl.json", "broken.json", "schema-2.json"}) {
    try {
      load_report_side(root / bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const DiffInputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  try {
    load_report_side(root / "schema-2.json");
  } catch (const DiffInputError& e) {
    EXPECT_NE(std::string(e.what()).find("schema_version 2; this whirl reads schema_version 1"), std::string::npos)
        << e.what();
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace whirl

// The section-point drift is the Hausdorff distance, exactly as the pairwise definition gives it, on point
// sets of every shape (duplicates, one point, a line, a cloud); and 200000 points a side (4e10 pairs for the
// pairwise loop) finish, with the drift the construction gives.
TEST(ReportDiff, SectionPointDistanceIsTheHausdorffDistance) {
  const auto brute = [](const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b) {
    const auto directed = [](const auto& from, const auto& to) {
      double worst = 0.0;
      for (const auto& p : from) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& q : to) nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
        worst = std::max(worst, nearest);
      }
      return worst;
    };
    return std::max(directed(a, b), directed(b, a));
  };
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int shape = 0; shape < 5; ++shape) {
    std::vector<std::array<double, 2>> a, b;
    for (int i = 0; i < 300; ++i) {
      const double t = uniform();
      switch (shape) {
        case 0: a.push_back({0.3, -0.2}), b.push_back({0.3 + 1e-3 * (i % 3), -0.2}); break;  // period-1-like
        case 1: a.push_back({t, 0.5}), b.push_back({uniform(), 0.5}); break;                 // on a line
        case 2: a.push_back({std::cos(6.28 * t), std::sin(6.28 * t)}), b.push_back({uniform() - 0.5, uniform()}); break;
        case 3: a.push_back({t, uniform()}), b.push_back({10.0 + t, uniform()}); break;  // far apart
        default:
          a.push_back({t * t, uniform()});
          if (i == 0) b.push_back({0.5, 0.5});  // one point
      }
    }
    EXPECT_DOUBLE_EQ(whirl::section_point_distance(a, b), brute(a, b)) << "shape " << shape;
  }
  std::vector<std::array<double, 2>> big_a, big_b;
  for (int i = 0; i < 200000; ++i) {
    const double t = 6.283185307179586 * i / 200000.0;
    big_a.push_back({0.5 * std::cos(t), 0.5 * std::sin(t)});
    big_b.push_back({0.5 * std::cos(t + 1e-6), 0.5 * std::sin(t + 1e-6) + 1e-4});
  }
  EXPECT_NEAR(whirl::section_point_distance(big_a, big_b), 1e-4, 2e-6);
}
