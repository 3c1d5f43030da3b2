#include "orgsim/isa/memory.h"

#include <algorithm>
#include <new>

namespace orgsim::isa {

namespace {
template <typename T>
T* zeroed_table(size_t count) {
  void* p = std::calloc(count, sizeof(T));
  if (!p) throw std::bad_alloc();
  return static_cast<T*>(p);
}
}  // namespace

Memory::Memory()
    : read_pages_(zeroed_table<uint8_t*>(kPageCount)),
      write_pages_(zeroed_table<uint8_t*>(kPageCount)),
      code_pages_(zeroed_table<uint8_t>(kPageCount)),
      page_gen_(zeroed_table<uint32_t>(kPageCount)),
      code_range_(zeroed_table<CodeRange>(kPageCount)) {}

void Memory::mark_code(uint32_t addr, unsigned len) {
  const uint32_t page = addr >> kPageBits, off = addr & (kPageSize - 1);
  CodeRange& r = code_range_[page];
  if (r.hi == 0) {
    r = {uint16_t(off), uint16_t(off + len)};
  } else {
    r.lo = std::min<uint16_t>(r.lo, uint16_t(off));
    r.hi = std::max<uint16_t>(r.hi, uint16_t(off + len));
  }
  code_pages_[page] = 1;
}

void Memory::note_external_write(uint32_t addr, uint32_t len) {
  if (!len) return;
  const uint32_t first = addr >> kPageBits,
                 last = uint32_t((uint64_t(addr) + len - 1) >> kPageBits);
  for (uint32_t page = first; page <= last && page < kPageCount; ++page) {
    if (code_pages_[page]) {
      ++page_gen_[page];
      ++code_writes_;
      notify_code_write();
    }
  }
}

void Memory::map_direct(uint32_t base, uint32_t size, uint8_t* host, bool writable) {
  for (uint64_t off = 0; off < size; off += kPageSize) {
    const uint32_t page = uint32_t((base + off) >> kPageBits);
    read_pages_[page] = host + off;
    write_pages_[page] = writable ? host + off : nullptr;
  }
  invalidate_code();
}

void Memory::unmap(uint32_t base, uint32_t size) {
  for (uint64_t off = 0; off < size; off += kPageSize) {
    const uint32_t page = uint32_t((base + off) >> kPageBits);
    read_pages_[page] = nullptr;
    write_pages_[page] = nullptr;
  }
  invalidate_code();
}

uint8_t* Memory::map_ram(uint32_t base, uint32_t size, bool writable) {
  owned_.emplace_back(zeroed_table<uint8_t>(size));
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
