#include "study/study.hpp"

#include "figure/naming.hpp"
#include "study_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace whirl {
namespace {

namespace fs = std::filesystem;

const fs::path reports_dir = fs::path(WHIRL_SOURCE_DIR) / "reports";

// The smallest valid study: one controller, every other key at its default.
const std::string minimal = R"([controller.pd]
kind = "pd"
p = 1.255
d = 0.045
)";

// Writes small study files into a fresh temporary folder (study_file.hpp).
class StudyFile : public test::StudyFileTest {};

TEST(StudyFiles, PaperStudyHasTheCalibratedParametersAndTheClaims) {
  const Study s = load_study(reports_dir / "paper.toml");
  EXPECT_EQ(s.name, "paper");
  EXPECT_DOUBLE_EQ(s.rotor.U, 0.2);
  EXPECT_DOUBLE_EQ(s.rotor.Kc, 0.2);
  EXPECT_DOUBLE_EQ(s.rotor.mu, 0.3);
  EXPECT_DOUBLE_EQ(s.rotor.clearance, 0.5);
  EXPECT_DOUBLE_EQ(s.rotor.alpha, 0.15);
  EXPECT_DOUBLE_EQ(s.rotor.W, 0.0);
  EXPECT_FALSE(s.rotor.saturation.enabled);

  ASSERT_EQ(s.controllers.size(), 3u);
  EXPECT_EQ(s.controllers[0].name, "pd");  // file order, not alphabetical
  EXPECT_EQ(s.controllers[1].name, "tvs");
  EXPECT_EQ(s.controllers[2].name, "pd-mean");
  EXPECT_EQ(s.controllers[2].label, "PD-mean");
  const ControllerSpec* pd = s.find_controller("pd");
  ASSERT_NE(pd, nullptr);
  EXPECT_EQ(pd->gains.kind, ControllerKind::pd);
  EXPECT_DOUBLE_EQ(pd->gains.p, 1.255);
  EXPECT_DOUBLE_EQ(pd->gains.d, 0.045);
  EXPECT_TRUE(pd->calibrated);
  const ControllerSpec* tvs = s.find_controller("tvs");
  ASSERT_NE(tvs, nullptr);
  EXPECT_EQ(tvs->gains.kind, ControllerKind::tvs);
  EXPECT_DOUBLE_EQ(tvs->gains.P1, 1.80);
  EXPECT_DOUBLE_EQ(tvs->gains.P2, 0.05);
  EXPECT_DOUBLE_EQ(tvs->gains.d, 0.045);
  EXPECT_DOUBLE_EQ(s.find_controller("pd-mean")->gains.p, 1.80);
  EXPECT_EQ(s.find_controller("lqr"), nullptr);

  EXPECT_EQ(s.simulation.initial_state, State::Zero());
  EXPECT_EQ(s.simulation.transient_periods, 1000);
  EXPECT_DOUBLE_EQ(s.simulation.settle_tol, 1e-9);
  EXPECT_EQ(s.simulation.section_points, 256);
  EXPECT_DOUBLE_EQ(s.simulation.solver.rtol, 1e-9);
  EXPECT_DOUBLE_EQ(s.simulation.solver.atol, 1e-11);
  EXPECT_EQ(s.simulation.solver.method, Method::dop853);

  EXPECT_DOUBLE_EQ(s.sweep.from, 0.1);
  EXPECT_DOUBLE_EQ(s.sweep.to, 2.0);
  EXPECT_EQ(s.sweep.count, 1000);
  EXPECT_EQ(s.sweep.directions, (std::vector<Direction>{Direction::up, Direction::down}));
  EXPECT_EQ(s.sweep.section_points, 128);
  EXPECT_EQ(s.detail.speeds, (std::vector<double>{0.55, 0.44, 0.475}));
  EXPECT_EQ(s.figures.include.size(), figure_kinds.size());

  EXPECT_DOUBLE_EQ(s.paper.onset.at("pd"), 0.42);
  EXPECT_DOUBLE_EQ(s.paper.onset.at("tvs"), 0.70);
  ASSERT_TRUE(s.paper.delay.has_value());
  EXPECT_DOUBLE_EQ(*s.paper.delay, 0.28);
  ASSERT_EQ(s.paper.intervals.size(), 6u);
  EXPECT_EQ(s.paper.intervals[0].cls, (ResponseClass{ResponseKind::periodic, 1}));  // "synchronous"
  EXPECT_EQ(s.paper.intervals[1].cls, (ResponseClass{ResponseKind::periodic, 2}));
  EXPECT_DOUBLE_EQ(s.paper.intervals[2].from, 0.46);  // the paper's printed 0.41, corrected
  EXPECT_EQ(s.paper.intervals[2].cls.period, 5);
  EXPECT_EQ(s.paper.intervals[5].controller, "tvs");
  EXPECT_EQ(s.paper.intervals[5].cls.label(), "period-3");
  EXPECT_DOUBLE_EQ(s.paper.intervals[5].to, 2.0);
  EXPECT_NE(s.text.find("[controller.pd-mean]"), std::string::npos);  // verbatim
}

TEST(StudyFiles, QuickStudyIsThePaperStudyAtCoarseResolution) {
  const Study paper = load_study(reports_dir / "paper.toml");
  const Study quick = load_study(reports_dir / "quick.toml");
  EXPECT_EQ(quick.name, "quick");
  EXPECT_DOUBLE_EQ(quick.rotor.alpha, paper.rotor.alpha);
  EXPECT_DOUBLE_EQ(quick.rotor.Kc, paper.rotor.Kc);
  ASSERT_EQ(quick.controllers.size(), paper.controllers.size());
  for (std::size_t i = 0; i < quick.controllers.size(); ++i) {
    EXPECT_EQ(quick.controllers[i].name, paper.controllers[i].name);
    EXPECT_DOUBLE_EQ(quick.controllers[i].gains.mean_gain(), paper.controllers[i].gains.mean_gain());
  }
  EXPECT_EQ(quick.paper.intervals.size(), paper.paper.intervals.size());
  EXPECT_EQ(quick.sweep.count, 60);
  EXPECT_EQ(quick.sweep.directions, std::vector<Direction>{Direction::up});
  EXPECT_EQ(quick.simulation.transient_periods, 300);
  EXPECT_EQ(quick.sweep.section_points, 32);
  EXPECT_EQ(quick.detail.speeds, std::vector<double>{0.55});
  EXPECT_LT(quick.stability.mathieu_omega_count * quick.stability.mathieu_P2_count,
            paper.stability.mathieu_omega_count * paper.stability.mathieu_P2_count);
}

// The five claims the calibrated model does not reproduce (docs/calibration.md), declared in both studies.
TEST(StudyFiles, BothStudiesDeclareTheFiveExpectedFailuresWithReasons) {
  for (const char* file : {"paper.toml", "quick.toml"}) {
    const Study s = load_study(reports_dir / file);
    std::vector<std::string> ids;
    for (const ExpectedFailure& e : s.paper.expected_failures) {
      ids.push_back(e.id);
      EXPECT_GT(e.reason.size(), 20u) << file << " " << e.id;
    }
    EXPECT_EQ(ids, (std::vector<std::string>{"onset.tvs", "delay", "regime.pd.period-2.0.420-0.460",
                                             "regime.pd.period-5.0.460-0.560", "regime.tvs.period-3.1.700-2.000"}))
        << file;
    EXPECT_EQ(paper_check_ids(s).size(), 9u) << file;  // 2 onsets, the delay, 6 regimes
  }
}

TEST_F(StudyFile, ExpectedFailuresNameChecksOfTheStudyOnceWithAReason) {
  const std::string claims = "[paper]\nonset = { pd = 0.42 }\ndelay = 0.28\n";
  const Study tables = load_study(
      write(minimal + claims + "[[paper.expected_failures]]\nid = \"onset.pd\"\nreason = \"ours\"\n", "t.toml"));
  ASSERT_EQ(tables.paper.expected_failures.size(), 1u);
  EXPECT_EQ(tables.paper.expected_failures[0].id, "onset.pd");
  EXPECT_EQ(tables.paper.expected_failures[0].reason, "ours");
  // The inline form in [paper] is the same array of tables.
  const Study inline_form = load_study(write(
      minimal + "[paper]\nonset = { pd = 0.42 }\nexpected_failures = [{ id = \"onset.pd\", reason = \"ours\" }]\n",
      "i.toml"));
  ASSERT_EQ(inline_form.paper.expected_failures.size(), 1u);
  EXPECT_EQ(inline_form.paper.expected_failures[0].id, "onset.pd");

  EXPECT_EQ(error_of(minimal + claims + "[[paper.expected_failures]]\nid = \"pd-period-2\"\nreason = \"x\"\n"),
            "FILE:9:6: paper.expected_failures[0].id must be the id of a check of the study's claims (onset.pd, "
            "delay) (got \"pd-period-2\")");
  EXPECT_EQ(error_of(minimal + claims + "[[paper.expected_failures]]\nid = \"delay\"\n"),
            "FILE:8:1: paper.expected_failures[0].reason must be set (an expected failure needs id (a check of the "
            "study's claims) and reason)");
  EXPECT_EQ(error_of(minimal + claims +
                     "[[paper.expected_failures]]\nid = \"delay\"\nreason = \"x\"\n"
                     "[[paper.expected_failures]]\nid = \"delay\"\nreason = \"y\"\n"),
            "FILE:12:6: paper.expected_failures[1].id must be distinct from the ids before it (got \"delay\")");
  // A study without claims has no check to expect a failure of.
  EXPECT_NE(error_of(minimal + "[[paper.expected_failures]]\nid = \"delay\"\nreason = \"x\"\n")
                .find("paper.expected_failures[0].id must be the id of a check"),
            std::string::npos);
}

TEST_F(StudyFile, MinimalStudyTakesEveryDefault) {
  const Study s = load_study(write(minimal, "tiny.toml"));
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.title, "tiny");
  EXPECT_EQ(s.text, minimal);
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].label, "PD");
  EXPECT_TRUE(s.controllers[0].calibrated);
  EXPECT_DOUBLE_EQ(s.rotor.U, 0.2);
  EXPECT_DOUBLE_EQ(s.rotor.saturation.i_max, 3.0);
  EXPECT_EQ(s.simulation.transient_periods, 1000);
  EXPECT_EQ(s.simulation.samples_per_period, 64);
  EXPECT_EQ(s.simulation.solver.steps_per_period, 800);
  EXPECT_EQ(s.restart, ChainStart::continuation);
  EXPECT_EQ(s.sweep.section_points, s.simulation.section_points);
  EXPECT_DOUBLE_EQ(s.sweep.onset_tol, 1e-4);
  EXPECT_EQ(s.detail.speeds, std::vector<double>{0.55});
  EXPECT_EQ(s.detail.spectrum_periods, 128);
  EXPECT_EQ(s.figures.preset, Preset::screen);
  EXPECT_EQ(s.figures.dpi, 200);
  EXPECT_EQ(s.figures.formats, (std::vector<std::string>{"png", "svg"}));
  EXPECT_EQ(s.figures.poincare_plane, PoincarePlane::x_y);
  EXPECT_TRUE(s.figures.wants(FigureKind::regimes));
  EXPECT_EQ(s.stability.mathieu_omega_count, 160);
  EXPECT_EQ(s.stability.mathieu_P2_count, 60);
  EXPECT_TRUE(s.paper.onset.empty());
  EXPECT_FALSE(s.paper.delay.has_value());
  EXPECT_EQ(s.jobs, 0);
}

TEST_F(StudyFile, TablesAndKeysReadIntoTheirFields) {
  const Study s = load_study(write(minimal + R"(
[model]
U = 1
[model.saturation]
enabled = true
i_max = 2.5
[simulation]
initial_state = [0.1, -0.2, 0, 0.5]
method = "rk4"
restart = "rest"
tolerance = 1e-6
[sweep]
from = 0.2
to = 1
count = 5
directions = ["down", "up"]
[figures]
formats = ["pdf"]
include = ["orbit"]
poincare_plane = "x-xdot"
[stability]
mathieu_grid = [20, 10]
floquet = false
)"));
  EXPECT_DOUBLE_EQ(s.rotor.U, 1.0);  // an integer where a float is expected
  EXPECT_TRUE(s.rotor.saturation.enabled);
  EXPECT_DOUBLE_EQ(s.rotor.saturation.i_max, 2.5);
  EXPECT_EQ(s.simulation.initial_state, State(0.1, -0.2, 0.0, 0.5));
  EXPECT_EQ(s.simulation.solver.method, Method::rk4);
  EXPECT_EQ(s.restart, ChainStart::initial_state);
  EXPECT_DOUBLE_EQ(s.simulation.solver.atol, 1e-8);
  EXPECT_EQ(s.sweep.omegas(), (std::vector<double>{0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
  EXPECT_EQ(s.sweep.directions, (std::vector<Direction>{Direction::down, Direction::up}));
  EXPECT_TRUE(s.figures.wants_format("pdf"));
  EXPECT_FALSE(s.figures.wants(FigureKind::cascade));
  EXPECT_EQ(s.figures.poincare_plane, PoincarePlane::x_xdot);
  EXPECT_EQ(s.stability.mathieu_omega_count, 20);
  EXPECT_EQ(s.stability.mathieu_P2_count, 10);
  EXPECT_FALSE(s.stability.floquet);
}

TEST_F(StudyFile, ControllersKeepFileOrder) {
  const Study s = load_study(write(R"([controller.zeta]
kind = "tvs"
P1 = 1.8
P2 = -0.05
d = 0.045
calibrated = false
[controller.alpha]
kind = "pd"
p = 1.3
d = 0
label = "Plain PD"
)"));
  ASSERT_EQ(s.controllers.size(), 2u);
  EXPECT_EQ(s.controllers[0].name, "zeta");
  EXPECT_EQ(s.controllers[0].label, "ZETA");
  EXPECT_FALSE(s.controllers[0].calibrated);
  EXPECT_EQ(s.controllers[1].label, "Plain PD");
}

TEST_F(StudyFile, APaperFigureSetWithoutItsZoomWindowOrThePaperFiguresIsRefused) {
  const std::string figure = "[[paper.figures]]\nnumber = \"3\"\nshows = \"bifurcation\"\ncontroller = \"pd\"\n";
  const std::string no_window = error_of(minimal + "[figures]\npaper_set = true\n" + figure);
  EXPECT_TRUE(no_window.starts_with("FILE:")) << no_window;
  EXPECT_NE(no_window.find("figures.windows must be set"), std::string::npos) << no_window;
  const std::string no_figures = error_of(minimal + "[figures]\npaper_set = true\nwindows = [[0.38, 0.8]]\n");
  EXPECT_TRUE(no_figures.starts_with("FILE:6:")) << no_figures;
  EXPECT_NE(no_figures.find("paper.figures is missing"), std::string::npos) << no_figures;
  const Study s = load_study(write(minimal + "[figures]\npaper_set = true\nwindows = [[0.38, 0.8]]\n" + figure));
  EXPECT_TRUE(s.figures.paper_set);
  EXPECT_TRUE(load_study(reports_dir / "paper.toml").figures.paper_set);
}

TEST_F(StudyFile, OutOfRangeValueNamesFileLineAndColumn) {
  EXPECT_EQ(error_of(minimal + "[sweep]\ncount = 0\n"), "FILE:6:9: sweep.count must be in [2, 100000] (got 0)");
  EXPECT_EQ(error_of(minimal + "[simulation]\ntolerance = 0.01\n"),
            "FILE:6:13: simulation.tolerance must be in [1e-13, 0.001] (got 0.01)");
  EXPECT_EQ(error_of(minimal + "[figures]\ndpi = 20\n"), "FILE:6:7: figures.dpi must be in [50, 1200] (got 20)");
  EXPECT_EQ(error_of(minimal + "[simulation]\nsettle_tol = -1e-9\n"),
            "FILE:6:14: simulation.settle_tol must be > 0 (got -1e-09)");
  EXPECT_EQ(error_of(minimal + "[simulation]\nsettle_cloud_tol = 0.1\n"),
            "FILE:6:20: simulation.settle_cloud_tol must be in [0, 0.1) (got 0.1)");
  EXPECT_EQ(error_of(minimal + "[simulation]\nsettle_cloud_tol = -1e-3\n"),
            "FILE:6:20: simulation.settle_cloud_tol must be in [0, 0.1) (got -0.001)");
  EXPECT_EQ(error_of(minimal + "[simulation]\nsamples_per_period = 4\n"),
            "FILE:6:22: simulation.samples_per_period must be in [8, 4096] (got 4)");
  EXPECT_EQ(error_of(minimal + "[model]\nU = nan\n"), "FILE:6:5: model.U must be finite (got nan)");
}

TEST_F(StudyFile, ArrayElementsAreReportedAtTheirOwnColumn) {
  EXPECT_EQ(error_of(minimal + "[simulation]\ninitial_state = [0, 1.5, 0, 0]\n"),
            "FILE:6:21: simulation.initial_state[1] must be in (-1, 1) (got 1.5)");
  EXPECT_EQ(error_of(minimal + "[simulation]\ninitial_state = [0, 0]\n"),
            "FILE:6:17: simulation.initial_state must be an array of 4 numbers [x, y, x', y'] (got [0, 0])");
  EXPECT_EQ(error_of(minimal + "[figures]\nformats = [\"png\", \"jpg\"]\n"),
            "FILE:6:19: figures.formats[1] must be one of \"png\", \"svg\", \"pdf\" (got \"jpg\")");
  EXPECT_EQ(error_of(minimal + "[sweep]\ndirections = [\"up\", \"up\"]\n"),
            "FILE:6:21: sweep.directions[1] must be distinct from the items before it (got \"up\")");
  EXPECT_EQ(error_of(minimal + "[detail]\nspeeds = [0.55, 0]\n"),
            "FILE:6:17: detail.speeds[1] must be in [0.001, 1000] (got 0)");
}

TEST_F(StudyFile, UnknownKeysAreErrorsWherever) {
  EXPECT_EQ(error_of(minimal + "[model]\nUu = 0.2\n"), "FILE:6:1: unknown key model.Uu (did you mean model.U?)");
  EXPECT_EQ(error_of(minimal + "[simulaton]\nsection_points = 3\n"),
            "FILE:5:2: unknown key simulaton (did you mean simulation?)");
  EXPECT_EQ(error_of(minimal + "[sweep]\ncount = 4\nspeed_range = [0, 1]\n"),
            "FILE:7:1: unknown key sweep.speed_range ([sweep] takes from, to, count, directions, section_points, "
            "onset_tol)");
  EXPECT_EQ(error_of("[controller.pd]\nkind = \"pd\"\np = 1.3\nd = 0.1\ngain = 2\n"),
            "FILE:5:1: unknown key controller.pd.gain ([controller.pd] takes kind, label, calibrated, p, d, P1, P2)");
  // The first unknown key in the file is the one reported.
  EXPECT_EQ(error_of("zzz = 1\naaa = 2\n" + minimal),
            "FILE:1:1: unknown key zzz (a study takes title, description, "
            "report, model, controller, comparison, simulation, sweep, detail, figures, "
            "stability, paper, map, attractors, runup, drop, units, standards)");
}

TEST_F(StudyFile, WrongTypesAreErrors) {
  EXPECT_EQ(error_of(minimal + "[model]\nKc = \"0.2\"\n"), "FILE:6:6: model.Kc must be a number (got \"0.2\")");
  EXPECT_EQ(error_of(minimal + "[sweep]\ncount = 20.0\n"), "FILE:6:9: sweep.count must be an integer (got 20.0)");
  EXPECT_EQ(error_of(minimal + "[stability]\nfloquet = 1\n"),
            "FILE:6:11: stability.floquet must be true or false (got 1)");
  EXPECT_EQ(error_of("model = 3\n" + minimal), "FILE:1:9: model must be a table (got 3)");
  EXPECT_EQ(error_of(minimal + "[model]\nU = 1979-05-27\n"), "FILE:6:5: model.U must be a number (got 1979-05-27)");
  EXPECT_EQ(error_of("title = 3\n" + minimal), "FILE:1:9: title must be a string (got 3)");
  EXPECT_EQ(error_of(minimal + "[simulation]\nmethod = \"rk45\"\n"),
            "FILE:6:10: simulation.method must be one of \"dopri5\", \"dop853\", \"rk4\" (got \"rk45\")");
  EXPECT_EQ(load_study(write(minimal + "[simulation]\nmethod = \"dop853\"\n")).simulation.solver.method,
            Method::dop853);
}

TEST_F(StudyFile, CrossKeyChecksPointAtTheKeyGiven) {
  EXPECT_EQ(error_of(minimal + "[sweep]\nfrom = 1.0\nto = 0.5\n"),
            "FILE:7:6: sweep.to must be > sweep.from = 1 (got 0.5)");
  EXPECT_EQ(error_of(minimal + "[sweep]\nfrom = 2.5\n"), "FILE:6:8: sweep.from must be < sweep.to = 2 (got 2.5)");
  EXPECT_EQ(error_of(minimal + "[simulation]\ntransient_periods = 10\nmin_transient_periods = 20\n"),
            "FILE:7:25: simulation.min_transient_periods must be ≤ simulation.transient_periods = 10 (got 20)");
}

TEST_F(StudyFile, MalformedTomlReportsTheParserPosition) {
  EXPECT_EQ(error_of(minimal + "[sweep]\ncount = [1,\n"),
            "FILE:6:13: Error while parsing array: encountered end-of-file");
  EXPECT_EQ(error_of(minimal + minimal),
            "FILE:5:1: Error while parsing table header: cannot redefine existing "
            "table 'controller.pd'");
}

TEST_F(StudyFile, MissingFileIsAnError) {
  const fs::path path = dir_ / "absent.toml";
  try {
    load_study(path);
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot read study file (no such file)");
  }
}

TEST_F(StudyFile, ControllerTablesAreChecked) {
  EXPECT_EQ(error_of("title = \"none\"\n"), "FILE: a study needs at least one [controller.NAME] table (got none)");
  EXPECT_EQ(error_of("[controller.pd]\nkind = \"lqr\"\n"),
            "FILE:2:8: controller.pd.kind must be one of \"pd\", \"tvs\" (got \"lqr\")");
  EXPECT_EQ(error_of("[controller.pd]\np = 1.3\n"), "FILE:1:1: controller.pd.kind must be set (\"pd\" or \"tvs\")");
  EXPECT_EQ(error_of("[controller.pd]\nkind = \"pd\"\np = 1.3\nP1 = 1.8\nd = 0.1\n"),
            "FILE:4:6: controller.pd.P1 does not belong to this controller (a \"pd\" controller takes p and d)");
  EXPECT_EQ(error_of("[controller.tvs]\nkind = \"tvs\"\nP1 = 1.8\nd = 0.1\n"),
            "FILE:1:1: controller.tvs.P2 must be set (a \"tvs\" controller takes P1, P2 and d)");
  EXPECT_EQ(error_of("[controller.PD]\nkind = \"pd\"\np = 1.3\nd = 0.1\n"),
            "FILE:1:13: controller name \"PD\" must be lowercase letters, digits and '-', starting with a letter, "
            "and not \"compare\"");
  EXPECT_EQ(error_of(minimal + "[controller.other]\nkind = \"pd\"\np = 1.3\nd = 0.1\nlabel = \"PD\"\n"),
            "FILE:9:9: controller.other.label must differ from controller.pd's label (got \"PD\")");
}

TEST_F(StudyFile, ControllerNamesThatMakeFigureNamesCollideAreRejected) {
  // "pd" + full-spectrum and "pd-full" + spectrum would both write pd-full-spectrum-<Ω>.*
  EXPECT_EQ(error_of(minimal + "[controller.pd-full]\nkind = \"pd\"\np = 1.3\nd = 0.1\n"),
            "FILE:5:1: controller name \"pd-full\" must not make figure names ambiguous: it and controller \"pd\" "
            "would both write \"pd-full-spectrum[-Ω].*\"; rename one of them");
  EXPECT_EQ(error_of(minimal + "[controller.compare-full]\nkind = \"pd\"\np = 1.3\nd = 0.1\n"),
            "FILE:5:1: controller name \"compare-full\" must not make figure names ambiguous: it and the comparison "
            "figures would both write \"compare-full-spectrum[-Ω].*\"; rename one of them");
  // The same through an override, which creates the controller.
  EXPECT_NE(error_of(minimal, {"controller.pd-full={kind=\"pd\", p=1.3, d=0.1}"}).find("controller name \"pd-full\""),
            std::string::npos);
  EXPECT_EQ(error_of(minimal + "[controller.pd-fast]\nkind = \"pd\"\np = 1.3\nd = 0.1\n"), "no error");
}

TEST_F(StudyFile, PhysicallyInvalidParametersAreReportedAtTheirLine) {
  EXPECT_EQ(error_of("[controller.pd]\nkind = \"pd\"\np = 1.0\nd = 0.045\n"),
            "FILE:3:5: controller.pd.p must be > 1 + alpha/2 = 1.075000 (otherwise the centred rotor is statically "
            "unstable) (got 1.0)");
  EXPECT_EQ(error_of("[controller.t]\nkind = \"tvs\"\nP1 = 1.8\nP2 = 2\nd = 0.045\n"),
            "FILE:4:6: controller.t.P2 must be smaller in magnitude than P1 (Kp(τ) must stay > 0) (got 2)");
  EXPECT_EQ(error_of(minimal + "[model]\nclearance = 1.5\n"), "FILE:6:13: model.clearance must be in (0, 1) (got 1.5)");
  EXPECT_EQ(error_of(minimal + "[model.saturation]\nenabled = true\ni_max = 0.5\n"),
            "FILE:7:9: model.saturation.i_max must be > 1 (the bias current) (got 0.5)");
}

TEST_F(StudyFile, PaperClaimsMustNameControllersAndClasses) {
  EXPECT_EQ(error_of(minimal + "[paper]\nonset = { pd = 0.42, tvs = 0.7 }\n"),
            "FILE:6:22: paper.onset.tvs must name a controller of the study (pd) (got \"tvs\")");
  EXPECT_EQ(
      error_of(minimal + "[[paper.intervals]]\ncontroller = \"tvs\"\nfrom = 0.1\nto = 0.7\nclass = \"period-1\"\n"),
      "FILE:6:14: paper.intervals[0].controller must be a controller of the study (pd) (got \"tvs\")");
  EXPECT_EQ(
      error_of(minimal + "[[paper.intervals]]\ncontroller = \"pd\"\nfrom = 0.1\nto = 0.7\nclass = \"period-0\"\n"),
      "FILE:9:9: paper.intervals[0].class must be one of \"period-n\" (n ≥ 1), \"synchronous\", "
      "\"quasi-periodic\", \"chaotic\", \"struck-stator\" (got \"period-0\")");
  EXPECT_EQ(error_of(minimal + "[[paper.intervals]]\ncontroller = \"pd\"\nfrom = 0.5\nto = 0.4\nclass = \"chaotic\"\n"),
            "FILE:8:6: paper.intervals[0].to must be > 0.5 (got 0.4)");
  EXPECT_EQ(error_of(minimal + "[[paper.intervals]]\ncontroller = \"pd\"\nfrom = 0.5\nclass = \"chaotic\"\n"),
            "FILE:5:1: paper.intervals[0].to must be set (an interval needs controller, from, to and class)");
}

TEST_F(StudyFile, OverridesApplyBeforeValidation) {
  const fs::path path =
      write(minimal + "[controller.tvs]\nkind = \"tvs\"\nP1 = 1.8\nP2 = 0.05\nd = 0.045\n[sweep]\nfrom = 0.2\n");
  const std::vector<std::string> overrides{"model.U=0.25",           "simulation.initial_state=[0.1,0,0,0]",
                                           "controller.tvs.P2=0.08", "figures.formats=[\"png\"]",
                                           "sweep.count=20",         "figures.preset=journal-page"};
  const Study s = load_study(path, overrides);
  EXPECT_DOUBLE_EQ(s.rotor.U, 0.25);
  EXPECT_EQ(s.simulation.initial_state, State(0.1, 0.0, 0.0, 0.0));  // [simulation] absent from the file
  EXPECT_DOUBLE_EQ(s.find_controller("tvs")->gains.P2, 0.08);
  EXPECT_EQ(s.figures.formats, std::vector<std::string>{"png"});
  EXPECT_EQ(s.sweep.count, 20);  // [sweep] present, count absent
  EXPECT_DOUBLE_EQ(s.sweep.from, 0.2);
  EXPECT_EQ(s.figures.preset, Preset::journal_page);  // a bare word is a string
  EXPECT_EQ(s.overrides, overrides);
  EXPECT_EQ(s.text.find("0.25"), std::string::npos);  // the verbatim text is the file's
}

TEST_F(StudyFile, BadOverridesNameTheOverride) {
  EXPECT_EQ(error_of(minimal, {"model.U=abc"}), "--set model.U=abc: model.U must be a number (got \"abc\")");
  EXPECT_EQ(error_of(minimal, {"sweep.count=1"}), "--set sweep.count=1: sweep.count must be in [2, 100000] (got 1)");
  EXPECT_EQ(error_of(minimal, {"model.Uu=1"}), "--set model.Uu=1: unknown key model.Uu (did you mean model.U?)");
  EXPECT_EQ(error_of(minimal, {"modle.U=1"}), "--set modle.U=1: unknown key modle (did you mean model?)");
  EXPECT_EQ(error_of(minimal, {"controller.pd.p=1.0"}),
            "--set controller.pd.p=1.0: controller.pd.p must be > 1 + alpha/2 = 1.075000 (otherwise the centred "
            "rotor is statically unstable) (got 1.0)");
  EXPECT_EQ(error_of(minimal, {"model.U"}), "--set model.U: an override must read KEY=VALUE (e.g. model.U=0.25)");
  EXPECT_EQ(error_of(minimal, {"model..U=1"}),
            "--set model..U=1: KEY must be a dotted study key such as model.U (got \"model..U\")");
  EXPECT_EQ(error_of(minimal, {"simulation.initial_state=[0,"}),
            "--set simulation.initial_state=[0,: simulation.initial_state must be a TOML value (got [0,: Error while "
            "parsing array: encountered end-of-file)");
  EXPECT_EQ(error_of(minimal + "[model]\nU = 0.2\n", {"model.U.x=1"}),
            "--set model.U.x=1: model.U must be a table to set model.U.x (got 0.2)");
  // An override is checked even when a file error would come later.
  EXPECT_EQ(error_of(minimal + "[sweep]\ncount = 5\n", {"sweep.count=0"}),
            "--set sweep.count=0: sweep.count must be in [2, 100000] (got 0)");
}

TEST_F(StudyFile, StudyErrorCarriesWhereAndKey) {
  try {
    load_study(write(minimal + "[sweep]\ncount = 0\n"));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_EQ(e.key(), "sweep.count");
    EXPECT_TRUE(e.where().ends_with("x.toml:6:9"));
  }
}

TEST(SweepSpec, OmegasRunExactlyFromTheFirstToTheLastSpeed) {
  SweepSpec s;
  s.from = 0.1;
  s.to = 2.0;
  s.count = 1000;
  const std::vector<double> w = s.omegas();
  ASSERT_EQ(w.size(), 1000u);
  EXPECT_EQ(w.front(), 0.1);
  EXPECT_EQ(w.back(), 2.0);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_GT(w[i], w[i - 1]);
  EXPECT_NEAR(w[1] - w[0], 1.9 / 999, 1e-15);
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

TEST(StudyFigures, SizeOverridesThePresetAndIsChecked) {
  const Study s = load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml", {"figures.size=[400, 300]"});
  EXPECT_EQ(s.figures.width_pt, 400);
  EXPECT_EQ(s.figures.height_pt, 300);
  EXPECT_EQ(load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml").figures.width_pt, 0);
  try {
    load_study(std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml", {"figures.size=[400, 10]"});
    FAIL() << "a 10 pt high figure must be rejected";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("figures.size[1]"), std::string::npos) << e.what();
  }
}

TEST_F(StudyFile, MapDirectionIsParsedOnceAndBothIsUpThenDown) {
  const auto directions_of = [this](const std::string& direction) {
    const std::string map = "[[map]]\ncontroller = \"pd\"\nparam = \"controller.pd.p=1.2:1.8:2\"\n" + direction;
    return load_study(write(minimal + map, "map.toml")).maps.at(0).directions;
  };
  EXPECT_EQ(directions_of(""), std::nullopt);  // the study's sweep.directions
  EXPECT_EQ(directions_of("direction = \"down\"\n"), (std::vector<Direction>{Direction::down}));
  EXPECT_EQ(directions_of("direction = \"both\"\n"), (std::vector<Direction>{Direction::up, Direction::down}));
}

TEST_F(StudyFile, FiguresIncludeNamesTheKindsAsTheFigureFilesDo) {
  // [figures] include = ["full-spectrum", "bifurcation-y"] asks for those two kinds, by their file names.
  const Study s =
      load_study(write(minimal + "[figures]\ninclude = [\"full-spectrum\", \"bifurcation-y\"]\n", "include.toml"));
  EXPECT_EQ(s.figures.include, (std::vector<FigureKind>{FigureKind::full_spectrum, FigureKind::bifurcation_y}));
  EXPECT_TRUE(s.figures.wants(FigureKind::full_spectrum));
  EXPECT_FALSE(s.figures.wants(FigureKind::spectrum));
}

// [attractors]: absent, no census; present, its defaults (the clearance as position radius, the sweep's range,
// at most 200 speeds); each bound refused at file:line:column with key and value.
TEST_F(StudyFile, AttractorsTableReadsItsDefaultsAndRefusesBadValues) {
  EXPECT_FALSE(load_study(write(minimal)).attractors.enabled);
  const Study s = load_study(write(minimal + "[model]\nclearance = 0.4\n[sweep]\ncount = 300\n[attractors]\n"));
  EXPECT_TRUE(s.attractors.enabled);
  EXPECT_EQ(s.attractors.census.starts, 64);
  EXPECT_EQ(s.attractors.census.position_radius, 0.4);
  EXPECT_EQ(s.attractors.census.velocity_bound, 0.5);
  ASSERT_EQ(s.attractors.speeds.size(), 200u);
  EXPECT_EQ(s.attractors.speeds.front(), 0.1);
  EXPECT_EQ(s.attractors.speeds.back(), 2.0);
  const Study listed = load_study(write(minimal + "[attractors]\nspeeds = [0.4, 1.9]\nstarts = 8\n"));
  EXPECT_EQ(listed.attractors.speeds, (std::vector<double>{0.4, 1.9}));
  EXPECT_EQ(listed.attractors.census.starts, 8);
  EXPECT_EQ(error_of(minimal + "[attractors]\nstarts = 0\n"),
            "FILE:6:10: attractors.starts must be in [1, 4096] (got 0)");
  EXPECT_EQ(error_of(minimal + "[attractors]\nstarts = 4097\n"),
            "FILE:6:10: attractors.starts must be in [1, 4096] (got 4097)");
  EXPECT_NE(error_of(minimal + "[attractors]\nvelocity_bound = 0\n").find("attractors.velocity_bound must be"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nmatch_tol = 0\n").find("attractors.match_tol must be"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nposition_radius = 0.98\n").find("(got 0.98)"), std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nspeeds = [0.4, 2.5]\n").find("attractors.speeds[1] must be in [0.1, 2]"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nspeeds = [0.4, 0.3]\n").find("above the speed before it"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nfrom = 0.05\n").find("attractors.from must be in [0.1, 2]"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\nspeeds = [0.4]\ncount = 3\n").find("one or the other"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[attractors]\ncontact_limit = 1.5\n").find("attractors.contact_limit"),
            std::string::npos);
}

}  // namespace
}  // namespace whirl
