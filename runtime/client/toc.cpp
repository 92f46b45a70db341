#include "runtime/client/toc.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace crazysim::client {

const TocElement* Toc::find(const std::string& full_name) const {
  for (const auto& e : elements)
    if (e.full_name() == full_name) return &e;
  return nullptr;
}

const TocElement* Toc::by_id(std::uint16_t id) const {
  if (id < elements.size() && elements[id].id == id) return &elements[id];
  for (const auto& e : elements)
    if (e.id == id) return &e;
  return nullptr;
}

TocCache::TocCache(std::string directory) : directory_(std::move(directory)) {}

namespace {
std::string cache_file(const std::string& dir, const std::string& kind, std::uint32_t crc) {
  char name[64];
  std::snprintf(name, sizeof name, "/%s-%08X.json", kind.c_str(), crc);
  return dir + name;
}
}  // namespace

std::optional<Toc> TocCache::get(const std::string& kind, std::uint32_t crc) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = tocs_.find({kind, crc});
  if (it != tocs_.end()) {
    ++hits_;
    return it->second;
  }
  if (directory_.empty()) return std::nullopt;
  std::ifstream in(cache_file(directory_, kind, crc));
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    Toc toc;
    toc.crc = crc;
    for (const auto& e : j.at("elements")) {
      TocElement el;
      el.id = e.at("id").get<std::uint16_t>();
      el.type = e.at("type").get<std::uint8_t>();
      el.group = e.at("group").get<std::string>();
      el.name = e.at("name").get<std::string>();
      toc.elements.push_back(el);
    }
    tocs_[{kind, crc}] = toc;
    ++hits_;
    return toc;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged cache file is a miss
  }
}

void TocCache::put(const std::string& kind, const Toc& toc) {
  std::lock_guard<std::mutex> lock(mutex_);
  tocs_[{kind, toc.crc}] = toc;
  if (directory_.empty()) return;
  nlohmann::json j;
  j["crc"] = toc.crc;
  j["elements"] = nlohmann::json::array();
  for (const auto& e : toc.elements)
    j["elements"].push_back({{"id", e.id}, {"type", e.type}, {"group", e.group}, {"name", e.name}});
  std::ofstream(cache_file(directory_, kind, toc.crc)) << j.dump(1) << "\n";
}

int TocCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

int param_type_size(std::uint8_t type) { return 1 << (type & 0x03); }

int log_type_size(std::uint8_t type) {
  switch (type & 0x0F) {
    case 1:
    case 4:
      return 1;
    case 2:
    case 5:
    case 8:
      return 2;
    case 3:
    case 6:
    case 7:
      return 4;
    default:
      return 0;
  }
}

float half_to_float(std::uint16_t h) {
  const int sign = (h >> 15) & 1, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
  float v;
  if (exponent == 0)
    v = std::ldexp(static_cast<float>(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? NAN : INFINITY;
  else
    v = std::ldexp(static_cast<float>(mantissa | 0x400), exponent - 25);
  return sign ? -v : v;
}

namespace {
template <typename T>
T load(const std::uint8_t* b) {
  T v;
  std::memcpy(&v, b, sizeof v);  // the wire and this host are little-endian
  return v;
}
template <typename T>
void store(T v, std::uint8_t* b) {
  std::memcpy(b, &v, sizeof v);
}
}  // namespace

bool decode_param(std::uint8_t type, const std::uint8_t* b, double& out) {
  const int size = type & 0x03;
  const bool is_float = type & 0x04, is_unsigned = type & 0x08;
  if (is_float) {
    if (size == 1)
      out = half_to_float(load<std::uint16_t>(b));
    else if (size == 2)
      out = load<float>(b);
    else if (size == 3)
      out = load<double>(b);
    else
      return false;
    return true;
  }
  switch (size) {
    case 0:
      out = is_unsigned ? double(load<std::uint8_t>(b)) : double(load<std::int8_t>(b));
      break;
    case 1:
      out = is_unsigned ? double(load<std::uint16_t>(b)) : double(load<std::int16_t>(b));
      break;
    case 2:
      out = is_unsigned ? double(load<std::uint32_t>(b)) : double(load<std::int32_t>(b));
      break;
    default:
      out = is_unsigned ? double(load<std::uint64_t>(b)) : double(load<std::int64_t>(b));
  }
  return true;
}

bool encode_param(std::uint8_t type, double v, std::uint8_t* b) {
  const int size = type & 0x03;
  const bool is_float = type & 0x04, is_unsigned = type & 0x08;
  if (is_float) {
    if (size == 2)
      store(static_cast<float>(v), b);
    else if (size == 3)
      store(v, b);
    else
      return false;  // no half-precision params are written
    return true;
  }
  const double r = std::round(v);
  switch (size) {
    case 0:
      is_unsigned ? store(static_cast<std::uint8_t>(r), b) : store(static_cast<std::int8_t>(r), b);
      break;
    case 1:
      is_unsigned ? store(static_cast<std::uint16_t>(r), b)
                  : store(static_cast<std::int16_t>(r), b);
      break;
    case 2:
      is_unsigned ? store(static_cast<std::uint32_t>(r), b)
                  : store(static_cast<std::int32_t>(r), b);
      break;
    default:
      is_unsigned ? store(static_cast<std::uint64_t>(r), b)
                  : store(static_cast<std::int64_t>(r), b);
  }
  return true;
}

bool decode_log(std::uint8_t type, const std::uint8_t* b, double& out) {
  switch (type & 0x0F) {
    case 1:
      out = load<std::uint8_t>(b);
      return true;
    case 2:
      out = load<std::uint16_t>(b);
      return true;
    case 3:
      out = load<std::uint32_t>(b);
      return true;
    case 4:
      out = load<std::int8_t>(b);
      return true;
    case 5:
      out = load<std::int16_t>(b);
      return true;
    case 6:
      out = load<std::int32_t>(b);
      return true;
    case 7:
      out = load<float>(b);
      return true;
    case 8:
      out = half_to_float(load<std::uint16_t>(b));
      return true;
    default:
      return false;
  }
}

}  // namespace crazysim::client
