// A figure's axes in the machine's units (output/machine_figures.cpp, label_physical_axes): with ω_n = 2π · 50
// rad/s and g0 = 0.5 mm, Ω = 1 is 3,000 rpm, ω/ω_n = 1 is 50 Hz, a length of 1 g0 is 500 µm and τ = 1 is
// 1/ω_n = 3.18 ms. Only the axes whose label and key name those quantities get the note, and only once.
#include "output/machine_figures.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace whirl {
namespace {

PhysicalUnits machine() { return PhysicalUnits{0.5e-3, 10.0, 2.0, 2.0 * std::numbers::pi * 50.0}; }

TEST(MachineFigures, AxesSayWhatOneIsInTheMachinesUnits) {
  Figure fig;
  Axes speed, orbit;
  speed.x = make_axis("Ω = ω/ω_n", "omega");
  speed.y = make_axis("r / g₀", "max_radius");
  orbit.x = make_axis("ω/ω_n", "frequency");
  orbit.y = make_axis("τ = ω_n t", "tau");
  fig.axes = {speed, orbit};
  label_physical_axes(fig, machine());
  EXPECT_EQ(fig.axes[0].x.label, "Ω = ω/ω_n (1 = 3,000 rpm)");
  EXPECT_EQ(fig.axes[0].y.label, "r / g₀ (1 = 500 µm)");
  EXPECT_EQ(fig.axes[1].x.label, "ω/ω_n (1 = 50.0 Hz)");
  EXPECT_EQ(fig.axes[1].y.label, "τ = ω_n t (1 = 3.18 ms)");
  // Once: a second pass (or an axis that already says it) is left alone.
  label_physical_axes(fig, machine());
  EXPECT_EQ(fig.axes[0].x.label, "Ω = ω/ω_n (1 = 3,000 rpm)");
  EXPECT_EQ(fig.axes[1].y.label, "τ = ω_n t (1 = 3.18 ms)");
}

TEST(MachineFigures, AxesOfOtherQuantitiesKeepTheirLabels) {
  Figure fig;
  Axes a;
  a.x = make_axis("x′", "x");  // a velocity in the x column: no g₀ in its label
  a.y = make_axis("", "y");    // unlabelled
  Axes b;
  b.x = make_axis("largest |μ|", "omega");  // the key alone is not enough
  b.y = make_axis("power (dB)", "power");
  fig.axes = {a, b};
  label_physical_axes(fig, machine());
  EXPECT_EQ(fig.axes[0].x.label, "x′");
  EXPECT_EQ(fig.axes[0].y.label, "");
  EXPECT_EQ(fig.axes[1].x.label, "largest |μ|");
  EXPECT_EQ(fig.axes[1].y.label, "power (dB)");
}

}  // namespace
}  // namespace whirl
