#include "coulomb/bundle/manifest.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace fs = std::filesystem;

namespace {

// A path the manifest may name: relative, inside the bundle, plain characters only.
bool safe_relative_path(const std::string& p) {
  if (p.empty() || p.size() > 200 || p.front() == '/') return false;
  for (char c : p)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/')) return false;
  std::stringstream parts(p);
  std::string part;
  while (std::getline(parts, part, '/'))
    if (part.empty() || part == "." || part == "..") return false;
  return p.back() != '/';
}

bool is_hex_digest(const std::string& h) {
  return h.size() == 2 * crypto_hash_sha256_BYTES &&
         std::all_of(h.begin(), h.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  char hex[2 * crypto_hash_sha256_BYTES + 1];
  sodium_bin2hex(hex, sizeof hex, digest, sizeof digest);
  return hex;
}

namespace {

// Why `path` cannot be read as a bundle file, or nullptr with its bytes in `bytes`. The file
// is opened without following a link (and without blocking on a FIFO), checked on the open
// descriptor, and read to the bound only, so what is checked is what is read.
const char* read_problem(const std::string& path, std::string& bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "missing from the bundle";
    if (errno == ELOOP) return "not a regular file (a bundle holds files only, no links)";
    return "cannot be opened";
  }
  struct ::stat st {};
  const char* problem = nullptr;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    problem = "not a regular file (a bundle holds files only, no links)";
  } else {
    bytes.clear();
    char buf[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        problem = "cannot be read";
        break;
      }
      if (n == 0) break;
      bytes.append(buf, static_cast<std::size_t>(n));
      if (bytes.size() > kMaxBundleFileBytes) {
        problem = "larger than a bundle file may be (16 MiB)";
        break;
      }
    }
  }
  ::close(fd);
  return problem;
}

}  // namespace

std::string read_bundle_file(const std::string& path) {
  std::string bytes;
  if (const char* problem = read_problem(path, bytes)) throw ConfigError(path, 0, problem);
  return bytes;
}

void write_manifest(const std::string& dir, std::vector<std::string> files) {
  std::sort(files.begin(), files.end());
  if (files.size() > kMaxBundleFiles) throw std::invalid_argument("a bundle holds at most 256 files");
  std::string manifest;
  for (const std::string& f : files) {
    if (!safe_relative_path(f) || f == kManifestName) throw std::invalid_argument("not a bundle path: " + f);
    manifest += sha256_hex(read_bundle_file(dir + "/" + f)) + "  " + f + "\n";
  }
  write_file_atomically(dir + "/" + kManifestName, manifest);
}

void verify_bundle(const std::string& dir) {
  const std::string manifest_path = dir + "/" + kManifestName;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ConfigError(dir, 0, "not a bundle folder");
  const std::string manifest = read_bundle_file(manifest_path);
  std::istringstream lines(manifest);
  std::string line;
  int number = 0;
  std::set<std::string> listed;
  while (std::getline(lines, line)) {
    ++number;
    // "HEX  PATH": sha256sum's text mode, two spaces.
    const std::string digest = line.substr(0, std::min(line.size(), std::size_t{64}));
    if (line.size() < 67 || !is_hex_digest(digest) || line.compare(64, 2, "  ") != 0)
      throw ConfigError(manifest_path, number, "not a manifest line (64 hex digits, two spaces, a path)");
    const std::string path = line.substr(66);
    if (!safe_relative_path(path) || path == kManifestName)
      throw ConfigError(manifest_path, number, "'" + path + "' is not a path inside the bundle");
    if (!listed.insert(path).second) throw ConfigError(manifest_path, number, "'" + path + "' is listed twice");
    if (listed.size() > kMaxBundleFiles) throw ConfigError(manifest_path, number, "more files than a bundle may hold");
    std::string bytes;
    if (const char* problem = read_problem(dir + "/" + path, bytes))
      throw ConfigError(manifest_path, number, "'" + path + "': " + problem);
    if (sha256_hex(bytes) != digest) throw ConfigError(manifest_path, number, "'" + path + "' was changed since export");
  }
  if (listed.empty()) throw ConfigError(manifest_path, 1, "the manifest lists no file");
  // Nothing may ride along unlisted: a robot reads only what was exported.
  std::size_t seen = 0;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (++seen > 4 * kMaxBundleFiles) throw ConfigError(dir, 0, "more entries than a bundle may hold");
    const std::string relative = it->path().lexically_relative(dir).generic_string();
    // A link could stand for a listed file or lead out of the bundle: none is allowed.
    if (it->is_symlink()) throw ConfigError(dir + "/" + relative, 0, "is a link; a bundle holds files only");
    if (it->is_directory()) continue;
    if (relative != kManifestName && listed.count(relative) == 0)
      throw ConfigError(dir + "/" + relative, 0, "is in the bundle but not in its manifest");
  }
  if (ec) throw ConfigError(dir, 0, "cannot be listed: " + ec.message());

  // The team must play the tree the bundle carries: a tree reference that leaves the bundle
  // would have the robot load a file no manifest vouches for.
  if (listed.count(kBundleTeam) == 0) throw ConfigError(manifest_path, 0, std::string("the bundle has no ") + kBundleTeam);
  const TeamFile team = load_team_file(dir + "/" + kBundleTeam);
  const std::string tree =
      fs::path(team.tree_path).lexically_normal().lexically_relative(fs::path(dir).lexically_normal()).generic_string();
  if (!safe_relative_path(tree) || listed.count(tree) == 0)
    throw ConfigError(dir + "/" + kBundleTeam, 0, "its tree '" + team.tree_path + "' is not a file of the bundle");
}

}  // namespace coulomb
