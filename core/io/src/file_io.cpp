#include "tipover/io/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;

int realOpen(char* pathTemplate) { return ::mkstemp(pathTemplate); }
ssize_t realWrite(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }
int realFsync(int fd) { return ::fsync(fd); }
int realClose(int fd) { return ::close(fd); }
int realRename(const char* from, const char* to) { return ::rename(from, to); }

// A temporary file in the folder of the target, removed on every path that does not rename it.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& target, const FileSystemCalls& calls)
      : target_(target), calls_(calls) {
    const fs::path path(target);
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::string name = folder.string();
    name += "/.";
    name += path.filename().string();
    name += ".XXXXXX";
    fd_ = calls_.open(name.data());
    if (fd_ < 0) fail("cannot write");
    temporary_ = name;
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) calls_.close(fd_);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
  }

  void write(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t written = calls_.write(fd_, text.data() + done, text.size() - done);
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) fail("cannot write");
      done += static_cast<std::size_t>(written);
    }
  }

  // The old file's mode (a new file: rw-r--r--), fsync, close, and rename into place.
  void commit() {
    struct stat old {};
    const mode_t mode = ::stat(target_.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;
    if (::fchmod(fd_, mode) != 0) fail("cannot write");
    if (calls_.fsync(fd_) != 0) fail("cannot write (flush to disk)");
    const int fd = fd_;
    fd_ = -1;
    if (calls_.close(fd) != 0) fail("cannot write (close)");
    if (calls_.rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot replace the file");
    temporary_.clear();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const int error = errno;
    throw InputError(ErrorKind::Unreadable, target_, "",
                     what + ": " + (error != 0 ? std::strerror(error) : "unknown error"));
  }

  std::string target_;
  const FileSystemCalls& calls_;
  std::string temporary_;
  int fd_ = -1;
};

}  // namespace

const FileSystemCalls& realFileSystemCalls() {
  static const FileSystemCalls calls{realOpen, realWrite, realFsync, realClose, realRename};
  return calls;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text, realFileSystemCalls());
}

void writeFileAtomically(const std::string& path, const std::string& text,
                         const FileSystemCalls& calls) {
  TemporaryFile file(path, calls);
  file.write(text);
  file.commit();
}

}  // namespace tipover
