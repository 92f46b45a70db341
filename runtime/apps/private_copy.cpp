#include "runtime/apps/private_copy.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>

namespace crazysim::rt::apps {

void* dlopen_private_copy(const std::string& so_path, std::string* error) {
  static std::atomic<unsigned long> copies{0};
  const std::string path = so_path + ".copy-" + std::to_string(getpid()) + "-" +
                           std::to_string(copies.fetch_add(1)) + ".so";
  std::error_code ec;
  std::filesystem::copy_file(so_path, path, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) {
    *error = "cannot copy " + so_path + ": " + ec.message();
    return nullptr;
  }
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  std::filesystem::remove(path, ec);
  if (handle == nullptr) {
    const char* e = dlerror();
    std::string why = e ? e : "dlopen failed";
    if (const auto at = why.find(".so: "); at != std::string::npos) why = why.substr(at + 5);
    *error = why;
  }
  return handle;
}

}  // namespace crazysim::rt::apps
