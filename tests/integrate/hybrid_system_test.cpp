#include "integrate/hybrid_system.hpp"

#include <array>
#include <cstdint>

#include <gtest/gtest.h>

#include "integrate/hybrid_integrator.hpp"
#include "integrate/variational.hpp"
#include "model/rotor_system.hpp"

namespace whirl {
namespace {

// The systems the integrators are used with meet the contract; a stepper-only system does not.
struct SmoothOnly {
  using Vector = Eigen::Vector2d;
  using Mode = unsigned;
  Vector derivative(double, const Vector& y, Mode) const { return y; }
};
static_assert(HybridSystem<RotorSystem>);
static_assert(DifferentiableHybridSystem<RotorSystem>);
static_assert(HybridSystem<Variational<RotorSystem>>);
static_assert(HybridSystem<PhysicalBranches<RotorSystem>>);
static_assert(OdeSystem<SmoothOnly>);
static_assert(!HybridSystem<SmoothOnly>);

TEST(ModeBits, CrossingAGuardFlipsItsBitAndNoOther) {
  const std::uint32_t mode = 0b1011;
  for (int j = 0; j < 13; ++j) {
    const std::uint32_t after = crossed_mode(mode, j);
    EXPECT_NE(positive_side(after, j), positive_side(mode, j)) << "guard " << j;
    EXPECT_EQ(after ^ mode, guard_bit<std::uint32_t>(j)) << "guard " << j;
    EXPECT_EQ(crossed_mode(after, j), mode);
  }
}

TEST(ModeBits, ModeOfGuardsSetsTheBitsOfPositiveGuardsOnly) {
  const std::array<double, 5> g{0.5, -1e-3, 0.0, 2.0, -7.0};
  const auto mode = mode_of_guards<std::uint32_t>(g);
  EXPECT_EQ(mode, 0b01001u);  // zero is not positive
}

TEST(RotorGuards, NamedIndicesFollowTheDocumentedLayout) {
  RotorParams rotor;
  rotor.saturation.enabled = true;
  rotor.saturation.i_max = 1.5;
  const RotorSystem system(rotor, ControllerGains{}, 0.5);
  // In contact (r = 0.6 > c = 0.5), x displaced towards +x: the x1 coil current 1 + Kp x exceeds i_max = 1.5,
  // and the x2 coil's 1 − Kp x = 1 − 1.255·0.6 stays within (0, i_max).
  const State s(0.6, 0.0, 0.0, 0.0);
  const auto mode = system.mode_at(0.0, s);
  EXPECT_TRUE(RotorSystem::in_contact(mode));
  EXPECT_TRUE(positive_side(mode, RotorSystem::coil_low_guard(coil_x1)));
  EXPECT_FALSE(positive_side(mode, RotorSystem::coil_high_guard(coil_x1)));
  EXPECT_TRUE(positive_side(mode, RotorSystem::coil_low_guard(coil_x2)));
  EXPECT_TRUE(positive_side(mode, RotorSystem::coil_high_guard(coil_x2)));
  EXPECT_EQ(system.force_mode(mode).coil(coil_x1), CoilClip::high);
  EXPECT_EQ(system.force_mode(mode).coil(coil_x2), CoilClip::none);
  for (int face = 0; face < 4; ++face) {
    EXPECT_TRUE(positive_side(mode, RotorSystem::pole_guard(face)));
    EXPECT_TRUE(RotorSystem::is_terminal(RotorSystem::pole_guard(face)));
  }
  EXPECT_FALSE(RotorSystem::is_terminal(RotorSystem::coil_high_guard(3)));
  EXPECT_EQ(RotorSystem::pole_guard(3), RotorSystem::guard_count - 1);
}

// A step may have grazed the contact surface only where its radius turns towards it inside the step and
// it ends within reach: r r' ≥ 0 → ≤ 0 (a maximum) out of contact, ≤ 0 → ≥ 0 (a minimum) in contact.
TEST(RotorGuards, AGrazeNeedsTheRadiusToTurnTowardsTheSurface) {
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.45);  // c = 0.5
  RotorSystem::Guards g0, g1;
  const double h = 0.5;
  // Out of contact at r = 0.48, moving tangentially at speed 0.3 (reach 0.3 > 0.02 from the surface).
  const State outward(0.48, 0.0, 0.05, 0.3), tangential(0.0, 0.48, -0.3, 0.0), inward(0.48, 0.0, -0.05, 0.3);
  const State after_max(0.0, 0.48, -0.3, -0.05);  // r r' < 0: past a maximum
  system.guards(0.0, outward, g0);
  system.guards(h, after_max, g1);
  EXPECT_TRUE(RotorSystem::may_graze(g0, g1, outward, after_max, h));      // + → −: a maximum inside
  EXPECT_TRUE(RotorSystem::may_graze(g0, g1, tangential, after_max, h));   // 0 → −
  EXPECT_FALSE(RotorSystem::may_graze(g0, g1, inward, after_max, h));      // − → −: moving away
  EXPECT_FALSE(RotorSystem::may_graze(g0, g1, outward, outward, h));       // + → +: still rising
  EXPECT_FALSE(RotorSystem::may_graze(g0, g1, outward, after_max, 1e-3));  // out of reach in one step
  // In contact at r = 0.52: a minimum inside (− → +) may have left the surface; a maximum may not.
  const State in_rising(0.52, 0.0, 0.05, 0.3), in_falling(0.0, 0.52, -0.3, -0.05);
  system.guards(0.0, in_falling, g0);
  system.guards(h, in_rising, g1);
  EXPECT_TRUE(RotorSystem::may_graze(g0, g1, in_falling, in_rising, h));
  EXPECT_FALSE(RotorSystem::may_graze(g0, g1, in_rising, in_falling, h));
}

}  // namespace
}  // namespace whirl
