// The per-drone key-value store persistent params live in (storage.c over the EEPROM):
// keys "prm/group.name", values the param's raw bytes. It is owned outside the flight stack
// (PlatformConfig::storage), so a drone rebooted within a run (a new Crazyflie on the same
// store) boots with what was stored, and a scenario can preload it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace crazysim::fw {

class ParamStore {
 public:
  void store(const std::string& key, const void* data, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(data);
    values_[key] = std::vector<std::uint8_t>(b, b + n);
  }
  // The stored bytes, or nullptr.
  const std::vector<std::uint8_t>* fetch(const std::string& key) const {
    auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
  }
  // storageDelete: true also when there was nothing to delete.
  bool remove(const std::string& key) {
    values_.erase(key);
    return true;
  }
  const std::map<std::string, std::vector<std::uint8_t>>& entries() const { return values_; }

  // The key a persistent param is stored under.
  static std::string key_for(const std::string& full_name) { return "prm/" + full_name; }

 private:
  std::map<std::string, std::vector<std::uint8_t>> values_;
};

}  // namespace crazysim::fw
