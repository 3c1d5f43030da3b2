// The CPLB descriptors (Programming Reference, "Memory Management"): which of
// the 16 instruction or data descriptors cover an address. The one lookup
// rule, used by the core's access checks (cpu.cc: protection, misses,
// multiple hits; its loop stays its own, on the ISS's hot path) and by the
// cycle model's cache policy (timing.cc: is the page cacheable, write-back
// or write-through). Register addresses and bits are orgsim/bf537.h's.
#pragma once

#include <cstdint>

#include "orgsim/bf537.h"

namespace orgsim::isa {

// The page a descriptor's xCPLB_DATA describes: 1 KB, 4 KB, 1 MB or 4 MB.
inline uint32_t cplb_page_bytes(uint32_t cplb_data) {
  static constexpr uint32_t kPageBytes[4] = {0x400, 0x1000, 0x100000, 0x400000};
  return kPageBytes[(cplb_data & PAGE_SIZE_MASK) >> PAGE_SIZE_SHIFT];
}

// Whether the descriptor (xCPLB_ADDRn, xCPLB_DATAn) is valid and its page
// holds addr.
inline bool cplb_covers(uint32_t cplb_addr, uint32_t cplb_data, uint32_t addr) {
  if (!(cplb_data & CPLB_VALID)) return false;
  const uint64_t lo = cplb_addr, hi = lo + cplb_page_bytes(cplb_data);
  if (addr < lo || addr >= hi) return false;
  return true;
}

// The xCPLB_DATA of the first of the 16 descriptors (addrs[n], datas[n])
// holding addr, or 0 (not valid) when none does.
inline uint32_t cplb_data_for(const uint32_t* addrs, const uint32_t* datas, uint32_t addr) {
  for (unsigned n = 0; n < CPLB_ENTRIES; ++n) {
    if (cplb_covers(addrs[n], datas[n], addr)) return datas[n];
  }
  return 0;
}

}  // namespace orgsim::isa
