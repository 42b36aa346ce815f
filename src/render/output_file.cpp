#include "render/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#include "base/check.hpp"

namespace whirl {

namespace {
constexpr std::size_t buffer_limit = 64 * 1024;
std::string os_reason(int error) { return std::strerror(error); }

// The live write roots: folder and descriptor.
std::mutex roots_mutex;
std::vector<std::pair<std::filesystem::path, int>> roots;

// `path` relative to the write root it lies below, and that root's descriptor; an empty path when none.
std::pair<std::filesystem::path, int> below_root(const std::filesystem::path& path) {
  const std::filesystem::path full = std::filesystem::absolute(path).lexically_normal();
  std::lock_guard<std::mutex> lock(roots_mutex);
  for (const auto& [root, fd] : roots) {
    const std::filesystem::path relative = full.lexically_relative(root);
    if (!relative.empty() && *relative.begin() != ".." && relative != ".") return {relative, fd};
  }
  return {{}, -1};
}

std::string open_reason(int error) {
  if (error == ELOOP || error == ENOTDIR)
    return os_reason(error) + " (a symbolic link inside the output folder is never followed)";
  return os_reason(error);
}

// Enters (and with `make` creates) the folders of `relative` below `root_fd`, one at a time with O_NOFOLLOW;
// returns a descriptor of the last one (or of root_fd's folder for a single component), which the caller
// closes unless it is root_fd.
int enter_folders(int root_fd, const std::filesystem::path& relative, bool make, bool include_last,
                  const std::filesystem::path& shown) {
  std::vector<std::filesystem::path> parts(relative.begin(), relative.end());
  if (!include_last) parts.pop_back();
  int dir = root_fd;
  for (const std::filesystem::path& part : parts) {
    if (make && ::mkdirat(dir, part.c_str(), 0755) != 0 && errno != EEXIST) {
      const int error = errno;
      if (dir != root_fd) ::close(dir);
      throw OutputError(shown, os_reason(error));
    }
    const int next = ::openat(dir, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    const int error = errno;
    if (dir != root_fd) ::close(dir);
    if (next < 0) throw OutputError(shown, open_reason(error));
    dir = next;
  }
  return dir;
}

}  // namespace

WriteRoot::WriteRoot(const std::filesystem::path& root, int fd)
    : root_(std::filesystem::absolute(root).lexically_normal()), fd_(fd) {
  std::lock_guard<std::mutex> lock(roots_mutex);
  roots.emplace_back(root_, fd_);
}

WriteRoot::~WriteRoot() {
  {
    std::lock_guard<std::mutex> lock(roots_mutex);
    std::erase_if(roots, [&](const auto& r) { return r.second == fd_; });
  }
  ::close(fd_);
}

void make_output_folders(const std::filesystem::path& dir) {
  const auto [relative, root_fd] = below_root(dir);
  if (root_fd < 0) {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw OutputError(dir, error.message());
    return;
  }
  const int last = enter_folders(root_fd, relative, true, true, dir);
  if (last != root_fd) ::close(last);
}

OutputError::OutputError(const std::filesystem::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path.string() + ": " + reason), path_(path) {}

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  constexpr int flags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW;
  const auto [relative, root_fd] = below_root(path);
  if (root_fd < 0) {
    fd_ = ::open(path.c_str(), flags, 0644);
    if (fd_ < 0) throw OutputError(path_, os_reason(errno));
    return;
  }
  const int dir = enter_folders(root_fd, relative, false, false, path_);
  fd_ = ::openat(dir, relative.filename().c_str(), flags, 0644);
  const int error = errno;
  if (dir != root_fd) ::close(dir);
  if (fd_ < 0) throw OutputError(path_, open_reason(error));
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
