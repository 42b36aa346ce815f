#include "report/bifurcation_text.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace whirl {
namespace {

TEST(BifurcationText, TypeNamesAreForPeopleAndTheMachineNamesForFiles) {
  EXPECT_EQ(bifurcation_type_name(BifurcationType::neimark_sacker), "Neimark–Sacker");
  EXPECT_EQ(bifurcation_type_name(BifurcationType::period_doubling), "period doubling");
  EXPECT_EQ(bifurcation_type_name(BifurcationType::fold), "fold");
  EXPECT_STREQ(to_string(BifurcationType::neimark_sacker), "neimark-sacker");
  EXPECT_STREQ(to_string(BifurcationType::period_doubling), "period-doubling");
  EXPECT_STREQ(to_string(BifurcationType::fold), "fold");
}

TEST(BifurcationText, NeimarkSackerNoteGivesTheRotationNumberAndANearbyStrongResonance) {
  Bifurcation b;
  b.type = BifurcationType::neimark_sacker;
  b.angle = 3.0913071912632133;  // the quick study's PD crossing: rotation number 0.49200…
  b.strong_resonance = 2;
  EXPECT_EQ(bifurcation_note(b),
            "loses stability; rotation number 0.492; near the 1:2 strong resonance (multiplier ≈ −1)");
  b.angle = 2.0 * std::numbers::pi * 0.16917;
  b.strong_resonance = 0;
  EXPECT_EQ(bifurcation_note(b), "loses stability; rotation number 0.1692");
  b.angle = 2.0 * std::numbers::pi / 3.0;
  b.strong_resonance = 3;
  b.losing_stability = false;
  EXPECT_EQ(bifurcation_note(b),
            "regains stability; rotation number 0.3333; near the 1:3 strong resonance (multiplier ≈ e^{±2πi/3})");
  EXPECT_EQ(bifurcation_direction(b), "regains stability");
}

TEST(BifurcationText, RealCrossingsSayOnlyTheDirectionUnlessAPairJustReachedTheAxis) {
  Bifurcation b;
  b.type = BifurcationType::period_doubling;
  EXPECT_EQ(bifurcation_note(b), "loses stability");
  b.pair_met_on_axis = true;
  EXPECT_EQ(bifurcation_note(b), "loses stability; a complex pair met on the real axis just before crossing");
  Bifurcation fold;
  fold.on_unstable_part = true;
  EXPECT_EQ(bifurcation_direction(fold), "stays unstable");
  EXPECT_EQ(bifurcation_note(fold), "stays unstable; the branch turns back in Ω");
  b.on_unstable_part = true;
  EXPECT_EQ(bifurcation_note(b), "stays unstable; a further real multiplier passes −1");
}

}  // namespace
}  // namespace whirl
