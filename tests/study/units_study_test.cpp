// The [units] and [standards] tables: read, derived, and refused with the key named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "study/study.hpp"
#include "study/units_reader.hpp"
#include "study_file.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

const std::string controller = "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.045\n";

class UnitsStudy : public test::StudyFileTest {
 protected:
  Study load(const std::string& text) { return load_study(write(controller + text)); }
  // The message (without the file path) of the StudyError the text raises.
  std::string error_of(const std::string& text) { return StudyFileTest::error_of(controller + text); }
};

TEST_F(UnitsStudy, NoTableLeavesTheStudyNondimensional) {
  const Study s = load("");
  EXPECT_FALSE(s.units.has_value());
  EXPECT_EQ(s.standards.vibration_zones, (std::array<double, 3>{0.3, 0.4, 0.5}));
  EXPECT_EQ(s.standards.sensitivity_zones, (std::array<double, 3>{3.0, 4.0, 5.0}));
}

TEST_F(UnitsStudy, OmegaNFollowsFromKm) {
  // 4 Km i_b² / (m g0³) = 4 · 7.8125e-6 · 4 / (10 · 1.25e-10) = 1e5.
  const Study s = load("[units]\ng0 = 0.5e-3\nm = 10\ni_b = 2\nKm = 7.8125e-6\n");
  ASSERT_TRUE(s.units.has_value());
  EXPECT_NEAR(s.units->omega_n, std::sqrt(1e5), 1e-12 * std::sqrt(1e5));
  EXPECT_NEAR(s.units->Km(), 7.8125e-6, 1e-15 * 7.8125e-6 * 10);
}

TEST_F(UnitsStudy, OmegaNGivenDirectly) {
  const Study s = load("[units]\ng0 = 1e-3\nm = 5\ni_b = 1.5\nomega_n = 400\n");
  ASSERT_TRUE(s.units.has_value());
  EXPECT_EQ(s.units->omega_n, 400.0);
  // And back: Km from ω_n gives ω_n again.
  EXPECT_NEAR(PhysicalUnits::omega_n_from_Km(s.units->Km(), 5, 1e-3, 1.5), 400.0, 1e-12 * 400);
}

TEST_F(UnitsStudy, ConsistentKmAndOmegaNAreAccepted) {
  EXPECT_NO_THROW(load("[units]\ng0 = 0.5e-3\nm = 10\ni_b = 2\nKm = 7.8125e-6\nomega_n = 316.2277660168\n"));
}

TEST_F(UnitsStudy, InconsistentKmAndOmegaNAreRefused) {
  const std::string e = error_of("[units]\ng0 = 0.5e-3\nm = 10\ni_b = 2\nKm = 7.8125e-6\nomega_n = 317\n");
  EXPECT_NE(e.find("FILE:10:11: units.omega_n must agree with units.Km"), std::string::npos) << e;
  EXPECT_NE(e.find("316.22776601683"), std::string::npos) << e;
}

// The cross-check on each side of its limit (units_agreement, 1e-6 relative in omega_n², inclusive):
// ω_n² = 1e5 from Km; an omega_n whose square is off by 0.9e-6 passes, by 1.1e-6 is refused.
TEST_F(UnitsStudy, KmAndOmegaNAgreeToOnePartInAMillionOfOmegaNSquared) {
  EXPECT_EQ(units_agreement, 1e-6);
  const auto with_omega_n = [](double relative) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", std::sqrt(1e5 * (1.0 + relative)));
    return std::string("[units]\ng0 = 0.5e-3\nm = 10\ni_b = 2\nKm = 7.8125e-6\nomega_n = ") + text + "\n";
  };
  for (double relative : {0.0, 0.9e-6, -0.9e-6}) EXPECT_NO_THROW(load(with_omega_n(relative))) << relative;
  for (double relative : {1.1e-6, -1.1e-6}) {
    const std::string e = error_of(with_omega_n(relative));
    EXPECT_NE(e.find("units.omega_n must agree with units.Km"), std::string::npos) << relative << ": " << e;
    EXPECT_NE(e.find("in omega_n² > 1e-06"), std::string::npos) << e;
  }
}

TEST_F(UnitsStudy, PartialTableNamesTheMissingKeys) {
  const std::string e = error_of("[units]\ng0 = 0.5e-3\n");
  EXPECT_NE(e.find("missing units.m, units.i_b, units.Km or units.omega_n"), std::string::npos) << e;
}

TEST_F(UnitsStudy, NonPositiveAndNonFiniteValuesAreRefused) {
  EXPECT_NE(error_of("[units]\ng0 = 0\nm = 10\ni_b = 2\nomega_n = 300\n").find("units.g0 must be > 0 (got 0)"),
            std::string::npos);
  EXPECT_NE(error_of("[units]\ng0 = 1e-3\nm = -1\ni_b = 2\nomega_n = 300\n").find("units.m must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[units]\ng0 = 1e-3\nm = 1\ni_b = 2\nomega_n = inf\n").find("units.omega_n"), std::string::npos);
  EXPECT_NE(error_of("[units]\ng0 = 1e-3\nm = 1\ni_b = nan\nomega_n = 3\n").find("units.i_b"), std::string::npos);
  EXPECT_NE(error_of("[units]\ng0 = 1e-3\nm = 1\ni_b = 1\nKm = -3\n").find("units.Km must be > 0"), std::string::npos);
  EXPECT_NE(error_of("[units]\ng0 = 1e-3\nm = 1\ni_b = 1\nKm = 1\nmass = 3\n").find("unknown key units.mass"),
            std::string::npos);
}

TEST_F(UnitsStudy, ZoneLimitsMustIncrease) {
  const Study s = load("[standards]\nvibration_zones = [0.2, 0.3, 0.45]\nsensitivity_harmonics = 4\n");
  EXPECT_EQ(s.standards.vibration_zones, (std::array<double, 3>{0.2, 0.3, 0.45}));
  EXPECT_EQ(s.standards.sensitivity_harmonics, 4);
  const std::string e = error_of("[standards]\nsensitivity_zones = [3, 5, 4]\n");
  EXPECT_NE(e.find("standards.sensitivity_zones[2] must be > standards.sensitivity_zones[1] = 5"), std::string::npos)
      << e;
  EXPECT_NE(error_of("[standards]\nvibration_zones = [0.3, 0.4]\n").find("standards.vibration_zones must be"),
            std::string::npos);
}

TEST(UnitsStudyFiles, PaperStudyHasAnExampleMachineAndQuickHasNone) {
  const fs::path reports = fs::path(WHIRL_SOURCE_DIR) / "reports";
  const Study paper = load_study(reports / "paper.toml");
  ASSERT_TRUE(paper.units.has_value());
  EXPECT_EQ(paper.units->g0, 0.5e-3);
  EXPECT_NEAR(paper.units->omega_n, std::sqrt(1e5), 1e-9);
  EXPECT_FALSE(load_study(reports / "quick.toml").units.has_value());
}

}  // namespace
}  // namespace whirl
