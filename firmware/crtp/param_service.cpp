#include "firmware/crtp/param_service.h"

#include <cstring>

#include "firmware/crtp/errno_codes.h"
#include "firmware/crtp/wire.h"
#include "firmware/param_store.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
// The raw little-endian bytes of a value of type `t` equal to `v`.
void encode(VarType t, double v, std::uint8_t* out) {
  std::uint8_t tmp[8] = {};
  write_var(t, tmp, v);
  std::memcpy(out, tmp, var_size(t));
}
}  // namespace

void ParamService::handle(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  switch (p.channel()) {
    case kToc:
      toc(p, out);
      break;
    case kRead:
      read(p, out);
      break;
    case kWrite:
      write(p, out);
      break;
    case kMisc:
      misc(p, out);
      break;
  }
}

void ParamService::toc(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  if (!crc_ready_) {
    crc_ = registry_.param_toc_crc();
    crc_ready_ = true;
  }
  WireReader r(p);
  const std::uint8_t cmd = r.u8();
  if (!r.ok()) return;
  const auto& params = registry_.params();
  const std::size_t count = params.size();
  WireWriter w(p.header);
  switch (cmd) {
    case kTocInfoV2:
      w.u8(kTocInfoV2).u16(static_cast<std::uint16_t>(count)).u32(crc_);
      break;
    case kTocItemV2: {
      const std::uint16_t id = r.u16();
      if (!r.ok()) return;
      w.u8(cmd);
      if (id >= count) break;  // out of range: the command byte alone
      const ParamEntry& e = params[id];
      w.u16(id).u8(param_toc_type(e)).str(e.group.c_str()).str(e.name.c_str());
      break;
    }
    default:
      return;  // the v1 commands and unknown ones: silence, as the real firmware
  }
  out.push_back(w.packet());
}

void ParamService::read(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  WireReader r(p);
  const std::uint16_t id = r.u16();
  if (!r.ok()) return;
  WireWriter w(p.header);
  w.u16(id);
  if (id >= registry_.params().size()) {
    w.u8(kENOENT);
  } else {
    const ParamEntry& e = registry_.params()[id];
    w.u8(0).bytes(e.ptr, static_cast<int>(var_size(e.type)));
  }
  out.push_back(w.packet());
}

void ParamService::write(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  WireReader r(p);
  const std::uint16_t id = r.u16();
  if (!r.ok()) return;
  if (id >= registry_.params().size()) {
    WireWriter w(p.header);
    w.u16(id).u8(kNotFound);  // PARAM_NOT_FOUND in place of the value
    out.push_back(w.packet());
    return;
  }
  const ParamEntry& e = registry_.params()[id];
  if (e.read_only()) return;  // the real firmware answers a read-only write with silence
  const std::uint8_t* value = r.bytes(static_cast<int>(var_size(e.type)));
  if (value == nullptr) return;
  std::memcpy(e.ptr, value, var_size(e.type));
  out.push_back(p);  // echo
  registry_.notify_changed(id);
}

bool ParamService::store_persistent(int index) {
  if (index < 0 || index >= static_cast<int>(registry_.params().size())) return false;
  const ParamEntry& e = registry_.params()[static_cast<std::size_t>(index)];
  if (!e.persistent()) return false;
  store_.store(ParamStore::key_for(e.full_name()), e.ptr, var_size(e.type));
  return true;
}

void ParamService::load_stored() {
  const auto& params = registry_.params();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamEntry& e = params[i];
    if (!e.persistent()) continue;
    const auto* v = store_.fetch(ParamStore::key_for(e.full_name()));
    if (v == nullptr || v->size() < var_size(e.type)) continue;
    std::memcpy(e.ptr, v->data(), var_size(e.type));
  }
}

void ParamService::misc(const CrtpPacket& p, std::vector<CrtpPacket>& out) {
  WireReader r(p);
  const std::uint8_t cmd = r.u8();
  if (!r.ok()) return;
  WireWriter w(p.header);
  const auto& params = registry_.params();
  if (cmd == kSetByName) {
    // [0, group\0, name\0, type, value]
    const int start = r.pos();
    int g_end = -1, n_end = -1;
    for (int i = start; i < p.size; ++i) {
      if (p.data[i] == 0) {
        if (g_end < 0) {
          g_end = i;
        } else {
          n_end = i;
          break;
        }
      }
    }
    if (n_end < 0) return;
    const std::string group(reinterpret_cast<const char*>(p.data.data() + start),
                            static_cast<std::size_t>(g_end - start));
    const std::string name(reinterpret_cast<const char*>(p.data.data() + g_end + 1),
                           static_cast<std::size_t>(n_end - g_end - 1));
    WireReader v(p, n_end + 1);
    const std::uint8_t type = v.u8();
    std::uint8_t err = 0;
    const int index = registry_.find_param(group + "." + name);
    if (index < 0) {
      err = kENOENT;
    } else {
      const ParamEntry& e = params[static_cast<std::size_t>(index)];
      const std::uint8_t* value = v.bytes(static_cast<int>(var_size(e.type)));
      // The type first, then read-only, as paramWriteByNameProcess.
      if (!v.ok() || value == nullptr || type != param_type_byte(e.type)) {
        err = kEINVAL;
      } else if (e.read_only()) {
        err = kEACCES;
      } else {
        std::memcpy(e.ptr, value, var_size(e.type));
        registry_.notify_changed(index);
      }
    }
    w.bytes(p.data.data(), n_end + 1).u8(err);
    out.push_back(w.packet());
    return;
  }
  const std::uint16_t id = r.u16();
  if (!r.ok()) return;
  w.u8(cmd).u16(id);
  const bool known = id < params.size();
  const ParamEntry* e = known ? &params[id] : nullptr;
  const int len = e ? static_cast<int>(var_size(e->type)) : 0;
  std::uint8_t def[8] = {};
  if (e) encode(e->type, e->default_value, def);
  switch (cmd) {
    case kGetExtendedType:
      w.u8(e && e->persistent() ? kParamExtendedPersistent : kNotFound);
      break;
    case kGetExtendedTypeV2:
      if (e && e->persistent())
        w.u8(0).u8(kParamExtendedPersistent);
      else
        w.u8(kENOENT);
      break;
    case kGetDefaultValue:  // read-only params have no default
      if (!e || e->read_only())
        w.u8(kNotFound);
      else
        w.bytes(def, len);
      break;
    case kGetDefaultValueV2:
      if (!e || e->read_only())
        w.u8(kENOENT);
      else
        w.u8(0).bytes(def, len);
      break;
    case kPersistentStore:
      // paramPersistentStoreByVarId refuses an unknown id and a non-persistent param.
      w.u8(store_persistent(id) ? 0 : kENOENT);
      break;
    case kPersistentGetState: {
      if (!e) {
        w.u8(kNotFound);
        break;
      }
      const auto* stored = store_.fetch(ParamStore::key_for(e->full_name()));
      const bool has = stored != nullptr && stored->size() >= static_cast<std::size_t>(len);
      w.u8(has ? kStored : kNotStored).bytes(def, len);
      if (has) w.bytes(stored->data(), len);
      break;
    }
    case kPersistentClear:
      if (!e) {
        w.u8(kENOENT);
      } else {
        w.u8(store_.remove(ParamStore::key_for(e->full_name())) ? 0 : kENOENT);
      }
      break;
    default:
      return;  // unknown misc command: silence
  }
  out.push_back(w.packet());
}

void ParamService::push_value_updated(int index, std::vector<CrtpPacket>& out) const {
  if (index < 0 || static_cast<std::size_t>(index) >= registry_.params().size()) return;
  const ParamEntry& e = registry_.params()[static_cast<std::size_t>(index)];
  WireWriter w(CrtpPort::Param, kMisc);
  w.u8(kValueUpdated).u16(static_cast<std::uint16_t>(index));
  w.bytes(e.ptr, static_cast<int>(var_size(e.type)));
  out.push_back(w.packet());
}

}  // namespace crazysim::fw
