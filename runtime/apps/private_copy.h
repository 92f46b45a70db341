// One private, loaded copy of a shared object: dlopen loads a path once per process, so
// each user (a drone's app, a drone's firmware module) loads its own copy of the file,
// under a unique name removed once mapped, with RTLD_NOW | RTLD_LOCAL. C globals in it are
// then the user's own.
#pragma once

#include <string>

namespace crazysim::rt::apps {

// The dlopen handle, or nullptr with *error set to dlerror's text (the copy's file name
// stripped, so it names the original: "undefined symbol: x").
void* dlopen_private_copy(const std::string& so_path, std::string* error);

}  // namespace crazysim::rt::apps
