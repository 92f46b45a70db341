// A checkout's linked firmware module (firmware.so from build_firmware), loaded as one
// drone's copy (runtime/fwbuild/module_loader.h: shared code, own data), and the firmware's own
// TOC read from it: the param and log tables PARAM_GROUP_START/LOG_GROUP_START place
// between _param_start/_param_stop and _log_start/_log_stop, walked as param_logic.c and
// log.c walk them. Nothing of the firmware runs: no constructor, task or init function is
// called (the module has no constructors of its own).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/fwbuild/module_loader.h"

namespace crazysim::rt::fwbuild {

struct TocEntry {
  std::string group, name;         // name "" never: group markers are not entries
  std::string type;                // uint8 uint16 uint32 uint64 int8 int16 int32 int64 float double
                                   // (params); uint8 ... float, fp16 (logs)
  std::vector<std::string> flags;  // params: core, ro, persistent; logs: core, by-function
  std::uint16_t raw_type = 0;      // params: type | extended_type << 8; logs: type
  // The variable in the loaded copy (a log added by function: its logByFunction_t).
  void* address = nullptr;
  // A param's change callback (PARAM_ADD_WITH_CALLBACK), which the firmware's param task
  // runs after a client's write; null without one.
  void (*callback)(void) = nullptr;
  std::string full_name() const { return group + "." + name; }
  std::string flags_text() const;  // "core,ro", or "-" without flags
};

struct FirmwareToc {
  std::vector<TocEntry> params, logs;
};

class FirmwareModule {
 public:
  FirmwareModule() = default;
  FirmwareModule(const FirmwareModule&) = delete;
  FirmwareModule& operator=(const FirmwareModule&) = delete;
  ~FirmwareModule();

  // Loads a copy of so_path of its own. False with *error on failure.
  bool open(const std::string& so_path, std::string* error);
  // The address of one of the module's symbols, or nullptr.
  void* symbol(const char* name) const;
  // Whether `address` is in this copy, and "function+0x1c" for it (empty outside).
  bool contains(const void* address) const;
  std::string describe(const void* address) const;
  // The TOC; false with *error when a table's bounds are missing or it is not a whole
  // array of the firmware's entries (group markers unbalanced, a null name).
  bool read_toc(FirmwareToc* toc, std::string* error) const;

 private:
  std::unique_ptr<LoadedModule> copy_;
};

}  // namespace crazysim::rt::fwbuild
