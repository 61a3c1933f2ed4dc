#include "data_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace coulomb {
namespace {

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

std::string default_data_file(const std::string& relative) {
  namespace fs = std::filesystem;
  if (is_file(relative)) return relative;
  std::vector<fs::path> roots;
  if (const char* data = std::getenv("COULOMB_DATA"); data != nullptr && *data != '\0') roots.emplace_back(data);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path().parent_path() / "share" / "coulomb");
#ifdef COULOMB_SOURCE_DIR
  roots.emplace_back(COULOMB_SOURCE_DIR);
#endif
  for (const fs::path& root : roots)
    if (is_file(root / relative)) return (root / relative).string();
  return relative;
}

}  // namespace coulomb
