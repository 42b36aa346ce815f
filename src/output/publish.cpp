#include "output/publish.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/output_file.hpp"

namespace whirl {

namespace fs = std::filesystem;

namespace {

// ".<name><suffix><pid>": a hidden sibling's name. (Built by append: GCC 12's -Wrestrict misfires on
// `"." + string`.)
std::string sibling_name(const std::string& target_name, const char* suffix, long pid = getpid()) {
  std::string name(".");
  name.append(target_name).append(suffix).append(std::to_string(pid));
  return name;
}

// WHIRL_TEST_KILL_AT=<step>: the tests stop the process at a publishing step, as a kill -9 would.
void test_kill_point(const char* step) {
  const char* at = std::getenv("WHIRL_TEST_KILL_AT");
  if (at && std::strcmp(at, step) == 0) ::raise(SIGKILL);
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH; }

// The start time of process `pid` (clock ticks since boot, /proc/PID/stat field 22), or -1 where unknown:
// with the PID it tells a process from a later one that reuses its number.
long long process_start(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i)
    if (!(fields >> field)) return -1;
  try {
    return std::stoll(field);
  } catch (const std::exception&) {
    return -1;
  }
}

// This run's identity: PID, start time and a random token, in every staging folder it makes.
const std::string& run_token() {
  static const std::string token = [] {
    std::random_device device;
    std::mt19937_64 mix(device() ^
                        static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::ostringstream out;
    out << std::hex << mix() << mix();
    return out.str();
  }();
  return token;
}

std::string staging_identity(const std::string& target_name) {
  return nlohmann::json{{"target", target_name},
                        {"pid", static_cast<long>(getpid())},
                        {"start", process_start(getpid())},
                        {"run", run_token()}}
             .dump() +
         "\n";
}

std::optional<nlohmann::json> read_json_file(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(path, error))) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// `dir` is `.NAME.tmp-PID` / `.NAME.old-PID` of a whirl that is gone: it carries whirl's staging marker naming
// NAME and PID, and that process no longer runs (or a later process reuses its number).
bool staged_by_dead_whirl(const fs::path& dir, const std::string& target_name, long pid) {
  const std::optional<nlohmann::json> mark = read_json_file(dir / staging_marker);
  if (!mark || !mark->is_object()) return false;
  const auto string_of = [&](const char* key) {
    return mark->contains(key) && (*mark)[key].is_string() ? (*mark)[key].get<std::string>() : std::string();
  };
  const auto integer_of = [&](const char* key) {
    return mark->contains(key) && (*mark)[key].is_number_integer() ? (*mark)[key].get<long long>() : -2LL;
  };
  if (string_of("target") != target_name || integer_of("pid") != pid) return false;
  if (pid == getpid() && string_of("run") == run_token()) return false;  // this very run
  if (!process_alive(pid)) return true;
  const long long start = integer_of("start");
  return start >= 0 && process_start(pid) >= 0 && process_start(pid) != start;
}

bool is_report_folder(const fs::path& dir) {
  std::error_code error;
  return fs::is_regular_file(fs::symlink_status(dir / report_marker, error));
}

bool no_rename_flags() { return std::getenv("WHIRL_TEST_NO_RENAME_EXCHANGE") != nullptr; }

// Swaps `a` and `b` under the directory `dir` atomically (Linux renameat2); false where the system cannot
// (errno says why).
bool exchange_at(int dir, const std::string& a, const std::string& b) {
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  if (no_rename_flags()) {
    errno = EINVAL;
    return false;
  }
  return ::renameat2(dir, a.c_str(), dir, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)dir, (void)a, (void)b;
  errno = ENOSYS;
  return false;
#endif
}

// Renames `from` to `to` under `dir` only if `to` does not exist: 0, or errno (EEXIST when it does). Where the
// system lacks RENAME_NOREPLACE, a plain rename, which replaces at most an empty folder.
int rename_no_replace(int dir, const std::string& from, const std::string& to) {
#if defined(__linux__) && defined(RENAME_NOREPLACE)
  if (!no_rename_flags()) {
    if (::renameat2(dir, from.c_str(), dir, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
    if (errno != EINVAL && errno != ENOSYS) return errno;
  }
#endif
  if (::renameat(dir, from.c_str(), dir, to.c_str()) == 0) return 0;
  return errno == ENOTEMPTY ? EEXIST : errno;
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

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  const std::size_t shown = std::min<std::size_t>(names.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > shown) text += " and " + std::to_string(names.size() - shown) + " more";
  return text;
}

// Every regular file under `dir` (relative, generic form, sorted), the staging marker left out.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!fs::is_regular_file(entry.symlink_status())) continue;
    const std::string rel = entry.path().lexically_relative(dir).generic_string();
    if (rel != staging_marker && rel != report_marker) files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The reason `real` (an existing directory) is a mount point, or nothing: it cannot be renamed, so whirl
// could not publish over it.
bool is_mount_point(const fs::path& real) {
  struct stat self {};
  struct stat parent {};
  if (::lstat(real.c_str(), &self) != 0 || ::stat(real.parent_path().c_str(), &parent) != 0) return false;
  return self.st_dev != parent.st_dev || (self.st_ino == parent.st_ino && self.st_dev == parent.st_dev);
}

std::string foreign_reason(const fs::path& dir, const std::vector<std::string>& foreign) {
  const std::optional<nlohmann::json> mark = read_json_file(dir / report_marker);
  const bool listing = mark && mark->is_object() && mark->contains("files") && (*mark)["files"].is_array();
  return dir.string() + " holds files whirl did not write: " + listed(foreign) +
         (listing ? "" : " (its marker, from an older whirl, lists no files)") +
         ". Move them out, or pass --force to replace the folder (and delete them with it)";
}

}  // namespace

std::string report_marker_text(const std::string& study_name, const std::string& command,
                               const std::vector<std::string>& files) {
  return nlohmann::json{
             {"schema_version", report_schema_version}, {"study", study_name}, {"command", command}, {"files", files}}
             .dump() +
         "\n";
}

fs::path resolve_output_folder(const fs::path& given) {
  fs::path target = fs::absolute(given).lexically_normal();
  if (!target.has_filename() && target != target.root_path()) target = target.parent_path();
  std::error_code error;
  if (fs::is_symlink(fs::symlink_status(target, error))) {  // publish through the link: replace what it names
    const fs::path real = fs::weakly_canonical(target, error);
    if (!error) target = real;
  }
  return target;
}

fs::path study_folder(const fs::path& study_path) { return fs::absolute(study_path).parent_path(); }

std::vector<std::string> foreign_entries(const fs::path& dir) {
  std::set<std::string> listed_files;
  const std::optional<nlohmann::json> mark = read_json_file(dir / report_marker);
  if (mark && mark->is_object() && mark->contains("files") && (*mark)["files"].is_array())
    for (const nlohmann::json& f : (*mark)["files"])
      if (f.is_string()) listed_files.insert(f.get<std::string>());
  std::vector<std::string> foreign;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::file_status status = it->symlink_status(error);
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel == report_marker || rel == staging_marker || fs::is_directory(status)) continue;
    if (!fs::is_regular_file(status) || !listed_files.count(rel)) foreign.push_back(rel);
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

void check_output_folder(const fs::path& target, const std::vector<fs::path>& inputs, const fs::path& cache,
                         const std::string& origin, const std::string& command, bool force) {
  std::error_code error;
  const fs::path real = fs::weakly_canonical(target, error);
  const fs::path cwd = fs::current_path(error);
  if (real == real.root_path()) throw ReportInputError(origin + ": refusing to write a report over the root folder");
  for (const fs::path& input : inputs) {
    const fs::path folder = fs::weakly_canonical(input, error);
    if (is_within(folder, real))
      throw ReportInputError(origin + ": refusing to replace " + real.string() + ", which holds the input " +
                             input.string() + " (choose a new folder, e.g. " + (real / "report").string() + ")");
  }
  if (is_within(cwd, real))
    throw ReportInputError(origin + ": refusing to replace " + real.string() +
                           ", the current folder or a parent of it");
  const bool in_a_cache =
      std::any_of(real.begin(), real.end(), [](const fs::path& part) { return part == ".whirl-cache"; });
  if (in_a_cache || real == fs::weakly_canonical(cache, error))
    throw ReportInputError(origin + ": refusing to write a report into the result cache " + real.string());
  const fs::file_status status = fs::symlink_status(real, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw ReportInputError(origin + ": " + real.string() + " is " +
                           (fs::is_symlink(status) ? "a symbolic link that leads nowhere whirl can write"
                                                   : "a file, not a report folder") +
                           "; whirl will not replace it");
  if (is_mount_point(real))
    throw ReportInputError(origin + ": " + real.string() +
                           " is a mount point; whirl publishes by renaming the folder, which a mount point cannot "
                           "be. Choose a folder inside it, e.g. " +
                           (real / "report").string());
  if (is_report_folder(real)) {
    const std::optional<nlohmann::json> mark = read_json_file(real / report_marker);
    const std::string written_by =
        mark && mark->is_object() && mark->contains("command") && (*mark)["command"].is_string()
            ? (*mark)["command"].get<std::string>()
            : std::string();
    if (!force && !written_by.empty() && written_by != command)
      throw ReportInputError(origin + ": " + real.string() + " holds the output of whirl " + written_by +
                             ", not of whirl " + command +
                             "; whirl replaces a folder only with the same command's output. Choose another "
                             "folder, or pass --force");
    const std::vector<std::string> foreign = foreign_entries(real);
    if (!force && !foreign.empty()) throw ReportInputError(origin + ": " + foreign_reason(real, foreign));
    return;
  }
  if (!fs::is_empty(real, error))
    throw ReportInputError(origin + ": " + real.string() + " is not a whirl report folder (no " + report_marker +
                           "); whirl replaces only folders it wrote. Choose a new or empty folder.");
}

void recover_interrupted_publish(const fs::path& target) {
  const std::string name = target.filename().string();
  std::vector<std::pair<fs::path, bool>> stale;  // path, is an old (set-aside) report
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string entry_name = entry.path().filename().string();
    if (!fs::is_directory(entry.symlink_status(error))) continue;
    for (const char* suffix : {".tmp-", ".old-"}) {
      const long pid = staging_owner(entry_name, name, suffix);
      if (pid > 0 && staged_by_dead_whirl(entry.path(), name, pid))
        stale.emplace_back(entry.path(), std::string(suffix) == ".old-");
    }
  }
  if (!fs::exists(fs::symlink_status(target, error))) {
    std::stable_sort(stale.begin(), stale.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [path, old] : stale)
      if (is_report_folder(path)) {
        fs::rename(path, target, error);
        if (!error) {
          fs::remove(target / staging_marker, error);
          break;
        }
      }
  }
  for (const auto& [path, old] : stale) fs::remove_all(path, error);
}

OutputFolder::OutputFolder(const std::string& command, const fs::path& given, const std::vector<fs::path>& inputs,
                           const std::string& origin, bool force, bool writer)
    : command_(command), origin_(origin), force_(force) {
  if (given.empty()) return;
  target_ = resolve_output_folder(given);
  const fs::path cache = target_.parent_path() / ".whirl-cache";
  check_output_folder(target_, inputs, cache, origin_, command_, force_);
  if (!writer) return;
  const fs::path parent = target_.parent_path();
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw ReportInputError(origin_ + ": cannot create " + parent.string() + " (" + error.message() + ")");
  recover_interrupted_publish(target_);
  check_output_folder(target_, inputs, cache, origin_, command_, force_);  // what recovery put back must be whirl's too
  parent_ = ::open(parent.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (parent_ < 0)
    throw ReportInputError(origin_ + ": cannot open " + parent.string() + " (" + std::strerror(errno) + ")");
  approve();
  const std::string name = sibling_name(target_.filename().string(), ".tmp-");
  if (::mkdirat(parent_, name.c_str(), 0755) != 0)
    throw ReportInputError(origin_ + ": cannot write in " + parent.string() + " (" + std::strerror(errno) +
                           (errno == EEXIST ? ": " + name + " is there and is not whirl's" : std::string()) + ")");
  staging_ = parent / name;
  // Every file below the staging folder is opened through this descriptor, never through a planted symlink.
  const int staging_fd = ::openat(parent_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (staging_fd < 0)
    throw ReportInputError(origin_ + ": cannot open " + staging_.string() + " (" + std::strerror(errno) + ")");
  root_ = std::make_unique<WriteRoot>(staging_, staging_fd);
  // mkdir can succeed where files cannot be written (read-only mounts): the identity is the probe.
  try {
    write_output_file(staging_ / staging_marker, staging_identity(target_.filename().string()));
  } catch (const OutputError& e) {
    fs::remove_all(staging_, error);
    staging_.clear();
    throw ReportInputError(origin_ + ": " + e.what());
  }
}

OutputFolder::~OutputFolder() {
  root_.reset();
  std::error_code ignored;
  if (!staging_.empty() && !released_) fs::remove_all(staging_, ignored);
  if (parent_ >= 0) ::close(parent_);
}

void OutputFolder::approve() {
  struct stat st {};
  if (::fstatat(parent_, target_.filename().c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    approved_ = Approved::absent;
    return;
  }
  device_ = st.st_dev;
  inode_ = st.st_ino;
  approved_ = is_report_folder(target_) ? Approved::whirl : Approved::empty;
}

// Whether the folder now at `name` beside the target is the one the guard approved, still as approved; the
// reason when it is not.
std::optional<std::string> OutputFolder::still_approved(const std::string& name) const {
  const fs::path dir = target_.parent_path() / name;
  struct stat st {};
  if (::fstatat(parent_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return std::nullopt;  // nothing to lose
  if (approved_ == Approved::absent)
    return target_.string() + " appeared while whirl computed (it did not exist when the run started)";
  if (!S_ISDIR(st.st_mode) || st.st_dev != device_ || st.st_ino != inode_)
    return target_.string() + " was replaced while whirl computed (it is no longer the folder checked at the start)";
  if (approved_ == Approved::whirl) {
    if (!is_report_folder(dir)) return target_.string() + " lost its " + report_marker + " while whirl computed";
    const std::vector<std::string> foreign = foreign_entries(dir);
    if (!force_ && !foreign.empty()) return foreign_reason(target_, foreign);
    return std::nullopt;
  }
  std::vector<std::string> added;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error))
    if (entry.path().filename() != staging_marker) added.push_back(entry.path().filename().string());
  if (!added.empty()) return target_.string() + " was empty at the start; now it holds " + listed(added);
  return std::nullopt;
}

void OutputFolder::refuse(const std::string& reason) {
  released_ = true;  // kept, and unmarked so that no later cleanup takes it for a leftover
  std::error_code ignored;
  fs::remove(staging_ / staging_marker, ignored);
  throw PublishRefused(
      origin_ + ": " + reason + ". whirl replaced nothing; the new output is kept in " + staging_.string(), staging_);
}

void OutputFolder::publish(const std::string& study_name) {
  if (staging_.empty()) return;
  write_output_file(staging_ / report_marker, report_marker_text(study_name, command_, files_under(staging_)));
  root_.reset();  // the staging folder is complete: it moves next
  test_kill_point("staged");
  const std::string name = target_.filename().string();
  const std::string tmp = staging_.filename().string();
  std::error_code error;
  struct stat st {};
  if (::fstatat(parent_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    // Nothing at DIR: move in only if nothing appears there meanwhile.
    const int failed = rename_no_replace(parent_, tmp, name);
    if (failed == EEXIST) refuse(still_approved(name).value_or(target_.string() + " appeared while whirl computed"));
    if (failed != 0)
      throw std::runtime_error("cannot move the new folder into " + target_.string() + ": " + std::strerror(failed));
    released_ = true;
    test_kill_point("exchanged");
    fs::remove(target_ / staging_marker, error);
    test_kill_point("published");
    return;
  }
  if (auto reason = still_approved(name)) refuse(*reason);
  test_kill_point("set-aside");
  // What is moved out carries this run's identity, so that a kill from here on leaves nothing unmarked.
  write_output_file(target_ / staging_marker, staging_identity(name));
  if (exchange_at(parent_, tmp, name)) {
    test_kill_point("exchanged");
    if (auto reason = still_approved(tmp)) {  // raced between the check and the exchange: undo it
      exchange_at(parent_, tmp, name);
      fs::remove(target_ / staging_marker, error);
      refuse(*reason);
    }
    released_ = true;
    fs::remove(target_ / staging_marker, error);
    fs::remove_all(staging_, error);  // now the previous folder
    test_kill_point("published");
    return;
  }
  const std::string old = sibling_name(name, ".old-");
  if (::renameat(parent_, name.c_str(), parent_, old.c_str()) != 0)
    throw std::runtime_error("cannot move the previous folder " + target_.string() + " aside: " + std::strerror(errno));
  if (auto reason = still_approved(old)) {
    ::renameat(parent_, old.c_str(), parent_, name.c_str());
    fs::remove(target_ / staging_marker, error);
    refuse(*reason);
  }
  test_kill_point("between-renames");
  if (const int failed = rename_no_replace(parent_, tmp, name); failed != 0) {
    ::renameat(parent_, old.c_str(), parent_, name.c_str());
    fs::remove(target_ / staging_marker, error);
    if (failed == EEXIST) refuse(target_.string() + " appeared while whirl published");
    throw std::runtime_error("cannot move the new folder into " + target_.string() + ": " + std::strerror(failed));
  }
  released_ = true;
  test_kill_point("exchanged");
  fs::remove(target_ / staging_marker, error);
  fs::remove_all(target_.parent_path() / old, error);
  test_kill_point("published");
}

}  // namespace whirl
