#pragma once
// A deployable bundle (`coulomb export`): a folder whose every file is listed in
// MANIFEST.sha256 with its SHA-256, one "HEX  PATH" line per file, the format `sha256sum -c`
// reads. A robot verifies the bundle before it runs: a changed byte, a missing file, an extra
// one or a path that leaves the folder stops it with one line naming the file.
#include <cstddef>
#include <string>
#include <vector>

namespace coulomb {

constexpr const char* kManifestName = "MANIFEST.sha256";
constexpr const char* kBundleTeam = "team.xml";  // the team the robot plays; its tree is in the bundle too
// Bounds on what a verifier reads: no file of a bundle is near these.
constexpr std::size_t kMaxBundleFileBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxBundleFiles = 256;

// The SHA-256 of `bytes`, 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

// Reads a bundle file whole; throws ConfigError naming it when it is missing, not a regular
// file (a symlink is refused: it could point out of the bundle) or larger than the bound.
std::string read_bundle_file(const std::string& path);

// Writes MANIFEST.sha256 in `dir` over `files` (relative paths, written sorted), atomically.
void write_manifest(const std::string& dir, std::vector<std::string> files);

// Throws ConfigError naming MANIFEST.sha256 and its line, or the unlisted file, when the
// bundle in `dir` is not exactly what its manifest says, and naming team.xml when it is not a
// team whose tree is a file of the bundle.
void verify_bundle(const std::string& dir);

}  // namespace coulomb
