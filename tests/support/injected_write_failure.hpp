// One failure (ENOSPC, a full disk) injected at one call of one step of the atomic writer
// (tipover/io/file_io.hpp), for the writer's own tests and the GUI's. Writes go at most 4 bytes
// at a time, so a text of n bytes takes ceil(n / 4) write calls and each can be the one that
// fails.
#pragma once

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <string>
#include <vector>

#include "tipover/io/file_io.hpp"

namespace tipover::test_support {

enum class WriteStep { Open, Write, Fsync, Close, Rename };

struct WriteInjection {
  WriteStep step = WriteStep::Open;
  int call = 1;  // the call of `step` that fails, from 1; past the last call, none fails
  int seen = 0;  // calls of `step` made so far
};
inline WriteInjection writeInjection;

// Each step with the message the writer gives when it fails there.
struct FailingStep {
  WriteStep step;
  int call;
  std::string message;
};
inline std::vector<FailingStep> everyFailingStep(int writeCalls) {
  const std::string full = ": No space left on device";
  std::vector<FailingStep> steps{{WriteStep::Open, 1, "cannot write" + full}};
  for (int call = 1; call <= writeCalls; ++call)
    steps.push_back({WriteStep::Write, call, "cannot write" + full});
  steps.push_back({WriteStep::Fsync, 1, "cannot write (flush to disk)" + full});
  steps.push_back({WriteStep::Close, 1, "cannot write (close)" + full});
  steps.push_back({WriteStep::Rename, 1, "cannot replace the file" + full});
  return steps;
}

namespace detail {
inline bool failsNow(WriteStep step) {
  if (writeInjection.step != step || ++writeInjection.seen != writeInjection.call) return false;
  errno = ENOSPC;
  return true;
}
inline int open(char* name) {
  return failsNow(WriteStep::Open) ? -1 : realFileSystemCalls().open(name);
}
inline ssize_t write(int fd, const void* data, std::size_t size) {
  if (failsNow(WriteStep::Write)) return -1;
  return realFileSystemCalls().write(fd, data, std::min<std::size_t>(size, 4));
}
inline int fsync(int fd) {
  return failsNow(WriteStep::Fsync) ? -1 : realFileSystemCalls().fsync(fd);
}
inline int close(int fd) {
  const int result = realFileSystemCalls().close(fd);  // a failed close(2) still frees fd
  return failsNow(WriteStep::Close) ? -1 : result;
}
inline int rename(const char* from, const char* to) {
  return failsNow(WriteStep::Rename) ? -1 : realFileSystemCalls().rename(from, to);
}
}  // namespace detail

inline const FileSystemCalls injectedWriteCalls{detail::open, detail::write, detail::fsync,
                                                detail::close, detail::rename};

}  // namespace tipover::test_support
