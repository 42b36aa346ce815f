#include "analysis/drop.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace whirl {
namespace {

ControllerGains pd() {
  ControllerGains g;
  g.kind = ControllerKind::pd;
  g.p = 1.255;
  g.d = 0.045;
  return g;
}

// No imbalance, no friction, a stiff elastic ring: the rotor falls from its levitated equilibrium straight
// down the y axis and bounces on a linear penalty spring without damping.
RotorParams frictionless() {
  RotorParams r;
  r.U = 0.0;
  r.mu = 0.0;
  r.Kc = 20.0;
  r.W = 0.02;
  r.clearance = 0.5;
  r.alpha = 0.0;
  return r;
}

DropSettings drop_settings(double duration = 150.0) {
  DropSettings s;
  s.sweep.simulation.transient_periods = 2000;
  s.sweep.simulation.section_points = 8;
  s.sweep.simulation.samples_per_period = 0;
  s.Omega = 0.5;
  s.tau_drop = 5.0;
  s.duration = duration;
  s.supply = MagnetSupply::off;
  s.samples_per_period = 32;
  return s;
}

// Energy: each impact at the free-fall speed √(2 W h) from the levitated height, each contact's largest
// force W + √(W² + Kc v²) (the linear spring's), and every bounce returning to the height it fell from —
// the penalty law without damping is elastic (restitution 1), so the rotor never settles.
TEST(Drop, WithoutFrictionTheBouncesAreElastic) {
  const RotorParams rotor = frictionless();
  const DropOutcome o = run_drop(rotor, pd(), drop_settings());
  ASSERT_EQ(o.outcome, Outcome::running);
  ASSERT_GE(o.contacts.size(), 3u);
  const double y0 = -rotor.W / (pd().p - 1.0);  // the levitated equilibrium (linear; the magnets' x² term aside)
  ASSERT_FALSE(o.history.empty());
  const double level = o.history.front().s[1];
  EXPECT_NEAR(level, y0, 5e-4);
  const double fall = rotor.clearance + level;  // from y = level down to y = −c
  const double v = std::sqrt(2.0 * rotor.W * fall);
  const double force = rotor.W + std::sqrt(rotor.W * rotor.W + rotor.Kc * v * v);
  for (std::size_t i = 0; i < o.contacts.size(); ++i) {
    if (o.contacts[i].end >= o.tau_drop + o.duration) break;  // still in contact at the end
    EXPECT_NEAR(o.contacts[i].impact_speed / v, 1.0, 1e-6) << i;
    EXPECT_NEAR(o.contacts[i].max_force / force, 1.0, 1e-6) << i;
  }
  EXPECT_NEAR(o.first_impact_speed, v, 1e-6 * v);
  EXPECT_NEAR(o.first_impact_force, force, 1e-6 * force);
  // The apex between bounces: back at the levitated height (energy W·h returned by the spring).
  double apex = -1.0;
  for (const HistorySample& h : o.history)
    if (h.tau > o.contacts[0].end && h.tau < o.contacts[1].start) apex = std::max(apex, h.s[1]);
  EXPECT_NEAR(apex, level, 1e-4);  // the history's rows sample the apex (32 a period): its curvature bounds this
  EXPECT_EQ(o.settled_state, "bouncing");
  EXPECT_TRUE(std::isnan(o.sustained_contact_tau));
  EXPECT_EQ(o.bounces, static_cast<int>(o.contacts.size()));
  EXPECT_NEAR(o.angular_momentum, 0.0, 1e-12);  // a straight fall has no whirl
}

// With friction the rotor is dragged round the ring against its spin (docs/model.md: the friction force is
// −μ Fn t̂ for a rotor spinning counter-clockwise): backward whirl. The mirror image (x → −x) of the model is
// the one with the friction's sign flipped, so the settled whirl flips exactly. (The friction never reverses,
// so the whirl keeps gaining speed until the rotor is flung onto the pole face, at τ ≈ 117 here: the window
// judged is the last quarter before τ = 105.)
TEST(Drop, SettledWhirlFlipsWithTheFrictionSign) {
  RotorParams rotor = frictionless();
  rotor.mu = 0.2;
  const DropSettings s = drop_settings(100.0);
  const DropOutcome backward = run_drop(rotor, pd(), s);
  rotor.mu = -0.2;  // not a study value (the loader refuses μ < 0): the friction reversed, for this test only
  const DropOutcome forward = run_drop(rotor, pd(), s);
  ASSERT_EQ(backward.outcome, Outcome::running);
  ASSERT_EQ(forward.outcome, Outcome::running);
  EXPECT_EQ(backward.whirl_direction, "backward");
  EXPECT_EQ(forward.whirl_direction, "forward");
  EXPECT_LT(backward.angular_momentum, 0.0);
  EXPECT_NEAR(forward.angular_momentum, -backward.angular_momentum, 1e-6 * std::abs(backward.angular_momentum));
  EXPECT_LT(backward.whirl_frequency, 0.0);
  EXPECT_NEAR(forward.whirl_frequency, -backward.whirl_frequency, 1e-9);
  EXPECT_LT(backward.mean_whirl_rate, 0.0);
  EXPECT_EQ(backward.bounces, forward.bounces);
  // Run on, the whirl never settles: the friction's work flings it onto the pole face (docs/model.md).
  const DropOutcome flung = run_drop(rotor, pd(), drop_settings(400.0));
  EXPECT_EQ(flung.settled_state, "struck-stator");
  EXPECT_EQ(flung.whirl_direction, "forward");  // μ < 0 here: the mirror image's
}

TEST(Drop, BiasOnKeepsTheNegativeStiffnessAndFallsFaster) {
  const RotorParams rotor = frictionless();
  DropSettings s = drop_settings(60.0);
  const DropOutcome off = run_drop(rotor, pd(), s);
  s.supply = MagnetSupply::bias_only;
  const DropOutcome bias = run_drop(rotor, pd(), s);
  ASSERT_FALSE(std::isnan(off.first_impact_tau));
  ASSERT_FALSE(std::isnan(bias.first_impact_tau));
  EXPECT_LT(bias.first_impact_tau, off.first_impact_tau);  // the bias pair pushes the falling rotor on
  EXPECT_GT(bias.first_impact_speed, off.first_impact_speed);
  EXPECT_EQ(bias.supply, "bias-only");
}

}  // namespace
}  // namespace whirl
