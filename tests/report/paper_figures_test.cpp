#include "report/paper_figures.hpp"

#include <gtest/gtest.h>

#include "../synthetic_study.hpp"
#include "output/paper_figure_set.hpp"
#include "report/comparison.hpp"

namespace whirl {
namespace {

PaperFigure figure(const std::string& number, PaperFigureShows shows, const std::string& controller,
                   std::optional<double> omega, const std::string& cls) {
  PaperFigure f;
  f.number = number;
  f.shows = shows;
  f.controller = controller;
  f.omega = omega;
  if (!cls.empty()) f.cls = parse_response_class(cls);
  return f;
}

ClaimVerdict verdict(const std::string& controller, Verdict v) {
  ClaimVerdict c;
  c.claim.controller = controller;
  c.verdict = v;
  return c;
}

DetailResult detail(double Omega, const std::string& cls, bool struck) {
  DetailResult d;
  d.speed.Omega = Omega;
  d.speed.classification.response = parse_response_class(cls);
  if (!struck) d.speed.section = {State::Zero()};
  d.speed.end_tau = struck ? 25.61 : 0.0;
  // Three lines within 20 dB of the strongest (−10 dB), one 25 dB below it.
  d.peaks = {{0.55, -10.0, "Ω"}, {0.11, -15.0, "Ω/5"}, {0.22, -29.9, "2Ω/5"}, {1.1, -35.0, "2Ω"}};
  return d;
}

TEST(PaperFigures, ABifurcationFigureIsAnsweredByTheClaimsReadOffIt) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.paper.figures = {figure("3a", PaperFigureShows::bifurcation, "pd", std::nullopt, "")};
  const auto answer = [&](std::vector<ClaimVerdict> claims) {
    return answer_paper_figures(s.study, s.results, claims).at(0);
  };
  EXPECT_EQ(answer({verdict("pd", Verdict::reproduced), verdict("pd", Verdict::reproduced),
                    verdict("tvs", Verdict::not_found)})
                .verdict,
            Verdict::reproduced);
  const PaperFigureAnswer partly = answer({verdict("pd", Verdict::reproduced), verdict("pd", Verdict::not_found)});
  EXPECT_EQ(partly.verdict, Verdict::partly_reproduced);
  EXPECT_EQ(partly.found, "1 of the 2 regimes the paper reads off it reproduced");
  EXPECT_EQ(answer({verdict("pd", Verdict::partly_reproduced), verdict("pd", Verdict::not_found)}).verdict,
            Verdict::partly_reproduced);
  EXPECT_EQ(answer({verdict("pd", Verdict::not_found)}).verdict, Verdict::not_found);
  EXPECT_EQ(answer({verdict("tvs", Verdict::reproduced)}).verdict, Verdict::shown) << "no claim of this controller";
  EXPECT_EQ(answer({}).figure_ids,
            (std::vector<std::string>{"pd-bifurcation-x", "pd-bifurcation-y", "compare-regimes"}));
}

TEST(PaperFigures, ADetailFigureIsJudgedByOurClassAtItsSpeed) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.detail.speeds = {0.55, 0.6};
  s.study.detail.reasons = {"PD's only period-5 window", "beyond the strike band"};
  s.results.controllers[1].details = {detail(0.55, "period-5", false), detail(0.6, "struck-stator", true)};
  s.study.paper.figures = {figure("4", PaperFigureShows::orbit, "pd", 0.55, "period-5"),
                           figure("5", PaperFigureShows::spectrum, "pd", 0.55, "period-1"),
                           figure("6", PaperFigureShows::poincare, "pd", 0.55, ""),
                           figure("8", PaperFigureShows::orbit, "pd", 0.6, "period-1"),
                           figure("9", PaperFigureShows::orbit, "pd", 0.7, "period-1"),
                           figure("10", PaperFigureShows::orbit, "nobody", 0.55, "period-1")};
  const auto answers = answer_paper_figures(s.study, s.results, {});
  ASSERT_EQ(answers.size(), 5u) << "a figure of a controller the study does not have is skipped";
  EXPECT_EQ(answers[0].verdict, Verdict::reproduced);
  EXPECT_EQ(answers[0].our_class, (ResponseClass{ResponseKind::periodic, 5}));
  EXPECT_EQ(answers[0].found, "period-5, 3 spectral lines within 20 dB of the strongest");
  EXPECT_EQ(answers[0].figure_ids, (std::vector<std::string>{"pd-orbit-0.55", "pd-orbit-3d-0.55"}));
  EXPECT_EQ(answers[0].reason, "PD's only period-5 window");
  EXPECT_EQ(answers[0].label, "PD");
  EXPECT_EQ(answers[1].verdict, Verdict::not_found);
  EXPECT_EQ(answers[1].figure_ids, (std::vector<std::string>{"pd-spectrum-0.55", "pd-full-spectrum-0.55"}));
  EXPECT_EQ(answers[2].verdict, Verdict::shown) << "the paper claims no class for it";
  EXPECT_EQ(answers[2].figure_ids, std::vector<std::string>{"pd-poincare-0.55"});
  const PaperFigureAnswer& struck = answers[3];
  EXPECT_EQ(struck.verdict, Verdict::not_found);
  ASSERT_TRUE(struck.strike_tau.has_value());
  EXPECT_DOUBLE_EQ(*struck.strike_tau, 25.61);
  EXPECT_EQ(struck.figure_ids, (std::vector<std::string>{"pd-orbit-0.6", "pd-radius-0.6"}));
  EXPECT_EQ(struck.found.substr(0, 26), "struck-stator at τ = 25.6");
  EXPECT_EQ(struck.reason, "beyond the strike band");
  EXPECT_EQ(answers[4].verdict, Verdict::not_found);
  EXPECT_EQ(answers[4].found, "no detail run at this speed");
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// Issue 30: Figs 4–6 show PD's period-5 at Ω = 0.55, where ours strikes the stator; PD's period-5 at 0.475 is
// the real counterpart, and each of those figures is linked to the figure of its kind there.
TEST(PaperFigures, AFigureOursDoesNotReproduceIsAlsoAnsweredWhereOursShowsThePapersClass) {
  synthetic::Synthetic s = synthetic::synthetic();
  ControllerResults* pd = nullptr;
  for (ControllerResults& r : s.results.controllers)
    if (r.spec.name == "pd") pd = &r;
  ASSERT_TRUE(pd);
  pd->details = {detail(0.55, "struck-stator", true), detail(0.44, "quasi-periodic", false),
                 detail(0.475, "period-5", false), detail(0.9, "period-5", false)};
  s.study.paper.figures = {figure("4", PaperFigureShows::orbit, "pd", 0.55, "period-5"),
                           figure("5", PaperFigureShows::spectrum, "pd", 0.55, "period-5"),
                           figure("6", PaperFigureShows::poincare, "pd", 0.55, "period-5")};
  const auto answers = answer_paper_figures(s.study, s.results, {});
  ASSERT_EQ(answers.size(), 3u);
  for (const PaperFigureAnswer& a : answers) {
    EXPECT_EQ(a.verdict, Verdict::not_found);
    ASSERT_TRUE(a.also_omega);
    EXPECT_DOUBLE_EQ(*a.also_omega, 0.475);  // the nearest period-5 speed, not 0.9
  }
  EXPECT_EQ(answers[0].also_ids, (std::vector<std::string>{"pd-orbit-0.475"}));
  EXPECT_EQ(answers[1].also_ids, (std::vector<std::string>{"pd-spectrum-0.475", "pd-full-spectrum-0.475"}));
  EXPECT_EQ(answers[2].also_ids, (std::vector<std::string>{"pd-poincare-0.475"}));
  // Reproduced where the paper says: nothing else to link.
  s.study.paper.figures = {figure("4", PaperFigureShows::orbit, "pd", 0.475, "period-5")};
  EXPECT_FALSE(answer_paper_figures(s.study, s.results, {}).at(0).also_omega);
}

TEST(PaperFigureSet, FilesAreNamedAfterThePaperFigureAndLetteredWhenSeveral) {
  PaperFigureAnswer bifurcation;
  bifurcation.figure = figure("3a–c", PaperFigureShows::bifurcation, "pd", std::nullopt, "");
  bifurcation.figure_ids = {"pd-bifurcation-x", "pd-bifurcation-y", "compare-regimes"};
  PaperFigureAnswer spectrum;
  spectrum.figure = figure("5", PaperFigureShows::spectrum, "pd", 0.55, "period-5");
  spectrum.figure_ids = {"pd-orbit-0.55", "pd-radius-0.55"};
  spectrum.also_ids = {"pd-spectrum-0.475"};
  PaperFigureAnswer orbit;
  orbit.figure = figure("8", PaperFigureShows::orbit, "tvs", 0.55, "synchronous");
  orbit.figure_ids = {"tvs-orbit-0.55", "tvs-orbit-3d-0.55"};  // the 3D orbit is a raster: not in the set
  const std::vector<std::string> drawn = {"pd-bifurcation-x",  "pd-bifurcation-y", "compare-regimes",
                                          "pd-multipliers",    "pd-orbit-0.55",    "pd-radius-0.55",
                                          "pd-spectrum-0.475", "tvs-orbit-0.55"};
  const std::vector<PaperSetFile> files = paper_set_files({bifurcation, spectrum, orbit}, drawn);
  std::vector<std::string> stems;
  for (const PaperSetFile& f : files) stems.push_back(f.stem);
  // The multipliers follow a bifurcation figure; a waterfall would follow the spectrum, but none was drawn.
  EXPECT_EQ(stems,
            (std::vector<std::string>{"fig3a-pd-bifurcation-x", "fig3b-pd-bifurcation-y", "fig3c-compare-regimes",
                                      "fig3d-pd-multipliers", "fig5a-pd-orbit-0.55", "fig5b-pd-radius-0.55",
                                      "fig5c-pd-spectrum-0.475", "fig8-tvs-orbit-0.55"}));
  EXPECT_EQ(files.front().paper, "3a–c");
  EXPECT_EQ(files.back().id, "tvs-orbit-0.55");
}

}  // namespace
}  // namespace whirl
