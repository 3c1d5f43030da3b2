// One Blackfin core: architectural state, the bundle executor and the core
// event controller. Semantics of each encoding group live in src/sem_*.cc;
// this class is the narrow API they use (register access with bundle-end
// commit, memory access with the architectural checks, exceptions, events).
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
  Exited,          // program exit (syscall exit, DBGHALT, HLT, ABORT)
  InsnLimit,       // --max-insns reached
  Fault,           // unrecoverable guest fault (double fault, exception with no handler...)
  Breakpoint,      // EMUEXCPT / debugger breakpoint
  Idle,            // IDLE with nothing that can wake the core
  HostRequest,     // request_stop() from the platform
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
  void* context = nullptr;
  // EXCPT 0 in the virtual environment: a libgloss syscall (P0 = number,
  // R0 = argument block). Returns true when it handled the call.
  bool (*syscall)(void* context, Cpu& cpu) = nullptr;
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
  void reset(uint32_t entry);

  // Executes until a stop or until `max_bundles` bundles have issued.
  StopReason run(uint64_t max_bundles);
  // Executes exactly one bundle (or takes one pending event).
  StopReason step();
  int exit_code() const { return exit_code_; }
  const std::string& stop_message() const { return stop_message_; }
  void request_stop() { stop_requested_ = true; }

  // --- core event controller --------------------------------------------
  // Latches a system interrupt (IVG7..IVG15) as the SIC would.
  void raise_interrupt(unsigned ivg);
  void clear_interrupt(unsigned ivg);

  // --- API for the semantic routines ------------------------------------
  // Register reads see the values from before the current bundle; writes
  // are queued and committed when the whole bundle has executed.
  uint32_t dreg(unsigned n) const { return s.dpreg[n & 7]; }
  uint32_t preg(unsigned n) const { return s.dpreg[8 + (n & 7)]; }
  uint32_t reg(unsigned allreg);  // by (group << 3 | reg); may raise for illegal ones
  void set_dreg(unsigned n, uint32_t v) { queue(&s.dpreg[n & 7], v); }
  void set_dreg_lo(unsigned n, uint16_t v);
  void set_dreg_hi(unsigned n, uint16_t v);
  void set_preg(unsigned n, uint32_t v) { queue(&s.dpreg[8 + (n & 7)], v); }
  void set_ireg(unsigned n, uint32_t v) { queue(&s.i[n & 3], v); }
  void set_mreg(unsigned n, uint32_t v) { queue(&s.m[n & 3], v); }
  void set_breg(unsigned n, uint32_t v) { queue(&s.b[n & 3], v); }
  void set_lreg(unsigned n, uint32_t v) { queue(&s.l[n & 3], v); }
  void set_reg(unsigned allreg, uint32_t v);  // any register, incl. system ones

  // Memory with alignment checks (EXCAUSE 0x24) and access errors.
  uint8_t load8(uint32_t addr);
  uint16_t load16(uint32_t addr);
  uint32_t load32(uint32_t addr);
  void store8(uint32_t addr, uint8_t v);
  void store16(uint32_t addr, uint16_t v);
  void store32(uint32_t addr, uint32_t v);

  // Circular-buffer address update of I register n by a signed modifier.
  uint32_t dag_add(unsigned n, int32_t modifier) const;

  // Program flow: set the PC of the next bundle.
  void branch(uint32_t target) {
    next_pc_ = target;
    branched_ = true;
  }
  uint32_t pc() const { return s.pc; }
  uint32_t next_sequential_pc() const { return s.pc + cur_len_; }
  // Sets up hardware loop n (LSETUP/LOOP).
  void setup_loop(unsigned n, uint32_t top, uint32_t bottom, uint32_t count);

  // Exceptions and events raised by instructions.
  [[noreturn]] void raise_exception(uint8_t excause) { throw CpuTrap{excause}; }
  [[noreturn]] void illegal_instruction() { raise_exception(EXC_UNDEF_INSN); }
  [[noreturn]] void illegal_combination() { raise_exception(EXC_ILLEGAL_COMBINATION); }
  void require_supervisor() {
    if (!s.supervisor) raise_exception(EXC_ILLEGAL_SUPERVISOR);
  }
  void excpt(unsigned n);           // EXCPT n
  void raise_software(unsigned n);  // RAISE n
  void return_from_event(unsigned kind);  // 0 RTS-less: RTI=0, RTX=1, RTN=2, RTE=3
  void idle() { s.idle = true; }
  void cli(unsigned dreg_index);  // CLI Dreg
  void sti(unsigned dreg_index);  // STI Dreg
  [[noreturn]] void stop(StopReason why, int code, std::string message = {});
  void console_write(const char* text, size_t len);

  // Which slot of a parallel bundle is executing (0 for a lone instruction),
  // and whether the current bundle is a parallel one.
  unsigned slot() const { return slot_; }
  bool in_parallel() const { return parallel_; }
  const Insn& current() const { return *cur_insn_; }

  // Core MMR block (0xFFE00000 and up).
  bool core_mmr_access(uint32_t addr, void* data, unsigned size, bool write);

  // The public state, for semantic routines and debuggers.
  CpuState s;
  Memory& mem;

 private:
  struct PendingWrite {
    uint32_t* where;
    uint32_t value;
  };
  void queue(uint32_t* where, uint32_t value) {
    pending_[pending_count_++] = {where, value};
  }
  void commit() {
    for (unsigned n = 0; n < pending_count_; ++n) *pending_[n].where = pending_[n].value;
    pending_count_ = 0;
  }
  void execute(const Bundle& b);
  void take_exception(uint8_t excause);
  bool service_events();
  uint16_t fetch16(uint32_t addr);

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

 public:
  // Core event controller registers (core MMRs).
  uint32_t evt[16] = {};
  uint32_t imask = 0x1F, ipend = 0x10, ilat = 0, iprio = 0, evt_override = 0;
  uint32_t tcntl = 0, tperiod = 0, tscale = 0, tcount = 0;
  uint32_t dspid = 0xE5040000;
};

}  // namespace orgsim::isa
