// The output folder of every command that writes (report, map, attractors, runup, drop, diff): publishing a
// folder of whirl output without ever losing a user's files (docs/interfaces.md, "Output folders").
//
// The rule, checked before any computation and again at the moment of publishing:
//   - DIR is new, empty, or whirl's: it carries the marker `.whirl-report`, written last, which names the
//     command that wrote it and lists every file written there; only the same command replaces it (a map
//     never replaces a report) unless --force. A file in DIR that the marker does not list (a user's notes.txt, a
//     symlink) is foreign: DIR is refused, naming it, unless --force. Any other folder, a file, `/`, the current
//     folder, the inputs' folders (the study's, diff's OLD and NEW) or a parent of them, the result cache and a mount
//     point are refused.
//   - The output is assembled in a hidden sibling `.NAME.tmp-PID` that carries `.whirl-staging`, this run's
//     identity, and is exchanged with DIR in one atomic step (renameat2). What was exchanged out is then
//     checked to be the very folder the guard approved (same inode, still whirl's or empty, nothing foreign);
//     if it is not (a folder appeared at DIR, or was replaced, while whirl computed), the exchange is undone
//     and the run refused (exit 2), the new output kept in its staging folder, whose path the error names.
//   - An --out that is a symbolic link is published through: the link is kept, the folder it points to is
//     replaced. Staging and publishing use a descriptor of DIR's parent held from the guard (mkdirat,
//     renameat2); every file is opened with O_NOFOLLOW inside the staging folder whirl just created.
//   - Start-up cleanup removes only siblings `.NAME.tmp-PID` / `.NAME.old-PID` that carry whirl's
//     `.whirl-staging` naming this NAME and this PID, of a process that is gone; anything else is left alone.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace whirl {

class WriteRoot;  // render/output_file.hpp

// Bad input found while preparing the output, before any computation (an --out that is not whirl's to
// replace, an unwritable folder, missing templates), or a publish the guard refused: exit status 2.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file that marks a folder as whirl's, written last; it holds {"schema_version", "study", "command",
// "files"}: the command that wrote it ("report", "map", …) and every file it wrote there.
inline constexpr const char* report_marker = ".whirl-report";
// The file that marks a staging folder as this run's: {"target", "pid", "start", "run"}.
inline constexpr const char* staging_marker = ".whirl-staging";
inline constexpr int report_schema_version = 2;  // 2: the marker lists its files

// The marker's text for a folder written from the study `study_name` holding `files` (relative paths).
std::string report_marker_text(const std::string& study_name, const std::string& command,
                               const std::vector<std::string>& files);

// Absolute and without a trailing "/" or "."; an --out that is a symbolic link resolves to the folder it
// points to (which is what gets replaced).
std::filesystem::path resolve_output_folder(const std::filesystem::path& given);

// The files in `dir` (recursively, relative paths) that its marker does not list, and every symlink or
// special file; a marker without a file list (an older whirl) makes every file foreign.
std::vector<std::string> foreign_entries(const std::filesystem::path& dir);

// Refuses, with ReportInputError naming `origin` (e.g. "--out DIR"), a target whirl must not replace (the rule
// above). `inputs` are folders whose contents the command reads (the study's folder; diff's OLD and NEW).
// `command` is the writing command ("report", "map", …): a whirl folder another command wrote is refused too.
void check_output_folder(const std::filesystem::path& target, const std::vector<std::filesystem::path>& inputs,
                         const std::filesystem::path& cache, const std::string& origin, const std::string& command,
                         bool force = false);

// Siblings a dead whirl left beside the target (.NAME.tmp-PID while staging, .NAME.old-PID set aside), each
// carrying its `.whirl-staging`, are removed; if the target itself is missing (killed between the two renames
// of the fallback), the previous folder, else a finished staging folder, is put back first. Live processes'
// folders and anything whirl did not mark are left alone.
void recover_interrupted_publish(const std::filesystem::path& target);

// A staging folder of this run whose publish the guard refused: exit status 2, the folder kept.
class PublishRefused : public ReportInputError {
 public:
  PublishRefused(const std::string& what, std::filesystem::path kept)
      : ReportInputError(what), kept_(std::move(kept)) {}
  const std::filesystem::path& kept() const { return kept_; }

 private:
  std::filesystem::path kept_;
};

// The --out DIR of a writing command. Constructed before any computation: resolves and checks DIR
// (ReportInputError, exit 2); on the writing rank (`writer`) also recovers an interrupted publish, checks
// again, holds DIR's parent and makes the staging folder. An empty `given`: no folder (wanted() is false).
class OutputFolder {
 public:
  OutputFolder() = default;
  OutputFolder(const std::string& command, const std::filesystem::path& given,
               const std::vector<std::filesystem::path>& inputs, const std::string& origin, bool force,
               bool writer = true);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  bool wanted() const { return !target_.empty(); }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }  // empty unless the writing rank

  // Writes the marker (listing every file in the staging folder) and moves the folder into place, the guard
  // checked again around the exchange (PublishRefused, the staging folder kept). Where the system cannot
  // exchange atomically, the old folder is set aside first and a kill between the two renames is repaired by
  // the next run.
  void publish(const std::string& study_name);

 private:
  enum class Approved { absent, empty, whirl };
  void approve();
  std::optional<std::string> still_approved(const std::string& name) const;
  [[noreturn]] void refuse(const std::string& reason);

  std::filesystem::path target_, staging_;
  std::string command_, origin_;
  bool force_ = false;
  Approved approved_ = Approved::absent;
  dev_t device_ = 0;
  ino_t inode_ = 0;
  int parent_ = -1;                  // descriptor of the target's parent, held from the guard
  std::unique_ptr<WriteRoot> root_;  // the staging folder's descriptor, files opened below it (O_NOFOLLOW)
  bool released_ = false;
};

// The folder of the study at `study_path`, as an input of check_output_folder.
std::filesystem::path study_folder(const std::filesystem::path& study_path);

}  // namespace whirl
