// The CPLB descriptors (Programming Reference, "Memory Management"): which of
// the 16 instruction or data descriptors cover an address. The one lookup,
// used by the core's access checks (cpu.cc: protection, misses, multiple
// hits) and by the cycle model's cache policy (timing.cc: is the page
// cacheable, write-back or write-through). Register addresses and bits are
// orgsim/bf537.h's.
#pragma once

#include <cstdint>

#include "orgsim/bf537.h"

namespace orgsim::isa {

// The page a descriptor's xCPLB_DATA describes: 1 KB, 4 KB, 1 MB or 4 MB.
inline uint32_t cplb_page_bytes(uint32_t cplb_data) {
  static constexpr uint32_t kPageBytes[4] = {0x400, 0x1000, 0x100000, 0x400000};
  return kPageBytes[(cplb_data & PAGE_SIZE_MASK) >> PAGE_SIZE_SHIFT];
}

// Bit n set: descriptor n (addrs[n], datas[n]: xCPLB_ADDRn, xCPLB_DATAn) is
// valid and its page holds addr.
inline uint32_t cplb_hits(const uint32_t* addrs, const uint32_t* datas, uint32_t addr) {
  uint32_t hits = 0;
  for (unsigned n = 0; n < CPLB_ENTRIES; ++n) {
    const uint32_t data = datas[n];
    if (!(data & CPLB_VALID)) continue;
    const uint64_t lo = addrs[n], hi = lo + cplb_page_bytes(data);
    if (addr >= lo && addr < hi) hits |= 1u << n;
  }
  return hits;
}

// The xCPLB_DATA of the first descriptor holding addr, or 0 (not valid) when
// none does.
inline uint32_t cplb_data_for(const uint32_t* addrs, const uint32_t* datas, uint32_t addr) {
  const uint32_t hits = cplb_hits(addrs, datas, addr);
  return hits ? datas[__builtin_ctz(hits)] : 0;
}

}  // namespace orgsim::isa
