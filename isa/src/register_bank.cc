#include "orgsim/register_bank.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace orgsim {

uint32_t Register::bus_read() const {
  if (spec_.access == Access::WriteOnly) return 0;
  return (on_read ? on_read() : get()) & mask();
}

bool Register::bus_write(uint32_t data) {
  data &= mask();
  const uint32_t old = get();
  if (on_raw_write) {
    on_raw_write(data);
  } else {
    switch (spec_.access) {
      case Access::ReadOnly: return true;
      case Access::ReadOnlyWriteError: return false;
      case Access::W1C: stored() = old & ~(data & spec_.writable); break;
      case Access::ReadWrite:
      case Access::WriteOnly: stored() = (old & ~spec_.writable) | (data & spec_.writable); break;
    }
  }
  if (on_write) on_write(old, data);
  return true;
}

void RegisterBank::add(const std::vector<RegisterSpec>& table) {
  for (const RegisterSpec& s : table) add(s);
}

Register& RegisterBank::add(const RegisterSpec& spec, uint32_t* storage) {
  if (spec.width != 2 && spec.width != 4) {
    throw std::invalid_argument(owner_ + ": register " + spec.name + " has width " +
                                std::to_string(spec.width));
  }
  if (find(spec.offset)) {
    throw std::invalid_argument(owner_ + ": two registers at offset " +
                                std::to_string(spec.offset));
  }
  regs_.emplace_back(spec, storage);
  Register* r = &regs_.back();
  const auto at = std::lower_bound(by_offset_.begin(), by_offset_.end(), spec.offset,
                                   [](const auto& e, uint32_t off) { return e.first < off; });
  by_offset_.insert(at, {spec.offset, r});
  return *r;
}

Register* RegisterBank::find(uint32_t offset) {
  // Small banks (most peripherals): a scan of the packed (offset, register)
  // pairs is the cheapest; large ones (the DMA controller, the EMAC, the
  // core MMRs): a binary search.
  if (by_offset_.size() <= 16) {
    for (const auto& [off, reg] : by_offset_) {
      if (off == offset) return reg;
    }
    return nullptr;
  }
  const auto at = std::lower_bound(by_offset_.begin(), by_offset_.end(), offset,
                                   [](const auto& e, uint32_t off) { return e.first < off; });
  return at != by_offset_.end() && at->first == offset ? at->second : nullptr;
}

Register* RegisterBank::find(const std::string& name) {
  for (Register& r : regs_) {
    if (name == r.name()) return &r;
  }
  return nullptr;
}

Register& RegisterBank::operator[](uint32_t offset) {
  Register* r = find(offset);
  if (!r) throw std::out_of_range(owner_ + ": no register at offset " + std::to_string(offset));
  return *r;
}

BusError RegisterBank::access(uint32_t offset, void* data, unsigned size, bool write) {
  Register* r = find(offset);
  if (!r) return BusError::NoRegister;
  if (size != r->width()) return BusError::WrongWidth;
  if (write) {
    uint32_t v = 0;
    std::memcpy(&v, data, size);
    if (!r->bus_write(v)) return BusError::ReadOnly;
  } else {
    const uint32_t v = r->bus_read();
    std::memcpy(data, &v, size);
  }
  return BusError::None;
}

void RegisterBank::reset() {
  for (Register& r : regs_) r.reset();
}

const char* bus_error_name(BusError e) {
  switch (e) {
    case BusError::None: return "none";
    case BusError::NoRegister: return "no register at this address";
    case BusError::WrongWidth: return "wrong access width";
    case BusError::ReadOnly: return "write to a read-only register";
  }
  return "?";
}

}  // namespace orgsim
