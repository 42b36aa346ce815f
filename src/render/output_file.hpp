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
