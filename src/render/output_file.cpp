#include "render/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "base/check.hpp"

namespace whirl {

namespace {
constexpr std::size_t buffer_limit = 64 * 1024;
std::string os_reason(int error) { return std::strerror(error); }
}  // namespace

OutputError::OutputError(const std::filesystem::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path.string() + ": " + reason), path_(path) {}

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw OutputError(path_, os_reason(errno));
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::append(std::string_view bytes) {
  WHIRL_ASSERT(fd_ >= 0, "OutputFile: append after close: " + path_.string());
  if (buffer_.size() + bytes.size() < buffer_limit) {
    buffer_.append(bytes);
    return;
  }
  flush();
  write_all(bytes);  // large pieces go straight out, uncopied
}

void OutputFile::write_all(std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw OutputError(path_, os_reason(errno));
    if (n == 0) throw OutputError(path_, "the write made no progress");
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::flush() {
  write_all(buffer_);
  buffer_.clear();
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  // close() reports deferred write errors (NFS, quotas); a file is only written once it has closed cleanly.
  if (::close(fd) != 0) throw OutputError(path_, os_reason(errno));
}

void write_output_file(const std::filesystem::path& path, std::string_view bytes) {
  OutputFile out(path);
  out.append(bytes);
  out.close();
}

}  // namespace whirl
