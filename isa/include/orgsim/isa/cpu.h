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
#include <string>

#include "orgsim/isa/decode.h"
#include "orgsim/isa/memory.h"
#include "orgsim/isa/state.h"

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
};

struct CpuStats {
  uint64_t bundles = 0;
  uint64_t instructions = 0;
  uint64_t cycles = 0;
};

class Cpu {
 public:
  explicit Cpu(Memory& memory);

  CpuState& state() { return s; }
  const CpuState& state() const { return s; }
  Memory& memory() { return mem; }
  CpuHooks& hooks() { return hooks_; }
  const CpuStats& stats() const { return stats_; }

  void set_environment(Environment env) { env_ = env; }
  Environment environment() const { return env_; }
  bool operating() const { return env_ == Environment::Operating; }
  // Architectural reset: registers cleared, PC = entry, SYSCFG = 0x30, and
  // in the operating environment IPEND = RST | global disable.
  void reset(uint32_t entry);

  // Executes until a stop or until `max_bundles` bundles have issued.
  StopReason run(uint64_t max_bundles);
  // Executes exactly one bundle (or takes one pending event).
  StopReason step();
  int exit_code() const { return exit_code_; }
  const std::string& stop_message() const { return stop_message_; }
  void request_stop() { stop_requested_ = true; }
  // EXCAUSE and PC of the exception behind a Fault stop.
  uint8_t fault_excause() const { return fault_excause_; }
  uint32_t fault_pc() const { return fault_pc_; }

  // --- core event controller --------------------------------------------
  // Latches a system interrupt (IVG7..IVG15) as the SIC would.
  void raise_interrupt(unsigned ivg);
  void clear_interrupt(unsigned ivg);
  // Current event level: the highest-priority active event in IPEND, or -1
  // in user mode (IVG_EMU and the global-disable bit do not count).
  int current_ivg() const;
  bool is_supervisor() const { return s.supervisor; }
  // Advances the core timer by `cycles` core clocks (operating environment).
  void tick_timer(uint64_t cycles);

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
  void set_ireg(unsigned n, uint32_t v) { queue(&s.i[n & 3], v); }
  void set_mreg(unsigned n, uint32_t v) { queue(&s.m[n & 3], v); }
  void set_breg(unsigned n, uint32_t v) { queue(&s.b[n & 3], v); }
  void set_lreg(unsigned n, uint32_t v) { queue(&s.l[n & 3], v); }
  // Any register, incl. system ones. ASTAT is written at once; writes to
  // SEQSTAT are ignored, to LT clear bit 0, to CYCLES2 go to its shadow.
  void set_reg(unsigned allreg, uint32_t v);
  // True for the reserved register encodings (group 4 regs 4-5, group 5).
  static bool reg_reserved(unsigned allreg);

  // Memory with the core's checks: misaligned (EXCAUSE 0x24), MMR space from
  // user mode or the second DAG (0x23), CPLBs when enabled, and unmapped
  // memory (virtual env: CPLB miss 0x26; system MMR space: 0x2E).
  uint8_t load8(uint32_t addr);
  uint16_t load16(uint32_t addr);
  uint32_t load32(uint32_t addr);
  void store8(uint32_t addr, uint8_t v);
  void store16(uint32_t addr, uint16_t v);
  void store32(uint32_t addr, uint32_t v);
  // The checks a cache-control instruction (PREFETCH, FLUSH...) makes on the
  // line holding addr; most faults are ignored there.
  void check_cache_line(uint32_t addr, bool write, bool insn);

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

  // Core clocks the current bundle takes (1 unless its semantics say more);
  // the core timer and CYCLES advance by it.
  uint32_t cycle_delay = 1;

  // Core MMR block (0xFFE00000 and up); false for an invalid access.
  bool core_mmr_access(uint32_t addr, void* data, unsigned size, bool write);

  // The public state, for semantic routines and debuggers.
  CpuState s;
  Memory& mem;

 private:
  struct PendingWrite {
    uint32_t* where;
    uint32_t value;
  };
  void queue(uint32_t* where, uint32_t value) { pending_[pending_count_++] = {where, value}; }
  void commit() {
    for (unsigned n = 0; n < pending_count_; ++n) *pending_[n].where = pending_[n].value;
    pending_count_ = 0;
  }
  void execute(const Bundle& b);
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
  uint32_t mmu[0x2000 / 4] = {};
};

}  // namespace orgsim::isa
