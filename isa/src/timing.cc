#include "orgsim/isa/timing.h"

#include <algorithm>

#include "orgsim/bf537.h"
#include "orgsim/isa/cplb.h"
#include "timing_fast.h"
#include "timing_params.h"

namespace orgsim::isa {

namespace {

using namespace timing;

// BF537 memory map (Hardware Reference, "Memory Map"; orgsim/bf537.h; the
// L1 code range and the system MMR base: timing_fast.h).
constexpr uint32_t kL1DataEnd = BF537_L1_CODE;  // banks A and B below, from BF537_L1_DATA_A
constexpr uint32_t kScratchBase = BF537_L1_SCRATCH,
                   kScratchEnd = BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE;
constexpr uint32_t kCoreMmrBase = BF537_COREMMR_BASE;

// The core's MMU registers, indexes into its mmu[] words.
constexpr unsigned kDmemControl = BF537_MMU_INDEX(DMEM_CONTROL),
                   kDcplbAddr = BF537_MMU_INDEX(DCPLB_ADDR0),
                   kDcplbData = BF537_MMU_INDEX(DCPLB_DATA0),
                   kImemControl = BF537_MMU_INDEX(IMEM_CONTROL),
                   kIcplbAddr = BF537_MMU_INDEX(ICPLB_ADDR0),
                   kIcplbData = BF537_MMU_INDEX(ICPLB_DATA0);

// timing_params.h keeps its numbers literal (one per docs/timing.md row,
// read by tests/timing/run_calibration.py); they are the map's.
static_assert(kL1DataBankA == BF537_L1_DATA_A && kL1DataBankB == BF537_L1_DATA_B &&
              kL1DataBankBytes == BF537_L1_DATA_SIZE);

bool in_l1(uint32_t addr) { return addr >= kL1DataBankA; }

template <typename F>
void for_each_bit(RegMask m, F f) {
  while (m) {
    f(unsigned(__builtin_ctzll(m)));
    m &= m - 1;
  }
}

}  // namespace

const char* stall_name(Stall s) {
  switch (s) {
    case Stall::Multicycle: return "multi-cycle instructions";
    case Stall::Flow: return "program flow (branches, calls, returns)";
    case Stall::AddrRegMove: return "address register written by a move";
    case Stall::AddrRegLoad: return "address register written by a load";
    case Stall::DataHazard: return "load / multiplier result latency";
    case Stall::BankConflict: return "L1 data sub-bank conflicts";
    case Stall::DataMemory: return "data memory (cache misses, external, MMR)";
    case Stall::InsnFetch: return "instruction fetch (cache misses, external)";
    case Stall::Event: return "event entry";
    case Stall::Idle: return "IDLE";
    default: return "?";
  }
}

BundleTiming bundle_timing(const Bundle& b) {
  BundleTiming t;
  t.cycles = 0;
  for (unsigned k = 0; k < b.count; ++k) {
    const InsnTiming s = analyze_timing(b.slot[k]);
    t.reads |= s.reads;
    t.addr_reads |= s.addr_reads;
    t.writes |= s.writes;
    t.load_writes |= s.load_writes;
    t.mac_writes |= s.mac_writes;
    t.late_addr_writes |= s.late_addr_writes;
    t.cycles = std::max(t.cycles, s.cycles);
    if (s.flow != Flow::None) {
      t.flow = s.flow;
      t.predicted = s.predicted;
    }
  }
  if (t.cycles == 0) t.cycles = kDefaultCycles;
  t.simple =
      t.cycles == 1 && t.flow == Flow::None && !(t.load_writes | t.late_addr_writes | t.mac_writes);
  return t;
}

TimingModel::RetireKind TimingModel::retire_kind(const BundleTiming& t) {
  if (t.simple) return RetireKind::Simple;
  if (t.late_addr_writes | t.mac_writes) return RetireKind::Full;
  if (t.flow == Flow::None) {
    return t.load_writes && t.cycles == 1 ? RetireKind::Load : RetireKind::Full;
  }
  if (t.load_writes) return RetireKind::Full;
  switch (t.flow) {
    case Flow::CondBranch: return RetireKind::CondBranch;
    case Flow::Jump:
    case Flow::IndirectJump:
    case Flow::Call:
    case Flow::IndirectCall:
    case Flow::Return: return RetireKind::Flow;
    default: return RetireKind::Full;
  }
}

TimingModel::TimingModel() {
  icache_.configure(bf537_icache_geometry());
  dcache_[0].configure(bf537_dcache_bank_geometry());
  dcache_[1].configure(bf537_dcache_bank_geometry());
  reset();
}

void TimingModel::reset() {
  icache_.invalidate_all();
  icache_.reset_stats();
  for (SetAssocCache& c : dcache_) {
    c.invalidate_all();
    c.reset_stats();
  }
  ext_.configure(ext_.config());
  ext_.reset_stats();
  stats_ = {};
  now_ = 0;
  std::fill(std::begin(data_ready_), std::end(data_ready_), 0);
  std::fill(std::begin(addr_ready_), std::end(addr_ready_), 0);
  pending_data_ = pending_addr_ = 0;
  last_dline_ = kNoLine;
  last_fetch_block_ = 1;
  fetch_block_mask_ = ~31u;
  ictl_ = {};
  dctl_ = {};
  icplbs_on_ = dcplbs_on_ = false;
}

void TimingModel::configure_from_mmu(const uint32_t* mmu) {
  const ICacheControl ictl = decode_imem_control(mmu[kImemControl]);
  const DCacheControl dctl = decode_dmem_control(mmu[kDmemControl]);
  // Turning a cache on starts it empty (software invalidates it first).
  if (ictl.enabled && !ictl_.enabled) icache_.invalidate_all();
  last_dline_ = kNoLine;
  if (dctl.enabled && !dctl_.enabled) {
    dcache_[0].invalidate_all();
    dcache_[1].invalidate_all();
  }
  if (ictl.locked_ways != ictl_.locked_ways) icache_.set_locked_ways(ictl.locked_ways);
  ictl_ = ictl;
  dctl_ = dctl;
  icplbs_on_ = mmu[kImemControl] & IMEM_ENICPLB;
  dcplbs_on_ = mmu[kDmemControl] & DMEM_ENDCPLB;
  for (unsigned n = 0; n < CPLB_ENTRIES; ++n) {
    icplb_addr_[n] = mmu[kIcplbAddr + n];
    icplb_data_[n] = mmu[kIcplbData + n];
    dcplb_addr_[n] = mmu[kDcplbAddr + n];
    dcplb_data_[n] = mmu[kDcplbData + n];
  }
}

CachePolicy TimingModel::insn_policy(uint32_t addr) {
  if (mode_ == CacheMode::Off) return {};
  if (mode_ == CacheMode::AllCached) return {true, false, false, false};
  if (!ictl_.enabled) return {};
  return icache_policy(ictl_, cplb_data_for(icplb_addr_, icplb_data_, addr));
}

CachePolicy TimingModel::data_policy(uint32_t addr) {
  if (mode_ == CacheMode::Off) return {};
  if (mode_ == CacheMode::AllCached) return {true, true, true, false};
  if (!dctl_.enabled) return {};
  return dcache_policy(dctl_, cplb_data_for(dcplb_addr_, dcplb_data_, addr));
}

uint32_t TimingModel::external(uint32_t addr, unsigned bytes, bool write, bool line_fill) {
  if (external_.latency)
    return external_.latency(external_.context, addr, bytes, write, line_fill, now_);
  if (line_fill) return ext_.line_fill(addr, now_).critical_cycles;
  return ext_.access_cycles(addr, bytes, write, now_);
}

// Instruction fetch: L1 instruction SRAM delivers 64 bits a cycle without a
// stall; external code goes through the instruction cache when the page is
// cacheable, or is fetched 64 bits at a time.
uint32_t TimingModel::fetch_stall(uint32_t pc, unsigned len) {
  const uint32_t last = pc + len - 1;
  // Most bundles come from the block the previous one was fetched from.
  if ((pc & fetch_block_mask_) == last_fetch_block_ &&
      (last & fetch_block_mask_) == last_fetch_block_) {
    return 0;
  }
  if (pc >= kL1CodeBase && pc < kL1CodeEnd) return 0;
  uint32_t stall = 0;
  const CachePolicy p = insn_policy(pc);
  if (p.cacheable) {
    fetch_block_mask_ = ~31u;
    for (uint32_t line = pc & ~31u; line <= last; line += 32) {
      if (line == last_fetch_block_) continue;
      last_fetch_block_ = line;
      const CacheResult r = icache_.read(line, p.lru_priority);
      // The fill starts with the word the sequencer asked for.
      const uint32_t wanted = line == (pc & ~31u) ? pc : line;
      if (!r.hit) stall += external(wanted, 8, false, true);
    }
    return stall;
  }
  fetch_block_mask_ = ~7u;
  for (uint32_t group = pc & ~7u; group <= last; group += 8) {
    if (group == last_fetch_block_) continue;
    last_fetch_block_ = group;
    stall += external(group, 8, false, false);
  }
  return stall;
}

uint32_t TimingModel::data_stall(const DataAccess& a) {
  if (a.addr >= kSystemMmrBase && a.addr < kCoreMmrBase) {
    // System MMRs: a load waits for the peripheral bus, a store is posted.
    if (a.write) return 0;
    return a.platform_cycles ? a.platform_cycles : ext_.system_mmr_cycles();
  }
  if (in_l1(a.addr)) return 0;  // L1 data SRAM, scratchpad, core MMRs: single cycle
  if (a.platform_cycles) return a.write ? 0 : a.platform_cycles;
  const CachePolicy p = data_policy(a.addr);
  const unsigned bank = dcache_bank(dctl_, a.addr);
  SetAssocCache& cache = dcache_[bank];
  if (p.cacheable) {
    // The line the last cached access used is the most recent in its set: a
    // read of it, or a write-back store to it once dirty, changes nothing.
    const uint32_t line = (a.addr & ~31u) | bank;
    if (line == last_dline_ && (!a.write || (p.write_back && last_dline_dirty_))) {
      cache.count_hit(a.write);
      return 0;
    }
    const CacheResult r =
        a.write ? cache.write(a.addr, p.write_back, p.allocate_on_write) : cache.read(a.addr);
    last_dline_ = r.resident ? line : kNoLine;
    last_dline_dirty_ = r.resident && r.dirty;
    uint32_t stall = 0;
    if (r.writeback) {
      // The victim leaves through the write buffer; the EBIU is busy with it.
      if (external_.latency) {
        external(r.victim_line_addr, 32, true, false);
      } else {
        ext_.line_writeback_cycles(r.victim_line_addr, now_);
      }
    }
    if (r.fill) stall += external(a.addr, a.size, false, true);
    if (r.mem_write) external(a.addr, a.size, true, false);  // posted
    return stall;
  }
  const uint32_t cycles = external(a.addr, a.size, a.write, false);
  return a.write ? 0 : cycles;  // stores are posted through the store buffer
}

// Two accesses of one bundle in the same 4 KB sub-bank of the same L1 data
// bank take turns.
// The 4 KB L1 data sub-bank an access uses, or 0 for none: L1 data SRAM and
// the scratchpad by address; a cached external access in its cache bank's
// cache half, sub-bank by address bits 13:12 (the set layout in cache.h).
uint32_t TimingModel::l1_subbank(uint32_t addr) {
  if ((addr >= kL1DataBankA && addr < kL1DataEnd) || (addr >= kScratchBase && addr < kScratchEnd)) {
    return addr / kL1SubBankBytes;
  }
  if (addr >= kL1DataBankA || !data_policy(addr).cacheable) return 0;
  const uint32_t bank = dcache_bank(dctl_, addr) ? kL1DataBankB : kL1DataBankA;
  return (bank + kL1DataBankBytes / 2 + ((addr >> 12) & 3) * kL1SubBankBytes) / kL1SubBankBytes;
}

// Two accesses of one bundle in the same 4 KB sub-bank take turns, whether
// the sub-bank is SRAM or holds cache lines.
uint32_t TimingModel::bank_conflicts(const DataAccess* accesses, unsigned count) {
  if (count != 2) return 0;
  const uint32_t a = l1_subbank(accesses[0].addr);
  return a && a == l1_subbank(accesses[1].addr) ? kL1SubBankConflictStall : 0;
}

uint32_t TimingModel::retire_full(const BundleTiming& t, uint32_t pc, unsigned len, bool branched,
                                  const DataAccess* accesses, unsigned count) {
  const uint64_t start = now_;
  // Register hazards: the bundle issues when its last operand is ready.
  // Only registers still waiting for a late result can hold it back.
  uint64_t issue = start;
  if (waits(t)) issue = hazard_wait(t, start);
  ++stats_.bundles;
  uint64_t end = issue + 1;
  // Flow changes and multi-cycle instructions.
  if (t.flow == Flow::CondBranch) {
    const unsigned extra = branch_cycles(t.predicted, branched) - 1;
    stats_.stall[unsigned(Stall::Flow)] += extra;
    end += extra + t.cycles - 1;
    stats_.stall[unsigned(Stall::Multicycle)] += t.cycles - 1;
  } else if (t.cycles > 1) {
    stats_.stall[unsigned(t.flow == Flow::None ? Stall::Multicycle : Stall::Flow)] += t.cycles - 1;
    end += t.cycles - 1;
  }
  // Memory: the fetch of this bundle, then its data accesses in order.
  const uint32_t last = pc + len - 1;
  if ((pc & fetch_block_mask_) != last_fetch_block_ ||
      (last & fetch_block_mask_) != last_fetch_block_) {
    now_ = issue;
    if (const uint32_t f = fetch_stall(pc, len)) {
      stats_.stall[unsigned(Stall::InsnFetch)] += f;
      end += f;
    }
  }
  if (branched) last_fetch_block_ = 1;  // the target is fetched afresh
  if (count) {
    end += memory_stalls(accesses, count, end);
    // Only a single-cycle bundle makes its two accesses in the same cycle; a
    // multi-cycle instruction (push/pop multiple of two registers, LINK,
    // UNLINK, TESTSET) makes them one per cycle and cannot conflict.
    if (t.cycles == 1) {
      const uint32_t c = bank_conflicts(accesses, count);
      stats_.stall[unsigned(Stall::BankConflict)] += c;
      end += c;
    }
  }

  // Results: when later bundles may use what this one wrote.
  written(t);
  if (t.load_writes | t.late_addr_writes | t.mac_writes) note_late_results(t, end);
  now_ = end;
  return uint32_t(end - start);
}

uint64_t TimingModel::hazard_wait(const BundleTiming& t, uint64_t start) {
  uint64_t issue = start;
  Stall cause = Stall::DataHazard;
  const RegMask data_waiting = t.reads & pending_data_, addr_waiting = t.addr_reads & pending_addr_;
  for_each_bit(data_waiting, [&](unsigned r) { issue = std::max(issue, data_ready_[r]); });
  for_each_bit(addr_waiting, [&](unsigned r) {
    if (addr_ready_[r] > issue) {
      issue = addr_ready_[r];
      cause = addr_cause_[r];
    }
  });
  // Registers whose results are in by now wait for nothing any more.
  for_each_bit(data_waiting, [&](unsigned r) {
    if (data_ready_[r] <= start) pending_data_ &= ~treg_bit(r);
  });
  for_each_bit(addr_waiting, [&](unsigned r) {
    if (addr_ready_[r] <= start) pending_addr_ &= ~treg_bit(r);
  });
  if (issue > start) stats_.stall[unsigned(cause)] += issue - start;
  return issue;
}

// A result is on its way while its ready cycle is later than the end of
// this bundle (where the next one starts).
void TimingModel::note_late_results(const BundleTiming& t, uint64_t end) {
  for_each_bit(t.load_writes, [&](unsigned r) {
    data_ready_[r] = end + kLoadToDregUseStall;
    addr_ready_[r] = end + kLoadToAddrRegStall;
    addr_cause_[r] = Stall::AddrRegLoad;
  });
  for_each_bit(t.late_addr_writes, [&](unsigned r) {
    if (!(t.load_writes & treg_bit(r))) data_ready_[r] = end;
    addr_ready_[r] = end + kDregToAddrRegStall;
    addr_cause_[r] = Stall::AddrRegMove;
  });
  for_each_bit(t.mac_writes, [&](unsigned r) {
    data_ready_[r] = end + kMacResultLatency;
    if (!((t.load_writes | t.late_addr_writes) & treg_bit(r))) addr_ready_[r] = end;
  });
  for_each_bit(t.load_writes | t.late_addr_writes | t.mac_writes, [&](unsigned r) {
    if (data_ready_[r] > end) pending_data_ |= treg_bit(r);
    if (addr_ready_[r] > end) pending_addr_ |= treg_bit(r);
  });
}

uint32_t TimingModel::memory_stalls(const DataAccess* accesses, unsigned count, uint64_t end) {
  uint32_t data = 0;
  now_ = end - 1;  // the accesses start in the bundle's execution cycle
  for (unsigned k = 0; k < count; ++k) {
    const uint32_t d = data_stall(accesses[k]);
    data += d;
    now_ += d;
  }
  stats_.stall[unsigned(Stall::DataMemory)] += data;
  return data;
}

void TimingModel::cache_op(CacheOp op, uint32_t addr) {
  last_dline_ = kNoLine;
  switch (op) {
    case CacheOp::IFlush: icache_.invalidate_line(addr); break;
    case CacheOp::Flush:
      if (dcache_[dcache_bank(dctl_, addr)].flush_line(addr)) {
        ext_.line_writeback_cycles(addr & ~31u, now_);
      }
      break;
    case CacheOp::FlushInvalidate:
      if (dcache_[dcache_bank(dctl_, addr)].flush_invalidate_line(addr)) {
        ext_.line_writeback_cycles(addr & ~31u, now_);
      }
      break;
    case CacheOp::Prefetch: {
      const CachePolicy p = data_policy(addr);
      if (!p.cacheable || in_l1(addr)) break;
      const CacheResult r = dcache_[dcache_bank(dctl_, addr)].read(addr);
      if (r.writeback) ext_.line_writeback_cycles(r.victim_line_addr, now_);
      if (r.fill) ext_.line_fill(addr, now_);  // fills in the background
      break;
    }
  }
}

}  // namespace orgsim::isa
