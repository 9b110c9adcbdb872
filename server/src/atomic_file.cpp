#include "flextune/server/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

namespace flextune::server {
namespace {

/// An open file descriptor, closed on destruction.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  [[nodiscard]] int get() const { return fd_; }
  /// Closes now and reports the error close() gives (data may be lost there).
  void close_or_throw(const std::string& what) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw std::system_error(errno, std::generic_category(), what);
  }

 private:
  int fd_;
};

[[noreturn]] void throw_errno(const std::string& what) { throw std::system_error(errno, std::generic_category(), what); }

void fsync_directory(const std::filesystem::path& dir) {
  FileDescriptor fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) throw_errno("open " + dir.string());
  if (::fsync(fd.get()) != 0) throw_errno("fsync " + dir.string());
}

void write_all(int fd, std::string_view content, const std::string& name) {
  while (!content.empty()) {
    const ssize_t written = ::write(fd, content.data(), content.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw_errno("write " + name);
    }
    content.remove_prefix(static_cast<std::size_t>(written));
  }
}

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  // Unique per process and call, so concurrent writers never share one.
  static std::atomic<unsigned long> counter{0};
  return path.parent_path() / (std::string(kTemporaryFilePrefix) + path.filename().string() + "." +
                               std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1)));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temporary = temporary_path_for(path);
  try {
    FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644));
    if (fd.get() < 0) throw_errno("create " + temporary.string());
    write_all(fd.get(), content, temporary.string());
    if (::fsync(fd.get()) != 0) throw_errno("fsync " + temporary.string());
    fd.close_or_throw("close " + temporary.string());
    if (::rename(temporary.c_str(), path.c_str()) != 0) throw_errno("rename to " + path.string());
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
  fsync_directory(path.parent_path());
}

bool remove_file_durably(const std::filesystem::path& path) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return false;
    throw_errno("remove " + path.string());
  }
  fsync_directory(path.parent_path());
  return true;
}

void remove_temporary_files(const std::filesystem::path& dir) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(kTemporaryFilePrefix, 0) == 0) std::filesystem::remove(it->path(), ec);
  }
}

}  // namespace flextune::server
