#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "torch_module.h"

namespace coulomb::torch_module {
namespace {

const Api* open_module() {
  std::string tried;
  for (const std::string& path : search_path()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      tried += "; " + path + ": missing";
      continue;
    }
    // Never closed: the critics it makes keep their vtables in it until the process ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      throw std::runtime_error("the LibTorch learners' module " + path + " does not open: " + (why != nullptr ? why : "?"));
    }
    const auto entry = reinterpret_cast<const Api* (*)()>(dlsym(handle, kEntryPoint));
    const Api* api = entry != nullptr ? entry() : nullptr;
    if (api == nullptr || api->abi == nullptr || std::strcmp(api->abi, kTorchModuleAbi) != 0 || api->field_loss == nullptr ||
        api->make_critic == nullptr)
      throw std::runtime_error("the LibTorch learners' module " + path + " is of another build than this program");
    return api;
  }
  throw std::runtime_error("the LibTorch learners' module is not where this program looks (" + tried.substr(2) + ")");
}

}  // namespace

std::vector<std::string> search_path() {
  std::vector<std::string> paths;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path().parent_path() / COULOMB_TORCH_MODULE_INSTALLED).string());
  paths.emplace_back(COULOMB_TORCH_MODULE_BUILT);
  return paths;
}

const Api& api() {
  static const Api* const loaded = open_module();
  return *loaded;
}

}  // namespace coulomb::torch_module
