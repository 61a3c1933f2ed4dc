#pragma once
#include <string>

namespace coulomb {
// Writes `contents` to `path` crash-safely: a temp file beside it, fsync, rename, fsync of the
// folder. Readers see the old file or the new one, never half of either. Throws
// std::runtime_error naming the path on failure and leaves no temp file behind.
void write_file_atomically(const std::string& path, const std::string& contents);
}  // namespace coulomb
