#include "coulomb/core/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace coulomb {
namespace {

constexpr int kMaxSymlinkHops = 40;  // as the kernel's own limit (ELOOP)

[[noreturn]] void fail(const std::string& path, const char* what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

void write_all(int fd, const std::string& path, const std::string& contents, const std::string& tmp) {
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      if (!tmp.empty()) ::unlink(tmp.c_str());
      errno = saved;
      fail(path, "write failed");
    }
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

OutputPath resolve_output_path(const std::string& path) {
  std::filesystem::path p(path);
  for (int hop = 0; hop <= kMaxSymlinkHops; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return {p.string(), true};
      fail(path, "cannot inspect the output path");
    }
    if (S_ISLNK(st.st_mode)) {
      std::error_code ec;
      const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
      if (ec) throw std::runtime_error(path + ": cannot read the symlink: " + ec.message());
      p = target.is_absolute() ? target : p.parent_path() / target;
      continue;
    }
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory, not a file to write");
    return {p.string(), S_ISREG(st.st_mode)};
  }
  throw std::runtime_error(path + ": too many levels of symlinks");
}

namespace {

// The temp file takes the target's place; then the folder is synced so the rename survives a
// crash too. On failure the temp file is removed.
void rename_and_sync_folder(const std::string& tmp, const std::string& file, const std::string& path) {
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    ::unlink(tmp.c_str());
    fail(path, "rename failed");
  }
  std::string dir = std::filesystem::path(file).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: the rename is already visible
    ::close(dfd);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents, unsigned mode) {
  const OutputPath out = resolve_output_path(path);
  if (!out.atomic) {
    // A FIFO or a device: opened as it is (no create, no truncate) and written through.
    const int fd = ::open(out.file.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open for writing");
    write_all(fd, path, contents, "");
    if (::close(fd) != 0) fail(path, "close failed");
    return;
  }
  const std::string tmp = out.file + ".tmp." + std::to_string(::getpid());
  ::unlink(tmp.c_str());  // O_EXCL below: a stale temp of this pid must not keep its mode
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, static_cast<mode_t>(mode));
  if (fd < 0) fail(path, "cannot create temp file");
  write_all(fd, path, contents, tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    fail(path, "fsync failed");
  }
  rename_and_sync_folder(tmp, out.file, path);
}

void commit_streamed_file(const std::string& temp, const std::string& target) {
  const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    fail(target, "fsync failed");
  }
  ::close(fd);
  rename_and_sync_folder(temp, target, target);
}

}  // namespace coulomb
