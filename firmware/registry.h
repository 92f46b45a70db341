// Param and log variables by real name (group.name), as the firmware's PARAM_GROUP and
// LOG_GROUP tables. Each module registers its own variables beside its code; an entry
// points at the module's member, so reads and writes cost no lookup in the tick.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crazysim::fw {

// The value types shared by params and logs.
enum class VarType : std::uint8_t { Uint8, Uint16, Uint32, Int8, Int16, Int32, Float };

// Param flags. The low byte is as the TOC type byte carries it (kParamExtended is set there
// for every persistent param); kParamPersistent is the real PARAM_PERSISTENT, which the TOC
// does not carry: a client learns it through the extended type (misc command 7).
constexpr std::uint16_t kParamExtended = 0x10;
constexpr std::uint16_t kParamCore = 0x20;
constexpr std::uint16_t kParamReadOnly = 0x40;
constexpr std::uint16_t kParamPersistent = 0x100;
// The extended type of a persistent param (PARAM_PERSISTENT >> 8).
constexpr std::uint8_t kParamExtendedPersistent = 1;

// Size in bytes of a value of `t`.
std::size_t var_size(VarType t);
// The param TOC type byte (bits 0-1 size, bit 2 float, bit 3 unsigned), without flags.
std::uint8_t param_type_byte(VarType t);
// The log TOC type code (1 u8, 2 u16, 3 u32, 4 i8, 5 i16, 6 i32, 7 float).
std::uint8_t log_type_code(VarType t);
// Name of the type as the CLI prints it ("uint8_t", "float", ...).
const char* var_type_name(VarType t);

// Reads the value stored at `ptr` as a double.
double read_var(VarType t, const void* ptr);
// Stores `v` at `ptr`, converted (saturated for integers) to `t`.
void write_var(VarType t, void* ptr, double v);
// Why `v` cannot be written to a variable of type `t` as a client would write it (a whole
// number within the integer type's range; a finite value within float's), e.g. "300 does
// not fit a uint8_t (0 .. 255)"; empty when it can. cflib refuses the same values.
std::string var_value_problem(VarType t, double v);

// Full type byte of a param as its TOC entry carries it (type | flags).
struct ParamEntry;
std::uint8_t param_toc_type(const ParamEntry& e);

// A module's reaction to a param written from outside (PARAM_ADD_WITH_CALLBACK): runs after
// the new value is stored, as the real param task calls it.
using ParamCallback = void (*)(void* context);

struct ParamEntry {
  std::string group;
  std::string name;
  VarType type;
  std::uint16_t flags;  // kParamCore | kParamReadOnly | kParamPersistent
  void* ptr;
  double default_value;     // the value at registration (boot, before stored values load)
  std::string unit;         // the unit of the value ("" for none), as the firmware uses it
  std::string description;  // one line: what the param does
  ParamCallback callback = nullptr;
  void* callback_context = nullptr;
  std::string full_name() const { return group + "." + name; }
  bool read_only() const { return (flags & kParamReadOnly) != 0; }
  bool persistent() const { return (flags & kParamPersistent) != 0; }
  // Chained after registration: r.add_param(...).describe("deg", "Roll angle ...").
  ParamEntry& describe(const char* u, const char* d) {
    unit = u;
    description = d;
    return *this;
  }
  ParamEntry& on_change(ParamCallback cb, void* context) {
    callback = cb;
    callback_context = context;
    return *this;
  }
};

struct LogEntry {
  std::string group;
  std::string name;
  VarType type;
  const void* ptr;
  std::string unit;
  std::string description;
  std::string full_name() const { return group + "." + name; }
  LogEntry& describe(const char* u, const char* d) {
    unit = u;
    description = d;
    return *this;
  }
};

// All params and logs of one drone, in registration (TOC) order.
class Registry {
 public:
  // The returned reference is valid until the next registration (chain describe() on it).
  ParamEntry& add_param(const char* group, const char* name, VarType type, void* ptr,
                        std::uint16_t flags = 0);
  LogEntry& add_log(const char* group, const char* name, VarType type, const void* ptr);

  // Typed helpers.
  ParamEntry& param_float(const char* g, const char* n, float* p, std::uint16_t f = 0) {
    return add_param(g, n, VarType::Float, p, f);
  }
  ParamEntry& param_u8(const char* g, const char* n, std::uint8_t* p, std::uint16_t f = 0) {
    return add_param(g, n, VarType::Uint8, p, f);
  }
  LogEntry& log_float(const char* g, const char* n, const float* p) {
    return add_log(g, n, VarType::Float, p);
  }

  // Fills the unit and description of every entry registered without them from the
  // firmware's table of names (firmware/toc_docs.h). Called once at boot, after registration.
  void fill_docs();

  const std::vector<ParamEntry>& params() const { return params_; }
  const std::vector<LogEntry>& logs() const { return logs_; }

  // Index of "group.name", or -1.
  int find_param(const std::string& full_name) const;
  int find_log(const std::string& full_name) const;

  double param_value(int index) const;
  // Writes a param (read-only ones refuse unless `force`).
  // Runs the param's callback, if any, as a write from outside does.
  bool set_param_value(int index, double v, bool force = false);
  // After a client wrote raw bytes into a param: its callback.
  void notify_changed(int index) const;
  double log_value(int index) const;

  // CRC-32 over the TOC (type, group, name of every entry, in order): cflib's cache key.
  std::uint32_t param_toc_crc() const;
  std::uint32_t log_toc_crc() const;

 private:
  std::vector<ParamEntry> params_;
  std::vector<LogEntry> logs_;
};

}  // namespace crazysim::fw
