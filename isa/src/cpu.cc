#include "orgsim/isa/cpu.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

#include "exec.h"
#include "orgsim/bf537.h"
#include "orgsim/isa/cplb.h"
#include "timing_fast.h"
#include "timing_params.h"

namespace orgsim::isa {

namespace {
constexpr uint32_t kCoreMmrBase = BF537_COREMMR_BASE;
constexpr uint32_t kSystemMmrBase = BF537_SYSMMR_BASE;

// The MMU registers the core's checks use, as indexes into mmu[] (the core
// MMRs themselves: core_mmrs.cc; addresses: orgsim/bf537.h).
constexpr unsigned kSramBase = BF537_MMU_INDEX(SRAM_BASE_ADDRESS),
                   kDmemControl = BF537_MMU_INDEX(DMEM_CONTROL),
                   kDcplbStatus = BF537_MMU_INDEX(DCPLB_STATUS),
                   kDcplbFaultAddr = BF537_MMU_INDEX(DCPLB_FAULT_ADDR),
                   kDcplbAddr = BF537_MMU_INDEX(DCPLB_ADDR0),
                   kDcplbData = BF537_MMU_INDEX(DCPLB_DATA0),
                   kImemControl = BF537_MMU_INDEX(IMEM_CONTROL),
                   kIcplbStatus = BF537_MMU_INDEX(ICPLB_STATUS),
                   kIcplbFaultAddr = BF537_MMU_INDEX(ICPLB_FAULT_ADDR),
                   kIcplbAddr = BF537_MMU_INDEX(ICPLB_ADDR0),
                   kIcplbData = BF537_MMU_INDEX(ICPLB_DATA0);
constexpr uint32_t kEnCplb = DMEM_ENDCPLB;  // ENDCPLB and ENICPLB: the same bit
static_assert(DMEM_ENDCPLB == IMEM_ENICPLB);

constexpr uint32_t IPEND_EMU = 1u << 0, IPEND_RST = 1u << 1, IPEND_IRPTEN = 1u << 4;
constexpr uint32_t kUnmaskable = Cpu::kImaskUnmaskable, kMaskable = Cpu::kImaskMaskable;
constexpr int kUser = 16;  // "level" of user mode in priority comparisons

// TCNTL bits.
constexpr uint32_t TAUTORLD = TCNTL_TAUTORLD, TINT = TCNTL_TINT;

// HWERRCAUSE values (SEQSTAT[18:14]).
constexpr unsigned HWERR_EXTERN_ADDR = 0x03, HWERR_RAISE_5 = 0x18;

AccessResult cpu_slow_path(void* context, uint32_t addr, void* data, unsigned size, bool write,
                           uint32_t* cycles) {
  Cpu& cpu = *static_cast<Cpu*>(context);
  cpu.settle_block();
  if (addr >= kCoreMmrBase) {
    // The virtual environment has no core devices (as the GNU simulator).
    if (!cpu.operating()) return AccessResult::Unmapped;
    return cpu.core_mmr_access(addr, data, size, write) ? AccessResult::Ok : AccessResult::Error;
  }
  if (addr >= kSystemMmrBase && cpu.hooks().system_mmr) {
    return cpu.hooks().system_mmr(cpu.hooks().context, addr, data, size, write, cycles);
  }
  if (addr < kSystemMmrBase && cpu.hooks().bus_device) {
    return cpu.hooks().bus_device(cpu.hooks().context, addr, data, size, write, cycles);
  }
  return AccessResult::Unmapped;
}

// Lowest set bit of the IPEND bits that name an event level, or -1.
int lowest_level(uint32_t bits) {
  bits &= ~(IPEND_EMU | IPEND_IRPTEN);
  return bits ? __builtin_ctz(bits) : -1;
}

const char* excause_name(uint8_t excause) {
  if (excause < 0x10) return "EXCPT instruction";
  switch (excause) {
    case EXC_SINGLE_STEP: return "hardware single step";
    case EXC_TRACE_FULL: return "trace buffer overflow";
    case EXC_UNDEF_INSN: return "undefined instruction";
    case EXC_ILLEGAL_COMBINATION: return "illegal instruction combination";
    case EXC_DATA_PROTECTION: return "data access protection violation";
    case EXC_DATA_MISALIGNED: return "misaligned data access";
    case EXC_UNRECOVERABLE: return "unrecoverable event (double fault)";
    case EXC_DATA_CPLB_MISS: return "data access to unmapped memory (CPLB miss)";
    case EXC_DATA_CPLB_MULTI: return "multiple data CPLB hits";
    case EXC_EMU_WATCHPOINT: return "watchpoint match";
    case EXC_INSN_MISALIGNED: return "misaligned instruction fetch";
    case EXC_INSN_PROTECTION: return "instruction fetch protection violation";
    case EXC_INSN_CPLB_MISS: return "instruction fetch from unmapped memory (CPLB miss)";
    case EXC_INSN_CPLB_MULTI: return "multiple instruction CPLB hits";
    case EXC_ILLEGAL_SUPERVISOR: return "illegal use of a supervisor resource";
    default: return "reserved exception";
  }
}

}  // namespace

Cpu::Cpu(Memory& memory, unsigned decode_cache_bits)
    : mem(memory),
      decode_cache_(static_cast<DecodedBundle*>(
          std::calloc(size_t(1) << std::min(decode_cache_bits, 20u), sizeof(DecodedBundle)))),
      decode_mask_((1u << std::min(decode_cache_bits, 20u)) - 1) {
  if (!decode_cache_) throw std::bad_alloc();
  // One block slot per 8 decoded bundles, and room for 8 bundles a block.
  const unsigned block_bits =
      std::min(decode_cache_bits, 20u) >= 4 ? std::min(decode_cache_bits, 20u) - 3 : 1;
  block_mask_ = (1u << block_bits) - 1;
  block_pool_size_ = std::max(8u << block_bits, 2 * kMaxBlockBundles);
  blocks_.reset(static_cast<Block*>(std::calloc(block_mask_ + 1, sizeof(Block))));
  block_pool_.reset(static_cast<BlockEntry*>(std::calloc(block_pool_size_, sizeof(BlockEntry))));
  if (!blocks_ || !block_pool_) throw std::bad_alloc();
  mem.set_slow_path(cpu_slow_path, this);
  mem.set_code_write_flag(&exit_block_);
  reset(0);
}

Cpu::~Cpu() {
  // A newer core on the same memory keeps its own flag.
  if (mem.code_write_flag() == &exit_block_) mem.set_code_write_flag(nullptr);
}

void Cpu::reset(uint32_t entry) {
  s = CpuState{};
  s.pc = entry;
  decode_cache_gen_ = ~uint64_t(0);
  ++block_epoch_;
  blk_entries_ = nullptr;
  s.syscfg = 0x30;
  s.supervisor = true;
  ksp = 0;
  emudat_out = 0;
  astat_reserved = 0;
  pending_count_ = 0;
  service_excause_ = -1;
  std::memset(evt, 0, sizeof evt);
  imask = kUnmaskable;
  ipend = operating() ? (IPEND_RST | IPEND_IRPTEN) : 0;
  ilat = 0;
  iprio = 0;
  evt_override = 0;
  tcntl = tperiod = tscale = tcount = 0;
  timer_running_ = false;
  timer_left_ = 0;
  dbgstat = 0;
  tbufctl = 0;
  tbuf_top_ = tbuf_bottom_ = 0;
  tbuf_mid_ = false;
  timing_.reset();
  mmu_dirty_ = true;
  event_cycles_ = idle_cycles_ = 0;
  std::memset(mmu, 0, sizeof mmu);
  mmu[kSramBase] = BF537_L1_DATA_A;
  mmu[kDmemControl] = 1;
  mmu[kImemControl] = 1;
  exit_code_ = 0;
  fault_excause_ = 0;
  fault_pc_ = 0;
  stop_message_.clear();
  stop_requested_ = false;
}

void Cpu::stop(StopReason why, int code, std::string message) {
  stop_message_ = std::move(message);
  throw CpuStop{why, code};
}

void Cpu::console_write(const char* text, size_t len) {
  if (hooks_.console) {
    hooks_.console(hooks_.context, text, len);
  } else {
    std::fwrite(text, 1, len, stdout);
  }
}

// --- registers --------------------------------------------------------------

void Cpu::set_dreg_lo(unsigned n, uint16_t v) {
  uint32_t* where = &s.dpreg[n & 7];
  for (unsigned k = pending_count_; k-- > 0;) {
    if (pending_[k].where == where) {
      pending_[k].value = (pending_[k].value & 0xFFFF0000u) | v;
      return;
    }
  }
  queue(where, (*where & 0xFFFF0000u) | v);
}

void Cpu::set_dreg_hi(unsigned n, uint16_t v) {
  uint32_t* where = &s.dpreg[n & 7];
  for (unsigned k = pending_count_; k-- > 0;) {
    if (pending_[k].where == where) {
      pending_[k].value = (pending_[k].value & 0xFFFFu) | uint32_t(v) << 16;
      return;
    }
  }
  queue(where, (*where & 0xFFFFu) | uint32_t(v) << 16);
}

bool Cpu::reg_reserved(unsigned allreg) {
  const unsigned grp = (allreg >> 3) & 7, idx = allreg & 7;
  return (grp == 4 && (idx == 4 || idx == 5)) || grp == 5;
}

uint32_t Cpu::reg(unsigned allreg) {
  const unsigned grp = (allreg >> 3) & 7, idx = allreg & 7;
  if (reg_reserved(allreg)) illegal_instruction();
  if (grp == 7) require_supervisor();
  switch (grp) {
    case 0:
    case 1: return s.dpreg[allreg & 15];
    case 2: return idx < 4 ? s.i[idx] : s.m[idx - 4];
    case 3: return idx < 4 ? s.b[idx] : s.l[idx - 4];
    case 4:
      switch (idx) {
        case 0: return uint32_t(int32_t(int8_t(s.ax[0])));
        case 1: return s.aw[0];
        case 2: return uint32_t(int32_t(int8_t(s.ax[1])));
        case 3: return s.aw[1];
        case 6: return s.astat.pack() | astat_reserved;
        default: return s.rets;
      }
    case 6:
      switch (idx) {
        case 0: return s.lc[0];
        case 1: return s.lt[0];
        case 2: return s.lb[0];
        case 3: return s.lc[1];
        case 4: return s.lt[1];
        case 5: return s.lb[1];
        case 6: s.cycles2_shadow = uint32_t(s.cycles >> 32); return uint32_t(s.cycles);
        default: return s.cycles2_shadow;
      }
    default:
      switch (idx) {
        case 0: return s.usp;
        case 1: return s.seqstat;
        case 2: return s.syscfg;
        case 3: return s.reti;
        case 4: return s.retx;
        case 5: return s.retn;
        case 6: return s.rete;
        default: return s.emudat;
      }
  }
}

void Cpu::set_reg(unsigned allreg, uint32_t v) {
  const unsigned grp = (allreg >> 3) & 7, idx = allreg & 7;
  if (grp == 4 && idx == 6) {
    s.astat.unpack(v);
    astat_reserved = v & ~kAstatMask;  // kept as written, as the simulator does
    return;
  }
  if (reg_reserved(allreg)) illegal_instruction();
  if (grp == 7) require_supervisor();
  switch (grp) {
    case 0:
    case 1: queue(&s.dpreg[allreg & 15], v); return;
    case 2: queue(idx < 4 ? &s.i[idx] : &s.m[idx - 4], v); return;
    case 3: queue(idx < 4 ? &s.b[idx] : &s.l[idx - 4], v); return;
    case 4:
      switch (idx) {
        case 0: queue(&s.ax[0], uint32_t(int32_t(int8_t(v)))); return;
        case 1: queue(&s.aw[0], v); return;
        case 2: queue(&s.ax[1], uint32_t(int32_t(int8_t(v)))); return;
        case 3: queue(&s.aw[1], v); return;
        default: queue(&s.rets, v); return;
      }
    case 6:
      switch (idx) {
        case 0: queue(&s.lc[0], v); return;
        case 1: queue(&s.lt[0], v & ~1u); return;
        case 2: queue(&s.lb[0], v); return;
        case 3: queue(&s.lc[1], v); return;
        case 4: queue(&s.lt[1], v & ~1u); return;
        case 5: queue(&s.lb[1], v); return;
        case 6: s.cycles = (s.cycles & 0xFFFFFFFF00000000ull) | v; return;
        default: s.cycles = (s.cycles & 0xFFFFFFFFull) | uint64_t(v) << 32; return;
      }
    default:
      switch (idx) {
        case 0: queue(&s.usp, v); return;
        case 1: return;  // SEQSTAT is read-only
        case 2: queue(&s.syscfg, v); return;
        case 3: queue(&s.reti, v); return;
        case 4: queue(&s.retx, v); return;
        case 5: queue(&s.retn, v); return;
        case 6: queue(&s.rete, v); return;
        default: queue(&emudat_out, v); return;  // EMUDAT writes go to the emulator
      }
  }
}

// --- memory -----------------------------------------------------------------

// The core's implicit and CPLB checks on one access (GNU sim: mmu_check_addr).
// Returns an EXCAUSE, or 0 when the access may go ahead.
int Cpu::check_access(uint32_t addr, unsigned size, bool write, bool insn) {
  const bool supv = s.supervisor;
  const bool dag1 = parallel_ && slot_ == 2 && !insn;
  const bool l1 = (addr & 0xFF000000) == 0xFF000000;
  const bool l1_code = (addr & 0xFFF00000) == BF537_L1_CODE;
  // Implicit rules: 3 misaligned, 1 protection, 0 miss, 4 hardware error,
  // -1 valid, -2 no opinion.
  int implicit = -2;
  if (addr & (size - 1)) {
    implicit = 3;
  } else if (addr >= kSystemMmrBase) {
    implicit = insn ? 0 : (!supv || dag1) ? 1 : -1;
  } else if (l1) {
    implicit = insn ? (l1_code ? -1 : 1) : (l1_code ? 4 : -1);
  }
  if (!operating()) {
    if (implicit < 0) return 0;
    if (implicit == 3) return insn ? EXC_INSN_MISALIGNED : EXC_DATA_MISALIGNED;
    if (addr >= kSystemMmrBase) return EXC_ILLEGAL_SUPERVISOR;
    return insn ? EXC_INSN_CPLB_MISS : EXC_DATA_CPLB_MISS;
  }
  const uint32_t control = mmu[insn ? kImemControl : kDmemControl];
  int hits = 1;
  uint32_t faults = 0;
  bool violation = false;
  if (control & kEnCplb) {
    const uint32_t* addrs = &mmu[insn ? kIcplbAddr : kDcplbAddr];
    const uint32_t* datas = &mmu[insn ? kIcplbData : kDcplbData];
    hits = 0;
    for (unsigned n = 0; n < CPLB_ENTRIES; ++n) {
      const uint32_t data = datas[n];
      if (!cplb_covers(addrs[n], data, addr)) continue;
      ++hits;
      faults |= 1u << n;
      if (write) {
        if (!supv && !(data & CPLB_USER_WR)) violation = true;
        if (supv && !(data & CPLB_SUPV_WR)) violation = true;
        if ((data & (CPLB_WT | CPLB_L1_CHBL | CPLB_DIRTY)) == CPLB_L1_CHBL) violation = true;
      } else if (!supv && !(data & CPLB_USER_RD)) {
        violation = true;
      }
    }
  }
  if (!violation && hits < 2) {
    switch (implicit) {
      case -1: return 0;
      case -2:
        if (hits == 1) return 0;
        break;
      case 4: hardware_error(HWERR_EXTERN_ADDR); return 0;
      default: hits = implicit; break;
    }
  } else if (hits > 2) {
    hits = 2;
  }
  // Log the fault in the CPLB status registers. Data faults also record the
  // PC in the instruction side.
  if (!insn) {
    mmu[kIcplbFaultAddr] = s.pc;
    mmu[kIcplbStatus] = uint32_t(supv) << 17;
  }
  mmu[insn ? kIcplbFaultAddr : kDcplbFaultAddr] = addr;
  mmu[insn ? kIcplbStatus : kDcplbStatus] = uint32_t(hits == 0) << 19 | uint32_t(dag1) << 18 |
                                            uint32_t(supv) << 17 | uint32_t(write) << 16 | faults;
  static constexpr uint8_t kInsn[4] = {EXC_INSN_CPLB_MISS, EXC_INSN_PROTECTION, EXC_INSN_CPLB_MULTI,
                                       EXC_INSN_MISALIGNED};
  static constexpr uint8_t kData[4] = {EXC_DATA_CPLB_MISS, EXC_DATA_PROTECTION, EXC_DATA_CPLB_MULTI,
                                       EXC_DATA_MISALIGNED};
  return (insn ? kInsn : kData)[hits];
}

// An access the memory map could not serve, in the virtual environment or
// in MMR space (an external bus error in the operating environment is a
// hardware error instead; see bus_error()).
void Cpu::memory_fault(uint32_t addr, bool write, bool insn) {
  const uint8_t excause = addr >= kSystemMmrBase ? EXC_ILLEGAL_SUPERVISOR
                          : insn                 ? EXC_INSN_CPLB_MISS
                                                 : EXC_DATA_CPLB_MISS;
  if (operating()) {
    if (!insn) {
      mmu[kIcplbFaultAddr] = s.pc;
      mmu[kIcplbStatus] = uint32_t(s.supervisor) << 17;
    }
    const bool dag1 = parallel_ && slot_ == 2 && !insn;
    mmu[insn ? kIcplbFaultAddr : kDcplbFaultAddr] = addr;
    mmu[insn ? kIcplbStatus : kDcplbStatus] =
        uint32_t(dag1) << 18 | uint32_t(s.supervisor) << 17 | uint32_t(write) << 16;
  }
  raise_exception(excause);
}

void Cpu::bus_error(uint32_t addr, bool write, bool insn) {
  if (addr >= kSystemMmrBase || !operating()) memory_fault(addr, write, insn);
  hardware_error(HWERR_EXTERN_ADDR);
}

void Cpu::data_check(uint32_t addr, unsigned size, bool write) {
  if (const int e = check_access(addr, size, write, false)) raise_exception(uint8_t(e));
}

void Cpu::cache_control(TimingModel::CacheOp op, uint32_t addr) {
  using Op = TimingModel::CacheOp;
  check_cache_line(addr, op == Op::Flush || op == Op::FlushInvalidate, op == Op::IFlush);
  if (op == Op::IFlush) mem.invalidate_code();
  if (timing_on_) timing_.cache_op(op, addr);
}

void Cpu::check_cache_line(uint32_t addr, bool write, bool insn) {
  const int e = check_access(addr & ~31u, 32, write, insn);
  if (e == 0) return;
  // Protection violations do not apply to the cache instructions.
  if (e == (insn ? EXC_INSN_PROTECTION : EXC_DATA_PROTECTION)) return;
  raise_exception(uint8_t(e));
}

uint16_t Cpu::fetch16(uint32_t addr) {
  uint16_t v;
  if (uint8_t* p = mem.host_read_ptr(addr)) {
    // Direct memory: only the implicit rules can object (L1 data is not
    // executable, CPLBs when enabled).
    if ((addr & 0xFF000000) != 0xFF000000 && !(operating() && (mmu[kImemControl] & kEnCplb))) {
      std::memcpy(&v, p, 2);
      return v;
    }
  }
  if (const int e = check_access(addr, 2, false, true)) raise_exception(uint8_t(e));
  if (!mem.read(addr, v)) {
    bus_error(addr, false, true);
    v = 0;
  }
  return v;
}

void Cpu::check_branch_target(uint32_t target) {
  if (const int e = check_access(target, 2, false, true)) raise_exception(uint8_t(e));
}

// Circular buffer addressing (Programming Reference, "Circular Buffer
// Addressing"). The DAG picks I+M or I+M-/+L from the carries of I+M and
// B+L, which differs from modular arithmetic when the buffer or the index
// straddles the top of the address space; with L = 0 both give I+M.
uint32_t Cpu::dag_add(unsigned n, int32_t modifier) const {
  const uint64_t i = s.i[n & 3], b = s.b[n & 3], l = s.l[n & 3];
  const uint64_t im = i + uint32_t(modifier);
  const uint32_t im32 = uint32_t(im);
  const bool im_carry = (im >> 32) & 1;
  if (modifier < 0) {
    const bool no_borrow = ((i >> 31) & 1) || im_carry;
    return (im32 < b) == no_borrow ? uint32_t(im + l) : im32;
  }
  const uint64_t lb = l + b;
  const bool same_carry = im_carry == bool((lb >> 32) & 1);
  return same_carry != (im32 < uint32_t(lb)) ? uint32_t(im - l) : im32;
}

uint32_t Cpu::dag_sub(unsigned n, int32_t modifier) const {
  const uint64_t i = s.i[n & 3], b = s.b[n & 3], l = s.l[n & 3];
  const uint64_t im = i + uint32_t(0u - uint32_t(modifier));
  const uint32_t im32 = uint32_t(im);
  const bool im_carry = (im >> 32) & 1;
  if (modifier < 0) {
    const uint64_t lb = l + b;
    const bool same_carry = (((i >> 31) & 1) && im_carry) == bool((lb >> 32) & 1);
    return same_carry != (im32 < uint32_t(lb)) ? uint32_t(im - l) : im32;
  }
  const bool no_borrow = modifier == 0 || im_carry;
  return (im32 < b) == no_borrow ? uint32_t(im + l) : im32;
}

void Cpu::setup_loop(unsigned n, uint32_t top, uint32_t bottom, uint32_t count) {
  queue(&s.lt[n & 1], top);
  queue(&s.lb[n & 1], bottom);
  queue(&s.lc[n & 1], count);
}

uint32_t Cpu::loop_next_pc() const {
  // Loop 1 is checked first: it is the inner loop when both end together.
  for (int n = 1; n >= 0; --n) {
    if (s.lc[n] > 1 && s.pc == s.lb[n]) return s.lt[n];
  }
  return s.pc + cur_len_;
}

// --- events -----------------------------------------------------------------

int Cpu::current_ivg() const { return operating() ? lowest_level(ipend) : -1; }

// Moves between user and supervisor mode after IPEND changed: SP swaps with
// the kernel/user stack pointer, and bit 0 of LB0/LB1 is set while in an
// event so user loop bottoms never match in a handler.
void Cpu::update_mode(int prev_ivg) {
  const int now = lowest_level(ipend);
  s.supervisor = now >= 0;
  if (prev_ivg < 0 && now >= 0) {
    s.lb[0] |= 1;
    s.lb[1] |= 1;
    s.usp = s.sp();
    s.sp() = ksp;
  } else if (prev_ivg >= 0 && now < 0) {
    s.lb[0] &= ~1u;
    s.lb[1] &= ~1u;
    ksp = s.sp();
    s.sp() = s.usp;
  }
}

void Cpu::enter_event(unsigned ivg, int curr_ivg) {
  const uint32_t pc = s.pc;
  if (timing_on_) {
    timing_.charge(Stall::Event, timing::kEventEntryCycles);
    event_cycles_ += timing::kEventEntryCycles;
  }
  const int prev = lowest_level(ipend);
  ipend |= 1u << ivg;
  ilat &= ~(1u << ivg);
  switch (ivg) {
    case IVG_EMU:
      // No emulator attached: note the event and carry on.
      s.rete = pc;
      return;
    case IVG_RST: stop(StopReason::Exited, 0, "core reset");
    case IVG_NMI: s.retn = pc; break;
    case IVG_EVX: break;  // RETX set by take_exception
    case IVG_IRPTEN: stop(StopReason::Fault, 1, "RAISE 4 has no defined behaviour");
    default: s.reti = pc | (int(ivg) == curr_ivg ? 1 : 0); break;
  }
  if (ivg >= IVG7 && (evt_override & 0xFF80 & (1u << ivg))) {
    s.pc = 0xEF000000;  // the reset vector (boot ROM)
  } else {
    s.pc = evt[ivg];
  }
  if ((tbufctl & 3) == 3) trace_branch(pc, s.pc);
  if (ivg >= IVG_IVHW) ipend |= IPEND_IRPTEN;
  s.idle = false;
  update_mode(prev);
}

// Takes the highest-priority latched interrupt when it may preempt the
// current level (GNU sim: _cec_raise with no new event).
bool Cpu::service_events() {
  if (!operating() || !ilat) return false;
  if (ipend & IPEND_IRPTEN) return false;
  const uint32_t pending = ilat & imask;
  if (!pending) return false;
  const int ivg = __builtin_ctz(pending);
  int curr = lowest_level(ipend);
  if (curr < 0) curr = kUser;
  const bool snen = s.syscfg & SYSCFG_SNEN;
  if (ivg > curr || (ivg == curr && !snen)) return false;
  if (ivg <= IVG_EVX && ivg != IVG_EMU && ivg != IVG_RST && curr <= ivg) {
    s.seqstat = (s.seqstat & ~0x3Fu) | EXC_UNRECOVERABLE;
    fault_excause_ = EXC_UNRECOVERABLE;
    fault_pc_ = s.pc;
    stop(StopReason::Fault, 1, "double fault");
  }
  enter_event(unsigned(ivg), curr);
  return true;
}

void Cpu::raise_interrupt(unsigned ivg) {
  ivg &= 15;
  ilat |= 1u << ivg;
  exit_block_ = true;
  if (!operating()) return;
  // A device event is taken at once when nothing blocks it; otherwise it
  // stays latched (GNU sim: _cec_raise for a given level).
  int curr = lowest_level(ipend);
  if (curr < 0) curr = kUser;
  const bool snen = s.syscfg & SYSCFG_SNEN;
  if ((ipend & IPEND_IRPTEN) && curr != kUser) return;
  if (!(imask & (1u << ivg))) return;
  if (int(ivg) < curr || (snen && int(ivg) == curr)) {
    try {
      enter_event(ivg, curr);
    } catch (const CpuStop& stop) {
      exit_code_ = stop.exit_code;
      stop_requested_ = true;
    }
  }
}

void Cpu::clear_interrupt(unsigned ivg) { ilat &= ~(1u << (ivg & 15)); }

void Cpu::latch(unsigned ivg) {
  if (!operating()) return;  // the virtual environment has no CEC
  ilat |= 1u << ivg;
  exit_block_ = true;
}

void Cpu::hardware_error(unsigned cause) {
  s.seqstat = (s.seqstat & ~(0x1Fu << 14)) | (cause & 0x1F) << 14;
  latch(IVG_IVHW);
}

void Cpu::virtual_fault(uint8_t excause) {
  s.seqstat = (s.seqstat & ~0x3Fu) | excause;
  fault_excause_ = excause;
  fault_pc_ = s.pc;
  char msg[96];
  std::snprintf(msg, sizeof msg, "unhandled exception 0x%02x (%s)", excause, excause_name(excause));
  stop(StopReason::Fault, excause, msg);
}

void Cpu::take_exception(uint8_t excause, uint32_t return_pc) {
  if (!operating()) virtual_fault(excause);
  s.seqstat = (s.seqstat & ~0x3Fu) | excause;
  const bool memory_cause = excause == EXC_INSN_MISALIGNED || excause == EXC_DATA_MISALIGNED ||
                            excause == EXC_INSN_CPLB_MISS || excause == EXC_DATA_CPLB_MISS ||
                            excause == EXC_INSN_PROTECTION || excause == EXC_DATA_PROTECTION ||
                            excause == EXC_INSN_CPLB_MULTI || excause == EXC_DATA_CPLB_MULTI;
  if (!memory_cause) {
    mmu[kIcplbFaultAddr] = s.pc;
    mmu[kIcplbStatus] = uint32_t(lowest_level(ipend) >= 0) << 17;
  }
  // An exception while at the exception level or above (NMI, reset) cannot
  // be taken: a double fault (Programming Reference, "Exceptions While
  // Executing an Exception Handler").
  const int curr = lowest_level(ipend);
  if (curr >= 0 && curr <= IVG_EVX) {
    s.seqstat = (s.seqstat & ~0x3Fu) | EXC_UNRECOVERABLE;
    fault_excause_ = EXC_UNRECOVERABLE;
    fault_pc_ = s.pc;
    char msg[112];
    std::snprintf(msg, sizeof msg, "double fault: exception 0x%02x (%s) at event level %d", excause,
                  excause_name(excause), curr);
    stop(StopReason::Fault, 1, msg);
  }
  s.retx = return_pc;
  enter_event(IVG_EVX, curr < 0 ? kUser : curr);
}

void Cpu::excpt(unsigned n) {
  n &= 15;
  if (!operating()) {
    if (n == 0 && hooks_.syscall && hooks_.syscall(hooks_.syscall_context, *this)) return;
    virtual_fault(uint8_t(n));
  }
  // A service exception: the instruction completes and RETX points past it.
  service_excause_ = int(n);
}

void Cpu::raise_software(unsigned n) {
  require_supervisor();
  n &= 15;
  if (n == IVG_IVHW) {
    hardware_error(HWERR_RAISE_5);
  } else {
    latch(n);
  }
}

void Cpu::return_from_event(unsigned kind) {
  static constexpr int kLevel[4] = {-1, IVG_EVX, IVG_NMI, IVG_EMU};
  uint32_t* const ret[4] = {&s.reti, &s.retx, &s.retn, &s.rete};
  kind &= 3;
  if (!operating()) {
    branch(*ret[kind]);
    return;
  }
  ipend &= ~IPEND_EMU;
  int curr = lowest_level(ipend);
  if (curr < 0) raise_exception(EXC_ILLEGAL_SUPERVISOR);  // no return from user mode
  const int ivg = kind == 0 ? curr : kLevel[kind];
  // Each return belongs to its own level; RTI to none of EMU, NMI, EVX.
  if (kind == 0 ? (curr == IVG_NMI || curr == IVG_EVX) : curr != ivg) {
    raise_exception(EXC_ILLEGAL_SUPERVISOR);
  }
  const uint32_t target = kind == 0 ? s.reti : *ret[kind];
  branch(target & ~1u);                      // traced at the handler's level
  if (!(target & 1)) ipend &= ~(1u << ivg);  // bit 0 set: return to the same level
  if (ivg >= IVG_IVHW || ivg == IVG_RST) ipend &= ~IPEND_IRPTEN;
  update_mode(curr);
}

void Cpu::idle() {
  if (!operating()) return;  // no events to wait for
  if (timer_running_ && idle_warp_) {
    idle_cycles_ = uint32_t(std::min<uint64_t>(timer_left_, 0xFFFFFFFF));  // warp to expiry
    return;
  }
  s.idle = true;
}

uint32_t Cpu::cli() {
  if (!operating()) return 0;
  require_supervisor();
  const uint32_t old = imask;
  imask &= kUnmaskable;
  return old;
}

void Cpu::sti(uint32_t mask) {
  if (!operating()) return;
  require_supervisor();
  imask = (mask & kMaskable) | (imask & kUnmaskable);
}

void Cpu::push_reti() {
  if (operating()) ipend &= ~IPEND_IRPTEN;
}

void Cpu::pop_reti() {
  if (operating()) ipend |= IPEND_IRPTEN;
}

// --- trace unit -------------------------------------------------------------
// Records each change of program flow (source, destination) while TBUFPWR
// and TBUFEN are set. Hardware loops and the reset level are not recorded;
// with TBUFOVF a full buffer raises the trace exception, and nothing at or
// above EVX (or in user mode, as the simulator decides) is recorded.
// TBUFCMPLP folds a repeat of the last (or second-to-last) entry into it,
// marking the folded address's bit 0.

void Cpu::trace_branch(uint32_t from, uint32_t to) {
  constexpr int kDepth = 64;
  if (!operating()) return;
  const int ivg = current_ivg();
  if (ivg == IVG_RST) return;
  if (ivg <= IVG_EVX && (tbufctl & 4)) return;
  const int len = tbuf_top_ - tbuf_bottom_;
  if (len == kDepth) {
    if (tbufctl & 4) {
      service_excause_ = EXC_TRACE_FULL;
      return;
    }
    ++tbuf_bottom_;
  }
  if (len >= 1 && (tbufctl & 0x08)) {
    TraceEntry& e = tbuf_[(tbuf_top_ - 1) & (kDepth - 1)];
    if (from == (e.src & ~1u) && to == (e.dst & ~1u)) {
      e.dst |= 1;
      return;
    }
  }
  if (len >= 2 && (tbufctl & 0x10)) {
    TraceEntry& e = tbuf_[(tbuf_top_ - 2) & (kDepth - 1)];
    if (from == (e.src & ~1u) && to == (e.dst & ~1u)) {
      e.src |= 1;
      return;
    }
  }
  tbuf_[tbuf_top_ & (kDepth - 1)] = {from, to};
  ++tbuf_top_;
}

// --- core timer ------------------------------------------------------------
// Once enabled (TMPWR and TMREN), TCOUNT drops by one every TSCALE+1 core
// clocks (Hardware Reference, "Core Timer": TSCALE is the number of cycles
// between decrements, minus one); when it runs out TINT is set, TCOUNT
// reloads from TPERIOD (TAUTORLD, and the timer runs on) or stays 0 (the
// timer stops until re-enabled) and IVTMR is raised. The GNU simulator drops
// TCOUNT by TSCALE+1 every cycle instead; with the cycle model on, the
// suite's timer tests pass with the prescaler and fail with the GNU reading.

namespace {
uint32_t timer_scale(uint32_t tscale) { return (tscale & 0xFF) + 1; }
}  // namespace

void Cpu::timer_start() {
  timer_running_ = true;
  timer_left_ = uint64_t(tcount) * timer_scale(tscale);
}

void Cpu::tick_timer(uint64_t cycles) {
  while (timer_running_ && cycles) {
    const uint32_t scale = timer_scale(tscale);
    if (cycles < timer_left_) {
      timer_left_ -= cycles;
      tcount = uint32_t((timer_left_ + scale - 1) / scale);
      return;
    }
    cycles -= timer_left_;
    timer_left_ = 0;
    timer_expire();
  }
}

void Cpu::timer_expire() {
  tcntl |= TINT;
  if (tcntl & TAUTORLD) {
    tcount = tperiod;
    timer_start();
  } else {
    tcount = 0;
    timer_running_ = false;
  }
  raise_interrupt(IVG_IVTMR);
}

// --- execution ----------------------------------------------------------------

namespace {
void slot_illegal_combination(Cpu& cpu, const Insn&) { cpu.illegal_combination(); }
void slot_undefined(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }
void fast_illegal_combination(Cpu& cpu, const FastInsn&) { cpu.illegal_combination(); }
void fast_undefined(Cpu& cpu, const FastInsn&) { cpu.illegal_instruction(); }
}  // namespace

static_assert(Cpu::kImemControlIndex == kImemControl && Cpu::kEnIcplb == kEnCplb);
static_assert(Cpu::kDmemControlIndex == kDmemControl && Cpu::kEnDcplb == kEnCplb);

Cpu::DecodedBundle& Cpu::decode_at(uint32_t pc) {
  if (decode_cache_gen_ != mem.code_generation()) {
    // A table nothing was put in since it was cleared is still all zeros
    // (empty); not touching it keeps its pages unallocated until used.
    if (decode_cache_used_) {
      for (uint32_t k = 0; k <= decode_mask_; ++k) decode_cache_[k].key = 0;
      decode_cache_used_ = false;
    }
    decode_cache_gen_ = mem.code_generation();
  }
  DecodedBundle& slot = decode_cache_[(pc >> 1) & decode_mask_];
  if (slot.key == pc + 1 && slot.page_gen == mem.page_generation(pc)) {
    // Still valid (code elsewhere was written, or the instruction CPLBs are
    // on and have to be asked again).
    slot.writes_seen = mem.code_writes();
    if (fetch_checks_needed()) {
      for (unsigned off = 0; off < slot.bundle.len; off += 2) {
        if (const int e = check_access(pc + off, 2, false, true)) raise_exception(uint8_t(e));
      }
    }
    return slot;
  }
  uint16_t words[4];
  words[0] = fetch16(pc);
  unsigned available = 1;
  if ((words[0] & 0xC000) == 0xC000) {
    words[1] = fetch16(pc + 2);
    available = 2;
    if (is_multi_issue(words[0])) {
      words[2] = fetch16(pc + 4);
      words[3] = fetch16(pc + 6);
      available = 4;
    }
  }
  const Bundle b = decode_bundle(words, available);
  const uint32_t last = pc + available * 2 - 1;
  const bool cacheable =
      (pc >> Memory::kPageBits) == (last >> Memory::kPageBits) && mem.host_read_ptr(pc) != nullptr;
  DecodedBundle& d = cacheable ? slot : uncached_;
  d.key = 0;
  d.bundle = b;
  for (unsigned k = 0; k < b.count; ++k) {
    const Insn& insn = b.slot[k];
    if (b.parallel && k > 0 && (insn.iw0 & 0xC000) == 0xC000) {
      // Past the first slot only 16-bit instructions may issue.
      d.fn[k] = slot_illegal_combination;
      d.x[k] = FastInsn{fast_illegal_combination, insn};
    } else if (insn.group == Group::Illegal && insn.len == 2) {
      // An unallocated 16-bit encoding in a bundle is reported as a bad
      // combination; an unallocated 32-bit one is always undefined.
      d.fn[k] = b.parallel ? slot_illegal_combination : slot_undefined;
      d.x[k] = FastInsn{b.parallel ? fast_illegal_combination : fast_undefined, insn};
    } else {
      d.fn[k] = kSemantics[unsigned(insn.group)];
      d.x[k] = select_fast(insn, b.parallel, k, pc);
    }
  }
  d.timing = bundle_timing(b);
  if (cacheable) {
    mem.mark_code(pc, available * 2);
    decode_cache_used_ = true;
    d.key = pc + 1;
    d.page_gen = mem.page_generation(pc);
    d.writes_seen = mem.code_writes();
  }
  return d;
}

void Cpu::execute(const DecodedBundle& d) {
  const Bundle& b = d.bundle;
  parallel_ = b.parallel;
  cur_len_ = b.len;
  disalign_ = false;
  slot_ = 0;
  cur_insn_ = &b.slot[0];
  d.fn[0](*this, b.slot[0]);
  for (unsigned k = 1; k < b.count; ++k) {
    slot_ = k;
    cur_insn_ = &b.slot[k];
    d.fn[k](*this, b.slot[k]);
  }
}

void Cpu::account_bundle(const Bundle& b) {
  ++stats_.bundles;
  stats_.instructions += b.count;
  stats_.cycles += cycle_delay;
  if (s.syscfg & SYSCFG_CCEN) s.cycles += cycle_delay;
}

// Program flow after a completed bundle: hardware loops, then PC.
void Cpu::finish_bundle(uint32_t pc, uint8_t len) {
  if (pc != s.lb[0] && pc != s.lb[1]) {
    s.pc = branched_ ? next_pc_ : pc + len;
    return;
  }
  uint32_t next = branched_ ? next_pc_ : pc + len;
  if (!branched_) {
    for (int n = 1; n >= 0; --n) {
      if (s.lc[n] > 1 && pc == s.lb[n]) {
        next = s.lt[n];
        break;
      }
    }
  }
  // Every completed bundle at a loop bottom counts the loop down, even a
  // taken branch; an exhausted inner loop lets the outer one count too.
  for (int n = 1; n >= 0; --n) {
    if (s.lc[n] && pc == s.lb[n]) {
      if (--s.lc[n]) break;
    }
  }
  s.pc = next;
}

template <bool kSingleStep, bool kFast>
void Cpu::run_bundle() {
  const uint32_t pc = s.pc;
  bundle_pc_ = pc;
  if (pc & 1) raise_exception(EXC_INSN_MISALIGNED);
  const DecodedBundle& d = lookup(pc);
  branched_ = false;
  service_excause_ = -1;
  idle_cycles_ = 0;
  access_count_ = 0;
  if constexpr (kFast) {
    execute_fast(d);
    if (pending_count_) commit();
  } else {
    execute(d);
    commit();
  }
  if (timing_on_) {
    if (mmu_dirty_) {
      timing_.configure_from_mmu(mmu);
      mmu_dirty_ = false;
    }
    cycle_delay = timing_.retire(d.timing, pc, d.bundle.len, branched_, accesses_, access_count_);
    if (idle_cycles_) timing_.charge(Stall::Idle, idle_cycles_);
  } else {
    cycle_delay = 1;
  }
  cycle_delay += idle_cycles_ + event_cycles_;
  event_cycles_ = 0;
  account_bundle(d.bundle);
  if (pc != s.lb[0] && pc != s.lb[1]) {
    s.pc = branched_ ? next_pc_ : pc + d.bundle.len;
  } else {
    finish_bundle(pc, d.bundle.len);
  }
  if (service_excause_ >= 0) {
    // EXCPT (or a full trace buffer) completed the bundle: RETX is the
    // next instruction (the loop top when it closed a loop).
    const uint32_t after = s.pc;
    s.pc = pc;
    take_exception(uint8_t(service_excause_), after);
  } else if (kSingleStep) {
    const int now = current_ivg();
    if (now < 0 || now > IVG_EVX) {
      const uint32_t after = s.pc;
      s.pc = pc;
      take_exception(EXC_SINGLE_STEP, after);
    }
  }
  if (timer_running_) tick_timer(cycle_delay);
}

template <bool kTiming>
[[gnu::always_inline]] inline void Cpu::run_fast_bundle() {
  const uint32_t pc = s.pc;
  bundle_pc_ = pc;
  if (pc & 1) [[unlikely]]
    raise_exception(EXC_INSN_MISALIGNED);
  const DecodedBundle& d = lookup(pc);
  branched_ = false;
  service_excause_ = -1;
  idle_cycles_ = 0;
  access_count_ = 0;
  execute_fast(d);
  if (pending_count_) commit();
  const uint8_t len = d.bundle.len;
  uint32_t delay = 1;
  if constexpr (kTiming) {
    if (mmu_dirty_) [[unlikely]] {
      timing_.configure_from_mmu(mmu);
      mmu_dirty_ = false;
    }
    delay = timing_.retire(d.timing, pc, len, branched_, accesses_, access_count_);
    if (idle_cycles_) [[unlikely]]
      timing_.charge(Stall::Idle, idle_cycles_);
  }
  delay += idle_cycles_ + event_cycles_;
  cycle_delay = delay;
  event_cycles_ = 0;
  ++stats_.bundles;
  stats_.instructions += d.bundle.count;
  stats_.cycles += delay;
  if (s.syscfg & SYSCFG_CCEN) s.cycles += delay;
  if (pc != s.lb[0] && pc != s.lb[1]) [[likely]] {
    s.pc = branched_ ? next_pc_ : pc + len;
  } else {
    finish_bundle(pc, len);
  }
  if (service_excause_ >= 0) [[unlikely]] {
    const uint32_t after = s.pc;
    s.pc = pc;
    take_exception(uint8_t(service_excause_), after);
  }
  if (timer_running_) tick_timer(delay);
}

// --- basic blocks -------------------------------------------------------------

// A bundle that must run alone, through run_fast_bundle(): what it does
// reads or changes state a block fixes for its whole run (system registers
// such as SYSCFG and CYCLES, the loop registers, the event state, decoded
// code), or needs the exact time (console and debug output).
bool Cpu::runs_alone(const DecodedBundle& d) const {
  constexpr RegMask kFixed = treg_bit(TREG_SYS) | treg_bit(TREG_LOOP);
  if ((d.timing.reads | d.timing.writes | d.timing.addr_reads) & kFixed) return true;
  for (unsigned k = 0; k < d.bundle.count; ++k) {
    switch (d.bundle.slot[k].group) {
      case Group::ProgCtrl:
        // NOP, RTS and the jumps and calls through a P register have their
        // own handlers; the rest (events, IDLE, syncs, RAISE...) runs alone.
        if (d.x[k].fn == kGroupFallback[unsigned(Group::ProgCtrl)]) return true;
        break;
      case Group::Illegal:
      case Group::CaCTRL:
      case Group::LoopSetup:
      case Group::pseudoDEBUG:
      case Group::pseudoOChar:
      case Group::pseudodbg_assert: return true;
      default: break;
    }
  }
  return false;
}

Cpu::Block& Cpu::refresh_block(Block& b, uint32_t pc) {
  const bool loop_bottom_inside = s.lb[0] - pc < b.span || s.lb[1] - pc < b.span;
  if (b.key == pc + 1 && b.epoch == block_epoch_ && b.code_gen == mem.code_generation() &&
      b.page_gen == mem.page_generation(pc) && !loop_bottom_inside) {
    b.writes_seen = mem.code_writes();  // code elsewhere was written
    return b;
  }
  if (block_pool_used_ + kMaxBlockBundles > block_pool_size_) {
    // The pool is full: every block is dropped and built again when run.
    block_pool_used_ = 0;
    ++block_epoch_;
  }
  b.key = 0;
  b.count = 0;
  b.span = 0;
  b.first = block_pool_used_;
  // The first bundle is fetched with every check (and faults as it would
  // when run); the others come from the same page of host memory, which
  // the same checks let through, so building never faults on them.
  const DecodedBundle* d = &decode_at(pc);
  uint32_t at = pc;
  uint32_t insns = 0;
  if (d != &uncached_ && !runs_alone(*d)) {
    for (;;) {
      BlockEntry& e = block_pool_[b.first + b.count++];
      for (unsigned k = 0; k < d->bundle.count; ++k) e.x[k] = d->x[k];
      e.timing = d->timing;
      e.retire_kind = TimingModel::retire_kind(d->timing);
      e.pc = at;
      e.len = d->bundle.len;
      e.count = d->bundle.count;
      e.parallel = d->bundle.parallel;
      e.complex = d->bundle.count > 1 || d->timing.flow != Flow::None;
      for (unsigned k = 0; k < d->bundle.count; ++k) {
        if (d->x[k].fn == kGroupFallback[unsigned(d->bundle.slot[k].group)]) e.complex = true;
      }
      insns += d->bundle.count;
      e.insns_upto = insns;
      // A conditional branch that is not taken lets the block go on (it is
      // a trace along the fall-through path); a taken one leaves it there.
      const bool ends = d->timing.flow != Flow::None && d->timing.flow != Flow::CondBranch;
      if (ends || at == s.lb[0] || at == s.lb[1] || b.count == kMaxBlockBundles) {
        break;
      }
      const uint32_t next = at + d->bundle.len;
      // A bundle is at most 8 bytes: it stays on the page.
      if ((next >> Memory::kPageBits) != (pc >> Memory::kPageBits) ||
          (next & (Memory::kPageSize - 1)) > Memory::kPageSize - 8) {
        break;
      }
      d = &decode_at(next);
      if (d == &uncached_ || runs_alone(*d)) break;
      at = next;
    }
    block_pool_used_ += b.count;
    b.span = at - pc;
  }
  b.key = pc + 1;
  b.epoch = block_epoch_;
  b.writes_seen = mem.code_writes();
  b.code_gen = mem.code_generation();
  b.page_gen = mem.page_generation(pc);
  return b;
}

void Cpu::settle_block() {
  exit_block_ = true;
  if (!blk_entries_) return;
  const unsigned k = blk_index_;
  const uint64_t bundles = blk_done_ + k;
  if (bundles == blk_settled_) return;
  const uint64_t acc = timing_on_ ? blk_acc_ : bundles;
  const uint64_t cycles = acc - blk_settled_cycles_;
  const uint64_t insns = blk_done_insns_ + (k ? blk_entries_[k - 1].insns_upto : 0);
  stats_.bundles += bundles - blk_settled_;
  stats_.instructions += insns - blk_settled_insns_;
  stats_.cycles += cycles;
  if (s.syscfg & SYSCFG_CCEN) s.cycles += cycles;
  // The block's bound keeps the core timer from expiring before its last
  // bundle.
  if (timer_running_) tick_timer(cycles);
  blk_settled_ = bundles;
  blk_settled_insns_ = insns;
  blk_settled_cycles_ = acc;
}

uint64_t Cpu::abandon_block() {
  if (!blk_entries_) return 0;
  settle_block();
  const uint64_t bundles = blk_done_ + blk_index_;
  bundle_pc_ = blk_entries_[blk_index_].pc;
  blk_entries_ = nullptr;
  blk_settled_ = blk_settled_insns_ = blk_settled_cycles_ = 0;
  return bundles;
}

// Runs the bundles of block b back to back, then the blocks that follow it
// while they are built and valid, as many bundles as the bounds allow: the
// bundle count (max_bundles), the cycle limit and the core timer's expiry
// are each reached at the same bundle as one bundle at a time would reach
// them, and whatever latches an event, asks for a stop or writes into code
// ends the run after its bundle. Statistics, CYCLES and the core timer are
// accounted once at the end (settle_block() brings them up to date for
// whatever looks at them in between).
template <bool kTiming>
[[gnu::always_inline]] inline void Cpu::run_blocks(const Block* b, uint64_t& n,
                                                   uint64_t max_bundles) {
  uint64_t budget = max_bundles - n;  // bundles this call may run
  uint64_t bound = cycle_limit_ - stats_.cycles;
  if (timer_running_) bound = std::min(bound, std::max<uint64_t>(timer_left_, 1));
  if constexpr (!kTiming) {
    // Timing off: every bundle of a block takes one cycle.
    budget = std::min(budget, bound);
  } else if (mmu_dirty_) [[unlikely]] {
    timing_.configure_from_mmu(mmu);
    mmu_dirty_ = false;
  }
  branched_ = false;
  service_excause_ = -1;
  idle_cycles_ = 0;
  exit_block_ = false;
  // What a one-slot bundle of a block leaves as it found it.
  parallel_ = false;
  slot_ = 0;
  disalign_ = false;
  blk_done_ = 0;
  blk_done_insns_ = 0;
  uint64_t done = 0;  // bundles run (of the passes completed), and their instructions
  uint64_t done_insns = 0;
  uint64_t acc = 0;  // their cycles (timing on)
  uint32_t delay = 1;
  const BlockEntry* last;
  for (;;) {
    const BlockEntry* const entries = &block_pool_[b->first];
    const uint32_t start = entries[0].pc;
    const uint32_t count = b->count;
    blk_entries_ = entries;
    for (;;) {  // passes of this block
      const uint32_t limit = budget - done < count ? uint32_t(budget - done) : count;
      unsigned k = 0;
      for (;;) {
        const BlockEntry& e = entries[k];
        blk_index_ = k;
        s.pc = e.pc;
        if constexpr (kTiming) access_count_ = 0;
        bool taken = false;  // a conditional branch taken inside the block ends the pass
        if (!e.complex) [[likely]] {
          e.x[0].fn(*this, e.x[0]);
        } else {
          cur_len_ = e.len;
          parallel_ = e.parallel;
          cur_insn_ = &e.x[0].insn;
          e.x[0].fn(*this, e.x[0]);
          for (unsigned j = 1; j < e.count; ++j) {
            slot_ = j;
            cur_insn_ = &e.x[j].insn;
            e.x[j].fn(*this, e.x[j]);
          }
          if (pending_count_) commit();
          parallel_ = false;
          slot_ = 0;
          disalign_ = false;
          taken = branched_;
        }
        ++k;
        if constexpr (kTiming) {
          if (mmu_dirty_) [[unlikely]] {  // a core MMR write of this bundle
            timing_.configure_from_mmu(mmu);
            mmu_dirty_ = false;
          }
          delay = timing_.retire_as(e.retire_kind, e.timing, e.pc, e.len, branched_, accesses_,
                                    access_count_);
          acc += delay;
          blk_acc_ = acc;
          if (acc >= bound) [[unlikely]]
            break;
        }
        if (exit_block_ || k >= limit || taken) [[unlikely]]
          break;
      }
      last = &entries[k - 1];
      const uint32_t last_pc = last->pc;
      if (last_pc != s.lb[0] && last_pc != s.lb[1]) [[likely]] {
        s.pc = branched_ ? next_pc_ : last_pc + last->len;
      } else if (!branched_ && last_pc != s.lb[0] && s.lc[1] > 1) {
        // The bottom of loop 1 alone, which runs again: finish_bundle()'s
        // result without the call.
        --s.lc[1];
        s.pc = s.lt[1];
      } else if (!branched_ && last_pc != s.lb[1] && s.lc[0] > 1) {
        --s.lc[0];
        s.pc = s.lt[0];
      } else {
        finish_bundle(last_pc, last->len);
      }
      done += k;
      done_insns += last->insns_upto;
      // (A pass ends early at a taken branch, which goes on to the next
      // block, or at one of the conditions here.)
      if (exit_block_ || service_excause_ >= 0 || done >= budget || (kTiming && acc >= bound))
          [[unlikely]] {
        goto finished;
      }
      blk_done_ = done;
      blk_done_insns_ = done_insns;
      branched_ = false;
      if (s.pc != start) break;
    }
    // Chain to the block at the next PC when it is built and still valid.
    b = valid_block(s.pc);
    if (!b) break;
  }
finished:
  // Events entered while the last bundle ran (from the platform) add their
  // cycles to it, as they do to a bundle run alone.
  uint64_t cycles = (kTiming ? acc : done) + event_cycles_;
  cycle_delay = delay + event_cycles_;
  event_cycles_ = 0;
  uint64_t bundles = done;
  uint64_t insns = done_insns;
  if (blk_settled_) [[unlikely]] {
    cycles -= blk_settled_cycles_;
    bundles -= blk_settled_;
    insns -= blk_settled_insns_;
    blk_settled_ = blk_settled_insns_ = blk_settled_cycles_ = 0;
  }
  stats_.bundles += bundles;
  stats_.instructions += insns;
  stats_.cycles += cycles;
  if (s.syscfg & SYSCFG_CCEN) s.cycles += cycles;
  blk_entries_ = nullptr;
  n += done - 1;
  if (service_excause_ >= 0) [[unlikely]] {
    const uint32_t after = s.pc;
    s.pc = last->pc;
    take_exception(uint8_t(service_excause_), after);
  }
  if (timer_running_) tick_timer(cycles);
  ++n;
}

template <bool kTiming>
void Cpu::run_fast_bundles(uint64_t& n, uint64_t max_bundles) {
  do {
    const uint32_t pc = s.pc;
    bundle_pc_ = pc;
    // Misaligned PCs, instruction CPLBs (which check every fetch) and event
    // cycles still to be charged to the next bundle take the one-bundle path.
    if (!((pc & 1) | event_cycles_ | uint32_t(fetch_checks_needed()))) [[likely]] {
      const Block& b = block_at(pc);
      if (b.count) [[likely]] {
        run_blocks<kTiming>(&b, n, max_bundles);
        continue;
      }
    }
    run_fast_bundle<kTiming>();
    ++n;
  } while (n < max_bundles && !needs_slow_step_fast());
}

StopReason Cpu::trap_taken(const CpuTrap& trap, uint32_t pc) {
  pending_count_ = 0;
  try {
    // Error exceptions return to the faulting instruction.
    s.pc = pc;
    take_exception(trap.excause, pc);
  } catch (const CpuStop& stop) {
    exit_code_ = stop.exit_code;
    return stop.reason;
  }
  return StopReason::None;
}

StopReason Cpu::step() {
  if (stop_requested_) {
    stop_requested_ = false;
    return StopReason::HostRequest;
  }
  bundle_pc_ = s.pc;
  try {
    if (service_events()) return StopReason::None;
    if (s.idle) return StopReason::Idle;
    // Hardware single step traps after each instruction below EVX.
    const int level = current_ivg();
    const bool single_step = operating() && (s.syscfg & SYSCFG_SSSTEP) && (level < 0 || level > 3);
    if (engine_ == Engine::Fast) {
      single_step ? run_bundle<true, true>() : run_bundle<false, true>();
    } else {
      single_step ? run_bundle<true, false>() : run_bundle<false, false>();
    }
  } catch (const CpuTrap& trap) {
    return trap_taken(trap, bundle_pc_);
  } catch (const CpuStop& stop) {
    pending_count_ = 0;
    exit_code_ = stop.exit_code;
    return stop.reason;
  }
  return StopReason::None;
}

StopReason Cpu::run(uint64_t max_bundles) { return run_until(UINT64_MAX, max_bundles); }

StopReason Cpu::run_until(uint64_t cycle_limit, uint64_t max_bundles) {
  cycle_limit_ = cycle_limit;
  const StopReason result =
      engine_ == Engine::Fast ? run_loop<true>(max_bundles) : run_loop<false>(max_bundles);
  cycle_limit_ = UINT64_MAX;
  return result;
}

template <bool kFast>
StopReason Cpu::run_loop(uint64_t max_bundles) {
  uint64_t n = 0;
  StopReason result = StopReason::InsnLimit;
  while (n < max_bundles) {
    if (stats_.cycles >= cycle_limit_) {
      result = StopReason::CycleLimit;
      break;
    }
    if (needs_slow_step()) {
      const StopReason r = step();
      ++n;
      if (r != StopReason::None) {
        result = r;
        break;
      }
      continue;
    }
    // The fast path: events, idle and single step need step(); the try
    // block is set up once for many bundles.
    try {
      if constexpr (kFast) {
        if (timing_on_) {
          run_fast_bundles<true>(n, max_bundles);
        } else {
          run_fast_bundles<false>(n, max_bundles);
        }
      } else {
        do {
          run_bundle<false, kFast>();
          ++n;
        } while (n < max_bundles && !needs_slow_step());
      }
    } catch (const CpuTrap& trap) {
      n += abandon_block() + 1;
      const StopReason r = trap_taken(trap, bundle_pc_);
      if (r != StopReason::None) {
        result = r;
        break;
      }
    } catch (const CpuStop& stop) {
      n += abandon_block() + 1;
      pending_count_ = 0;
      exit_code_ = stop.exit_code;
      result = stop.reason;
      break;
    }
  }
  return result;
}

void Cpu::advance_idle(uint64_t cycles) {
  if (!cycles) return;
  stats_.cycles += cycles;
  if (s.syscfg & SYSCFG_CCEN) s.cycles += cycles;
  if (timing_on_) timing_.charge(Stall::Idle, cycles);
  if (timer_running_) tick_timer(cycles);
}

bool Cpu::would_take(unsigned ivg) const {
  ivg &= 15;
  if (!operating() || !(imask & (1u << ivg))) return false;
  if (ipend & IPEND_IRPTEN) return false;
  int curr = lowest_level(ipend);
  if (curr < 0) curr = kUser;
  return int(ivg) < curr || (int(ivg) == curr && (s.syscfg & SYSCFG_SNEN));
}

}  // namespace orgsim::isa
