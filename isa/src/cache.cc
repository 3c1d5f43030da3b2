#include "orgsim/isa/cache.h"

#include <bit>
#include <stdexcept>
#include <string>

namespace orgsim::isa {

namespace {
bool pow2(uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }
unsigned log2u(uint32_t v) { return unsigned(std::countr_zero(v)); }
}  // namespace

void SetAssocCache::configure(const CacheGeometry& g) {
  auto bad = [](const std::string& why) { throw std::invalid_argument("cache geometry: " + why); };
  if (!pow2(g.line_bytes)) bad("line_bytes must be a power of two");
  if (g.ways < 1 || g.ways > 64) bad("ways must be 1..64");
  const uint64_t way_line = uint64_t(g.ways) * g.line_bytes;
  if (g.size_bytes == 0 || g.size_bytes % way_line != 0)
    bad("size must be a multiple of ways*line");
  const uint64_t sets = g.size_bytes / way_line;
  if (!pow2(uint32_t(sets))) bad("number of sets must be a power of two");
  uint32_t per_sub = uint32_t(sets), subs = 1, sub_shift = 0;
  if (g.subbank_bytes != 0) {
    if (!pow2(g.subbank_bytes) || g.subbank_bytes % way_line != 0 ||
        g.size_bytes % g.subbank_bytes != 0)
      bad("subbank_bytes must be a power of two dividing size and a multiple of ways*line");
    per_sub = uint32_t(g.subbank_bytes / way_line);
    subs = g.size_bytes / g.subbank_bytes;
    sub_shift = log2u(g.subbank_bytes);
  }
  geom_ = g;
  sets_ = uint32_t(sets);
  line_shift_ = log2u(g.line_bytes);
  sets_per_sub_ = per_sub;
  subbanks_ = subs;
  sub_shift_ = sub_shift;
  locked_ = 0;
  clock_ = 0;
  lines_.assign(size_t(sets_) * g.ways, Line{});
  most_recent_.resize(sets_);
  for (uint32_t set = 0; set < sets_; ++set) most_recent_[set] = set * g.ways;
  stats_ = {};
}

int SetAssocCache::find(uint32_t addr) const {
  const uint32_t tag = line_addr(addr);
  const size_t base = size_t(set_index(addr)) * geom_.ways;
  for (uint32_t w = 0; w < geom_.ways; ++w) {
    const Line& l = lines_[base + w];
    if (l.valid && l.tag == tag) return int(base + w);
  }
  return -1;
}

bool SetAssocCache::is_dirty(uint32_t addr) const {
  const int i = find(addr);
  return i >= 0 && lines_[size_t(i)].dirty;
}

int SetAssocCache::choose_victim(uint32_t set) const {
  const size_t base = size_t(set) * geom_.ways;
  int lru_low = -1, lru_any = -1;  // least recently used unlocked way: without / with priority
  for (uint32_t w = 0; w < geom_.ways; ++w) {
    if ((locked_ >> w) & 1) continue;
    const Line& l = lines_[base + w];
    if (!l.valid) return int(base + w);
    if (lru_any < 0 || l.last_use < lines_[size_t(lru_any)].last_use) lru_any = int(base + w);
    if (!l.prio && (lru_low < 0 || l.last_use < lines_[size_t(lru_low)].last_use))
      lru_low = int(base + w);
  }
  return lru_low >= 0 ? lru_low : lru_any;
}

CacheResult SetAssocCache::allocate(uint32_t addr, bool prio) {
  CacheResult r;
  const uint32_t set = set_index(addr);
  int v = choose_victim(set);
  // A low-priority line never displaces a high-priority one: with only high-priority lines
  // left to choose from it is not cached.
  if (v >= 0 && !prio && lines_[size_t(v)].valid && lines_[size_t(v)].prio) v = -1;
  if (v < 0) return r;
  Line& l = lines_[size_t(v)];
  if (l.valid && l.dirty) {
    r.writeback = true;
    r.victim_line_addr = l.tag;
    ++stats_.writebacks;
  }
  l.tag = line_addr(addr);
  l.valid = true;
  l.dirty = false;
  l.prio = prio;
  touch(size_t(v));
  r.fill = true;
  r.resident = true;
  ++stats_.fills;
  return r;
}

CacheResult SetAssocCache::read(uint32_t addr, bool lru_priority) {
  bool dirty;
  if (read_if_most_recent(addr, lru_priority, dirty)) {
    CacheResult r;
    r.hit = true;
    r.resident = true;
    r.dirty = dirty;
    return r;
  }
  ++stats_.reads;
  const int i = find(addr);
  if (i >= 0) {
    ++stats_.hits;
    Line& l = lines_[size_t(i)];
    l.prio = l.prio || lru_priority;
    touch(size_t(i));
    CacheResult r;
    r.hit = true;
    r.resident = true;
    r.dirty = l.dirty;
    return r;
  }
  ++stats_.misses;
  return allocate(addr, lru_priority);
}

CacheResult SetAssocCache::write(uint32_t addr, bool write_back_policy, bool allocate_on_write) {
  ++stats_.writes;
  CacheResult r;
  int i = find(addr);
  if (i >= 0) {
    ++stats_.hits;
    r.hit = true;
  } else {
    ++stats_.misses;
    if (allocate_on_write) {
      r = allocate(addr, false);
      if (r.fill) i = find(addr);
    }
  }
  if (i >= 0) {
    Line& l = lines_[size_t(i)];
    touch(size_t(i));
    if (write_back_policy) {
      l.dirty = true;
    } else {
      r.mem_write = true;
    }
    r.resident = true;
    r.dirty = l.dirty;
  } else {
    r.mem_write = true;
  }
  return r;
}

void SetAssocCache::invalidate_line(uint32_t addr) {
  const int i = find(addr);
  if (i >= 0) lines_[size_t(i)] = Line{};
}

bool SetAssocCache::flush_line(uint32_t addr) {
  const int i = find(addr);
  if (i < 0 || !lines_[size_t(i)].dirty) return false;
  lines_[size_t(i)].dirty = false;
  ++stats_.writebacks;
  return true;
}

bool SetAssocCache::flush_invalidate_line(uint32_t addr) {
  const bool dirty = flush_line(addr);
  invalidate_line(addr);
  return dirty;
}

void SetAssocCache::invalidate_all() {
  for (Line& l : lines_) l = Line{};
}

void SetAssocCache::clear_lru_priority() {
  for (Line& l : lines_) l.prio = false;
}

// --- MMR / CPLB decoding -----------------------------------------------------------------

ICacheControl decode_imem_control(uint32_t v) {
  ICacheControl c;
  // The instruction cache works only with the ICPLBs enabled: the CPLB says what is cacheable.
  c.enabled = (v & l1::kImemImc) && (v & l1::kImemEnicplb);
  c.locked_ways = uint8_t((v >> l1::kImemIlocShift) & 0xF);
  c.lru_prio_reset = v & l1::kImemLruprirst;
  return c;
}

DCacheControl decode_dmem_control(uint32_t v) {
  DCacheControl c;
  const unsigned dmc = (v >> l1::kDmemDmcShift) & 3;
  c.cache_banks = dmc == 3 ? 2 : dmc == 2 ? 1 : 0;  // 01 is reserved: treated as no cache
  c.enabled = (v & l1::kDmemEndcplb) && c.cache_banks != 0;
  c.select_bit23 = v & l1::kDmemDcbs;
  return c;
}

CachePolicy icache_policy(const ICacheControl& ctl, uint32_t d) {
  CachePolicy p;
  p.cacheable = ctl.enabled && (d & l1::kCplbValid) && (d & l1::kCplbL1Chbl);
  p.lru_priority = p.cacheable && (d & l1::kCplbLruprio);
  return p;
}

CachePolicy dcache_policy(const DCacheControl& ctl, uint32_t d) {
  CachePolicy p;
  p.cacheable = ctl.enabled && (d & l1::kCplbValid) && (d & l1::kCplbL1Chbl);
  if (!p.cacheable) return p;
  p.write_back = !(d & l1::kCplbWt);
  p.allocate_on_write = p.write_back || (d & l1::kCplbL1Aow);
  return p;
}

CacheGeometry bf537_icache_geometry() { return {16 * 1024, 4, 32, 4 * 1024}; }
CacheGeometry bf537_dcache_bank_geometry() { return {16 * 1024, 2, 32, 4 * 1024}; }

}  // namespace orgsim::isa
