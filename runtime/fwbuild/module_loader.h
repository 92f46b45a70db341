// One drone's copy of a linked firmware module (firmware.so), loaded by crazysim itself
// rather than by dlopen, so that copies share what they can:
// - the read-only and executable segments are mapped from the file, so every copy's code
//   is the same physical memory (one copy of the firmware's code in the caches however
//   many drones fly: with dlopen each drone needed a file of its own, and 64 drones had
//   23 MiB of code);
// - the writable segment (.data, the tables, .got, .bss) is the copy's own: every C
//   global of the firmware is per drone, as on a fleet of real drones;
// - the whole copy lies below 2 GiB (MAP_32BIT), where the firmware's casts of pointers
//   to uint32_t (param_logic.c, platformservice.c, ...) keep their meaning.
// The module is the one runtime/fwbuild links: x86-64, -Bsymbolic, no TLS, relocations
// R_X86_64_RELATIVE, 64, GLOB_DAT and JUMP_SLOT only (anything else is refused by name).
// Its undefined symbols (libc, libm) come from the process, as dlopen would give them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace crazysim::rt::fwbuild {

class LoadedModule {
 public:
  // Maps, relocates and initialises (DT_INIT, DT_INIT_ARRAY) a copy of `path`; nullptr
  // with *error ("undefined symbol: x", "unsupported relocation type 37", ...) when it
  // cannot.
  static std::unique_ptr<LoadedModule> load(const std::string& path, std::string* error);
  ~LoadedModule();  // runs DT_FINI_ARRAY and DT_FINI, then unmaps the copy
  LoadedModule(const LoadedModule&) = delete;
  LoadedModule& operator=(const LoadedModule&) = delete;

  // A defined dynamic symbol of this copy, or nullptr.
  void* symbol(const char* name) const;
  // Whether `address` lies in this copy's mapping.
  bool contains(const void* address) const;
  // "function+0x1c" for an address in this copy (from .symtab when the file has one, so
  // static functions are named too); empty when nothing covers it.
  std::string describe(const void* address) const;

 private:
  LoadedModule() = default;
  struct File;
  static std::shared_ptr<const File> open_file(const std::string& path, std::string* error);
  std::shared_ptr<const File> file_;
  std::uint8_t* base_ = nullptr;  // load address (the file's vaddr 0)
  std::size_t span_ = 0;          // bytes reserved from base_
  bool initialised_ = false;
};

}  // namespace crazysim::rt::fwbuild
