#include "runtime/fwbuild/firmware_module.h"

#include <cstddef>
#include <cstring>
#include <type_traits>

#include "runtime/fwbuild/module_loader.h"

namespace crazysim::rt::fwbuild {

namespace {

// The entries as param.h and log.h of the firmware lay them out (struct param_s,
// struct log_s), for the host's ABI: the module is compiled for it.
struct ParamEntryLayout {
  std::uint8_t type;
  std::uint8_t extended_type;
  const char* name;
  void* address;
  void (*callback)(void);
  void* (*getter)(void);
};
static_assert(sizeof(ParamEntryLayout) == 40 && offsetof(ParamEntryLayout, name) == 8);

struct LogEntryLayout {
  std::uint8_t type;
  const char* name;
  void* address;
};
static_assert(sizeof(LogEntryLayout) == 24 && offsetof(LogEntryLayout, name) == 8);

// param.h: the size in the low two bits, float at bit 2, unsigned at bit 3, the extended
// type (bit 4) in extended_type, core (bit 5), read-only (bit 6), group (bit 7) with
// start (1) or stop (0) in bit 0; extended_type bit 0 is persistent (PARAM_PERSISTENT >> 8).
constexpr std::uint8_t kParamFloat = 0x04, kParamUnsigned = 0x08, kParamExtended = 0x10,
                       kParamCore = 0x20, kParamReadOnly = 0x40, kGroup = 0x80, kStart = 0x01;
constexpr std::uint8_t kParamPersistentExt = 0x01;
// log.h: the type number in the low bits (1 uint8 ... 7 float, 8 fp16), core (0x20),
// by function (0x40), group (0x80) with start (1) / stop (0).
constexpr std::uint8_t kLogCore = 0x20, kLogByFunction = 0x40, kLogTypeMask = 0x1F;

std::string param_type_name(std::uint8_t t) {
  const int bytes = 1 << (t & 0x03);
  if (t & kParamFloat) return bytes == 8 ? "double" : bytes == 4 ? "float" : "float?";
  return std::string(t & kParamUnsigned ? "uint" : "int") + std::to_string(bytes * 8);
}

std::string log_type_name(std::uint8_t t) {
  static const char* const kNames[] = {"?",     "uint8", "uint16", "uint32", "int8",
                                       "int16", "int32", "float",  "fp16"};
  const unsigned n = t & kLogTypeMask;
  return n < sizeof kNames / sizeof kNames[0] ? kNames[n] : "?";
}

template <typename Entry, typename Describe>
bool walk(const void* start, const void* stop, const char* table, std::vector<TocEntry>* out,
          std::string* error, Describe describe) {
  const auto* b = static_cast<const unsigned char*>(start);
  const auto* e = static_cast<const unsigned char*>(stop);
  if (b == nullptr || e == nullptr || e < b) {
    *error = std::string("the module has no ") + table + " table bounds";
    return false;
  }
  if ((e - b) % sizeof(Entry) != 0) {
    *error = std::string("the ") + table + " table is not a whole array of entries (" +
             std::to_string(e - b) + " bytes)";
    return false;
  }
  const auto* entries = reinterpret_cast<const Entry*>(b);
  const std::size_t n = static_cast<std::size_t>(e - b) / sizeof(Entry);
  std::string group;
  bool open = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Entry& x = entries[i];
    if (x.name == nullptr) {
      *error = std::string("the ") + table + " table's entry " + std::to_string(i) +
               " has no name (padding between groups?)";
      return false;
    }
    if (x.type & kGroup) {
      if (x.type & kStart) {
        if (open) {
          *error = std::string(table) + " group " + x.name + " starts inside " + group;
          return false;
        }
        group = x.name;
        open = true;
      } else {
        open = false;
      }
      continue;
    }
    if (!open) {
      *error = std::string(table) + " entry " + x.name + " is outside any group";
      return false;
    }
    TocEntry t;
    t.group = group;
    t.name = x.name;
    t.address = x.address;
    if constexpr (std::is_same_v<Entry, ParamEntryLayout>) t.callback = x.callback;
    describe(x, &t);
    out->push_back(std::move(t));
  }
  if (open) {
    *error = std::string(table) + " group " + group + " has no end";
    return false;
  }
  return true;
}

}  // namespace

std::string TocEntry::flags_text() const {
  std::string s;
  for (const auto& f : flags) s += (s.empty() ? "" : ",") + f;
  return s.empty() ? "-" : s;
}

FirmwareModule::~FirmwareModule() = default;

bool FirmwareModule::open(const std::string& so_path, std::string* error) {
  copy_.reset();
  copy_ = LoadedModule::load(so_path, error);
  if (copy_ == nullptr) return false;
  // The flash image of .data (crazysim_fw_sections.ld): the initial values, copied before
  // the firmware runs, where param_logic.c reads a param's default value.
  auto* image = static_cast<char*>(symbol("_sidata"));
  const auto* data = static_cast<const char*>(symbol("_sdata"));
  const auto* end = static_cast<const char*>(symbol("_edata"));
  if (image != nullptr && data != nullptr && end != nullptr && image != data && end > data)
    std::memcpy(image, data, static_cast<std::size_t>(end - data));
  return true;
}

void* FirmwareModule::symbol(const char* name) const {
  return copy_ == nullptr ? nullptr : copy_->symbol(name);
}

bool FirmwareModule::contains(const void* address) const {
  return copy_ != nullptr && copy_->contains(address);
}

std::string FirmwareModule::describe(const void* address) const {
  return copy_ == nullptr ? std::string() : copy_->describe(address);
}

bool FirmwareModule::read_toc(FirmwareToc* toc, std::string* error) const {
  toc->params.clear();
  toc->logs.clear();
  const bool params_ok = walk<ParamEntryLayout>(
      symbol("_param_start"), symbol("_param_stop"), "param", &toc->params, error,
      [](const ParamEntryLayout& p, TocEntry* t) {
        t->type = param_type_name(p.type);
        t->raw_type = static_cast<std::uint16_t>(
            p.type | ((p.type & kParamExtended) ? p.extended_type << 8 : 0));
        if (p.type & kParamCore) t->flags.push_back("core");
        if (p.type & kParamReadOnly) t->flags.push_back("ro");
        if ((p.type & kParamExtended) && (p.extended_type & kParamPersistentExt)) {
          t->flags.push_back("persistent");
        }
      });
  if (!params_ok) return false;
  return walk<LogEntryLayout>(symbol("_log_start"), symbol("_log_stop"), "log", &toc->logs, error,
                              [](const LogEntryLayout& l, TocEntry* t) {
                                t->type = log_type_name(l.type);
                                t->raw_type = l.type;
                                if (l.type & kLogCore) t->flags.push_back("core");
                                if (l.type & kLogByFunction) t->flags.push_back("by-function");
                              });
}

}  // namespace crazysim::rt::fwbuild
