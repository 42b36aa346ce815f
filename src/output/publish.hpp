// Publishing a folder of whirl output (a report, a map's files) without ever losing a user's files
// (docs/interfaces.md, "Output folders"): whirl replaces only a folder it wrote — marked by `.whirl-report`,
// written last — or an empty one; the output is assembled in a hidden sibling and moved into place in one
// step, so a failed or killed run leaves the previous folder as it was; the next run removes the leftovers.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace whirl {

// Bad input found while preparing the output, before any computation (an --out that is not whirl's to
// replace, an unwritable folder, missing templates): exit status 2.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file that marks a folder as whirl's, written last; whirl replaces only folders that have it (or empty
// ones). It holds {"schema_version", "study"}.
inline constexpr const char* report_marker = ".whirl-report";
inline constexpr int report_schema_version = 1;

// The marker's text for a folder written from the study `study_name`.
std::string report_marker_text(const std::string& study_name);

// Absolute and without a trailing "/" or ".", so that the folder's hidden siblings can be named.
std::filesystem::path resolve_output_folder(const std::filesystem::path& given);

// Refuses, with ReportInputError naming `origin` (e.g. "--out DIR"), a target whirl must not replace: the
// root folder, the study's folder or a parent of it, the current folder or a parent of it, the result cache,
// a file, or a non-empty folder without the marker. Checked before any computation.
void check_output_folder(const std::filesystem::path& target, const std::filesystem::path& study_path,
                         const std::filesystem::path& cache, const std::string& origin);

// Folders a dead whirl left beside the target (.NAME.tmp-PID while staging, .NAME.old-PID set aside) are
// removed; if the target itself is missing (killed between the two renames of the fallback), the previous
// folder, else a finished staging folder, is put back first. Live processes' folders are left alone.
void recover_interrupted_publish(const std::filesystem::path& target);

// A temporary folder beside the target, removed unless published. Throws ReportInputError when the target's
// parent cannot be written.
class StagingDirectory {
 public:
  StagingDirectory(const std::filesystem::path& target, const std::string& origin);
  ~StagingDirectory();
  StagingDirectory(const StagingDirectory&) = delete;
  StagingDirectory& operator=(const StagingDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Moves the finished (marked) folder into place. Where the system can, old and new are exchanged in one
  // atomic step (renameat2), so there is no moment without a complete folder; elsewhere the old one is set
  // aside first and a kill between the two renames is repaired by the next run (recover_interrupted_publish).
  void publish(const std::filesystem::path& target);

 private:
  std::filesystem::path path_;
  bool released_ = false;
};

// The --out DIR of a command that writes whirl's own folder beside no report (whirl map, whirl attractors):
// resolved and checked before any computation (ReportInputError, exit 2) on every rank; on the writing rank an
// interrupted publish is recovered, DIR checked again and a staging folder made beside it. Empty `out`: none.
struct CommandOutput {
  std::filesystem::path target;
  std::optional<StagingDirectory> staging;  // on the writing rank, when there is an --out
};
void prepare_command_output(CommandOutput& output, const std::string& out, const std::filesystem::path& study_path,
                            bool writer);

}  // namespace whirl
