// `whirl map` end to end on the built binary: a map row is `whirl sweep --set` of its value, bad keys are
// refused with exit status 2, and the numbers are bitwise the same on 1 and 2 threads and 2 MPI ranks.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>
#include <sstream>

#include "run_whirl.hpp"

namespace {

const std::string binary = WHIRL_BINARY;
const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";
// Few speeds across the TVS onset, few P2 values: seconds.
const std::string small_map = " --controller tvs --param controller.tvs.P2=0:0.1:3 --omega 0.6:0.8:5";

void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

whirl_test::Invocation whirl(const std::string& args) {
  return whirl_test::run_captured(binary + " " + args, "whirl-map-test");
}

TEST(MapCommand, ARowEqualsTheSweepWithItsValueSet) {
  const auto map = whirl("map " + quick + small_map + " --format json --direction both");
  ASSERT_EQ(map.status, 0) << map.err;
  const nlohmann::json m = nlohmann::json::parse(map.out);
  const auto csv = whirl("map " + quick + small_map + " --direction both");
  ASSERT_EQ(csv.status, 0) << csv.err;
  const auto sweep =
      whirl("sweep " + quick +
            " --controller tvs --set controller.tvs.P2=0.05 --omega 0.6:0.8:5 --direction both --format json");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const nlohmann::json s = nlohmann::json::parse(sweep.out);
  ASSERT_EQ(s["chains"].size(), 2u);
  for (const nlohmann::json& chain : s["chains"]) {
    const std::string direction = chain["direction"];
    // The onset of row P2 = 0.05 in the map is the sweep's.
    EXPECT_EQ(m["onset"][direction][1]["value"].get<double>(), 0.05);
    EXPECT_EQ(m["onset"][direction][1]["onset"], chain["onset"]) << direction;
    // Every speed: class, period and max_radius, to the printed digits of the CSV.
    for (const nlohmann::json& speed : chain["speeds"]) {
      std::ostringstream row;
      row.precision(10);
      row << "\n0.05," << speed["omega"].get<double>() << ',' << direction << ',' << speed["class"].get<std::string>()
          << ',' << (speed["period"].is_null() ? std::string() : std::to_string(speed["period"].get<int>())) << ','
          << speed["max_radius"].get<double>() << '\n';
      EXPECT_NE(csv.out.find(row.str()), std::string::npos) << "missing map row:" << row.str();
    }
  }
  // Header and one row per (value, direction, speed).
  EXPECT_EQ(csv.out.rfind("param,omega,direction,class,period,max_radius\n", 0), 0u);
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 1 + 3 * 2 * 5);
}

TEST(MapCommand, RefusesAKeyOfAnotherControllerWithStatusTwo) {
  const auto r = whirl("map " + quick + " --controller pd --param controller.tvs.P2=0:0.1:3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("controller.tvs.P2 is a key of controller tvs"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(MapCommand, RefusesAnUnknownDirectionWithStatusTwo) {
  const auto r = whirl("map " + quick + " --controller tvs --param controller.tvs.P2=0:0.1:3 --direction sideways");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "--direction must be up, down or both (got sideways)\n");
  EXPECT_TRUE(r.out.empty());
}

TEST(MapCommand, RefusesNonNumericKeysAndBadValuesWithStatusTwo) {
  for (const std::string param : {"controller.tvs.label=0:1:3", "figures.preset=0:1:3", "report.name=1:2:3",
                                  "controller.tvs.P1=0.5:2:3", "controller.tvs.P2=0:0.1:1", "model.nothing=0:1:3"}) {
    const auto r = whirl("map " + quick + " --controller tvs --param " + param);
    EXPECT_EQ(r.status, 2) << param << ": " << r.err;
    EXPECT_NE(r.err.find("quick.toml"), std::string::npos) << r.err;
  }
}

TEST(MapCommand, OutputIsBitwiseTheSameOnOneAndTwoThreads) {
  const auto one = whirl("map " + quick + small_map + " --jobs 1 --format json");
  const auto two = whirl("map " + quick + small_map + " --jobs 2 --format json");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const auto csv1 = whirl("map " + quick + small_map + " --jobs 1");
  const auto csv2 = whirl("map " + quick + small_map + " --jobs 2");
  EXPECT_EQ(csv1.out, csv2.out);
}

TEST(MapCommand, OutputIsBitwiseTheSameOnTwoMpiRanks) {
  if (whirl_test::run_captured("command -v mpirun", "whirl-map-mpirun").status != 0) GTEST_SKIP() << "no mpirun";
  const auto one = whirl("map " + quick + small_map + " --jobs 1");
  // As root Open MPI needs --allow-run-as-root; 2 ranks on 2 cores may need --oversubscribe.
  const auto ranks = whirl_test::run_captured(
      "mpirun --allow-run-as-root --oversubscribe -np 2 " + binary + " map " + quick + small_map + " --jobs 1",
      "whirl-map-mpi");
  ASSERT_EQ(ranks.status, 0) << ranks.err;
  EXPECT_EQ(ranks.out, one.out);  // rank 0 prints once, the same bytes
}

TEST(MapCommand, ShowsProgressWithAnEtaOnATerminal) {
  // script(1) gives the command a terminal; without one the progress line stays silent.
  if (whirl_test::run_captured("command -v script", "whirl-map-script").status != 0) GTEST_SKIP() << "no script(1)";
  const auto tty = whirl_test::run_captured(
      "script -qec '" + binary + " map " + quick + small_map + " --jobs 1 >/dev/null' /dev/null", "whirl-map-tty");
  EXPECT_EQ(tty.status, 0) << tty.err;
  EXPECT_NE(tty.out.find("ETA"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("3/3"), std::string::npos) << tty.out;
  const auto piped = whirl("map " + quick + small_map + " --jobs 1");
  EXPECT_EQ(piped.err.find("ETA"), std::string::npos);
}

TEST(MapCommand, WritesTheRegimeMapFigureAndData) {
  const std::string dir = std::filesystem::temp_directory_path() / ("whirl-map-out-" + std::to_string(getpid()));
  const auto r = whirl("map " + quick + small_map + " --out " + dir + " --set 'figures.formats=[\"png\"]'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"tvs-map-P2.png", "tvs-map-P2.csv", "tvs-map-P2.json"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / name)) << name;
  EXPECT_EQ(whirl_test::slurp(std::filesystem::path(dir) / "tvs-map-P2.csv"), r.out);
  std::filesystem::remove_all(dir);
}

// `whirl report` under mpirun: the other ranks compute map chains for rank 0, which writes the report. The
// results are the same bytes as one process: summary.json apart from its provenance, and every data file.
TEST(MapCommand, AReportUnderMpirunIsTheSameAsOneProcess) {
  namespace fs = std::filesystem;
  if (whirl_test::run_captured("command -v mpirun", "whirl-report-mpirun").status != 0) GTEST_SKIP() << "no mpirun";
  const fs::path base = fs::temp_directory_path() / ("whirl-report-mpi-" + std::to_string(getpid()));
  fs::create_directories(base);
  const std::string args = " report " + quick + " --no-cache --jobs 1 --set 'figures.formats=[\"png\"]' --out ";
  const auto one = whirl_test::run_captured(binary + args + (base / "one").string(), "whirl-report-one");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto ranks = whirl_test::run_captured(
      "mpirun --allow-run-as-root --oversubscribe -np 2 " + binary + args + (base / "ranks").string(),
      "whirl-report-mpi");
  ASSERT_EQ(ranks.status, 0) << ranks.err;
  auto results_of = [](const fs::path& dir) {
    nlohmann::json s = nlohmann::json::parse(whirl_test::slurp(dir / "summary.json"));
    s.erase("provenance");  // date, machine, threads and stage times differ by design
    return s;
  };
  const nlohmann::json a = results_of(base / "one"), b = results_of(base / "ranks");
  EXPECT_FALSE(a["maps"].empty());  // the quick study has maps: the ranks had work to share
  EXPECT_EQ(a, b);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(base / "one" / "data")) {
    ++files;
    EXPECT_EQ(whirl_test::slurp(entry.path()), whirl_test::slurp(base / "ranks" / "data" / entry.path().filename()))
        << entry.path().filename();
  }
  EXPECT_GT(files, 0);
  fs::remove_all(base);
}

// --out is whirl's own folder (output/publish.hpp): a user's folder is refused before any computation and
// left as it was; whirl's previous map folder is replaced as a whole, nothing of the old run left in it; a file
// a user added to it is refused unless --force.
TEST(MapCommand, OutReplacesOnlyAFolderWhirlWrote) {
  namespace fs = std::filesystem;
  const fs::path user = fs::temp_directory_path() / ("whirl-map-user-" + std::to_string(getpid()));
  fs::create_directories(user);
  write_text(user / "tvs-map-P2.csv", "a user's own file\n");
  const auto refused = whirl("map " + quick + small_map + " --out " + user.string());
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find(user.string()), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(".whirl-report"), std::string::npos) << refused.err;
  EXPECT_EQ(refused.out, "");  // refused before computing: no map printed
  EXPECT_EQ(whirl_test::slurp(user / "tvs-map-P2.csv"), "a user's own file\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(user), fs::directory_iterator()), 1);
  fs::remove_all(user);

  const fs::path out = fs::temp_directory_path() / ("whirl-map-mine-" + std::to_string(getpid()));
  const std::string png = " --set 'figures.formats=[\"png\"]'";
  ASSERT_EQ(whirl("map " + quick + small_map + " --out " + out.string() + png).status, 0);
  EXPECT_TRUE(fs::exists(out / ".whirl-report"));
  // A file left by hand in whirl's folder is not whirl's: refused, naming it, unless --force.
  write_text(out / "stale.txt", "left by hand in whirl's folder\n");
  const auto refused_again = whirl("map " + quick + small_map + " --out " + out.string() + png);
  EXPECT_EQ(refused_again.status, 2) << refused_again.err;
  EXPECT_NE(refused_again.err.find("stale.txt"), std::string::npos) << refused_again.err;
  EXPECT_TRUE(fs::exists(out / "stale.txt"));
  const auto again = whirl("map " + quick + small_map + " --out " + out.string() + png + " --force");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(out / "stale.txt"));  // the folder was replaced, not written into
  EXPECT_TRUE(fs::exists(out / "tvs-map-P2.png"));
  for (const auto& entry : fs::directory_iterator(out.parent_path()))  // no staging folder left beside it
    EXPECT_EQ(entry.path().filename().string().find(".whirl-map-mine-"), std::string::npos) << entry.path();
  fs::remove_all(out);
}

}  // namespace
