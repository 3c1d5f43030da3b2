// One Blackfin core: architectural state, the bundle executor and the core
// event controller. Semantics of each encoding group live in src/sem_*.cc;
// this class is the narrow API they use (register access with bundle-end
// commit, memory access with the architectural checks, exceptions, events).
//
// Two environments, as in the GNU simulator:
//  - Virtual: a user program on a host. The core is always in supervisor
//    mode, there are no core MMRs, EXCPT 0 is a libgloss system call and every
//    other exception ends the run (a "fault" stop with the cause).
//  - Operating: bare metal. The core starts in the reset event (IPEND =
//    RST | global disable) and every exception and interrupt is vectored
//    through EVT; only a double fault or a reset ends the run.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "orgsim/bf537.h"
#include "orgsim/isa/decode.h"
#include "orgsim/isa/memory.h"
#include "orgsim/isa/state.h"
#include "orgsim/isa/timing.h"

namespace orgsim {
class RegisterBank;
}

namespace orgsim::isa {

enum class Environment : uint8_t {
  Virtual,    // user programs: EXCPT 0 is a libgloss syscall served by the host
  Operating,  // bare metal: every event goes through the EVT table
};

// Why run() returned.
enum class StopReason : uint8_t {
  None,
  Exited,       // program exit (syscall exit, HLT, ABORT, failed DBGA, RAISE 1)
  InsnLimit,    // --max-insns reached
  Fault,        // an exception nothing handles (virtual env) or a double fault;
                // fault_excause() says which
  Breakpoint,   // EMUEXCPT / debugger breakpoint
  Idle,         // IDLE with nothing that can wake the core
  HostRequest,  // request_stop() from the platform
  CycleLimit,   // run_until()'s cycle limit reached (end of a time quantum)
  Killed,       // the program sent itself a signal; exit_code() is its number
};

// Thrown by semantics to abandon the current bundle; never crosses run().
struct CpuTrap {
  uint8_t excause;
};

// Thrown by semantics for a stop that is not an architectural event (exit,
// failed DBGA assertion, ABORT...).
struct CpuStop {
  StopReason reason;
  int exit_code;
};

class Cpu;

// Which executor runs the decoded bundles (docs/performance.md). Both give
// bit-identical results: Fast runs per-form handlers chosen at decode time
// with their operands extracted and writes registers directly when a bundle
// has one slot; Reference runs one routine per encoding group through the
// bundle-end write queue, and is kept to check the fast one against.
enum class Engine : uint8_t { Fast, Reference };

struct FastInsn;
using FastFn = void (*)(Cpu& cpu, const FastInsn& x);
// One slot as the fast engine runs it: the handler of its instruction form
// and the form's operands, both fixed when the bundle is decoded.
struct FastInsn {
  FastFn fn = nullptr;
  Insn insn;                           // for forms that run their group routine
  uint8_t a = 0, b = 0, c = 0, d = 0;  // register numbers and options (per form)
  uint32_t imm = 0;                    // immediate, offset or branch target
};

// Host services a core needs; plain function pointers keep the hot path free
// of virtual calls. Unset entries fall back to the defaults in cpu.cc.
struct CpuHooks {
  void* context = nullptr;  // for console and system_mmr
  // EXCPT 0 in the virtual environment: a libgloss syscall (P0 = number,
  // R0 = argument block). Returns true when it handled the call.
  bool (*syscall)(void* context, Cpu& cpu) = nullptr;
  void* syscall_context = nullptr;
  // Guest console output (OUTC, DBG and friends).
  void (*console)(void* context, const char* text, size_t len) = nullptr;
  // System MMR space (0xFFC00000-0xFFDFFFFF) accesses, for the platform.
  SlowAccessFn system_mmr = nullptr;
  // Other accesses no host memory serves (below the system MMRs: devices
  // on the async memory banks), for the platform; Unmapped without it.
  SlowAccessFn bus_device = nullptr;
};

struct CpuStats {
  uint64_t bundles = 0;
  uint64_t instructions = 0;
  uint64_t cycles = 0;
};

class Cpu {
 public:
  // decode_cache_bits: log2 of the decoded-bundle table's entries (about
  // 190 bytes each). The default suits whole programs; short-lived cores
  // (fuzzing, unit tests) may take a small table.
  static constexpr unsigned kDefaultDecodeCacheBits = 15;
  explicit Cpu(Memory& memory, unsigned decode_cache_bits = kDefaultDecodeCacheBits);
  ~Cpu();
  Cpu(const Cpu&) = delete;
  Cpu& operator=(const Cpu&) = delete;

  CpuState& state() { return s; }
  const CpuState& state() const { return s; }
  Memory& memory() { return mem; }
  CpuHooks& hooks() { return hooks_; }
  const CpuStats& stats() const { return stats_; }

  void set_environment(Environment env) {
    env_ = env;
    decode_cache_gen_ = ~uint64_t(0);  // the fetch checks differ
    ++block_epoch_;
  }
  Environment environment() const { return env_; }
  bool operating() const { return env_ == Environment::Operating; }
  // Architectural reset: registers cleared, PC = entry, SYSCFG = 0x30, and
  // in the operating environment IPEND = RST | global disable.
  void reset(uint32_t entry);

  // The executor (Fast by default); switching keeps every decoded bundle.
  void set_engine(Engine e) { engine_ = e; }
  Engine engine() const { return engine_; }

  // Executes until a stop or until `max_bundles` bundles have issued.
  StopReason run(uint64_t max_bundles);
  // Executes until a stop, or until stats().cycles reaches cycle_limit (a
  // platform's time quantum; the bundle that crosses it completes), or until
  // `max_bundles` bundles have issued.
  StopReason run_until(uint64_t cycle_limit, uint64_t max_bundles = UINT64_MAX);
  // Executes exactly one bundle (or takes one pending event).
  StopReason step();
  int exit_code() const { return exit_code_; }
  const std::string& stop_message() const { return stop_message_; }
  void request_stop() {
    stop_requested_ = true;
    exit_block_ = true;
  }
  // EXCAUSE and PC of the exception behind a Fault stop.
  uint8_t fault_excause() const { return fault_excause_; }
  uint32_t fault_pc() const { return fault_pc_; }

  // --- core event controller --------------------------------------------
  // Latches a system interrupt (IVG7..IVG15) as the SIC would.
  void raise_interrupt(unsigned ivg);
  void clear_interrupt(unsigned ivg);
  // A hardware error (IVHW) with HWERRCAUSE `cause`, as a bus error or a
  // system MMR error of the platform raises it.
  void signal_hardware_error(unsigned cause) { hardware_error(cause); }
  static constexpr unsigned kHwErrSystemMmr = 0x02;  // HWERRCAUSE: system MMR error
  static constexpr unsigned kHwErrExternalAddr = 0x03;
  // Current event level: the highest-priority active event in IPEND, or -1
  // in user mode (IVG_EMU and the global-disable bit do not count).
  int current_ivg() const;
  bool is_supervisor() const { return s.supervisor; }
  // Advances the core timer by `cycles` core clocks (operating environment).
  void tick_timer(uint64_t cycles);

  // --- waiting in IDLE (platform) ----------------------------------------
  // With idle warp on (the default, for a core with no platform around it)
  // IDLE with the core timer running skips straight to its expiry. A
  // platform turns it off: IDLE then always stops run() with Idle, and the
  // platform waits for a wake-up, accounts the cycles with advance_idle()
  // and resumes with wake().
  void set_idle_warp(bool on) { idle_warp_ = on; }
  bool is_idle() const { return s.idle; }
  // Core clocks until the core timer next expires; UINT64_MAX when it is off.
  uint64_t core_timer_cycles_left() const { return timer_running_ ? timer_left_ : UINT64_MAX; }
  // Cycles spent in IDLE: CYCLES, the core timer, stats() and the cycle
  // model's Idle stall advance by them.
  void advance_idle(uint64_t cycles);
  // Leaves IDLE without taking an event (a wake-up through SIC_IWR while the
  // interrupt is masked): execution continues after the IDLE instruction.
  void wake() { s.idle = false; }
  // The interrupt levels the core would take now if they were latched:
  // unmasked and of higher priority than the current level (or any when the
  // core is idle and the level is enabled in IMASK).
  bool would_take(unsigned ivg) const;

  // --- API for the semantic routines ------------------------------------
  // Register reads see the values from before the current bundle; writes
  // are queued and committed when the whole bundle has executed.
  uint32_t dreg(unsigned n) const { return s.dpreg[n & 7]; }
  uint32_t preg(unsigned n) const { return s.dpreg[8 + (n & 7)]; }
  // Any register by (group << 3 | reg): reserved encodings are illegal and
  // group 7 (USP, SEQSTAT, SYSCFG, RETI, RETX, RETN, RETE, EMUDAT) needs
  // supervisor mode. Reading CYCLES latches CYCLES2.
  uint32_t reg(unsigned allreg);
  void set_dreg(unsigned n, uint32_t v) { queue(&s.dpreg[n & 7], v); }
  void set_dreg_lo(unsigned n, uint16_t v);
  void set_dreg_hi(unsigned n, uint16_t v);
  void set_preg(unsigned n, uint32_t v) { queue(&s.dpreg[8 + (n & 7)], v); }
  void set_dpreg(unsigned n, uint32_t v) { queue(&s.dpreg[n & 15], v); }  // R0-7, P0-5, SP, FP
  void set_ireg(unsigned n, uint32_t v) { queue(&s.i[n & 3], v); }
  void set_mreg(unsigned n, uint32_t v) { queue(&s.m[n & 3], v); }
  void set_breg(unsigned n, uint32_t v) { queue(&s.b[n & 3], v); }
  void set_lreg(unsigned n, uint32_t v) { queue(&s.l[n & 3], v); }
  // The fast engine's register write: straight into the register when the
  // bundle has a single slot (its handler reads all operands first, so no
  // one can see the new value early), through the bundle-end queue when
  // slot-mates must still read the old one.
  template <bool kDirect>
  void write_reg(uint32_t& where, uint32_t v) {
    if constexpr (kDirect) {
      where = v;
    } else {
      queue(&where, v);
    }
  }
  template <bool kDirect>
  void write_dreg_half(unsigned n, bool high, uint16_t v) {
    if constexpr (kDirect) {
      uint32_t& r = s.dpreg[n & 7];
      r = high ? (r & 0xFFFFu) | uint32_t(v) << 16 : (r & 0xFFFF0000u) | v;
    } else if (high) {
      set_dreg_hi(n, v);
    } else {
      set_dreg_lo(n, v);
    }
  }
  // Any register, incl. system ones. ASTAT is written at once; writes to
  // SEQSTAT are ignored, to LT clear bit 0, to CYCLES2 go to its shadow.
  void set_reg(unsigned allreg, uint32_t v);
  // True for the reserved register encodings (group 4 regs 4-5, group 5).
  static bool reg_reserved(unsigned allreg);

  // Memory with the core's checks: misaligned (EXCAUSE 0x24), MMR space from
  // user mode or the second DAG (0x23), CPLBs when enabled, and unmapped
  // memory (virtual env: CPLB miss 0x26; system MMR space: 0x2E).
  uint8_t load8(uint32_t addr) { return load<uint8_t>(addr); }
  uint16_t load16(uint32_t addr) { return load<uint16_t>(addr); }
  uint32_t load32(uint32_t addr) { return load<uint32_t>(addr); }
  void store8(uint32_t addr, uint8_t v) { store<uint8_t>(addr, v); }
  void store16(uint32_t addr, uint16_t v) { store<uint16_t>(addr, v); }
  void store32(uint32_t addr, uint32_t v) { store<uint32_t>(addr, v); }
  // The checks a cache-control instruction (PREFETCH, FLUSH...) makes on the
  // line holding addr; most faults are ignored there.
  void check_cache_line(uint32_t addr, bool write, bool insn);
  // A cache-control instruction on the line holding addr: the checks above,
  // then its effect on the cache model (and IFLUSH drops decoded code).
  void cache_control(TimingModel::CacheOp op, uint32_t addr);

  // --- timing -------------------------------------------------------------
  // On: every bundle costs what the cycle model says (docs/timing.md). Off:
  // one cycle per bundle. CYCLES, the core timer and stats().cycles follow.
  void enable_timing(bool on) { timing_on_ = on; }
  bool timing_enabled() const { return timing_on_; }
  TimingModel& timing() { return timing_; }
  const TimingModel& timing() const { return timing_; }

  // Circular-buffer update of I register n: I + M, and I - M (which is not
  // I + (-M) at the edges). The caller writes the result back.
  uint32_t dag_add(unsigned n, int32_t modifier) const;
  uint32_t dag_sub(unsigned n, int32_t modifier) const;

  // Program flow: set the PC of the next bundle.
  void branch(uint32_t target) {
    next_pc_ = target;
    branched_ = true;
    if ((tbufctl & 3) == 3) trace_branch(s.pc, target);
  }
  uint32_t pc() const { return s.pc; }
  uint32_t next_sequential_pc() const { return s.pc + cur_len_; }
  // The PC that follows the current bundle when it does not branch: the
  // loop top when the bundle is the bottom of an active hardware loop. This
  // is what CALL leaves in RETS and a service exception in RETX.
  uint32_t loop_next_pc() const;
  // Sets up hardware loop n (LSETUP/LOOP).
  void setup_loop(unsigned n, uint32_t top, uint32_t bottom, uint32_t count);
  // Checks an indirect branch target (odd: misaligned instruction 0x2A).
  void check_branch_target(uint32_t target);

  // Exceptions and events raised by instructions.
  [[noreturn]] void raise_exception(uint8_t excause) { throw CpuTrap{excause}; }
  [[noreturn]] void illegal_instruction() { raise_exception(EXC_UNDEF_INSN); }
  [[noreturn]] void illegal_combination() { raise_exception(EXC_ILLEGAL_COMBINATION); }
  // Illegal combination inside a parallel bundle, undefined otherwise.
  [[noreturn]] void illegal_instruction_or_combination() {
    raise_exception(parallel_ ? EXC_ILLEGAL_COMBINATION : EXC_UNDEF_INSN);
  }
  void require_supervisor() {
    if (!s.supervisor) raise_exception(EXC_ILLEGAL_SUPERVISOR);
  }
  void excpt(unsigned n);                 // EXCPT n
  void raise_software(unsigned n);        // RAISE n
  void return_from_event(unsigned kind);  // RTI = 0, RTX = 1, RTN = 2, RTE = 3
  void idle();                            // IDLE
  uint32_t cli();                         // CLI: returns the old IMASK
  void sti(uint32_t mask);                // STI
  void push_reti();                       // [--SP] = RETI: re-enables interrupts (IPEND[4] = 0)
  void pop_reti();                        // RETI = [SP++]: disables them again
  [[noreturn]] void stop(StopReason why, int code, std::string message = {});
  void console_write(const char* text, size_t len);

  // Which slot of a parallel bundle is executing (0 for a lone instruction),
  // and whether the current bundle is a parallel one.
  unsigned slot() const { return slot_; }
  bool in_parallel() const { return parallel_; }
  const Insn& current() const { return *cur_insn_; }

  // DISALGNEXCPT (explicit, or implied by the byte-aligned DSP ops) in slot 0
  // makes the 32-bit I-register loads of the same bundle ignore address bits
  // 1:0 instead of faulting. Cleared when each bundle starts (execute()).
  void disable_align_exception() { disalign_ = true; }
  bool align_exception_disabled() const { return disalign_; }
  bool disalign_ = false;

  // Core clocks the last bundle took; the core timer and CYCLES advance by it.
  uint32_t cycle_delay = 1;

  // Brings stats(), CYCLES and the core timer up to the start of the bundle
  // in flight when it runs inside a basic block (which accounts them once at
  // its end), and ends the block after this bundle: for accesses that leave
  // the core (MMRs, the platform) and may look at the time or raise events.
  void settle_block();

  // Core MMR block (0xFFE00000 and up, core_mmrs.cc); false for an invalid
  // access (no register there, not 32 bits, or a write the register refuses).
  bool core_mmr_access(uint32_t addr, void* data, unsigned size, bool write);

  static constexpr unsigned kImemControlIndex = BF537_MMU_INDEX(IMEM_CONTROL);  // in mmu[]
  static constexpr uint32_t kEnIcplb = IMEM_ENICPLB;
  static constexpr unsigned kDmemControlIndex = BF537_MMU_INDEX(DMEM_CONTROL);  // in mmu[]
  static constexpr uint32_t kEnDcplb = DMEM_ENDCPLB;
  static constexpr uint32_t kL1CodeBase = BF537_L1_CODE;
  // IMASK: bits 4:0 (EMU, RST, NMI, EVX, IVHW) stay set; writes change 15:5.
  static constexpr uint32_t kImaskUnmaskable = 0x001F, kImaskMaskable = 0xFFE0;

  // The public state, for semantic routines and debuggers.
  CpuState s;
  Memory& mem;

 private:
  // An aligned access below L1 instruction memory with the data CPLBs off
  // passes every check of check_access(): it goes straight to memory.
  bool data_checks_needed(uint32_t addr, unsigned size) const {
    return (addr & (size - 1)) || addr >= kL1CodeBase ||
           (env_ == Environment::Operating && (mmu[kDmemControlIndex] & kEnDcplb));
  }
  template <typename T>
  T load(uint32_t addr) {
    if (data_checks_needed(addr, sizeof(T))) data_check(addr, sizeof(T), false);
    T v = 0;
    uint32_t cycles = 0;
    if (!mem.read(addr, v, &cycles)) bus_error(addr, false, false);
    if (timing_on_) note_access(addr, sizeof(T), false, cycles);
    return v;
  }
  template <typename T>
  void store(uint32_t addr, T v) {
    if (data_checks_needed(addr, sizeof(T))) data_check(addr, sizeof(T), true);
    uint32_t cycles = 0;
    if (!mem.write(addr, v, &cycles)) bus_error(addr, true, false);
    if (timing_on_) note_access(addr, sizeof(T), true, cycles);
  }
  void note_access(uint32_t addr, unsigned size, bool write, uint32_t cycles) {
    if (access_count_ < TimingModel::kMaxAccesses) {
      accesses_[access_count_++] = {addr, cycles, uint8_t(size), write};
    }
  }
  TimingModel timing_;
  bool timing_on_ = false;
  bool mmu_dirty_ = true;
  DataAccess accesses_[TimingModel::kMaxAccesses];
  unsigned access_count_ = 0;
  uint32_t idle_cycles_ = 0;   // IDLE warping to the core timer's expiry
  uint32_t event_cycles_ = 0;  // event entries since the last bundle
  using SlotFn = void (*)(Cpu& cpu, const Insn& insn);
  // A bundle as fetched and decoded at `pc`, reused while the code page's
  // generation is unchanged. Structural illegality (a 32-bit instruction in
  // a 16-bit slot, an unallocated 16-bit encoding in a bundle) is resolved
  // here into a slot function that raises the exception at the same point
  // of the bundle the check used to be made.
  // Zero-filled memory is an empty cache: an entry holds pc + 1 as its key.
  struct DecodedBundle {
    uint32_t key;
    uint32_t page_gen;     // of its page when it was decoded
    uint64_t writes_seen;  // Memory::code_writes() when it was last validated
    SlotFn fn[3] = {};     // reference engine
    FastInsn x[3];         // fast engine
    Bundle bundle;
    BundleTiming timing;
  };
  // Fetches and decodes the bundle at pc with every fetch check, into the
  // decode cache when its words came straight from host memory of one page.
  DecodedBundle& decode_at(uint32_t pc);
  DecodedBundle& lookup(uint32_t pc) {
    DecodedBundle& d = decode_cache_[(pc >> 1) & decode_mask_];
    if (d.key == pc + 1 && d.writes_seen == mem.code_writes() && !fetch_checks_needed()) {
      return d;
    }
    return decode_at(pc);
  }
  // Instruction CPLBs make every fetch depend on the current CPLB set-up.
  bool fetch_checks_needed() const {
    return env_ == Environment::Operating && (mmu[kImemControlIndex] & kEnIcplb);
  }
  void execute(const DecodedBundle& d);
  void execute_fast(const DecodedBundle& d) {
    const Bundle& b = d.bundle;
    parallel_ = b.parallel;
    cur_len_ = b.len;
    disalign_ = false;
    slot_ = 0;
    cur_insn_ = &d.x[0].insn;
    d.x[0].fn(*this, d.x[0]);
    for (unsigned k = 1; k < b.count; ++k) {
      slot_ = k;
      cur_insn_ = &d.x[k].insn;
      d.x[k].fn(*this, d.x[k]);
    }
  }
  // --- basic blocks (docs/performance.md, "Basic blocks") ---------------
  // A straight-line run of decoded bundles on one page, ending at a flow
  // change, a hardware-loop bottom (as LB0/LB1 were when it was built) or
  // before a bundle that must run alone (system registers, loop set-up,
  // events, cache control). The fast loop validates it once and runs its
  // handlers back to back, accounting statistics, CYCLES and the core timer
  // once at its end.
  static constexpr unsigned kMaxBlockBundles = 64;
  struct BlockEntry {
    FastInsn x[3];
    BundleTiming timing;
    uint32_t pc;
    uint32_t insns_upto;  // instructions of the block up to and including this bundle
    uint8_t len, count;
    TimingModel::RetireKind retire_kind;
    bool parallel;
    // Needs the bundle context (length, parallel flag, slot, current slot)
    // and the write queue: a parallel bundle, a group routine, a flow
    // change. The other bundles are one direct handler.
    bool complex;
  };
  struct Block {
    uint32_t key;          // pc + 1; 0: empty
    uint32_t epoch;        // block_epoch_ when built
    uint64_t writes_seen;  // Memory::code_writes() when last validated
    uint64_t code_gen;     // Memory::code_generation() when built
    uint32_t page_gen;     // of its page when built
    uint32_t span;         // pc of its last bundle - pc of its first
    uint32_t first;        // its first entry in block_pool_
    uint32_t count;        // bundles; 0: the bundle at pc runs alone (run_fast_bundle)
  };
  // The block at pc when it is built and valid as it stands: none of its
  // code written since it was validated, and no loop bottom inside it (at
  // its last bundle is fine), which needs a shorter block.
  bool block_valid(const Block& b, uint32_t pc) const {
    return b.key == pc + 1 && b.writes_seen == mem.code_writes() && b.epoch == block_epoch_ &&
           s.lb[0] - pc >= b.span && s.lb[1] - pc >= b.span;
  }
  Block& block_at(uint32_t pc) {
    Block& b = blocks_[(pc >> 1) & block_mask_];
    if (block_valid(b, pc)) [[likely]]
      return b;
    return refresh_block(b, pc);
  }
  // A block to chain to: valid and more than a bundle that runs alone.
  const Block* valid_block(uint32_t pc) const {
    const Block& b = blocks_[(pc >> 1) & block_mask_];
    return block_valid(b, pc) && b.count ? &b : nullptr;
  }
  Block& refresh_block(Block& b, uint32_t pc);
  bool runs_alone(const DecodedBundle& d) const;
  template <bool kTiming>
  void run_blocks(const Block* b, uint64_t& n, uint64_t max_bundles);
  // A bundle of the block in flight trapped or stopped: accounts the ones
  // before it, points bundle_pc_ at it and returns how many there were.
  uint64_t abandon_block();
  struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
  };
  std::unique_ptr<Block[], FreeDeleter> blocks_;
  std::unique_ptr<BlockEntry[], FreeDeleter> block_pool_;
  uint32_t block_mask_ = 0;
  uint32_t block_pool_size_ = 0;
  uint32_t block_pool_used_ = 0;
  uint32_t block_epoch_ = 1;
  // The block in flight: its entries, the bundle executing, the cycles of
  // the bundles before it (timing on) and what settle_block() accounted.
  // A block may run several passes (a loop); blk_done_ and blk_done_insns_
  // count the bundles and instructions of the passes completed.
  const BlockEntry* blk_entries_ = nullptr;
  unsigned blk_index_ = 0;
  uint64_t blk_done_ = 0, blk_done_insns_ = 0;
  uint64_t blk_acc_ = 0;
  uint64_t blk_settled_ = 0, blk_settled_insns_ = 0, blk_settled_cycles_ = 0;
  // Set by whatever must end the block after the current bundle: an access
  // leaving the core, an event latched, a stop request, a write into code.
  bool exit_block_ = false;

  // Fetch, execute and retire one bundle (no event is taken here).
  template <bool kSingleStep, bool kFast>
  void run_bundle();
  template <bool kFast>
  StopReason run_loop(uint64_t max_bundles);
  bool needs_slow_step() const {
    return stop_requested_ || s.idle || ilat || (s.syscfg & SYSCFG_SSSTEP) ||
           stats_.cycles >= cycle_limit_;
  }
  // The same test with one branch for the four flags (the fast loop's).
  bool needs_slow_step_fast() const {
    return (uint32_t(stop_requested_) | uint32_t(s.idle) | ilat | (s.syscfg & SYSCFG_SSSTEP)) ||
           stats_.cycles >= cycle_limit_;
  }
  // run_bundle<false, true>() for the fast loop: the same steps, inlined,
  // with the cycle model's branch resolved at compile time.
  template <bool kTiming>
  void run_fast_bundle();
  // Bundles until one needs step() (events, idle, single step, a stop
  // request, the cycle limit) or n reaches max_bundles.
  template <bool kTiming>
  void run_fast_bundles(uint64_t& n, uint64_t max_bundles);
  StopReason trap_taken(const CpuTrap& trap, uint32_t pc);
  void account_bundle(const Bundle& b);
  std::unique_ptr<DecodedBundle[], FreeDeleter> decode_cache_;
  DecodedBundle uncached_{};  // for bundles the cache cannot hold
  uint64_t decode_cache_gen_ = ~uint64_t(0);
  bool decode_cache_used_ = false;  // an entry was filled since the last clear
  uint32_t decode_mask_;            // entries - 1
  uint32_t bundle_pc_ = 0;          // PC of the bundle in flight, for exceptions

  struct PendingWrite {
    uint32_t* where;
    uint32_t value;
  };
  void queue(uint32_t* where, uint32_t value) { pending_[pending_count_++] = {where, value}; }
  void commit() {
    for (unsigned n = 0; n < pending_count_; ++n) *pending_[n].where = pending_[n].value;
    pending_count_ = 0;
  }
  void finish_bundle(uint32_t pc, uint8_t len);
  void take_exception(uint8_t excause, uint32_t return_pc);
  [[noreturn]] void virtual_fault(uint8_t excause);
  bool service_events();
  void enter_event(unsigned ivg, int curr_ivg);
  void update_mode(int prev_ivg);
  void latch(unsigned ivg);
  void hardware_error(unsigned cause);
  uint16_t fetch16(uint32_t addr);
  int check_access(uint32_t addr, unsigned size, bool write, bool insn);
  int check_cplbs(uint32_t addr, unsigned size, bool write, bool insn);
  [[noreturn]] void memory_fault(uint32_t addr, bool write, bool insn);
  void data_check(uint32_t addr, unsigned size, bool write);
  void timer_expire();
  void trace_branch(uint32_t from, uint32_t to);
  void timer_start();
  void bus_error(uint32_t addr, bool write, bool insn);

  CpuHooks hooks_;
  CpuStats stats_;
  Environment env_ = Environment::Virtual;
  Engine engine_ = Engine::Fast;
  PendingWrite pending_[32];
  unsigned pending_count_ = 0;
  uint32_t next_pc_ = 0;
  bool branched_ = false;
  uint8_t cur_len_ = 0;
  unsigned slot_ = 0;
  bool parallel_ = false;
  const Insn* cur_insn_ = nullptr;
  int exit_code_ = 0;
  std::string stop_message_;
  bool stop_requested_ = false;
  int service_excause_ = -1;  // EXCPT / single step raised by the bundle
  uint8_t fault_excause_ = 0;
  uint32_t fault_pc_ = 0;
  // Trace buffer: the last 64 discontinuities (the chip keeps 16).
  struct TraceEntry {
    uint32_t src, dst;
  };
  TraceEntry tbuf_[64] = {};
  int tbuf_top_ = 0, tbuf_bottom_ = 0;
  bool tbuf_mid_ = false;
  bool timer_running_ = false;
  uint64_t timer_left_ = 0;  // core clocks until the core timer expires
  bool idle_warp_ = true;
  uint64_t cycle_limit_ = UINT64_MAX;

 public:
  // Kernel stack pointer: SP is swapped with it on user <-> supervisor moves.
  uint32_t ksp = 0;
  uint32_t emudat_out = 0;
  // ASTAT bits without a flag: stored and read back as written.
  uint32_t astat_reserved = 0;
  // Core event controller registers (core MMRs).
  uint32_t evt[16] = {};
  uint32_t imask = 0x1F, ipend = 0x10, ilat = 0, iprio = 0, evt_override = 0;
  uint32_t tcntl = 0, tperiod = 0, tscale = 0, tcount = 0;
  uint32_t dspid = 0xE5040000;
  uint32_t dbgstat = 0;
  uint32_t tbufctl = 0;  // trace unit control (TBUFPWR | TBUFEN | TBUFOVF | TBUFCMPLP)
  // Memory management unit MMRs, 0xFFE00000-0xFFE01FFF, indexed by offset / 4.
  uint32_t mmu[(BF537_MMU_END - BF537_COREMMR_BASE) / 4] = {};

 private:
  // The core MMRs as a register bank over the fields above (core_mmrs.cc),
  // built at the first core MMR access.
  struct RegisterBankDeleter {
    void operator()(RegisterBank* bank) const;
  };
  std::unique_ptr<RegisterBank, RegisterBankDeleter> core_mmrs_;
  void build_core_mmrs();
};

}  // namespace orgsim::isa
