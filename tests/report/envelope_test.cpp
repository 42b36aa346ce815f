#include "report/envelope.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

ResponseClass periodic(int n) { return {ResponseKind::periodic, n}; }
const ResponseClass struck{ResponseKind::struck_stator, 0};
const ResponseClass quasi{ResponseKind::quasi_periodic, 0};

// A chain on the grid 0.1, 0.2, … with the given classes.
ChainResult chain(Direction d, const std::vector<ResponseClass>& classes) {
  ChainResult c;
  c.spec.direction = d;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    SpeedResult s;
    s.Omega = 0.1 * (i + 1);
    s.classification.response = classes[i];
    c.speeds.push_back(s);
  }
  return c;
}

TEST(Envelope, BandsFollowTheGridRunsOfEachRegime) {
  // 0.1–0.3 synchronous, 0.4 period-2 and 0.5 quasi-periodic (one non-synchronous band), 0.6–0.8 struck, 0.9
  // synchronous.
  const auto e = direction_envelope(chain(
      Direction::up, {periodic(1), periodic(1), periodic(1), periodic(2), quasi, struck, struck, struck, periodic(1)}));
  ASSERT_EQ(e.synchronous.size(), 2u);
  EXPECT_DOUBLE_EQ(e.synchronous[0].from, 0.1);
  EXPECT_DOUBLE_EQ(e.synchronous[0].to, 0.30000000000000004);
  EXPECT_EQ(e.synchronous[1].speeds, 1);
  ASSERT_EQ(e.non_synchronous.size(), 1u);
  EXPECT_EQ(e.non_synchronous[0].speeds, 2);
  ASSERT_EQ(e.struck.size(), 1u);
  EXPECT_DOUBLE_EQ(e.struck[0].from, 0.6000000000000001);
  EXPECT_DOUBLE_EQ(e.struck[0].to, 0.8);
  // Each grid speed owns one grid step: three struck speeds are 0.3 wide, not 0.2.
  EXPECT_NEAR(e.width(Regime::struck), 0.3, 1e-12);
  EXPECT_EQ(e.widest(Regime::synchronous)->speeds, 3);
  EXPECT_EQ(e.widest(Regime::struck)->speeds, 3);
}

TEST(Envelope, DivergedCountsAsStruckAndAbsentRegimesHaveNoWidest) {
  const auto e = direction_envelope(chain(Direction::up, {periodic(1), {ResponseKind::diverged, 0}}));
  EXPECT_EQ(e.struck.size(), 1u);
  EXPECT_EQ(e.widest(Regime::non_synchronous), nullptr);
  EXPECT_EQ(e.width(Regime::non_synchronous), 0.0);
}

TEST(Envelope, HysteresisIsWhereUpAndDownSweepsDiffer) {
  const ChainResult up = chain(Direction::up, {periodic(1), struck, struck, quasi, periodic(1)});
  const ChainResult down = chain(Direction::down, {periodic(1), periodic(1), struck, periodic(1), periodic(1)});
  const auto bands = hysteresis_bands(up, down);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_DOUBLE_EQ(bands[0].from, 0.2);
  EXPECT_DOUBLE_EQ(bands[0].to, 0.2);
  EXPECT_EQ(bands[0].up, Regime::struck);
  EXPECT_EQ(bands[0].down, Regime::synchronous);
  EXPECT_DOUBLE_EQ(bands[1].from, 0.4);
  EXPECT_EQ(bands[1].up, Regime::non_synchronous);
  const auto e = controller_envelope("pd", "PD", {up, down});
  EXPECT_EQ(e.directions.size(), 2u);
  EXPECT_NE(e.direction(Direction::down), nullptr);
  EXPECT_EQ(e.hysteresis.size(), 2u);
  EXPECT_TRUE(controller_envelope("pd", "PD", {up}).hysteresis.empty()) << "one direction: nothing to compare";
}

// A census envelope over 0.1 … 2.0: safe to 0.49, nothing safe over 0.50–0.66, safe if reached (at worst 25%
// of the starts strike, at 1.9) over 1.52–2.00, safe between.
CensusEnvelope census_bands() {
  CensusEnvelope c;
  c.starts = 64;
  c.bands = {{0.10, 0.49, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.10, 40},
             {0.50, 0.66, EnvelopeVerdict::no_safe_attractor, {1.0, 0.943, 1.0}, 0.50, 17},
             {0.67, 1.51, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.67, 85},
             {1.52, 2.00, EnvelopeVerdict::safe_if_reached, {0.25, 0.16, 0.37}, 1.90, 49}};
  // Census speeds every 0.01 would be many; these few stand for the bands, two in each.
  c.speeds = {0.10, 0.49, 0.50, 0.66, 0.67, 1.51, 1.52, 2.00};
  c.verdicts = {EnvelopeVerdict::safe,
                EnvelopeVerdict::safe,
                EnvelopeVerdict::no_safe_attractor,
                EnvelopeVerdict::no_safe_attractor,
                EnvelopeVerdict::safe,
                EnvelopeVerdict::safe,
                EnvelopeVerdict::safe_if_reached,
                EnvelopeVerdict::safe_if_reached};
  return c;
}

// Of equally wide bands the widest is the first (the lowest speeds), whatever follows.
TEST(Envelope, TheWidestOfEquallyWideBandsIsTheFirst) {
  const auto e = direction_envelope(
      chain(Direction::up, {struck, struck, periodic(1), struck, struck, periodic(1), struck, struck}));
  ASSERT_EQ(e.struck.size(), 3u);
  const SpeedBand* widest = e.widest(Regime::struck);
  ASSERT_NE(widest, nullptr);
  EXPECT_DOUBLE_EQ(widest->from, 0.1);
  EXPECT_DOUBLE_EQ(widest->to, 0.2);
}

// A speed where both sweeps agree closes a hysteresis band: the same disagreement after it is a band of its own.
TEST(Envelope, AnAgreeingSpeedSplitsHysteresisBands) {
  const ChainResult up = chain(Direction::up, {periodic(1), struck, periodic(1), struck, struck});
  const ChainResult down = chain(Direction::down, {periodic(1), periodic(1), periodic(1), periodic(1), periodic(1)});
  const std::vector<HysteresisBand> h = hysteresis_bands(up, down);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_DOUBLE_EQ(h[0].from, 0.2);
  EXPECT_DOUBLE_EQ(h[0].to, 0.2);
  EXPECT_DOUBLE_EQ(h[1].from, 0.4);
  EXPECT_DOUBLE_EQ(h[1].to, 0.5);
  EXPECT_EQ(h[1].up, Regime::struck);
  EXPECT_EQ(h[1].down, Regime::synchronous);
}

TEST(Envelope, CensusBandsAreListedByVerdict) {
  const CensusEnvelope c = census_bands();
  EXPECT_EQ(census_bands_text(c, EnvelopeVerdict::safe), "0.10–0.49, 0.67–1.51");
  EXPECT_EQ(census_bands_text(c, EnvelopeVerdict::no_safe_attractor), "0.50–0.66");
  EXPECT_EQ(census_bands_text(c, EnvelopeVerdict::safe_if_reached), "1.52–2.00");
  EXPECT_EQ(worst_unsafe_text(c), "25% [16–37%] at Ω = 1.900");
  CensusEnvelope none = c;
  none.bands.pop_back();
  EXPECT_EQ(worst_unsafe_text(none), "—");
  EXPECT_EQ(census_bands_text(none, EnvelopeVerdict::safe_if_reached), "—");
  // A band that would read X–X at two decimals gets three.
  CensusEnvelope narrow;
  narrow.bands = {{0.731, 0.734, EnvelopeVerdict::no_safe_attractor, {1.0, 0.9, 1.0}, 0.731, 2}};
  EXPECT_EQ(census_bands_text(narrow, EnvelopeVerdict::no_safe_attractor), "0.731–0.734");
}

// A sweep's struck band is only the machine's verdict where the census finds no safe attractor inside it; what
// the census says there names the census speeds it ran, never the gaps between them.
TEST(Envelope, CensusSaysWhereASafeAttractorCoexistsWithASweepsStrike) {
  const CensusEnvelope c = census_bands();
  const auto inside = c.safe_within(0.50, 0.70);  // the census speed 0.67 is safe
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_EQ(inside[0].from, 0.67);
  EXPECT_EQ(inside[0].to, 0.67);
  EXPECT_TRUE(c.safe_within(0.50, 0.66).empty());
  EXPECT_EQ(coexisting_safe_text(c, {{0.50, 0.66, 17}}), "");
  EXPECT_EQ(coexisting_safe_text(c, {{0.60, 1.60, 79}, {1.76, 2.00, 25}}),
            "safe attractor coexists at 0.67–1.52, 2.00");
}

}  // namespace
}  // namespace whirl
