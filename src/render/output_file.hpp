// The one way whirl writes a file: every write and the close are checked, and a failure names the path
// and the operating system's reason ("cannot write r/index.html: No space left on device"). A stream that
// silently stops (disk full, quota, memory pressure) must never become a truncated file with exit 0.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace whirl {

// A file could not be written: exit status 1. what() is "cannot write PATH: REASON".
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::filesystem::path& path, const std::string& reason);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// While a WriteRoot lives, every file whirl writes below its folder is opened relative to a descriptor of that
// folder, held since whirl created it, one component at a time with O_NOFOLLOW (openat): a symbolic link planted
// anywhere inside it, in place of a file or of a folder, is refused with OutputError ("… is a symbolic link …"),
// never followed. OutputFolder (output/publish.hpp) holds one on its staging folder.
class WriteRoot {
 public:
  WriteRoot(const std::filesystem::path& root, int fd);  // takes the descriptor (a folder opened O_NOFOLLOW)
  ~WriteRoot();
  WriteRoot(const WriteRoot&) = delete;
  WriteRoot& operator=(const WriteRoot&) = delete;

 private:
  std::filesystem::path root_;
  int fd_;
};

// create_directories for output: below a WriteRoot each folder is made with mkdirat and entered with
// O_NOFOLLOW, so that a planted symlink is refused (OutputError) rather than followed.
void make_output_folders(const std::filesystem::path& dir);

// Creates or truncates `path` and writes `bytes` to it; throws OutputError on any failed open, write or
// close.
void write_output_file(const std::filesystem::path& path, std::string_view bytes);

// A file written piece by piece (tables, streamed documents). Every append is checked; close() must be
// called to finish the file (the destructor of an unclosed file closes it and ignores errors, which is
// only right on the way out of a failure that is already being reported).
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void append(std::string_view bytes);
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();
  void write_all(std::string_view bytes);
  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;  // appends are gathered into writes of about 64 KiB
};

}  // namespace whirl
