#include "study/comparison_roles.hpp"

#include <gtest/gtest.h>

#include <string>

#include "study_file.hpp"

namespace whirl {
namespace {

using test::StudyFileTest;

// Three controllers as the paper study has them, in a given order: PD (p = 1.255), TVS (P1 = 1.8) and the
// control case PD at p = 1.8.
std::string study_text(const std::string& first, const std::string& comparison = "") {
  const std::string pd = "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.045\n";
  const std::string mean = "[controller.pd-mean]\nkind = \"pd\"\np = 1.8\nd = 0.045\n";
  const std::string tvs = "[controller.tvs]\nkind = \"tvs\"\nP1 = 1.8\nP2 = 0.05\nd = 0.045\n";
  return (first == "pd-mean" ? mean + tvs + pd : pd + tvs + mean) + comparison;
}

class ComparisonRolesTest : public StudyFileTest {};

TEST_F(ComparisonRolesTest, InferredWithoutTheTable) {
  const Study study = load_study(write(study_text("pd")));
  EXPECT_FALSE(study.roles.declared);
  EXPECT_EQ(study.roles.baseline, "pd");
  EXPECT_EQ(study.roles.modulated, "tvs");
  EXPECT_EQ(study.roles.mean_gain, "pd-mean");
}

// File order does not make the control case the baseline: the PD at the TVS mean gain is the mean-gain role
// wherever it stands, the baseline the first other PD.
TEST_F(ComparisonRolesTest, TheMeanGainControlIsNeverTheInferredBaseline) {
  const Study study = load_study(write(study_text("pd-mean")));
  EXPECT_EQ(study.roles.baseline, "pd");
  EXPECT_EQ(study.roles.mean_gain, "pd-mean");
}

TEST_F(ComparisonRolesTest, DeclaredRolesWin) {
  // The control case declared as the baseline: no other PD sits at the mean gain, so no mean-gain role.
  const Study study = load_study(write(study_text("pd", "[comparison]\nbaseline = \"pd-mean\"\n")));
  EXPECT_TRUE(study.roles.declared);
  EXPECT_EQ(study.roles.baseline, "pd-mean");
  EXPECT_EQ(study.roles.modulated, "tvs");
  EXPECT_EQ(study.roles.mean_gain, "");
}

// A declared mean-gain controller off the TVS mean gain keeps its role (a map row varies P1 under the same
// declaration); is_mean_gain_of says whether the delay's split may be stated.
TEST_F(ComparisonRolesTest, ADeclaredMeanGainOffP1KeepsItsRoleButIsNotAtTheMeanGain) {
  const Study study =
      load_study(write(study_text("pd", "[comparison]\nmean_gain = \"pd-mean\"\n")), {"controller.tvs.P1=1.7"});
  EXPECT_EQ(study.roles.mean_gain, "pd-mean");
  EXPECT_FALSE(is_mean_gain_of(study.find_controller("pd-mean")->gains, study.find_controller("tvs")->gains));
  EXPECT_TRUE(is_mean_gain_of(load_study(write(study_text("pd"))).find_controller("pd-mean")->gains,
                              load_study(write(study_text("pd"))).find_controller("tvs")->gains));
}

// The paper study declares its roles and maps TVS's P1 over 1.4–2.0: each map row loads the study with that
// override, which must not be refused.
TEST_F(ComparisonRolesTest, TheShippedPaperStudyLoadsUnderItsMapOverrides) {
  const std::string paper = std::string(WHIRL_SOURCE_DIR) + "/reports/paper.toml";
  EXPECT_TRUE(load_study(paper).roles.declared);
  for (const char* row : {"controller.tvs.P1=1.4", "controller.tvs.P2=0", "controller.pd.p=2.0"})
    EXPECT_NO_THROW(load_study(paper, {row})) << row;
}

TEST_F(ComparisonRolesTest, AStudyWithoutTvsHasNoModulatedOrMeanGainRole) {
  const Study study = load_study(write("[controller.a]\nkind = \"pd\"\np = 1.3\nd = 0.05\n"));
  EXPECT_EQ(study.roles.baseline, "a");
  EXPECT_EQ(study.roles.modulated, "");
  EXPECT_EQ(study.roles.mean_gain, "");
}

TEST_F(ComparisonRolesTest, BadRolesAreRefusedWithTheKeyAndValue) {
  EXPECT_EQ(error_of(study_text("pd", "[comparison]\nbaseline = \"pid\"\n")),
            "FILE:15:12: comparison.baseline = \"pid\" is not a [controller.NAME] table");
  EXPECT_EQ(error_of(study_text("pd", "[comparison]\nmodulated = \"pd\"\n")),
            "FILE:15:13: comparison.modulated = \"pd\" is a \"pd\" controller; the role needs \"tvs\"");
  EXPECT_EQ(error_of(study_text("pd", "[comparison]\nbaseline = \"tvs\"\n")),
            "FILE:15:12: comparison.baseline = \"tvs\" is a \"tvs\" controller; the role needs \"pd\"");
  EXPECT_EQ(error_of(study_text("pd", "[comparison]\nbaseline = \"pd-mean\"\nmean_gain = \"pd-mean\"\n")),
            "FILE:16:13: comparison.baseline and comparison.mean_gain name one controller, \"pd-mean\"; the control "
            "case must be another PD controller");
  EXPECT_NE(error_of(study_text("pd", "[comparison]\nbaseline_controller = \"pd\"\n")), "no error");
}

}  // namespace
}  // namespace whirl
