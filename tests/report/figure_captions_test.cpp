#include "report/figure_captions.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace whirl {
namespace {

const std::string params = "U = 0.2, Kc = 0.2, μ = 0.3, W = 0, c = 0.5, α = 0.15; PD p = 1.255, d = 0.045";

SweepFacts pd_sweep() {
  SweepFacts s;
  s.label = "PD";
  s.direction = Direction::up;
  s.speeds = 60;
  s.section_points = 64;
  s.params = params;
  return s;
}

TEST(FigureCaptions, BifurcationCaptionNamesTheOnsetAndTheContinuedBranchOnlyWhenThereAreSome) {
  SweepFacts s = pd_sweep();
  EXPECT_EQ(bifurcation_caption(s, SectionCoordinate::x),
            "PD: stroboscopic section x(τ_k), τ_k = 2πk/Ω, against Ω (60 speeds, upward continuation sweep, 64 "
            "section points per speed after the transient), coloured by response class. " +
                params + ".");
  s.onset = 0.43125;
  s.continued = true;
  EXPECT_EQ(bifurcation_caption(s, SectionCoordinate::y),
            "PD: stroboscopic section y(τ_k), τ_k = 2πk/Ω, against Ω (60 speeds, upward continuation sweep, 64 "
            "section points per speed after the transient), coloured by response class; dotted line: onset of "
            "non-synchronous response at Ω = 0.4313; lines: the period-1 orbit continued by pseudo-arclength, solid "
            "where stable, dashed where unstable. " +
                params + ".");
  s.doubled = true;
  EXPECT_NE(bifurcation_caption(s, SectionCoordinate::x)
                .find(", and the period-2 branch off its period doubling (dash-dot stable, "
                      "dotted unstable). "),
            std::string::npos);
}

TEST(FigureCaptions, MultipliersCaptionSaysWhetherTheBranchGoesOnPastTheOnset) {
  SweepFacts s = pd_sweep();
  s.direction = Direction::down;
  const std::string plain = multipliers_caption(s);
  EXPECT_EQ(plain,
            "PD: largest |Floquet multiplier| of the Newton-refined period-n orbit at each speed of the downward "
            "sweep (gaps: no stable periodic orbit). " +
                params + ".");
  s.continued = true;  // the pass ran but found no branch points: nothing to continue
  EXPECT_EQ(multipliers_caption(s), plain);
  s.continued_points = true;
  EXPECT_NE(multipliers_caption(s).find("; continued past the onset along the period-1 branch by pseudo-arclength, "
                                        "through |μ| = 1 at the bifurcation. "),
            std::string::npos);
}

TEST(FigureCaptions, DetailCaptionsEndWithTheSpeedClassAndTransient) {
  DetailFacts d{"PD", 0.44, {ResponseKind::quasi_periodic}, 1000, params, std::nullopt};
  const std::string tail =
      "PD at Ω = 0.44 (quasi-periodic), after 1000 transient periods from the initial state; " + params + ".";
  EXPECT_EQ(poincare_caption(d, 256, PoincarePlane::x_y),
            "Poincaré map: 256 stroboscopic section points (x, y) at τ_k = 2πk/Ω. " + tail);
  EXPECT_EQ(
      poincare_caption(d, 8, PoincarePlane::both),
      "Poincaré map: 8 stroboscopic section points (a) (x, y) and (b) (x, x′), x′ = dx/dτ at τ_k = 2πk/Ω. " + tail);
  EXPECT_EQ(orbit_caption(d, 64),
            "Whirl orbit y against x over the last 64 forcing periods, with the auxiliary-bearing clearance circle "
            "r = c and the pole face r = 1; dots: section points. " +
                tail);
  EXPECT_EQ(spectrum_caption(d, 128),
            "Power spectrum of x(τ) (Hann window, 128 forcing periods, one-sided power in dB of the mean square) "
            "against ω/ω_n; peaks labelled as multiples of Ω. " +
                tail);
  EXPECT_EQ(full_spectrum_caption(d),
            "Full spectrum of x + i·y: forward whirl at positive, backward whirl at negative ω/ω_n. " + tail);
  // With the study's units the speed has its rpm beside it: Ω = 0.44 at ω_n = √1e5 rad/s is 1,329 rpm.
  d.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  EXPECT_NE(orbit_caption(d, 64).find("PD at Ω = 0.44 (1,329 rpm) (quasi-periodic)"), std::string::npos)
      << orbit_caption(d, 64);
}

TEST(FigureCaptions, StrikeCaptionsSayFromWhereTheOrbitIsDrawn) {
  StrikeFacts s{"TVS", 0.7, 123.456, 0, "P", std::nullopt};
  const std::string tail =
      "TVS at Ω = 0.7, started from the initial state; the run meets the strike test (|x| or |y| ≥ 0.98, the rotor "
      "on the pole face) at τ = 123.46, so there is no steady orbit, spectrum or Poincaré map. P.";
  EXPECT_EQ(strike_radius_caption(s),
            "Orbit radius r(τ) and max(|x|, |y|) from the initial state at τ = 0 against the clearance c and the "
            "strike level 0.98; dashed vertical: the strike time. " +
                tail);
  s.periods_skipped = 40;
  EXPECT_EQ(strike_orbit_caption(s),
            "Whirl orbit y against x over the last forcing periods before the strike (40 earlier periods not drawn) "
            "up to the strike, with the auxiliary-bearing clearance circle r = c and the pole face r = 1; dot: the "
            "last sample before the strike. " +
                tail);
  EXPECT_EQ(
      undrawn_detail_note("TVS", 0.7, {ResponseKind::struck_stator}, "|x| reached 0.98", true),
      "TVS at Ω = 0.7: struck-stator (|x| reached 0.98); no steady orbit, spectrum or Poincaré map to draw: the orbit "
      "up to the strike and r(τ) show what happens instead.");
  EXPECT_EQ(undrawn_detail_note("TVS", 0.7, {ResponseKind::diverged}, "non-finite state", false),
            "TVS at Ω = 0.7: diverged (non-finite state); no steady orbit, spectrum or Poincaré map to draw.");
  // With units: rpm beside Ω, seconds beside the strike time (τ = 123.46 is 0.390 s at ω_n = √1e5 rad/s).
  s.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  EXPECT_NE(strike_radius_caption(s).find("TVS at Ω = 0.7 (2,114 rpm), started"), std::string::npos)
      << strike_radius_caption(s);
  EXPECT_NE(strike_radius_caption(s).find("at τ = 123.46 (0.390 s), so"), std::string::npos)
      << strike_radius_caption(s);
}

TEST(FigureCaptions, NumbersInCaptionsUseTheirSpelling) {
  // Gains and steps as the study wrote them (shortest decimal); the colour step is the range over the levels.
  EXPECT_EQ(mathieu_caption("TVS", 1.5, 0.05, 0.15, 0.3),
            "TVS: stability of the linearised contact-free system (damped Mathieu equation) over Ω × P2 at P1 = 1.5, "
            "d = 0.05, α = 0.15; shaded: largest |Floquet multiplier| > 1; line: the study's P2 = 0.3.");
  EXPECT_NE(waterfall_caption("TVS", 12, 8, 80, "P")
                .find("(12 speeds continued from the upward sweep), power in 8 "
                      "levels of 10 dB;"),
            std::string::npos);
  EXPECT_NE(orbit_3d_caption("PD", 0.55, 12, "P").find("over the last 12 forcing periods at Ω = 0.55. P."),
            std::string::npos);
}

TEST(FigureCaptions, RegimeCaptionFollowsTheStudysDirections) {
  EXPECT_NE(regimes_caption({Direction::up, Direction::down}, true, "P")
                .find("(rows in study order: up then down per controller"),
            std::string::npos);
  const std::string up_only = regimes_caption({Direction::up}, false, "P");
  EXPECT_NE(up_only.find("(rows in study order: up per controller"), std::string::npos);
  EXPECT_EQ(up_only.find("the paper's stated intervals"), std::string::npos);
  EXPECT_NE(
      regimes_caption({Direction::up}, true, "P").find("; the bar above a band: the paper's stated intervals. P."),
      std::string::npos);
}

TEST(FigureCaptions, MapCaptionSaysWhatTheMathieuCheckFound) {
  MapFacts m;
  m.label = "TVS";
  m.key = "controller.tvs.P2";
  m.values = 5;
  m.value_from = 0.1;
  m.value_to = 0.5;
  m.speeds = 40;
  m.onset_tol = 0.001;
  m.gains = "P1 = 1.5, P2 = 0.3, d = 0.05";
  m.onset_lines = {{Direction::up, LineStyle::solid}, {Direction::down, LineStyle::dashed}};
  const std::string base =
      "TVS: the response class over Ω × controller.tvs.P2 (5 values 0.1–0.5, 40 speeds each, one continuation chain "
      "per value and direction); black: the rotor struck the stator; lines: the onset of non-synchronous whirl, "
      "bisected to 0.001 (solid up, dashed down)";
  EXPECT_EQ(map_caption(m), base + ". P1 = 1.5, P2 = 0.3, d = 0.05.");
  m.mathieu_checked = true;
  EXPECT_EQ(map_caption(m),
            base + "; no cell is Mathieu-unstable (contact-free, linearised). P1 = 1.5, P2 = 0.3, d = 0.05.");
  m.mathieu_unstable = true;
  m.natural_frequency = true;
  EXPECT_EQ(map_caption(m), base +
                                "; dash-dotted: the contact-free natural frequency √(gain − 1 − α/2); yellow veil: "
                                "Mathieu-unstable cells (contact-free, linearised). P1 = 1.5, P2 = 0.3, d = 0.05.");
}

TEST(FigureCaptions, ComparisonCaptionsEndWithTheRotorParameters) {
  for (const std::string& caption : {compare_bifurcation_caption("P", LineStyle::dotted), contact_caption("P"),
                                     compare_multipliers_caption("P"), cascade_caption("PD", 3, "P")})
    EXPECT_EQ(caption.substr(caption.size() - 4), ". P.") << caption;
}

// The map's onset lines are named as the figure draws them: one direction mapped, one style named.
TEST(FigureCaptions, MapCaptionNamesOnlyTheOnsetLinesDrawn) {
  MapFacts m;
  m.label = "TVS";
  m.key = "controller.tvs.P2";
  m.onset_lines = {{Direction::up, LineStyle::solid}};
  EXPECT_NE(map_caption(m).find("bisected to 0 (solid up)"), std::string::npos) << map_caption(m);
  EXPECT_EQ(map_caption(m).find("dashed"), std::string::npos) << map_caption(m);
  EXPECT_NE(compare_bifurcation_caption("P", LineStyle::dotted).find("onsets dotted"), std::string::npos);
  EXPECT_EQ(compare_bifurcation_caption("P", std::nullopt).find("onsets"), std::string::npos);
}

}  // namespace
}  // namespace whirl
