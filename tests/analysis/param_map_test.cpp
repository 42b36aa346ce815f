#include "analysis/param_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace whirl {
namespace {

// A small TVS map over P2 across the PD-like onset region: synchronous, then non-synchronous speeds.
MapSpec small_map() {
  MapSpec spec;
  spec.controller = "tvs";
  spec.param = {"controller.tvs.P2", MapTarget::controller, "P2"};
  SweepSettings settings;
  settings.simulation.transient_periods = 150;
  settings.simulation.section_points = 16;
  settings.classify.lyapunov.periods = 30;
  for (double P2 : {0.0, 0.05, 0.1}) {
    const ControllerGains gains{ControllerKind::tvs, 0.0, 1.255, P2, 0.045};
    spec.rows.push_back({P2, RotorParams{}, gains, settings});
  }
  spec.directions = {Direction::up, Direction::down};
  for (int i = 0; i < 6; ++i) spec.omegas.push_back(0.38 + 0.02 * i);
  spec.onset_tol = 2e-3;
  return spec;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const MapChain& a, const MapChain& b) {
  EXPECT_EQ(encode_map_chain(a), encode_map_chain(b)) << "chain " << a.index;
}

TEST(ParamMap, ChainsAreBitwiseIdenticalForOneAndTwoThreads) {
  const MapSpec spec = small_map();
  const auto one = run_map(spec, 1), two = run_map(spec, 2);
  ASSERT_EQ(one.size(), spec.chain_count());
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t i = 0; i < one.size(); ++i) expect_identical(one[i], two[i]);
}

// Several maps on one pool: each map's chains in the order asked for, bitwise what each map gives alone.
TEST(ParamMap, MapsSharingOnePoolGiveEachMapsChainsInTheOrderAskedFor) {
  MapSpec wide = small_map();
  wide.omegas.push_back(0.50);  // more speeds: its chains start first
  const MapSpec narrow = small_map();
  const std::vector<std::vector<std::size_t>> indices{{5, 0, 3}, {2, 4}};
  const auto alone = run_map(narrow, 1);
  const auto wide_alone = run_map_chains(wide, indices[0], 1);
  int calls = 0, last = 0;
  const auto pooled = run_maps_chains({wide, narrow}, indices, 2, [&](int done, int total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 5);
  });
  ASSERT_EQ(pooled.size(), 2u);
  ASSERT_EQ(pooled[0].size(), 3u);
  ASSERT_EQ(pooled[1].size(), 2u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(pooled[0][k].index, indices[0][k]);
    expect_identical(pooled[0][k], wide_alone[k]);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(pooled[1][k].index, indices[1][k]);
    expect_identical(pooled[1][k], alone[indices[1][k]]);
  }
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(last, 5);
}

TEST(ParamMap, ChainIsTheSweepOfItsRowWithItsOnset) {
  const MapSpec spec = small_map();
  const std::size_t index = 2 * 2 + 0;  // row 2 (P2 = 0.1), up
  const MapChain chain = run_map_chain(spec, index);
  const MapRow& row = spec.rows[2];
  const auto swept = run_sweeps(row.rotor, {{"tvs", row.gains, Direction::up, spec.omegas}}, row.settings, 2);
  const Onset onset = find_onset(row.rotor, swept.front(), row.settings, spec.onset_tol);
  EXPECT_EQ(chain.value, 0.1);
  EXPECT_EQ(chain.direction, Direction::up);
  ASSERT_EQ(chain.speeds.size(), spec.omegas.size());
  for (std::size_t i = 0; i < chain.speeds.size(); ++i) {
    EXPECT_EQ(chain.speeds[i].response, swept.front().speeds[i].classification.response);
    EXPECT_TRUE(same_bits(chain.speeds[i].max_radius, swept.front().speeds[i].max_radius));
  }
  EXPECT_EQ(chain.onset.found, onset.found);
  EXPECT_TRUE(same_bits(chain.onset.refined, onset.refined));
}

// Direction is asserted, not assumed: a row swept down is the plain downward sweep of its value (class,
// radius and onset), and where the row has hysteresis it differs from the same row swept up.
TEST(ParamMap, ADownwardRowIsTheDownwardSweepAndDiffersFromTheUpwardOneWhereThereIsHysteresis) {
  const MapSpec spec = small_map();
  int hysteretic_rows = 0;
  for (std::size_t r = 0; r < spec.rows.size(); ++r) {
    const MapChain up = run_map_chain(spec, 2 * r + 0);
    const MapChain down = run_map_chain(spec, 2 * r + 1);
    ASSERT_EQ(up.direction, Direction::up);
    ASSERT_EQ(down.direction, Direction::down);
    const MapRow& row = spec.rows[r];
    const auto swept = run_sweeps(row.rotor, {{"tvs", row.gains, Direction::down, spec.omegas}}, row.settings, 1);
    const Onset onset = find_onset(row.rotor, swept.front(), row.settings, spec.onset_tol);
    ASSERT_EQ(down.speeds.size(), spec.omegas.size());
    bool differs = up.onset.found != down.onset.found || !same_bits(up.onset.refined, down.onset.refined);
    for (std::size_t i = 0; i < down.speeds.size(); ++i) {
      const SpeedResult& s = swept.front().speeds[i];  // both in ascending Ω whatever the direction
      ASSERT_EQ(s.Omega, down.speeds[i].Omega);
      EXPECT_EQ(down.speeds[i].response, s.classification.response) << "P2 " << row.value << " Ω " << s.Omega;
      EXPECT_TRUE(same_bits(down.speeds[i].max_radius, s.max_radius)) << "P2 " << row.value << " Ω " << s.Omega;
      differs |= !(up.speeds[i].response == down.speeds[i].response);
    }
    EXPECT_EQ(down.onset.found, onset.found);
    EXPECT_TRUE(same_bits(down.onset.refined, onset.refined));
    if (differs) ++hysteretic_rows;
  }
  EXPECT_GT(hysteretic_rows, 0) << "the small map crosses the hysteresis band below the onset";
}

TEST(ParamMap, EncodingRoundTripsEveryBitAndRefusesDamagedBytes) {
  MapChain c;
  c.index = 7;
  c.value = 0.1 + 0.2;  // not a short decimal
  c.direction = Direction::down;
  c.speeds = {{0.4, {ResponseKind::periodic, 1}, 0.123456789012345},
              {0.5, {ResponseKind::struck_stator, 0}, std::nextafter(1.0, 2.0)},
              {0.6, {ResponseKind::quasi_periodic, 0}, -0.0}};
  c.onset.found = true;
  c.onset.refined = 0.4123456789;
  c.onset.after = {ResponseKind::struck_stator, 0};
  c.onset.bisection_steps = 6;
  c.struck = {{0.5, 0.5}};
  const std::string bytes = encode_map_chain(c);
  const MapChain d = decode_map_chain(bytes);
  EXPECT_EQ(encode_map_chain(d), bytes);
  EXPECT_TRUE(same_bits(d.value, c.value));
  EXPECT_TRUE(same_bits(d.speeds[2].max_radius, -0.0));
  EXPECT_EQ(d.direction, Direction::down);
  EXPECT_EQ(d.onset.after, c.onset.after);

  EXPECT_THROW(decode_map_chain(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(decode_map_chain(bytes + "x"), std::runtime_error);
  std::string wrong_tag = bytes;
  wrong_tag[0] ^= 1;
  EXPECT_THROW(decode_map_chain(wrong_tag), std::runtime_error);
  std::string huge_count = bytes;
  huge_count[8 * 4 + 7] = '\x7f';  // the speed count's top byte
  EXPECT_THROW(decode_map_chain(huge_count), std::runtime_error);
}

TEST(ParamMap, StruckBandsAreRunsOfStruckGridSpeeds) {
  ChainResult chain;
  chain.spec.direction = Direction::up;
  const ResponseKind kinds[] = {ResponseKind::periodic, ResponseKind::struck_stator, ResponseKind::struck_stator,
                                ResponseKind::periodic, ResponseKind::struck_stator};
  for (int i = 0; i < 5; ++i) {
    SpeedResult s;
    s.Omega = 0.1 * (i + 1);
    s.classification.response = {kinds[i], kinds[i] == ResponseKind::periodic ? 1 : 0};
    chain.speeds.push_back(s);
  }
  const MapChain summary = summarise_chain(chain, onset_on_grid(chain), 0, 1.0);
  ASSERT_EQ(summary.struck.size(), 2u);
  EXPECT_DOUBLE_EQ(summary.struck[0].lo, 0.2);
  EXPECT_DOUBLE_EQ(summary.struck[0].hi, 0.3);
  EXPECT_DOUBLE_EQ(summary.struck[1].lo, 0.5);
  EXPECT_DOUBLE_EQ(summary.struck[1].hi, 0.5);
  EXPECT_TRUE(summary.onset.found);
  EXPECT_DOUBLE_EQ(summary.onset.first_grid, 0.2);
}

TEST(ParamMap, OnsetSlopeRecoversALinearOnsetCurveAndSkipsRowsWithoutOnset) {
  std::vector<MapChain> chains;
  for (int i = 0; i < 5; ++i) {
    MapChain c;
    c.value = 1.2 + 0.1 * i;
    c.onset.found = i != 3;  // a row that stays synchronous is not on the curve
    c.onset.refined = 0.3 + 0.5 * c.value;
    chains.push_back(c);
  }
  MapChain down = chains.front();
  down.direction = Direction::down;
  down.onset.refined = 99;
  chains.push_back(down);
  const OnsetSlope fit = onset_slope(chains, Direction::up);
  EXPECT_EQ(fit.rows, 4);
  EXPECT_NEAR(fit.slope, 0.5, 1e-12);
  EXPECT_NEAR(fit.intercept, 0.3, 1e-12);
  EXPECT_TRUE(std::isnan(onset_slope({chains.front()}, Direction::up).slope));
}

TEST(ParamMap, MathieuCellsAreUnstableInsideThePrincipalTongueOnly) {
  // P1 = 1.8, α = 0.15: principal tongue at Ω = 2√(P1 − 1 − α/2) ≈ 1.70; with d = 0.045 it needs P2 ≳ 0.077.
  MapSpec spec;
  spec.directions = {Direction::up};
  for (double P2 : {0.0, 0.3}) spec.rows.push_back({P2, RotorParams{}, {ControllerKind::tvs, 0.0, 1.8, P2, 0.045}, {}});
  spec.omegas = {1.0, 1.703};
  const std::vector<bool> unstable = map_mathieu_unstable(spec, 2);
  ASSERT_EQ(unstable.size(), 4u);
  EXPECT_FALSE(unstable[0]);
  EXPECT_FALSE(unstable[1]);  // unmodulated: stable everywhere
  EXPECT_FALSE(unstable[2]);  // far from the tongue
  EXPECT_TRUE(unstable[3]);   // inside it
}

}  // namespace
}  // namespace whirl
