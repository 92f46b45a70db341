// A table of contents (log variables or params) as the firmware lists it with the v2
// TOC protocol, and a cache of tables by CRC32, as cflib keeps one (in memory, and
// optionally as JSON files in a directory).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crazysim::client {

struct TocElement {
  std::uint16_t id = 0;
  std::uint8_t type = 0;  // log: wire type 1..8; param: the type byte with its flags
  std::string group, name;
  std::string full_name() const { return group + "." + name; }
};

struct Toc {
  std::uint32_t crc = 0;
  std::vector<TocElement> elements;  // by id
  const TocElement* find(const std::string& full_name) const;
  const TocElement* by_id(std::uint16_t id) const;
};

// Shared by every client of a program (thread-safe). Kinds are "log" and "param".
class TocCache {
 public:
  // In memory only, or also in `directory` (files `<kind>-<crc>.json`).
  explicit TocCache(std::string directory = "");
  std::optional<Toc> get(const std::string& kind, std::uint32_t crc);
  void put(const std::string& kind, const Toc& toc);
  int hits() const;

 private:
  std::string directory_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::uint32_t>, Toc> tocs_;
  int hits_ = 0;
};

// Bytes of a value of the given type (param type byte or log wire type).
int param_type_size(std::uint8_t type);
int log_type_size(std::uint8_t type);
// Decode/encode a little-endian value as double; false if the type is unknown.
bool decode_param(std::uint8_t type, const std::uint8_t* bytes, double& out);
bool encode_param(std::uint8_t type, double value, std::uint8_t* bytes);
bool decode_log(std::uint8_t type, const std::uint8_t* bytes, double& out);
float half_to_float(std::uint16_t h);

}  // namespace crazysim::client
