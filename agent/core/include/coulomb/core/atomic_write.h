#pragma once
#include <string>

namespace coulomb {

// Where an output written to `path` goes. A regular file, or none yet, is replaced atomically
// (`atomic`); a symlink is followed and stays a link; anything else that is not a directory (a
// FIFO, a device such as /dev/null) is written through, never replaced by a regular file.
// Throws std::runtime_error naming the path for a directory or a symlink loop.
struct OutputPath {
  std::string file;
  bool atomic{true};
};
OutputPath resolve_output_path(const std::string& path);

// Writes `contents` to `path` crash-safely where the target allows (see resolve_output_path):
// a temp file beside it, fsync, rename, fsync of the folder, so readers see the old file or the
// new one, never half of either; through a FIFO or device, straight. Throws std::runtime_error
// naming the path on failure and leaves no temp file behind. The file gets `mode` less the umask
// (0600 for a secret: never readable by others, not even while it is being written).
void write_file_atomically(const std::string& path, const std::string& contents, unsigned mode = 0644);

// For a file streamed to `temp` (closed, beside `target`, which resolve_output_path called
// atomic): fsync, rename over `target`, fsync of the folder, as write_file_atomically does.
// Throws std::runtime_error naming `target` on failure and removes `temp`.
void commit_streamed_file(const std::string& temp, const std::string& target);

}  // namespace coulomb
