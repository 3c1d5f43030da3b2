#include "orgsim/isa/memory.h"

namespace orgsim::isa {

Memory::Memory()
    : read_pages_(new uint8_t*[kPageCount]()),
      write_pages_(new uint8_t*[kPageCount]()),
      code_pages_(new uint8_t[kPageCount]()) {}

void Memory::map_direct(uint32_t base, uint32_t size, uint8_t* host, bool writable) {
  for (uint64_t off = 0; off < size; off += kPageSize) {
    const uint32_t page = uint32_t((base + off) >> kPageBits);
    read_pages_[page] = host + off;
    write_pages_[page] = writable ? host + off : nullptr;
  }
  ++code_generation_;
}

void Memory::unmap(uint32_t base, uint32_t size) {
  for (uint64_t off = 0; off < size; off += kPageSize) {
    const uint32_t page = uint32_t((base + off) >> kPageBits);
    read_pages_[page] = nullptr;
    write_pages_[page] = nullptr;
  }
  ++code_generation_;
}

uint8_t* Memory::map_ram(uint32_t base, uint32_t size, bool writable) {
  owned_.emplace_back(new uint8_t[size]());
  uint8_t* host = owned_.back().get();
  map_direct(base, size, host, writable);
  return host;
}

bool Memory::slow(uint32_t addr, void* data, unsigned size, bool write, uint32_t* cycles) {
  if (!slow_fn_) return false;
  uint32_t ignored = 0;
  return slow_fn_(slow_context_, addr, data, size, write, cycles ? cycles : &ignored) ==
         AccessResult::Ok;
}

bool Memory::read_block(uint32_t addr, void* out, uint32_t len) {
  auto* dst = static_cast<uint8_t*>(out);
  for (uint32_t k = 0; k < len; ++k) {
    uint8_t v;
    if (!read(addr + k, v)) return false;
    dst[k] = v;
  }
  return true;
}

bool Memory::write_block(uint32_t addr, const void* in, uint32_t len) {
  const auto* src = static_cast<const uint8_t*>(in);
  for (uint32_t k = 0; k < len; ++k) {
    if (!write(addr + k, src[k])) return false;
  }
  return true;
}

}  // namespace orgsim::isa
