#include "orgsim/isa/cpu.h"

#include <cstring>

#include "exec.h"

namespace orgsim::isa {

namespace {
constexpr uint32_t kCoreMmrBase = 0xFFE00000;
constexpr uint32_t kSystemMmrBase = 0xFFC00000;

// Core MMR offsets (Blackfin Programming Reference, core MMR assignments).
constexpr uint32_t kEvt0 = 0xFFE02000;
constexpr uint32_t kImask = 0xFFE02104;
constexpr uint32_t kIpend = 0xFFE02108;
constexpr uint32_t kIlat = 0xFFE0210C;
constexpr uint32_t kIprio = 0xFFE02110;
constexpr uint32_t kEvtOverride = 0xFFE02100;
constexpr uint32_t kTcntl = 0xFFE03000;
constexpr uint32_t kTperiod = 0xFFE03004;
constexpr uint32_t kTscale = 0xFFE03008;
constexpr uint32_t kTcount = 0xFFE0300C;
constexpr uint32_t kDspid = 0xFFE05000;

AccessResult cpu_slow_path(void* context, uint32_t addr, void* data, unsigned size, bool write,
                           uint32_t* cycles) {
  Cpu& cpu = *static_cast<Cpu*>(context);
  if (addr >= kCoreMmrBase) {
    return cpu.core_mmr_access(addr, data, size, write) ? AccessResult::Ok : AccessResult::Error;
  }
  if (addr >= kSystemMmrBase && cpu.hooks().system_mmr) {
    return cpu.hooks().system_mmr(cpu.hooks().context, addr, data, size, write, cycles);
  }
  return AccessResult::Unmapped;
}

}  // namespace

Cpu::Cpu(Memory& memory) : mem(memory) { mem.set_slow_path(cpu_slow_path, this); }

void Cpu::reset(uint32_t entry) {
  s = CpuState{};
  s.pc = entry;
  s.supervisor = true;
  pending_count_ = 0;
  imask = 0x1F;
  ipend = 0x10;
  ilat = 0;
  exit_code_ = 0;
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

uint32_t Cpu::reg(unsigned allreg) {
  const unsigned grp = allreg >> 3, idx = allreg & 7;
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
        case 6: return s.astat.pack();
        case 7: return s.rets;
      }
      break;
    case 6:
      switch (idx) {
        case 0: return s.lc[0];
        case 1: return s.lt[0];
        case 2: return s.lb[0];
        case 3: return s.lc[1];
        case 4: return s.lt[1];
        case 5: return s.lb[1];
        case 6:
          s.cycles2_shadow = uint32_t(s.cycles >> 32);
          return uint32_t(s.cycles);
        case 7: return s.cycles2_shadow;
      }
      break;
    case 7:
      switch (idx) {
        case 0: return s.usp;
        case 1: require_supervisor(); return s.seqstat;
        case 2: require_supervisor(); return s.syscfg;
        case 3: require_supervisor(); return s.reti;
        case 4: require_supervisor(); return s.retx;
        case 5: require_supervisor(); return s.retn;
        case 6: require_supervisor(); return s.rete;
        case 7: return s.emudat;
      }
      break;
  }
  illegal_instruction();
}

void Cpu::set_reg(unsigned allreg, uint32_t v) {
  const unsigned grp = allreg >> 3, idx = allreg & 7;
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
        case 6: s.astat.unpack(v); return;
        case 7: queue(&s.rets, v); return;
      }
      break;
    case 6:
      switch (idx) {
        case 0: queue(&s.lc[0], v); return;
        case 1: queue(&s.lt[0], v); return;
        case 2: queue(&s.lb[0], v); return;
        case 3: queue(&s.lc[1], v); return;
        case 4: queue(&s.lt[1], v); return;
        case 5: queue(&s.lb[1], v); return;
        case 6: s.cycles = (s.cycles & 0xFFFFFFFF00000000ull) | v; return;
        case 7: s.cycles = (s.cycles & 0xFFFFFFFFull) | uint64_t(v) << 32; return;
      }
      break;
    case 7:
      switch (idx) {
        case 0: queue(&s.usp, v); return;
        case 1: require_supervisor(); queue(&s.seqstat, v); return;
        case 2: require_supervisor(); queue(&s.syscfg, v); return;
        case 3: require_supervisor(); queue(&s.reti, v); return;
        case 4: require_supervisor(); queue(&s.retx, v); return;
        case 5: require_supervisor(); queue(&s.retn, v); return;
        case 6: require_supervisor(); queue(&s.rete, v); return;
        case 7: queue(&s.emudat, v); return;
      }
      break;
  }
  illegal_instruction();
}

// --- memory -----------------------------------------------------------------

uint8_t Cpu::load8(uint32_t addr) {
  uint8_t v;
  if (!mem.read(addr, v)) raise_exception(EXC_DATA_PROTECTION);
  return v;
}
uint16_t Cpu::load16(uint32_t addr) {
  if (addr & 1) raise_exception(EXC_DATA_MISALIGNED);
  uint16_t v;
  if (!mem.read(addr, v)) raise_exception(EXC_DATA_PROTECTION);
  return v;
}
uint32_t Cpu::load32(uint32_t addr) {
  if (addr & 3) raise_exception(EXC_DATA_MISALIGNED);
  uint32_t v;
  if (!mem.read(addr, v)) raise_exception(EXC_DATA_PROTECTION);
  return v;
}
void Cpu::store8(uint32_t addr, uint8_t v) {
  if (!mem.write(addr, v)) raise_exception(EXC_DATA_PROTECTION);
}
void Cpu::store16(uint32_t addr, uint16_t v) {
  if (addr & 1) raise_exception(EXC_DATA_MISALIGNED);
  if (!mem.write(addr, v)) raise_exception(EXC_DATA_PROTECTION);
}
void Cpu::store32(uint32_t addr, uint32_t v) {
  if (addr & 3) raise_exception(EXC_DATA_MISALIGNED);
  if (!mem.write(addr, v)) raise_exception(EXC_DATA_PROTECTION);
}

uint16_t Cpu::fetch16(uint32_t addr) {
  uint16_t v;
  if (uint8_t* p = mem.host_read_ptr(addr)) {
    std::memcpy(&v, p, 2);
    return v;
  }
  if (!mem.read(addr, v)) raise_exception(EXC_INSN_PROTECTION);
  return v;
}

// Circular buffer addressing (Programming Reference, "Circular Buffer
// Addressing"): with L != 0 the new index wraps into [B, B+L).
uint32_t Cpu::dag_add(unsigned n, int32_t modifier) const {
  const uint32_t i = s.i[n], b = s.b[n], l = s.l[n];
  uint32_t res = i + uint32_t(modifier);
  if (l != 0) {
    const uint64_t m = uint32_t(modifier < 0 ? -int64_t(modifier) : modifier);
    if (modifier < 0) {
      if (uint64_t(i) - m < uint64_t(b)) res += l;
      // Written in 64-bit to avoid wrap of the comparisons.
      if (int64_t(i) - int64_t(m) < int64_t(b)) res = i - uint32_t(m) + l;
    } else {
      if (uint64_t(i) + m >= uint64_t(b) + l) res = i + uint32_t(m) - l;
    }
  }
  return res;
}

void Cpu::setup_loop(unsigned n, uint32_t top, uint32_t bottom, uint32_t count) {
  queue(&s.lt[n], top);
  queue(&s.lb[n], bottom);
  queue(&s.lc[n], count);
}

// --- events -----------------------------------------------------------------

void Cpu::raise_interrupt(unsigned ivg) { ilat |= 1u << ivg; }
void Cpu::clear_interrupt(unsigned ivg) { ilat &= ~(1u << ivg); }

void Cpu::excpt(unsigned n) {
  if (n == 0 && env_ == Environment::Virtual && hooks_.syscall) {
    if (hooks_.syscall(hooks_.context, *this)) return;
  }
  raise_exception(uint8_t(EXC_SYS_EXCPT0 + (n & 15)));
}

void Cpu::raise_software(unsigned n) {
  require_supervisor();
  ilat |= 1u << (n & 15);
}

void Cpu::cli(unsigned d) {
  require_supervisor();
  set_dreg(d, imask);
  imask = 0x1F & imask;
}

void Cpu::sti(unsigned d) {
  require_supervisor();
  imask = dreg(d) | 0x1F;
}

// Returns the active event of highest priority (lowest number), or -1.
static int highest_active(uint32_t ipend) {
  uint32_t active = ipend & ~0x10u;
  if (!active) return -1;
  return __builtin_ctz(active);
}

void Cpu::return_from_event(unsigned kind) {
  require_supervisor();
  static constexpr uint8_t kLevel[] = {0xFF, IVG_EVX, IVG_NMI, IVG_EMU};
  uint32_t target;
  int level;
  switch (kind) {
    case 0:  // RTI: the highest-priority active interrupt
      target = s.reti;
      level = highest_active(ipend);
      break;
    case 1: target = s.retx; level = kLevel[1]; break;
    case 2: target = s.retn; level = kLevel[2]; break;
    default: target = s.rete; level = kLevel[3]; break;
  }
  if (level >= 0) ipend &= ~(1u << level);
  ipend &= ~0x10u;
  s.supervisor = highest_active(ipend) >= 0;
  branch(target & ~1u);
}

void Cpu::take_exception(uint8_t excause) {
  if (env_ == Environment::Virtual && !evt[IVG_EVX]) {
    stop(StopReason::Fault, 1, "unhandled exception");
  }
  // An exception while servicing an exception or a higher event is a double
  // fault (Programming Reference, "Exceptions While Executing an Exception
  // Handler").
  const int active = highest_active(ipend);
  if (active >= 0 && active <= IVG_EVX) {
    s.seqstat = (s.seqstat & ~0x3Fu) | EXC_UNRECOVERABLE;
    stop(StopReason::Fault, 1, "double fault");
  }
  s.seqstat = (s.seqstat & ~0x3Fu) | excause;
  // Service exceptions (EXCPT) return past the instruction; error
  // exceptions return to the faulting instruction.
  s.retx = excause < 0x10 ? next_sequential_pc() : s.pc;
  ipend |= 1u << IVG_EVX;
  s.supervisor = true;
  s.pc = evt[IVG_EVX];
}

bool Cpu::service_events() {
  if (!ilat) return false;
  const uint32_t enabled = ilat & (imask | 0x1F);
  if (!enabled) return false;
  const int level = __builtin_ctz(enabled);
  const int active = highest_active(ipend);
  if (active >= 0 && active <= level) return false;
  if (level >= IVG_IVHW && (ipend & 0x10)) return false;  // global disable
  ilat &= ~(1u << level);
  switch (level) {
    case IVG_EMU: s.rete = s.pc; break;
    case IVG_NMI: s.retn = s.pc; break;
    case IVG_EVX: s.retx = s.pc; break;
    default: s.reti = s.pc; break;
  }
  ipend |= 1u << level;
  if (level >= IVG_IVHW) ipend |= 0x10;
  s.supervisor = true;
  s.idle = false;
  s.pc = evt[level];
  return true;
}

bool Cpu::core_mmr_access(uint32_t addr, void* data, unsigned size, bool write) {
  if (size != 4 || (addr & 3)) return false;
  uint32_t* reg = nullptr;
  if (addr >= kEvt0 && addr < kEvt0 + 16 * 4) {
    reg = &evt[(addr - kEvt0) / 4];
  } else {
    switch (addr) {
      case kEvtOverride: reg = &evt_override; break;
      case kImask: reg = &imask; break;
      case kIpend: reg = &ipend; break;
      case kIlat: reg = &ilat; break;
      case kIprio: reg = &iprio; break;
      case kTcntl: reg = &tcntl; break;
      case kTperiod: reg = &tperiod; break;
      case kTscale: reg = &tscale; break;
      case kTcount: reg = &tcount; break;
      case kDspid: reg = &dspid; break;
      default: break;
    }
  }
  static uint32_t scratch;
  if (!reg) {
    // Core MMRs without a model read as zero and ignore writes (for now).
    reg = &scratch;
    scratch = 0;
  }
  if (write) {
    uint32_t v;
    std::memcpy(&v, data, 4);
    if (reg == &ipend || reg == &dspid) return true;  // read-only
    if (reg == &imask) v |= 0x1F;
    *reg = v;
  } else {
    std::memcpy(data, reg, 4);
  }
  return true;
}

// --- execution ----------------------------------------------------------------

void Cpu::execute(const Bundle& b) {
  parallel_ = b.parallel;
  cur_len_ = b.len;
  for (unsigned k = 0; k < b.count; ++k) {
    slot_ = k;
    cur_insn_ = &b.slot[k];
    if (b.parallel && k > 0 && b.slot[k].len != 2) illegal_combination();
    kSemantics[unsigned(b.slot[k].group)](*this, b.slot[k]);
  }
}

StopReason Cpu::step() {
  if (stop_requested_) {
    stop_requested_ = false;
    return StopReason::HostRequest;
  }
  if (service_events()) return StopReason::None;
  if (s.idle) return StopReason::Idle;
  const uint32_t pc = s.pc;
  try {
    if (pc & 1) raise_exception(EXC_INSN_MISALIGNED);
    uint16_t words[4];
    words[0] = fetch16(pc);
    unsigned available = 1;
    if (is_32bit(words[0])) {
      words[1] = fetch16(pc + 2);
      available = 2;
      if (is_multi_issue(words[0])) {
        words[2] = fetch16(pc + 4);
        words[3] = fetch16(pc + 6);
        available = 4;
      }
    }
    const Bundle b = decode_bundle(words, available);
    branched_ = false;
    execute(b);
    commit();
    ++stats_.bundles;
    stats_.instructions += b.count;
    ++s.cycles;
    uint32_t next = branched_ ? next_pc_ : pc + b.len;
    // Zero-overhead loops: loop 1 has priority over loop 0.
    for (int n = 1; n >= 0; --n) {
      if (s.lc[n] && pc == s.lb[n]) {
        if (!branched_ && s.lc[n] > 1) next = s.lt[n];
        if (--s.lc[n]) break;
      }
    }
    s.pc = next;
  } catch (const CpuTrap& trap) {
    pending_count_ = 0;
    try {
      take_exception(trap.excause);
    } catch (const CpuStop& stop) {
      exit_code_ = stop.exit_code;
      return stop.reason;
    }
  } catch (const CpuStop& stop) {
    pending_count_ = 0;
    exit_code_ = stop.exit_code;
    return stop.reason;
  }
  return StopReason::None;
}

StopReason Cpu::run(uint64_t max_bundles) {
  for (uint64_t n = 0; n < max_bundles; ++n) {
    const StopReason r = step();
    if (r != StopReason::None) return r;
  }
  return StopReason::InsnLimit;
}

}  // namespace orgsim::isa
