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

// Param flags as in the TOC type byte.
constexpr std::uint8_t kParamCore = 0x20;
constexpr std::uint8_t kParamReadOnly = 0x40;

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

// Full type byte of a param as its TOC entry carries it (type | flags).
struct ParamEntry;
std::uint8_t param_toc_type(const ParamEntry& e);

struct ParamEntry {
  std::string group;
  std::string name;
  VarType type;
  std::uint8_t flags;  // kParamCore | kParamReadOnly
  void* ptr;
  double default_value;  // the value at registration (boot)
  std::string full_name() const { return group + "." + name; }
  bool read_only() const { return (flags & kParamReadOnly) != 0; }
};

struct LogEntry {
  std::string group;
  std::string name;
  VarType type;
  const void* ptr;
  std::string full_name() const { return group + "." + name; }
};

// All params and logs of one drone, in registration (TOC) order.
class Registry {
 public:
  void add_param(const char* group, const char* name, VarType type, void* ptr,
                 std::uint8_t flags = 0);
  void add_log(const char* group, const char* name, VarType type, const void* ptr);

  // Typed helpers.
  void param_float(const char* g, const char* n, float* p, std::uint8_t f = 0) {
    add_param(g, n, VarType::Float, p, f);
  }
  void param_u8(const char* g, const char* n, std::uint8_t* p, std::uint8_t f = 0) {
    add_param(g, n, VarType::Uint8, p, f);
  }
  void log_float(const char* g, const char* n, const float* p) { add_log(g, n, VarType::Float, p); }

  const std::vector<ParamEntry>& params() const { return params_; }
  const std::vector<LogEntry>& logs() const { return logs_; }

  // Index of "group.name", or -1.
  int find_param(const std::string& full_name) const;
  int find_log(const std::string& full_name) const;

  double param_value(int index) const;
  // Writes a param (read-only ones refuse unless `force`).
  bool set_param_value(int index, double v, bool force = false);
  double log_value(int index) const;

  // CRC-32 over the TOC (type, group, name of every entry, in order): cflib's cache key.
  std::uint32_t param_toc_crc() const;
  std::uint32_t log_toc_crc() const;

 private:
  std::vector<ParamEntry> params_;
  std::vector<LogEntry> logs_;
};

}  // namespace crazysim::fw
