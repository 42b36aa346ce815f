// `whirl attractors` end to end on the built binary: the CSV and JSON agree with each other and with the
// basin arithmetic, bad input is refused with exit status 2 before any work, and the numbers are bitwise the
// same on 1 and 2 threads and on 2 MPI ranks.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "run_whirl.hpp"

namespace {

const std::string binary = WHIRL_BINARY;
const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";
// PD where the safe synchronous orbit coexists with strikes, and where it is alone: seconds.
const std::string census = " --controller pd --omega 1.7:1.9:3 --starts 24";

whirl_test::Invocation whirl(const std::string& args) {
  return whirl_test::run_captured(binary + " " + args, "whirl-attractors-test");
}

TEST(AttractorsCommand, CsvRowsAreTheJsonAttractorsWithWilsonIntervals) {
  const auto json = whirl("attractors " + quick + census + " --format json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto csv = whirl("attractors " + quick + census);
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("omega,attractor,class,period,basin_fraction,basin_low,basin_high,max_radius,"
                          "contact_fraction,starts\n",
                          0),
            0u);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["speeds"].size(), 3u);
  EXPECT_EQ(j["settings"]["starts"], 24);
  for (const char* key : {"position_radius", "velocity_bound", "match_tol", "capture_radius", "capture_periods",
                          "cell_size", "cloud_match", "branch_tol", "batch", "radius_limit", "contact_limit"})
    EXPECT_TRUE(j["settings"].contains(key)) << key;  // every setting the census result depends on
  std::size_t rows = 0;
  for (const nlohmann::json& speed : j["speeds"]) {
    EXPECT_EQ(speed["sampled"], 24);
    EXPECT_EQ(speed["starts"].size(), 26u);  // 24 sampled + the initial state + the linear orbit
    double total = 0.0;
    int hits = 0;
    for (const nlohmann::json& a : speed["attractors"]) {
      ++rows;
      const double p = a["basin"]["fraction"];
      total += p;
      hits += a["sampled_hits"].get<int>();
      EXPECT_DOUBLE_EQ(p, a["sampled_hits"].get<int>() / 24.0);
      EXPECT_LE(a["basin"]["low"].get<double>(), p);
      EXPECT_GE(a["basin"]["high"].get<double>(), p);
      // Every start the attractor lists points back at it.
      for (int s : a["starts"]) EXPECT_EQ(speed["starts"][s]["attractor"], a["attractor"]);
      std::ostringstream row;
      row.precision(10);
      row << '\n'
          << speed["omega"].get<double>() << ',' << a["attractor"].get<int>() << ',' << a["class"].get<std::string>()
          << ',';
      EXPECT_NE(csv.out.find(row.str()), std::string::npos) << "missing CSV row " << row.str();
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_EQ(hits, 24);
  }
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.out.begin(), csv.out.end(), '\n')), 1 + rows);
  // At Ω = 1.9 the contact-free synchronous orbit exists (the upward sweep's branch), r ≈ 0.21.
  bool safe_orbit = false;
  for (const nlohmann::json& a : j["speeds"][2]["attractors"])
    safe_orbit = safe_orbit || (a["class"] == "period-1" && std::abs(a["max_radius"].get<double>() - 0.21) < 0.02);
  EXPECT_TRUE(safe_orbit) << j["speeds"][2].dump();
  EXPECT_NE(j["speeds"][2]["verdict"], "no-safe-attractor");
}

TEST(AttractorsCommand, OutputIsBitwiseTheSameOnOneAndTwoThreads) {
  const auto one = whirl("attractors " + quick + census + " --jobs 1 --format json");
  const auto two = whirl("attractors " + quick + census + " --jobs 2 --format json");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const auto single1 = whirl("attractors " + quick + " --controller pd --omega 1.9 --starts 24 --jobs 1");
  const auto single2 = whirl("attractors " + quick + " --controller pd --omega 1.9 --starts 24 --jobs 2");
  EXPECT_EQ(single1.out, single2.out);
}

TEST(AttractorsCommand, OutputIsBitwiseTheSameOnTwoMpiRanks) {
  if (whirl_test::run_captured("command -v mpirun", "whirl-attractors-mpirun").status != 0) GTEST_SKIP() << "no mpirun";
  const auto one = whirl("attractors " + quick + census + " --jobs 1 --format json");
  const auto ranks = whirl_test::run_captured("mpirun --allow-run-as-root --oversubscribe -np 2 " + binary +
                                                  " attractors " + quick + census + " --jobs 1 --format json",
                                              "whirl-attractors-mpi");
  ASSERT_EQ(ranks.status, 0) << ranks.err;
  EXPECT_EQ(ranks.out, one.out);
  // Speeds are dealt as ranks ask (runs of at least --jobs speeds): who computes what changes, the bytes do not.
  const std::string grid = " --controller tvs --omega 0.3:1.9:9 --starts 8 --format json";
  const auto alone = whirl("attractors " + quick + grid + " --jobs 1");
  ASSERT_EQ(alone.status, 0) << alone.err;
  for (const char* layout : {"-np 2 ", "-np 3 "}) {
    const auto dealt = whirl_test::run_captured("mpirun --allow-run-as-root --oversubscribe " + std::string(layout) +
                                                    binary + " attractors " + quick + grid + " --jobs 2",
                                                "whirl-attractors-mpi-grid");
    ASSERT_EQ(dealt.status, 0) << layout << dealt.err;
    EXPECT_EQ(dealt.out, alone.out) << layout;
  }
}

// The report's census and basin slices under mpirun: the ranks share the speeds rank 0 finds missing from the
// cache (its list counts), and the census — summary.json's envelope, every data/<controller>-attractors.csv —
// is the same bytes as one process on one thread: cold, and again from a cache holding only part of the entries
// (every other one removed), two threads a rank.
TEST(AttractorsCommand, AReportsCensusOverTwoMpiRanksIsTheSameAsOneProcess) {
  namespace fs = std::filesystem;
  if (whirl_test::run_captured("command -v mpirun", "whirl-report-census-mpirun").status != 0)
    GTEST_SKIP() << "no mpirun";
  const fs::path base = fs::temp_directory_path() / ("whirl-report-census-mpi-" + std::to_string(getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "cached");
  const std::string args = " report " + quick + " --set 'figures.formats=[\"png\"]' --out ";
  const auto one = whirl_test::run_captured(binary + args + (base / "one").string() + " --no-cache --jobs 1",
                                            "whirl-report-census-one");
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -np 2 ";
  const auto cold = whirl_test::run_captured(mpirun + binary + args + (base / "cold").string() + " --jobs 1",
                                             "whirl-report-census-cold");
  ASSERT_EQ(cold.status, 0) << cold.err;
  fs::rename(base / ".whirl-cache", base / "cached" / ".whirl-cache");
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(base / "cached" / ".whirl-cache")) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());
  ASSERT_GT(entries.size(), 4u);
  for (std::size_t i = 0; i < entries.size(); i += 2) fs::remove(entries[i]);
  const auto partial = whirl_test::run_captured(
      mpirun + binary + args + (base / "cached" / "partial").string() + " --jobs 2", "whirl-report-census-partial");
  ASSERT_EQ(partial.status, 0) << partial.err;
  EXPECT_EQ(partial.err.find("(0 cached results reused)"), std::string::npos) << partial.err;

  auto summary_of = [](const fs::path& dir) { return nlohmann::json::parse(whirl_test::slurp(dir / "summary.json")); };
  const nlohmann::json reference = summary_of(base / "one");
  ASSERT_TRUE(reference["envelope"]["pd"].contains("census")) << reference["envelope"].dump();
  for (const fs::path& dir : {base / "cold", base / "cached" / "partial"}) {
    nlohmann::json ranks = summary_of(dir);
    EXPECT_EQ(ranks["envelope"], reference["envelope"]) << dir;
    ranks.erase("provenance");  // date, machine, threads and stage times differ by design
    nlohmann::json alone = reference;
    alone.erase("provenance");
    EXPECT_EQ(ranks, alone) << dir;
    for (const char* controller : {"pd", "tvs", "pd-mean"}) {
      const std::string csv = std::string("data/") + controller + "-attractors.csv";
      EXPECT_FALSE(whirl_test::slurp(base / "one" / csv).empty()) << csv;
      EXPECT_EQ(whirl_test::slurp(dir / csv), whirl_test::slurp(base / "one" / csv)) << dir / csv;
    }
  }
  fs::remove_all(base);
}

TEST(AttractorsCommand, RefusesBadInputWithStatusTwoBeforeAnyWork) {
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {" --controller pd --omega 1.9 --starts 0", "--starts must be in [1, 4096] (got 0)"},
      {" --controller pd --omega 1.9 --starts 5000", "--starts must be in [1, 4096] (got 5000)"},
      {" --controller pd --omega 0", "--omega must be a speed W in [0.001, 1000]"},
      {" --controller pd --omega fast", "(got fast)"},
      {" --controller nobody --omega 1.9", "--controller nobody is not a controller"},
      {" --controller pd --omega 1.9 --set attractors.velocity_bound=0", "attractors.velocity_bound"},
      {" --controller pd --omega 1.9 --set attractors.velocity_bound=-1", "(got -1)"},
      {" --controller pd --omega 1.9 --set attractors.match_tol=0", "attractors.match_tol"},
      {" --controller pd --omega 1.9 --set attractors.starts=0", "attractors.starts"},
      {" --controller pd --omega 1.9 --set attractors.from=0.05", "attractors.from"},
      {" --controller pd --omega 1.9 --set attractors.position_radius=0.99", "attractors.position_radius"},
  };
  for (const Case& c : cases) {
    const auto r = whirl("attractors " + quick + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

// --out is whirl's own folder, as for whirl map: a user's folder is refused before any work and left as it was;
// a new one gets the CSV and JSON the command prints, and whirl's marker.
TEST(AttractorsCommand, OutWritesTheTablesAndNeverAUsersFolder) {
  namespace fs = std::filesystem;
  const fs::path user = fs::temp_directory_path() / ("whirl-attractors-user-" + std::to_string(getpid()));
  fs::create_directories(user);
  { std::ofstream(user / "notes.txt") << "mine\n"; }
  const auto refused = whirl("attractors " + quick + " --controller pd --omega 1.9 --starts 8 --out " + user.string());
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(refused.out, "");
  EXPECT_EQ(whirl_test::slurp(user / "notes.txt"), "mine\n");
  fs::remove_all(user);
  const fs::path out = fs::temp_directory_path() / ("whirl-attractors-out-" + std::to_string(getpid()));
  const auto written = whirl("attractors " + quick + " --controller pd --omega 1.9 --starts 8 --out " + out.string());
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_EQ(whirl_test::slurp(out / "pd-attractors.csv"), written.out);
  EXPECT_TRUE(fs::exists(out / "pd-attractors.json"));
  EXPECT_TRUE(fs::exists(out / ".whirl-report"));
  fs::remove_all(out);
}

}  // namespace
