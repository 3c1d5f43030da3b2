// The dynamic half of the cycle model: what each retired bundle costs, given
// its static facts (timing_info.h), what ran before it (a register
// scoreboard), its branch outcome and the memory system (L1 SRAM banks, the
// L1 caches, external memory). A plain class with no virtual calls; the core
// calls retire() once per bundle when timing is on. Every number it uses has a
// row in docs/timing.md.
#pragma once

#include <cstdint>

#include "orgsim/isa/cache.h"
#include "orgsim/isa/decode.h"
#include "orgsim/isa/ext_memory.h"
#include "orgsim/isa/timing_info.h"

namespace orgsim::isa {

// Where the cycles beyond one per bundle go (orgsim-run --stats).
enum class Stall : uint8_t {
  Multicycle,    // multi-cycle instructions (push/pop multiple, 32-bit multiply, LINK, ...)
  Flow,          // jumps, calls, returns, taken and mispredicted conditional branches
  AddrRegMove,   // a DAG waits for a P/I register written from a Dreg or accumulator
  AddrRegLoad,   // a DAG waits for a P/I register written by a load
  DataHazard,    // an execution unit waits for a load or multiplier result
  BankConflict,  // two data accesses of one bundle in the same L1 sub-bank
  DataMemory,    // data cache misses, uncached external and MMR accesses
  InsnFetch,     // instruction cache misses and uncached code fetches
  Event,         // entering an interrupt or exception handler
  Idle,          // IDLE until the wake-up event
  Count
};
const char* stall_name(Stall s);

struct TimingStats {
  uint64_t bundles = 0;  // each issues in one cycle: the "issue" part of the count
  uint64_t stall[unsigned(Stall::Count)] = {};
  uint64_t total() const {
    uint64_t t = bundles;
    for (uint64_t v : stall) t += v;
    return t;
  }
};

// A bundle's static facts: the union of its slots'.
struct BundleTiming {
  RegMask reads = 0, addr_reads = 0, writes = 0, load_writes = 0, mac_writes = 0,
          late_addr_writes = 0;
  uint8_t cycles = 1;  // the slowest slot
  Flow flow = Flow::None;
  bool predicted = false;
  // One cycle, no flow change, no result that comes late: when it reads no
  // late register and stays in the fetch block, it costs exactly 1.
  bool simple = false;
};
BundleTiming bundle_timing(const Bundle& b);

// One data access of the bundle in flight, as the core made it.
struct DataAccess {
  uint32_t addr;
  uint32_t platform_cycles;  // latency a platform slow path reported (0: use the model)
  uint8_t size;
  bool write;
};

// How the L1 memories behave: from the core's MMRs (IMEM_CONTROL,
// DMEM_CONTROL and the CPLBs), or forced on for programs that cannot set
// them up (the virtual environment: as if a boot loader had enabled both
// caches over all of external memory, write-back).
enum class CacheMode : uint8_t { FromMmrs, AllCached, Off };

// The platform's say on accesses that leave the core. Unset: the built-in
// external memory model (ExtMemoryModel, the BF537-STAMP SDRAM set-up).
struct ExternalTiming {
  void* context = nullptr;
  // Core cycles from the request to the data for an uncached access of
  // `bytes`, or a 32-byte line fill (line_fill) of the line holding addr.
  uint32_t (*latency)(void* context, uint32_t addr, unsigned bytes, bool write, bool line_fill,
                      uint64_t now) = nullptr;
};

class TimingModel {
 public:
  static constexpr unsigned kMaxAccesses = 16;  // push/pop multiple of 14 registers fits

  TimingModel();
  void reset();
  void set_cache_mode(CacheMode m) {
    mode_ = m;
    all_cached_ = m == CacheMode::AllCached;
    last_dline_ = kNoLine;  // its policy may differ now
  }
  CacheMode cache_mode() const { return mode_; }
  void set_external(const ExternalTiming& e) { external_ = e; }
  ExtMemoryModel& ext_memory() { return ext_; }
  // Re-reads IMEM_CONTROL, DMEM_CONTROL and the CPLBs from the core's MMU
  // block (indexed by offset / 4 from 0xFFE00000) after a write to it.
  void configure_from_mmu(const uint32_t* mmu);

  // Cycles the bundle at pc (len bytes) takes, given whether it branched and
  // the data accesses it made. Advances the model's clock by the result.
  uint32_t retire(const BundleTiming& t, uint32_t pc, unsigned len, bool branched,
                  const DataAccess* accesses, unsigned count) {
    // Most bundles: nothing to wait for, nothing to fetch, no data access.
    if (t.simple && count == 0 && !branched && !waits(t) &&
        (pc & fetch_block_mask_) == last_fetch_block_ &&
        ((pc + len - 1) & fetch_block_mask_) == last_fetch_block_) {
      ++stats_.bundles;
      ++now_;
      written(t);
      return 1;
    }
    return retire_full(t, pc, len, branched, accesses, count);
  }
  uint32_t retire_full(const BundleTiming& t, uint32_t pc, unsigned len, bool branched,
                       const DataAccess* accesses, unsigned count);
  // The path retire_as() takes a bundle by, chosen once from its static
  // facts (a basic block keeps it with the bundle): each handles the common
  // dynamic case of its kind inline (no register to wait for, the same
  // fetch block, a store to L1 or to the last data-cache line) exactly as retire_full()
  // would, and leaves every other case to retire_full().
  enum class RetireKind : uint8_t {
    Full,        // anything else
    Simple,      // BundleTiming::simple: no access, or one store
    CondBranch,  // IF CC JUMP, nothing late
    Flow,        // JUMP, CALL, RTS (immediate or through a register), nothing late
    Load,        // one cycle, no flow change, late results of loads only
  };
  static RetireKind retire_kind(const BundleTiming& t);
  // retire() for a bundle of kind `kind` (src/timing_fast.h).
  inline uint32_t retire_as(RetireKind kind, const BundleTiming& t, uint32_t pc, unsigned len,
                            bool branched, const DataAccess* accesses, unsigned count);
  // Costs charged outside a bundle.
  void charge(Stall cause, uint64_t cycles) {
    stats_.stall[unsigned(cause)] += cycles;
    now_ += cycles;
  }
  // A cache-control instruction: PREFETCH, FLUSH, FLUSHINV, IFLUSH.
  enum class CacheOp : uint8_t { Prefetch, FlushInvalidate, Flush, IFlush };
  void cache_op(CacheOp op, uint32_t addr);

  uint64_t now() const { return now_; }
  const TimingStats& stats() const { return stats_; }
  const SetAssocCache& icache() const { return icache_; }
  const SetAssocCache& dcache(unsigned bank) const { return dcache_[bank & 1]; }

 private:
  uint32_t fetch_stall(uint32_t pc, unsigned len);
  inline bool fetch_costs_nothing(uint32_t pc, unsigned len);
  uint64_t hazard_wait(const BundleTiming& t, uint64_t start);
  void note_late_results(const BundleTiming& t, uint64_t end);
  uint32_t memory_stalls(const DataAccess* accesses, unsigned count, uint64_t end);
  inline bool store_costs_nothing(const DataAccess& a);
  inline bool load_costs_nothing(const DataAccess& a);
  uint32_t data_stall(const DataAccess& a);
  uint32_t bank_conflicts(const DataAccess* accesses, unsigned count);
  uint32_t l1_subbank(uint32_t addr);
  uint32_t external(uint32_t addr, unsigned bytes, bool write, bool line_fill);
  CachePolicy data_policy(uint32_t addr);
  CachePolicy insn_policy(uint32_t addr);

  CacheMode mode_ = CacheMode::FromMmrs;
  // mode_ == AllCached: every fetch outside L1 code, every data access
  // below L1 data cached (data: write-back, allocating).
  bool all_cached_ = false;
  ExternalTiming external_;
  ExtMemoryModel ext_;
  SetAssocCache icache_;
  SetAssocCache dcache_[2];
  ICacheControl ictl_;
  DCacheControl dctl_;
  uint32_t icplb_addr_[16] = {}, icplb_data_[16] = {}, dcplb_addr_[16] = {}, dcplb_data_[16] = {};
  bool icplbs_on_ = false, dcplbs_on_ = false;
  TimingStats stats_;
  uint64_t now_ = 0;
  // Earliest cycle a consumer can issue without a stall, per register, for
  // the execution units and for the DAGs; and who made the DAG wait.
  uint64_t data_ready_[TREG_COUNT] = {};
  uint64_t addr_ready_[TREG_COUNT] = {};
  Stall addr_cause_[TREG_COUNT] = {};
  // Registers with a result still on its way to the execution units
  // (data_ready_ later than now) and to the DAGs (addr_ready_): a superset,
  // cleared when a register is written again or its result is in.
  RegMask pending_data_ = 0, pending_addr_ = 0;
  // Whether the bundle reads a register that may still be on its way.
  bool waits(const BundleTiming& t) const {
    return (t.reads & pending_data_) | (t.addr_reads & pending_addr_);
  }
  // Its writes are on time (note_late_results() marks the late ones again).
  void written(const BundleTiming& t) {
    pending_data_ &= ~t.writes;
    pending_addr_ &= ~t.writes;
  }
  // The data-cache line (| bank) of the last cached access, and whether it
  // is dirty.
  static constexpr uint32_t kNoLine = ~0u;
  uint32_t last_dline_ = kNoLine;
  bool last_dline_dirty_ = false;
  // The 32-byte line (cached code) or 64-bit group (uncached code) fetched
  // last; odd: none.
  uint32_t last_fetch_block_ = 1;
  uint32_t fetch_block_mask_ = ~31u;
};

}  // namespace orgsim::isa
