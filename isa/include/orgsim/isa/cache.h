// L1 cache model for the timing side of the ISS: which accesses hit, which fill a line, which
// write a dirty line back. It tracks tags only (the data stays in Memory). Every number and bit
// position here has a row in docs/timing.md ("L1 caches").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "orgsim/bf537.h"

namespace orgsim::isa {

struct CacheGeometry {
  uint32_t size_bytes = 0;
  uint32_t ways = 1;
  uint32_t line_bytes = 32;
  // 0: the set index is the address bits just above the line offset. Otherwise the cache is
  // made of size_bytes / subbank_bytes sub-banks: the sub-bank is selected by the address bits
  // just above log2(subbank_bytes) and the set inside it by the bits above the line offset (the
  // Blackfin L1 layout: 4 KB sub-banks, icache set = address bits 9:5, sub-bank = bits 13:12).
  uint32_t subbank_bytes = 0;
};

struct CacheResult {
  bool hit = false;
  bool fill = false;       // a line was allocated and must be filled from the next level
  bool writeback = false;  // the victim of that fill was dirty: write victim_line_addr back
  bool mem_write = false;  // write only: the data also goes to the next level (write-through,
                           // or a write miss that does not allocate)
  uint32_t victim_line_addr = 0;  // valid when writeback is set
  // After the access: whether the line is in the cache, and dirty (what
  // contains() and is_dirty() would say, without looking it up again).
  bool resident = false;
  bool dirty = false;
};

struct CacheStats {
  uint64_t reads = 0;
  uint64_t writes = 0;
  uint64_t hits = 0;
  uint64_t misses = 0;
  uint64_t fills = 0;
  uint64_t writebacks = 0;  // dirty lines written back (evictions and flushes)
};

// A set-associative cache with true LRU replacement. configure() allocates; the access path
// does not. Each access is O(ways) and deterministic: an invalid way is taken before any valid
// one (lowest way first), otherwise the least recently used way.
class SetAssocCache {
 public:
  SetAssocCache() = default;
  explicit SetAssocCache(const CacheGeometry& g) { configure(g); }

  // Throws std::invalid_argument unless line_bytes, sets and subbank_bytes are powers of two,
  // 1 <= ways <= 64 and size_bytes is a multiple of ways * line_bytes. Invalidates everything
  // and clears the statistics.
  void configure(const CacheGeometry& g);
  const CacheGeometry& geometry() const { return geom_; }
  uint32_t sets() const { return sets_; }
  uint32_t set_index(uint32_t addr) const {
    const uint32_t in_sub = (addr >> line_shift_) & (sets_per_sub_ - 1);
    if (subbanks_ == 1) return in_sub;
    const uint32_t sub = (addr >> sub_shift_) & (subbanks_ - 1);
    return sub * sets_per_sub_ + in_sub;
  }
  uint32_t line_addr(uint32_t addr) const { return addr & ~(geom_.line_bytes - 1); }

  // A read (load or instruction fetch). lru_priority: the line is marked "keep" (ICPLB LRUPRIO):
  // a victim is chosen among the lines without the mark while there is one.
  CacheResult read(uint32_t addr, bool lru_priority = false);
  // A store. write_back_policy: a hit marks the line dirty instead of writing through.
  // allocate_on_write: a miss allocates (and fills) the line; otherwise the store goes around.
  CacheResult write(uint32_t addr, bool write_back_policy, bool allocate_on_write);

  bool contains(uint32_t addr) const { return find(addr) >= 0; }
  bool is_dirty(uint32_t addr) const;

  // Drops the line without writing it back (IFLUSH, DTEST invalidation).
  void invalidate_line(uint32_t addr);
  // FLUSH: writes a dirty line back and keeps it valid and clean. Returns whether it was dirty.
  bool flush_line(uint32_t addr);
  // FLUSHINV: flush_line then invalidate_line. Returns whether it was dirty.
  bool flush_invalidate_line(uint32_t addr);
  // Everything invalid, nothing written back (e.g. turning the cache on).
  void invalidate_all();
  // ILOC: ways whose bit is set are never chosen as victims (hits still hit). With every way
  // locked a miss does not allocate.
  void set_locked_ways(uint64_t mask) { locked_ = mask; }
  // LRUPRIORST: clears every line's LRU priority mark.
  void clear_lru_priority();

  // A read of the line used last in its set, if it is that one: a hit that
  // changes the counts and the LRU-priority mark only (true LRU orders a set
  // by last use, and that line is last already, so touching it again changes
  // no victim choice). False: nothing changed, read() it.
  bool read_if_most_recent(uint32_t addr, bool lru_priority, bool& dirty) {
    Line& l = lines_[most_recent_[set_index(addr)]];
    if (!l.valid || l.tag != line_addr(addr)) return false;
    l.prio = l.prio || lru_priority;
    count_hit(false);
    dirty = l.dirty;
    return true;
  }

  // write(addr, true, ...) when addr is in the line used last in its set:
  // a write-back hit, which marks it dirty. False: nothing changed.
  bool write_back_if_most_recent(uint32_t addr) {
    Line& l = lines_[most_recent_[set_index(addr)]];
    if (!l.valid || l.tag != line_addr(addr)) return false;
    l.dirty = true;
    count_hit(true);
    return true;
  }

  // A hit on the line the previous access used (the caller knows it is the
  // most recent in its set, so only the statistics change).
  void count_hit(bool write) {
    ++(write ? stats_.writes : stats_.reads);
    ++stats_.hits;
  }
  const CacheStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }

 private:
  struct Line {
    uint32_t tag = 0;  // the line address
    bool valid = false;
    bool dirty = false;
    bool prio = false;
    uint64_t last_use = 0;
  };
  int find(uint32_t addr) const;  // index into lines_, or -1
  // Picks the way to refill in the set of addr; -1 when every way is locked.
  int choose_victim(uint32_t set) const;
  CacheResult allocate(uint32_t addr, bool prio);
  void touch(std::size_t i) {
    lines_[i].last_use = ++clock_;
    most_recent_[i / geom_.ways] = uint32_t(i);
  }

  CacheGeometry geom_{};
  uint32_t sets_ = 0;
  uint32_t line_shift_ = 5;
  uint32_t sets_per_sub_ = 0;  // sets in one sub-bank (== sets_ without sub-banks)
  uint32_t sub_shift_ = 0;
  uint32_t subbanks_ = 1;
  uint64_t locked_ = 0;
  uint64_t clock_ = 0;
  std::vector<Line> lines_;  // sets_ * ways, set-major
  // Per set, the index in lines_ of the line touched last (valid or not).
  std::vector<uint32_t> most_recent_;
  CacheStats stats_{};
};

// --- L1 configuration from the memory-control MMRs and CPLB descriptors --------------------
// Bit positions: ADSP-BF53x/BF56x Programming Reference, Memory chapter (IMEM_CONTROL,
// DMEM_CONTROL, ICPLB_DATA/DCPLB_DATA); the one copy is orgsim/bf537.h (the same values are
// in libgloss def_LPBlackfin.h and in the GNU sim dv-bfin_mmu.h). Typed names for C++ here.
namespace l1 {
// IMEM_CONTROL
constexpr uint32_t kImemEnicplb = IMEM_ENICPLB;       // ENICPLB: ICPLBs enabled
constexpr uint32_t kImemImc = IMEM_IMC;               // IMC: L1 code memory is cache
constexpr unsigned kImemIlocShift = IMEM_ILOC_SHIFT;  // ILOC[3:0], bits 6:3: lock way 0..3
constexpr uint32_t kImemLruprirst = IMEM_LRUPRIRST;
// DMEM_CONTROL
constexpr uint32_t kDmemEndcplb = DMEM_ENDCPLB;     // ENDCPLB: DCPLBs enabled
constexpr unsigned kDmemDmcShift = DMEM_DMC_SHIFT;  // DMC, bits 3:2
constexpr uint32_t kDmemDcbs = DMEM_DCBS;           // DCBS: bank select by address bit 23 (else 14)
// xCPLB_DATA
constexpr uint32_t kCplbValid = CPLB_VALID;
constexpr uint32_t kCplbLock = CPLB_LOCK;
constexpr uint32_t kCplbDirty = CPLB_DIRTY;
constexpr uint32_t kCplbLruprio = CPLB_LRUPRIO;  // ICPLB only
constexpr uint32_t kCplbL1Chbl = CPLB_L1_CHBL;   // cacheable in L1
constexpr uint32_t kCplbWt = CPLB_WT;            // DCPLB: write-through (else write-back)
constexpr uint32_t kCplbL1Aow = CPLB_L1_AOW;     // DCPLB: allocate on write-through writes
}  // namespace l1

struct ICacheControl {
  bool enabled = false;     // IMC and ENICPLB both set
  uint8_t locked_ways = 0;  // ILOC bits, way n = bit n
  bool lru_prio_reset = false;
};
ICacheControl decode_imem_control(uint32_t imem_control);

struct DCacheControl {
  bool enabled = false;       // ENDCPLB set and DMC selects at least bank A as cache
  uint8_t cache_banks = 0;    // 0, 1 (bank A) or 2 (banks A and B)
  bool select_bit23 = false;  // DCBS: with two banks, bank chosen by address bit 23 (else 14)
};
DCacheControl decode_dmem_control(uint32_t dmem_control);

// How one access to a page behaves in L1.
struct CachePolicy {
  bool cacheable = false;
  bool write_back = false;         // data only: CPLB_WT clear
  bool allocate_on_write = false;  // data only: write-back always allocates, write-through
                                   // only with CPLB_L1_AOW
  bool lru_priority = false;       // instruction only: CPLB_LRUPRIO
};
CachePolicy icache_policy(const ICacheControl& ctl, uint32_t icplb_data);
CachePolicy dcache_policy(const DCacheControl& ctl, uint32_t dcplb_data);

// Which data bank (0 = A, 1 = B) caches addr. With one cache bank always A.
inline unsigned dcache_bank(const DCacheControl& ctl, uint32_t addr) {
  if (ctl.cache_banks < 2) return 0;
  const unsigned bit = ctl.select_bit23 ? 23 : 14;
  return ((addr >> bit) & 1) ? 0 : 1;  // the select bit set picks bank A
}

// BF537 geometries: 16 KB 4-way instruction cache; each data bank 16 KB 2-way; 32-byte lines,
// 4 KB sub-banks.
CacheGeometry bf537_icache_geometry();
CacheGeometry bf537_dcache_bank_geometry();

}  // namespace orgsim::isa
