// TimingModel::retire_as(), for the fast engine's basic blocks (cpu.cc):
// the common cases of each kind of bundle, inline, computing what
// retire_full() computes for them step for step (timing.cc).
#pragma once

#include "orgsim/bf537.h"
#include "orgsim/isa/timing.h"
#include "timing_params.h"

namespace orgsim::isa {

namespace timing {
// L1 instruction memory (BF537 Hardware Reference, "Memory Map";
// orgsim/bf537.h): fetched without a stall, never through the instruction
// cache.
constexpr uint32_t kL1CodeBase = BF537_L1_CODE,
                   kL1CodeEnd = BF537_L1_CODE_CACHE + BF537_L1_CODE_CACHE_SIZE;
constexpr uint32_t kSystemMmrBase = BF537_SYSMMR_BASE;  // system MMRs up to the core MMRs
}  // namespace timing

// A store data_stall() would charge nothing for, making its changes: every
// store at or above L1 data (posted to system MMRs), one a platform
// reported, one to the data-cache line the last cached access used once it
// is dirty (resident, the most recent in its set, and only a
// write-back line gets dirty). The same line has the same bank (an address
// bit above the line offset) and policy (the CPLBs, which reset last_dline_).
bool TimingModel::store_costs_nothing(const DataAccess& a) {
  if (a.addr >= timing::kL1DataBankA || a.platform_cycles) return true;
  if ((a.addr & ~31u) == (last_dline_ & ~31u) && last_dline_dirty_) {
    dcache_[last_dline_ & 1].count_hit(true);
    return true;
  }
  // With everything cached (write-back), a store to the line used last in
  // its set is a hit that marks it dirty.
  if (!all_cached_) return false;
  const unsigned bank = dcache_bank(dctl_, a.addr);
  if (!dcache_[bank].write_back_if_most_recent(a.addr)) return false;
  last_dline_ = (a.addr & ~31u) | bank;
  last_dline_dirty_ = true;
  return true;
}

// A load data_stall() would charge nothing for, making its changes: one
// at or above L1 data outside the system MMRs, and, with everything cached
// (the policy without a CPLB search), a read of the line the last cached
// access used or of the line used last in its set (a hit: only the counts
// and the last line change). False: it changed nothing.
bool TimingModel::load_costs_nothing(const DataAccess& a) {
  if (a.addr >= timing::kL1DataBankA) return a.addr < timing::kSystemMmrBase;
  if (!all_cached_ || a.platform_cycles) return false;
  const unsigned bank = dcache_bank(dctl_, a.addr);
  const uint32_t line = (a.addr & ~31u) | bank;
  if (line == last_dline_) {
    dcache_[bank].count_hit(false);
    return true;
  }
  bool dirty;
  if (!dcache_[bank].read_if_most_recent(a.addr, false, dirty)) return false;
  last_dline_ = line;
  last_dline_dirty_ = dirty;
  return true;
}

// A fetch that leaves the fetch block (after a taken branch, or into the
// next line) which fetch_stall() would charge nothing for: with every
// fetch cached, a bundle within one line outside L1 code that is the line
// used last in its instruction-cache set (a hit that changes only the
// counts). It makes that fetch's changes; false: it changed nothing.
bool TimingModel::fetch_costs_nothing(uint32_t pc, unsigned len) {
  const uint32_t line = pc & ~31u;
  bool dirty;
  if (!all_cached_ || ((pc + len - 1) & ~31u) != line ||
      (pc >= timing::kL1CodeBase && pc < timing::kL1CodeEnd) ||
      !icache_.read_if_most_recent(line, false, dirty)) {
    return false;
  }
  fetch_block_mask_ = ~31u;
  last_fetch_block_ = line;
  return true;
}

[[gnu::always_inline]] inline uint32_t TimingModel::retire_as(RetireKind kind,
                                                              const BundleTiming& t, uint32_t pc,
                                                              unsigned len, bool branched,
                                                              const DataAccess* accesses,
                                                              unsigned count) {
  // (A fetch made here and then left to retire_full() is one it does not
  // make again: the fetch block matches then.)
  if (kind != RetireKind::Full && !waits(t) &&
      (((pc & fetch_block_mask_) == last_fetch_block_ &&
        ((pc + len - 1) & fetch_block_mask_) == last_fetch_block_) ||
       fetch_costs_nothing(pc, len))) {
    switch (kind) {
      case RetireKind::Simple:
        if (branched || count > 1) break;
        if (count == 1 && !(accesses[0].write && store_costs_nothing(accesses[0]))) break;
        ++stats_.bundles;
        ++now_;
        written(t);
        return 1;
      case RetireKind::CondBranch: {
        if (count) break;
        ++stats_.bundles;
        const unsigned extra = timing::branch_cycles(t.predicted, branched) - 1;
        stats_.stall[unsigned(Stall::Flow)] += extra;
        stats_.stall[unsigned(Stall::Multicycle)] += t.cycles - 1;
        const uint32_t cycles = 1 + extra + (t.cycles - 1u);
        if (branched) last_fetch_block_ = 1;
        written(t);
        now_ += cycles;
        return cycles;
      }
      case RetireKind::Flow:
        if (count) break;
        ++stats_.bundles;
        stats_.stall[unsigned(Stall::Flow)] += t.cycles - 1u;
        if (branched) last_fetch_block_ = 1;
        written(t);
        now_ += t.cycles;
        return t.cycles;
      case RetireKind::Load:
        // note_late_results() for loads alone, at the end of this cycle.
        if (branched || count != 1 || accesses[0].write || !load_costs_nothing(accesses[0])) break;
        ++stats_.bundles;
        ++now_;
        written(t);
        for (RegMask m = t.load_writes; m; m &= m - 1) {
          const unsigned r = unsigned(__builtin_ctzll(m));
          data_ready_[r] = now_ + timing::kLoadToDregUseStall;
          addr_ready_[r] = now_ + timing::kLoadToAddrRegStall;
          addr_cause_[r] = Stall::AddrRegLoad;
          if constexpr (timing::kLoadToDregUseStall > 0) pending_data_ |= treg_bit(r);
          if constexpr (timing::kLoadToAddrRegStall > 0) pending_addr_ |= treg_bit(r);
        }
        return 1;
      default: break;
    }
  }
  return retire_full(t, pc, len, branched, accesses, count);
}

}  // namespace orgsim::isa
