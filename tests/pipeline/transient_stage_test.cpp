// The report's run-ups and drop stage (pipeline/transient_stage.cpp): the settings each [[runup]] table and the
// [drop] run with, one outcome per rate in the table's order, one cache entry per ramp and one for the drop (all
// reused on a second run), the drop under drop.W, and the same numbers on one and two threads.
#include "pipeline/transient_stage.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "pipeline/cache.hpp"
#include "study/run_settings.hpp"

namespace whirl {
namespace {

// The quick study with two short run-up tables (a run-up of two rates, a coast-down of one) and a short drop
// under W = 0.05 (quick.toml's own model has no gravity).
Study transient_study() {
  Study study = load_study(std::filesystem::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml");
  RunupSpec up;
  up.controller = "pd";
  up.from = 0.30, up.to = 0.34, up.rates = {1e-2, 2e-2};
  up.samples_per_period = 4;
  RunupSpec down = up;
  down.controller = "tvs";
  down.from = 0.36, down.to = 0.33, down.rates = {3e-2};
  study.runups = {up, down};
  DropSpec drop;
  drop.controller = "tvs";
  drop.omega = 0.3, drop.tau = 5.0, drop.duration = 20.0;
  drop.W = 0.05;
  study.drop = drop;
  return study;
}

// The outcome's cache record without its wall time (the one field that may differ between runs).
nlohmann::json numbers(nlohmann::json record) {
  record.erase("seconds");
  return record;
}

TEST(TransientStage, SettingsComeFromTheTablesAndTheSimulation) {
  Study study = transient_study();
  const RunupSettings r = runup_settings(study, study.runups[0]);
  EXPECT_EQ(r.samples_per_period, 4);
  EXPECT_EQ(r.branch_speeds, 0);  // the report compares each ramp with its own sweep
  EXPECT_FALSE(r.keep_history);   // the report keeps the envelope, not the history
  const SweepSettings sweep = sweep_settings(study, study.simulation.section_points);
  EXPECT_EQ(r.sweep.simulation.section_points, sweep.simulation.section_points);
  EXPECT_EQ(r.sweep.simulation.transient_periods, sweep.simulation.transient_periods);

  const DropSettings d = drop_settings(study, *study.drop);
  EXPECT_DOUBLE_EQ(d.Omega, 0.3);
  EXPECT_DOUBLE_EQ(d.tau_drop, 5.0);
  EXPECT_DOUBLE_EQ(d.duration, 20.0);
  EXPECT_EQ(d.supply, MagnetSupply::off);
  EXPECT_TRUE(d.keep_history);
  study.drop->bias_on = true;
  EXPECT_EQ(drop_settings(study, *study.drop).supply, MagnetSupply::bias_only);

  // drop.W replaces model.W for the drop only; without it the drop falls under model.W.
  EXPECT_DOUBLE_EQ(drop_rotor(study, *study.drop).W, 0.05);
  EXPECT_DOUBLE_EQ(study.rotor.W, 0.0);
  study.drop->W.reset();
  EXPECT_DOUBLE_EQ(drop_rotor(study, *study.drop).W, study.rotor.W);
}

TEST(TransientStage, RunsEveryRampAndTheDropOnceAndReusesThemFromTheCache) {
  const Study study = transient_study();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whirl-transient-stage-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const ResultCache cache(dir);
  int calls = 0, last_total = 0;
  const TransientRuns first = run_transient_stage(study, 1, cache, [&](int done, int total) {
    ++calls;
    EXPECT_EQ(done, calls);
    last_total = total;
  });
  // Two settles (one per table), three ramps and the drop.
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(last_total, 6);
  EXPECT_EQ(first.entries, 4);
  EXPECT_EQ(first.cached, 0);
  ASSERT_EQ(first.runups.size(), 2u);
  ASSERT_EQ(first.runups[0].ramps.size(), 2u);
  ASSERT_EQ(first.runups[1].ramps.size(), 1u);
  EXPECT_EQ(first.runups[0].spec.controller, "pd");
  EXPECT_EQ(first.runups[1].spec.controller, "tvs");
  // The ramps in the table's order, each with its own ends and rate and |to − from| / rate of τ.
  const double rates[] = {1e-2, 2e-2};
  for (std::size_t k = 0; k < 2; ++k) {
    const RampOutcome& o = first.runups[0].ramps[k];
    EXPECT_DOUBLE_EQ(o.rate, rates[k]);
    EXPECT_DOUBLE_EQ(o.from, 0.30);
    EXPECT_DOUBLE_EQ(o.to, 0.34);
    EXPECT_NEAR(o.duration, 0.04 / rates[k], 1e-9);
  }
  // Below the quick study's onsets (PD's Ω = 0.425, TVS's 0.728) each ramp starts on the synchronous orbit and
  // passes to its end.
  for (const RunupRun& run : first.runups)
    for (const RampOutcome& o : run.ramps) {
      EXPECT_EQ(o.verdict, "passes");
      EXPECT_EQ(o.start_class.label(), "period-1");
      EXPECT_DOUBLE_EQ(o.end_tau, o.duration);
    }
  const RampOutcome& coast = first.runups[1].ramps[0];
  EXPECT_DOUBLE_EQ(coast.from, 0.36);
  EXPECT_DOUBLE_EQ(coast.to, 0.33);
  EXPECT_NEAR(coast.duration, 0.03 / 3e-2, 1e-9);
  ASSERT_TRUE(first.drop);
  EXPECT_DOUBLE_EQ(first.drop_W, 0.05);
  EXPECT_DOUBLE_EQ(first.drop->Omega, 0.3);
  EXPECT_DOUBLE_EQ(first.drop->tau_drop, 5.0);
  EXPECT_EQ(first.drop->supply, "off");

  // A second run computes nothing: every entry is the cache's, with the same numbers.
  calls = 0;
  const TransientRuns again = run_transient_stage(study, 2, cache, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(again.entries, 4);
  EXPECT_EQ(again.cached, 4);
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < first.runups[t].ramps.size(); ++k)
      EXPECT_EQ(numbers(ramp_to_cache(again.runups[t].ramps[k])), numbers(ramp_to_cache(first.runups[t].ramps[k])));
  ASSERT_TRUE(again.drop);
  EXPECT_EQ(numbers(drop_to_cache(*again.drop)), numbers(drop_to_cache(*first.drop)));
  std::filesystem::remove_all(dir);
}

TEST(TransientStage, OneAndTwoThreadsGiveTheSameNumbers) {
  const Study study = transient_study();
  const ResultCache none(std::nullopt);
  const TransientRuns one = run_transient_stage(study, 1, none);
  const TransientRuns two = run_transient_stage(study, 2, none);
  EXPECT_EQ(one.cached, 0);
  EXPECT_EQ(two.cached, 0);
  for (std::size_t t = 0; t < one.runups.size(); ++t)
    for (std::size_t k = 0; k < one.runups[t].ramps.size(); ++k)
      EXPECT_EQ(numbers(ramp_to_cache(two.runups[t].ramps[k])), numbers(ramp_to_cache(one.runups[t].ramps[k])));
  ASSERT_TRUE(one.drop && two.drop);
  EXPECT_EQ(numbers(drop_to_cache(*two.drop)), numbers(drop_to_cache(*one.drop)));
}

}  // namespace
}  // namespace whirl
