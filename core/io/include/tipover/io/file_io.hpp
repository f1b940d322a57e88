// The one atomic file writer, shared by tipover_io, the app layer and the GUI (sessions, plate
// profiles, CSV, exports). Reading is readInputFile (json_io.hpp).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace tipover {

// The system calls the atomic writer makes, one per step, replaceable by a test to inject a
// failure at any of them: open (mkstemp), write, fsync, close, rename.
struct FileSystemCalls {
  int (*open)(char* pathTemplate);  // mkstemp
  ssize_t (*write)(int fd, const void* data, std::size_t size);
  int (*fsync)(int fd);
  int (*close)(int fd);
  int (*rename)(const char* from, const char* to);
};
[[nodiscard]] const FileSystemCalls& realFileSystemCalls();

// Writes `text` to a temporary file in the folder of `path` (each write checked, then fsync
// and close checked) and renames it over `path`, so a reader never sees a half-written file
// and the old file stays whole until the new one is complete. On any failure the temporary
// file is removed, the old file is left as it was, and InputError names `path` and the
// problem ("cannot write: No space left on device").
void writeFileAtomically(const std::string& path, const std::string& text);
void writeFileAtomically(const std::string& path, const std::string& text,
                         const FileSystemCalls& calls);

}  // namespace tipover
