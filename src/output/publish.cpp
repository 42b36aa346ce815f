#include "output/publish.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/output_file.hpp"

namespace whirl {

namespace fs = std::filesystem;

namespace {

// ".<name><suffix><pid>": a hidden sibling of the target. (Built by append: GCC 12's -Wrestrict misfires
// on `"." + string`.)
fs::path sibling(const fs::path& target, const char* suffix, long pid = getpid()) {
  std::string name(".");
  name.append(target.filename().string()).append(suffix).append(std::to_string(pid));
  return target.parent_path() / name;
}

// WHIRL_TEST_KILL_AT=<step>: the tests stop the process at a publishing step, as a kill -9 would.
void test_kill_point(const char* step) {
  const char* at = std::getenv("WHIRL_TEST_KILL_AT");
  if (at && std::strcmp(at, step) == 0) ::raise(SIGKILL);
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH; }

bool is_report_folder(const fs::path& dir) {
  std::error_code error;
  return fs::is_regular_file(dir / report_marker, error);
}

// Swaps two paths atomically (Linux renameat2); false where the system cannot (then errno says why).
bool exchange_paths(const fs::path& a, const fs::path& b) {
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  if (std::getenv("WHIRL_TEST_NO_RENAME_EXCHANGE")) {
    errno = EINVAL;
    return false;
  }
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a, (void)b;
  errno = ENOSYS;
  return false;
#endif
}

// ".NAME.tmp-PID" / ".NAME.old-PID" → PID, else -1.
long staging_owner(const std::string& entry, const std::string& name, const char* suffix) {
  const std::string prefix = "." + name + suffix;
  if (entry.rfind(prefix, 0) != 0) return -1;
  const std::string digits = entry.substr(prefix.size());
  if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

bool is_within(const fs::path& inner, const fs::path& outer) {  // both canonical: inner == outer or below it
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

}  // namespace

std::string report_marker_text(const std::string& study_name) {
  return nlohmann::json{{"schema_version", report_schema_version}, {"study", study_name}}.dump() + "\n";
}

fs::path resolve_output_folder(const fs::path& given) {
  fs::path target = fs::absolute(given).lexically_normal();
  if (!target.has_filename() && target != target.root_path()) target = target.parent_path();
  return target;
}

void check_output_folder(const fs::path& target, const fs::path& study_path, const fs::path& cache,
                         const std::string& origin) {
  std::error_code error;
  const fs::path real = fs::weakly_canonical(target, error);
  const fs::path study_dir = fs::weakly_canonical(fs::absolute(study_path).parent_path(), error);
  const fs::path cwd = fs::current_path(error);
  if (real == real.root_path()) throw ReportInputError(origin + ": refusing to write a report over the root folder");
  if (is_within(study_dir, real))
    throw ReportInputError(origin + ": refusing to replace " + real.string() + ", which holds the study " +
                           study_path.string() + " (choose a new folder, e.g. " + (real / "report").string() + ")");
  if (is_within(cwd, real))
    throw ReportInputError(origin + ": refusing to replace " + real.string() +
                           ", the current folder or a parent of it");
  const bool in_a_cache =
      std::any_of(real.begin(), real.end(), [](const fs::path& part) { return part == ".whirl-cache"; });
  if (in_a_cache || real == fs::weakly_canonical(cache, error))
    throw ReportInputError(origin + ": refusing to write a report into the result cache " + real.string());
  if (!fs::exists(real, error)) return;
  if (!fs::is_directory(real, error))
    throw ReportInputError(origin + ": " + real.string() +
                           " is a file, not a report folder; whirl will not replace it");
  if (!is_report_folder(real) && !fs::is_empty(real, error))
    throw ReportInputError(origin + ": " + real.string() + " is not a whirl report folder (no " + report_marker +
                           "); whirl replaces only folders it wrote. Choose a new or empty folder.");
}

void recover_interrupted_publish(const fs::path& target) {
  const std::string name = target.filename().string();
  std::vector<std::pair<fs::path, bool>> stale;  // path, is an old (set-aside) report
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string entry_name = entry.path().filename().string();
    for (const char* suffix : {".tmp-", ".old-"}) {
      const long pid = staging_owner(entry_name, name, suffix);
      if (pid > 0 && pid != getpid() && !process_alive(pid))
        stale.emplace_back(entry.path(), std::string(suffix) == ".old-");
    }
  }
  if (!fs::exists(target, error)) {
    std::stable_sort(stale.begin(), stale.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [path, old] : stale)
      if (is_report_folder(path)) {
        fs::rename(path, target, error);
        if (!error) break;
      }
  }
  for (const auto& [path, old] : stale) fs::remove_all(path, error);
}

StagingDirectory::StagingDirectory(const fs::path& target, const std::string& origin) {
  const fs::path parent = target.parent_path();
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw ReportInputError(origin + ": cannot create " + parent.string() + " (" + error.message() + ")");
  path_ = sibling(target, ".tmp-");
  fs::remove_all(path_, error);
  if (!fs::create_directory(path_, error) || error)
    throw ReportInputError(origin + ": cannot write in " + parent.string() + " (" +
                           (error ? error.message() : std::string("permission denied")) + ")");
  // create_directory can succeed where files cannot be written (read-only mounts): probe.
  try {
    write_output_file(path_ / ".probe", "");
  } catch (const OutputError& e) {
    fs::remove_all(path_, error);
    throw ReportInputError(origin + ": " + e.what());
  }
  fs::remove(path_ / ".probe", error);
}

StagingDirectory::~StagingDirectory() {
  if (!released_) {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
}

void StagingDirectory::publish(const fs::path& target) {
  test_kill_point("staged");
  std::error_code error;
  const bool had_old = fs::exists(target, error);
  if (had_old) test_kill_point("set-aside");  // (the exchange sets nothing aside: the same moment)
  if (had_old && exchange_paths(path_, target)) {
    released_ = true;
    test_kill_point("exchanged");
    fs::remove_all(path_, error);  // now the previous folder
    test_kill_point("published");
    return;
  }
  const fs::path old = sibling(target, ".old-");
  if (had_old) {
    fs::remove_all(old, error);
    fs::rename(target, old, error);
    if (error)
      throw std::runtime_error("cannot move the previous folder " + target.string() + " aside: " + error.message());
    test_kill_point("between-renames");
  }
  fs::rename(path_, target, error);
  if (error) {
    const std::string reason = error.message();
    if (had_old) fs::rename(old, target, error);
    throw std::runtime_error("cannot move the new folder into " + target.string() + ": " + reason);
  }
  released_ = true;
  test_kill_point("exchanged");
  if (had_old) fs::remove_all(old, error);
  test_kill_point("published");
}

void prepare_command_output(CommandOutput& output, const std::string& out, const std::filesystem::path& study_path,
                            bool writer) {
  if (out.empty()) return;
  output.target = resolve_output_folder(out);
  const std::string origin = "--out " + out;
  const std::filesystem::path cache = output.target.parent_path() / ".whirl-cache";
  check_output_folder(output.target, study_path, cache, origin);
  if (!writer) return;
  recover_interrupted_publish(output.target);
  check_output_folder(output.target, study_path, cache, origin);
  output.staging.emplace(output.target, origin);
}

}  // namespace whirl
