// `whirl runup` and `whirl drop` end to end on the built binary: the outcome objects and the decimated history,
// and bad input (a rate of 0, a ramp beyond the step budget, equal ends, a drop without gravity, τ_d < 0) refused
// with exit status 2 before any computation, naming the key and the value.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "run_whirl.hpp"

namespace {

const std::string binary = WHIRL_BINARY;
const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";

whirl_test::Invocation whirl(const std::string& args) {
  return whirl_test::run_captured(binary + " " + args, "whirl-transient-test");
}

std::filesystem::path study_file(const std::string& name, const std::string& extra) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("whirl-transient-" + std::to_string(::getpid()) + "-" + name + ".toml");
  std::ofstream(path) << "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.045\n" << extra;
  return path;
}

// A light imbalance: TVS runs from 0.1 to 2.0 through its resonance without touching the auxiliary bearing.
TEST(RunupCommand, PrintsOneOutcomePerRate) {
  const auto r = whirl("runup " + quick + " --controller tvs --omega 0.1:2.0 --rate 1e-4,1e-2 --set model.U=0.02");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["ramps"].size(), 2u);
  const nlohmann::json& slow = j["ramps"][0];
  EXPECT_EQ(slow["rate"].get<double>(), 1e-4);
  EXPECT_EQ(slow["direction"], "run-up");
  EXPECT_EQ(slow["verdict"], "passes");
  EXPECT_EQ(slow["contacts"], 0);
  EXPECT_TRUE(slow["strike_omega"].is_null());
  EXPECT_NEAR(slow["duration"].get<double>(), 1.9 / 1e-4, 1e-6);
  // The largest radius is near TVS's contact-free natural frequency √(P1 − 1 − α/2) = 0.851, after it.
  EXPECT_GT(slow["max_radius_omega"].get<double>(), 0.851);
  EXPECT_LT(slow["max_radius_omega"].get<double>(), 0.95);
  // A faster passage peaks lower and later.
  const nlohmann::json& fast = j["ramps"][1];
  EXPECT_LT(fast["max_radius"].get<double>(), slow["max_radius"].get<double>());
  EXPECT_GT(fast["max_radius_omega"].get<double>(), slow["max_radius_omega"].get<double>());
}

TEST(RunupCommand, CsvIsTheHistoryAtTheStatedRowsPerPeriod) {
  const auto r =
      whirl("runup " + quick + " --controller pd --omega 0.3:0.2 --rate 1e-3 --samples-per-period 4 --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("tau,omega,x,y,vx,vy,r,contact_force,rate\n", 0), 0u);
  // A coast-down over (0.09 − 0.04) / (2 · 1e-3) / 2π = 3.98 forcing periods: ⌊4 × 3.98⌋ + 1 rows.
  const double periods = (0.09 - 0.04) / 2e-3 / (2 * std::numbers::pi);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + static_cast<long>(std::floor(4 * periods)) + 1);
  std::istringstream lines(r.out);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(first.rfind("0,0.3,", 0), 0u) << first;
}

TEST(RunupCommand, RefusesBadRatesAndSpeedsWithStatusTwo) {
  const auto zero = whirl("runup " + quick + " --controller pd --omega 0.1:2.0 --rate 0");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("--rate 0 must be > 0"), std::string::npos) << zero.err;
  const auto negative = whirl("runup " + quick + " --controller pd --omega 0.1:2.0 --rate 1e-3,-1e-3");
  EXPECT_EQ(negative.status, 2);
  EXPECT_NE(negative.err.find("--rate -0.001 must be > 0"), std::string::npos) << negative.err;
  const auto slow = whirl("runup " + quick + " --controller pd --omega 0.1:2.0 --rate 1e-9");
  EXPECT_EQ(slow.status, 2);
  EXPECT_NE(slow.err.find("simulation.step_budget"), std::string::npos) << slow.err;
  EXPECT_LT(slow.seconds, 5.0);  // refused before any computation
  const auto same = whirl("runup " + quick + " --controller pd --omega 0.5:0.5 --rate 1e-3");
  EXPECT_EQ(same.status, 2);
  EXPECT_NE(same.err.find("--omega TO must be different"), std::string::npos) << same.err;
  const auto malformed = whirl("runup " + quick + " --controller pd --omega 0.5 --rate 1e-3");
  EXPECT_EQ(malformed.status, 2);
  EXPECT_NE(malformed.err.find("--omega must be FROM:TO"), std::string::npos) << malformed.err;
}

TEST(RunupStudy, RefusesARateOfZeroAtItsLine) {
  const auto path = study_file("rate0", "[[runup]]\ncontroller = \"pd\"\nfrom = 0.1\nto = 2.0\nrates = [1e-3, 0]\n");
  const auto r = whirl("runup " + path.string() + " --controller pd --omega 0.1:0.2 --rate 1e-3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path.string() + ":9:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runup[0].rates[1] must be > 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(got 0)"), std::string::npos) << r.err;
  std::filesystem::remove(path);
}

TEST(RunupStudy, WithoutOmegaAndRateTheStudysTablesRun) {
  const auto path = study_file("tables",
                               "[model]\nU = 0.02\n[[runup]]\ncontroller = \"pd\"\nfrom = 0.3\nto = 0.2\n"
                               "rates = [1e-3, 2e-3]\n[[runup]]\ncontroller = \"pd\"\nfrom = 0.2\nto = 0.25\n"
                               "rates = [1e-3]\n");
  const auto r = whirl("runup " + path.string() + " --controller pd");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["ramps"].size(), 3u);
  EXPECT_EQ(j["ramps"][0]["direction"], "coast-down");
  EXPECT_EQ(j["ramps"][1]["rate"].get<double>(), 2e-3);
  EXPECT_EQ(j["ramps"][2]["direction"], "run-up");
  const auto none = whirl("runup " + quick + " --controller pd");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("the study has no [[runup]] for controller pd"), std::string::npos) << none.err;
  std::filesystem::remove(path);
}

TEST(DropCommand, RefusesADropWithoutGravity) {
  const auto r = whirl("drop " + quick + " --controller pd --omega 0.3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("model.W must be > 0 for a drop"), std::string::npos) << r.err;
  const auto path = study_file("w0", "[drop]\nomega = 0.3\n");
  const auto s = whirl("drop " + path.string() + " --controller pd --omega 0.3");
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("model.W must be > 0 for a drop"), std::string::npos) << s.err;
  std::filesystem::remove(path);
}

TEST(DropCommand, RefusesANegativeDropTime) {
  const auto r = whirl("drop " + quick + " --controller pd --omega 0.3 --set model.W=0.05 --set drop.tau=-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("drop.tau must be ≥ 0 (got -1)"), std::string::npos) << r.err;
}

// No friction, no imbalance: the rotor falls from its levitated height straight down and bounces elastically.
TEST(DropCommand, PrintsTheImpactAndTheSettledMotion) {
  const std::string set =
      " --set model.W=0.02 --set model.Kc=20 --set model.mu=0 --set model.U=0 --set drop.tau=5 "
      "--set drop.duration=100";
  const auto r = whirl("drop " + quick + " --controller pd --omega 0.3" + set);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["supply"], "off");
  EXPECT_EQ(j["outcome"], "running");
  EXPECT_EQ(j["settled_state"], "bouncing");
  EXPECT_EQ(j["whirl_direction"], "none");
  // Free fall from y0 = −W/(p − 1 − α/2) (to the magnets' x² term) to −c: v = √(2 W (c + y0)).
  const double y0 = -0.02 / (1.255 - 1 - 0.075), v = std::sqrt(2 * 0.02 * (0.5 + y0));
  EXPECT_NEAR(j["first_impact_speed"].get<double>() / v, 1.0, 5e-3);
  EXPECT_NEAR(j["first_impact_tau"].get<double>(), 5 + std::sqrt(2 * (0.5 + y0) / 0.02), 0.5);
  const auto csv = whirl("drop " + quick + " --controller pd --omega 0.3 --format csv" + set);
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("tau,omega,x,y,vx,vy,r,contact_force\n", 0), 0u);
}

// --out writes the figures in the study's formats (quick.toml: PNG and SVG), the history CSV and the JSON the
// command prints, into a folder marked as whirl's.
TEST(RunupCommand, OutWritesTheRadiusAndOneSpectrogramPerRateWithTheCsvAndJson) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whirl-runup-out-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto r = whirl("runup " + quick + " --controller pd --omega 0.3:0.34 --rate 1e-2,2e-2 --samples-per-period 4 " +
                       "--out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* format : {".png", ".svg"})
    for (const char* stem : {"pd-runup-radius", "pd-runup-spectrogram-1", "pd-runup-spectrogram-2"})
      EXPECT_GT(std::filesystem::file_size(dir / (std::string(stem) + format)), 0u) << stem << format;
  EXPECT_FALSE(std::filesystem::exists(dir / "pd-runup-spectrogram-3.png"));  // two rates, two spectrograms
  EXPECT_EQ(nlohmann::json::parse(whirl_test::slurp(dir / "pd-runup.json")), nlohmann::json::parse(r.out));
  const std::string csv = whirl_test::slurp(dir / "pd-runup.csv");
  EXPECT_EQ(csv.rfind("tau,omega,x,y,vx,vy,r,contact_force,rate\n", 0), 0u);
  // Rows of both rates, each row ending in its rate.
  EXPECT_NE(csv.find(",0.01\n"), std::string::npos);
  EXPECT_NE(csv.find(",0.02\n"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / ".whirl-report"));
  std::filesystem::remove_all(dir);
}

TEST(DropCommand, OutWritesTheOrbitAndTimeFiguresWithTheCsvAndJson) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whirl-drop-out-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto r = whirl("drop " + quick + " --controller tvs --omega 0.3 --set model.W=0.05 --set drop.tau=5 " +
                       "--set drop.duration=20 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* format : {".png", ".svg"})
    for (const char* stem : {"tvs-drop-orbit", "tvs-drop-time"})
      EXPECT_GT(std::filesystem::file_size(dir / (std::string(stem) + format)), 0u) << stem << format;
  EXPECT_EQ(nlohmann::json::parse(whirl_test::slurp(dir / "tvs-drop.json")), nlohmann::json::parse(r.out));
  EXPECT_EQ(whirl_test::slurp(dir / "tvs-drop.csv").rfind("tau,omega,x,y,vx,vy,r,contact_force\n", 0), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
