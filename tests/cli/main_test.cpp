// The help stands alone: `whirl --help` and every subcommand's help explain themselves, show an example and
// point at nothing outside the repository; every option they list is documented in the man page
// (docs/whirl.1) and in docs/interfaces.md; the man page is well-formed and installed.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

const std::string source_dir = WHIRL_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Shell {
  int status;
  std::string out;
};

Shell shell(const std::string& command) {
  const fs::path out = fs::temp_directory_path() / ("whirl-help-" + std::to_string(getpid()));
  const int raw = std::system((command + " >" + out.string() + " 2>&1").c_str());
  Shell r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out)};
  fs::remove(out);
  return r;
}

Shell help(const std::string& subcommand) {
  return shell(std::string(WHIRL_BINARY) + (subcommand.empty() ? "" : " " + subcommand) + " --help");
}

// The subcommand names listed under "Subcommands:" in `whirl --help`.
std::vector<std::string> subcommands() {
  std::vector<std::string> names;
  std::istringstream lines(help("").out);
  std::string line;
  bool in_list = false;
  while (std::getline(lines, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      in_list = true;
      continue;
    }
    if (!in_list) continue;
    if (line.size() < 3 || line[0] != ' ' || line[2] == ' ') {
      if (!names.empty()) break;
      continue;
    }
    names.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return names;
}

// The long options (--name) a help text lists in its option table (lines starting with spaces).
std::set<std::string> listed_options(const std::string& text) {
  std::set<std::string> options;
  std::istringstream lines(text);
  std::string line;
  const std::regex option("^\\s+(?:-[a-zA-Z],)?(--[a-z][a-z0-9-]*)");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, option)) options.insert(m[1]);
  }
  return options;
}

// roff writes each '-' of an option as "\-".
std::string roff(const std::string& option) {
  std::string out;
  for (char c : option) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

TEST(HelpText, ListsTheSubcommandsAndExitsZero) {
  const Shell top = help("");
  EXPECT_EQ(top.status, 0) << top.out;
  const auto names = subcommands();
  for (const char* expected : {"report", "sweep", "orbit"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected << " in\n" << top.out;
  EXPECT_NE(top.out.find("Exit status"), std::string::npos) << top.out;
  EXPECT_NE(top.out.find("Example"), std::string::npos) << top.out;
}

TEST(HelpText, EverySubcommandHasAnExampleAndPointsNowhereOutsideTheRepository) {
  for (const std::string& name : subcommands()) {
    const Shell h = help(name);
    EXPECT_EQ(h.status, 0) << name;
    const auto example = h.out.find("Example");
    EXPECT_NE(example, std::string::npos) << "whirl " << name << " --help shows no example:\n" << h.out;
    if (example != std::string::npos) {
      EXPECT_NE(h.out.find("whirl " + name + " ", example), std::string::npos) << "the example runs whirl " << name;
    }
    for (const char* outside : {"DESIGN", "../shared", "shared/"})
      EXPECT_EQ(h.out.find(outside), std::string::npos) << "whirl " << name << " --help names " << outside;
  }
  for (const char* outside : {"DESIGN", "../shared", "shared/"})
    EXPECT_EQ(help("").out.find(outside), std::string::npos);
}

// An unknown command says so and lists the commands; so does a call with none (exit 2, bad input).
TEST(HelpText, AnUnknownCommandIsNamedWithTheListOfCommands) {
  const Shell unknown = shell(std::string(WHIRL_BINARY) + " reprot paper.toml");
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown command 'reprot'"), std::string::npos) << unknown.out;
  const Shell none = shell(std::string(WHIRL_BINARY));
  EXPECT_EQ(none.status, 2) << none.out;
  for (const std::string& name : subcommands()) {
    EXPECT_NE(unknown.out.find(name), std::string::npos) << name << " not listed in: " << unknown.out;
    EXPECT_NE(none.out.find(name), std::string::npos) << name << " not listed in: " << none.out;
  }
}

// The examples name the studies where an installed whirl has them, not a clone's reports/.
TEST(HelpText, ExamplesUseTheInstalledStudies) {
  for (const std::string& name : subcommands()) {
    const std::string out = help(name).out;
    const std::size_t example = out.find("Example");
    ASSERT_NE(example, std::string::npos) << name;
    EXPECT_EQ(out.find(" reports/", example), std::string::npos) << "whirl " << name << " --help:\n" << out;
  }
  EXPECT_NE(help("").out.find("share/whirl/studies"), std::string::npos);
}

TEST(HelpText, EveryOptionIsDocumentedInTheManPageAndInInterfaces) {
  const std::string man = slurp(source_dir + "/docs/whirl.1");
  const std::string interfaces = slurp(source_dir + "/docs/interfaces.md");
  ASSERT_FALSE(man.empty());
  ASSERT_FALSE(interfaces.empty());
  for (const std::string& name : subcommands()) {
    EXPECT_NE(man.find(".B whirl " + name), std::string::npos) << "docs/whirl.1 has no synopsis for whirl " << name;
    EXPECT_NE(interfaces.find("### `whirl " + name), std::string::npos)
        << "docs/interfaces.md has no section for whirl " << name;
    const auto options = listed_options(help(name).out);
    EXPECT_FALSE(options.empty()) << name;
    for (const std::string& option : options) {
      if (option == "--help") continue;
      EXPECT_NE(man.find(roff(option)), std::string::npos)
          << "docs/whirl.1 does not document whirl " << name << " " << option;
      EXPECT_NE(interfaces.find("`" + option), std::string::npos)
          << "docs/interfaces.md does not document whirl " << name << " " << option;
    }
  }
}

TEST(ManPage, RendersWithoutGroffWarnings) {
  if (shell("command -v groff").status != 0) GTEST_SKIP() << "groff is not installed";
  const Shell r = shell("groff -man -ww -z " + source_dir + "/docs/whirl.1");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "") << "groff warnings:\n" << r.out;
}

TEST(ManPage, IsInstalledIntoShareManMan1) {
  const fs::path prefix = fs::temp_directory_path() / ("whirl-install-" + std::to_string(getpid()));
  fs::remove_all(prefix);
  const Shell r = shell("cmake --install " + std::string(WHIRL_BINARY_DIR) + " --prefix " + prefix.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(prefix / "share/man/man1/whirl.1"), slurp(source_dir + "/docs/whirl.1"));
  EXPECT_TRUE(fs::is_regular_file(prefix / "bin/whirl"));
  fs::remove_all(prefix);
}

}  // namespace

// The 3D back end is opened when a 3D scene is drawn, not at start-up: libOSMesa brings libLLVM, and
// loading it cost each whirl process more than all of a short sweep (docs/architecture.md). The loader's
// trace (what ldd prints) lists what a plain start maps.
TEST(StartUp, LoadsNoThreeDimensionalBackEndUntilASceneIsDrawn) {
  const std::string loaded = shell("LD_TRACE_LOADED_OBJECTS=1 " + std::string(WHIRL_BINARY)).out;
  EXPECT_NE(loaded.find("libcairo"), std::string::npos) << loaded;  // the trace is what it claims to be
  EXPECT_EQ(loaded.find("libOSMesa"), std::string::npos) << loaded;
  EXPECT_EQ(loaded.find("libLLVM"), std::string::npos) << loaded;
}
