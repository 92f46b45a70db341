#include "firmware/registry.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "firmware/crc32.h"
#include "firmware/toc_docs.h"

namespace crazysim::fw {

std::size_t var_size(VarType t) {
  switch (t) {
    case VarType::Uint8:
    case VarType::Int8:
      return 1;
    case VarType::Uint16:
    case VarType::Int16:
      return 2;
    default:
      return 4;
  }
}

std::uint8_t param_type_byte(VarType t) {
  switch (t) {
    case VarType::Int8:
      return 0x00;
    case VarType::Int16:
      return 0x01;
    case VarType::Int32:
      return 0x02;
    case VarType::Uint8:
      return 0x08;
    case VarType::Uint16:
      return 0x09;
    case VarType::Uint32:
      return 0x0A;
    case VarType::Float:
      return 0x06;
  }
  return 0;
}

std::uint8_t log_type_code(VarType t) {
  switch (t) {
    case VarType::Uint8:
      return 1;
    case VarType::Uint16:
      return 2;
    case VarType::Uint32:
      return 3;
    case VarType::Int8:
      return 4;
    case VarType::Int16:
      return 5;
    case VarType::Int32:
      return 6;
    case VarType::Float:
      return 7;
  }
  return 0;
}

const char* var_type_name(VarType t) {
  switch (t) {
    case VarType::Uint8:
      return "uint8_t";
    case VarType::Uint16:
      return "uint16_t";
    case VarType::Uint32:
      return "uint32_t";
    case VarType::Int8:
      return "int8_t";
    case VarType::Int16:
      return "int16_t";
    case VarType::Int32:
      return "int32_t";
    case VarType::Float:
      return "float";
  }
  return "?";
}

double read_var(VarType t, const void* ptr) {
  switch (t) {
    case VarType::Uint8:
      return *static_cast<const std::uint8_t*>(ptr);
    case VarType::Uint16:
      return *static_cast<const std::uint16_t*>(ptr);
    case VarType::Uint32:
      return *static_cast<const std::uint32_t*>(ptr);
    case VarType::Int8:
      return *static_cast<const std::int8_t*>(ptr);
    case VarType::Int16:
      return *static_cast<const std::int16_t*>(ptr);
    case VarType::Int32:
      return *static_cast<const std::int32_t*>(ptr);
    case VarType::Float:
      return *static_cast<const float*>(ptr);
  }
  return 0;
}

namespace {
template <typename T>
void store_int(void* ptr, double v) {
  double lo = static_cast<double>(std::numeric_limits<T>::min());
  double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (std::isnan(v)) v = 0;
  if (v < lo) v = lo;
  if (v > hi) v = hi;
  *static_cast<T*>(ptr) = static_cast<T>(v);
}
}  // namespace

void write_var(VarType t, void* ptr, double v) {
  switch (t) {
    case VarType::Uint8:
      store_int<std::uint8_t>(ptr, v);
      break;
    case VarType::Uint16:
      store_int<std::uint16_t>(ptr, v);
      break;
    case VarType::Uint32:
      store_int<std::uint32_t>(ptr, v);
      break;
    case VarType::Int8:
      store_int<std::int8_t>(ptr, v);
      break;
    case VarType::Int16:
      store_int<std::int16_t>(ptr, v);
      break;
    case VarType::Int32:
      store_int<std::int32_t>(ptr, v);
      break;
    case VarType::Float:
      *static_cast<float*>(ptr) = static_cast<float>(v);
      break;
  }
}

namespace {
std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
}  // namespace

std::string var_value_problem(VarType t, double v) {
  const std::string value = number_text(v);
  if (!std::isfinite(v)) return value + " is not a number a param can hold";
  if (t == VarType::Float) {
    if (std::fabs(v) > std::numeric_limits<float>::max()) return value + " does not fit a float";
    return {};
  }
  double lo = 0, hi = 0;
  switch (t) {
    case VarType::Uint8:
      hi = std::numeric_limits<std::uint8_t>::max();
      break;
    case VarType::Uint16:
      hi = std::numeric_limits<std::uint16_t>::max();
      break;
    case VarType::Uint32:
      hi = std::numeric_limits<std::uint32_t>::max();
      break;
    case VarType::Int8:
      lo = std::numeric_limits<std::int8_t>::min();
      hi = std::numeric_limits<std::int8_t>::max();
      break;
    case VarType::Int16:
      lo = std::numeric_limits<std::int16_t>::min();
      hi = std::numeric_limits<std::int16_t>::max();
      break;
    case VarType::Int32:
      lo = std::numeric_limits<std::int32_t>::min();
      hi = std::numeric_limits<std::int32_t>::max();
      break;
    case VarType::Float:
      break;
  }
  if (v != std::floor(v))
    return value + " is not a whole number, and the param is a " + var_type_name(t);
  if (v < lo || v > hi)
    return value + " does not fit a " + var_type_name(t) + " (" + number_text(lo) + " .. " +
           number_text(hi) + ")";
  return {};
}

ParamEntry& Registry::add_param(const char* group, const char* name, VarType type, void* ptr,
                                std::uint16_t flags) {
  ParamEntry e{group, name, type, flags, ptr, read_var(type, ptr), "", ""};
  params_.push_back(std::move(e));
  return params_.back();
}

LogEntry& Registry::add_log(const char* group, const char* name, VarType type, const void* ptr) {
  logs_.push_back(LogEntry{group, name, type, ptr, "", ""});
  return logs_.back();
}

void Registry::fill_docs() {
  for (auto& p : params_) {
    if (!p.description.empty()) continue;
    if (const TocDoc* d = find_toc_doc(p.full_name())) {
      p.unit = d->unit;
      p.description = d->description;
    }
  }
  for (auto& l : logs_) {
    if (!l.description.empty()) continue;
    if (const TocDoc* d = find_toc_doc(l.full_name())) {
      l.unit = d->unit;
      l.description = d->description;
    }
  }
}

void Registry::notify_changed(int index) const {
  const auto& p = params_.at(static_cast<std::size_t>(index));
  if (p.callback) p.callback(p.callback_context);
}

int Registry::find_param(const std::string& full_name) const {
  for (std::size_t i = 0; i < params_.size(); ++i) {
    const auto& p = params_[i];
    if (full_name.size() == p.group.size() + 1 + p.name.size() &&
        full_name.compare(0, p.group.size(), p.group) == 0 && full_name[p.group.size()] == '.' &&
        full_name.compare(p.group.size() + 1, std::string::npos, p.name) == 0)
      return static_cast<int>(i);
  }
  return -1;
}

int Registry::find_log(const std::string& full_name) const {
  for (std::size_t i = 0; i < logs_.size(); ++i) {
    const auto& l = logs_[i];
    if (full_name.size() == l.group.size() + 1 + l.name.size() &&
        full_name.compare(0, l.group.size(), l.group) == 0 && full_name[l.group.size()] == '.' &&
        full_name.compare(l.group.size() + 1, std::string::npos, l.name) == 0)
      return static_cast<int>(i);
  }
  return -1;
}

double Registry::param_value(int index) const {
  const auto& p = params_.at(static_cast<std::size_t>(index));
  return read_var(p.type, p.ptr);
}

bool Registry::set_param_value(int index, double v, bool force) {
  auto& p = params_.at(static_cast<std::size_t>(index));
  if (p.read_only() && !force) return false;
  write_var(p.type, p.ptr, v);
  if (p.callback) p.callback(p.callback_context);
  return true;
}

std::uint8_t param_toc_type(const ParamEntry& e) {
  std::uint16_t t = param_type_byte(e.type) | (e.flags & (kParamCore | kParamReadOnly));
  if (e.persistent()) t |= kParamExtended;
  return static_cast<std::uint8_t>(t);
}

std::uint32_t Registry::param_toc_crc() const {
  std::uint32_t crc = 0;
  for (const auto& p : params_) {
    const std::uint8_t t = param_toc_type(p);
    crc = crc32_update(crc, &t, 1);
    crc = crc32_update(crc, p.group.c_str(), p.group.size() + 1);
    crc = crc32_update(crc, p.name.c_str(), p.name.size() + 1);
  }
  return crc;
}

std::uint32_t Registry::log_toc_crc() const {
  std::uint32_t crc = 0;
  for (const auto& l : logs_) {
    const std::uint8_t t = log_type_code(l.type);
    crc = crc32_update(crc, &t, 1);
    crc = crc32_update(crc, l.group.c_str(), l.group.size() + 1);
    crc = crc32_update(crc, l.name.c_str(), l.name.size() + 1);
  }
  return crc;
}

double Registry::log_value(int index) const {
  const auto& l = logs_.at(static_cast<std::size_t>(index));
  return read_var(l.type, l.ptr);
}

}  // namespace crazysim::fw
