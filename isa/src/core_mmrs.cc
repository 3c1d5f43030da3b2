// The core MMRs (0xFFE00000 and up: Blackfin Programming Reference, "Core
// MMR Assignments"; addresses in orgsim/bf537.h) as a register bank, the
// mechanism the peripheral models use (orgsim/register_bank.h). The values
// live in the Cpu's own fields (mmu[], evt[], imask, ...), which the access
// checks and the event controller read directly on the hot path; the bank
// only serves the rare MMR loads and stores and states, per register, its
// access rule. Access rules as the GNU simulator's (dv-bfin_mmu, dv-bfin_cec,
// dv-bfin_ctimer, dv-bfin_trace): only 32-bit accesses; an address with no
// register, or a write to a register that refuses it, is an illegal access.
#include <algorithm>
#include <initializer_list>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/isa/cpu.h"
#include "orgsim/register_bank.h"

namespace orgsim::isa {

namespace {

constexpr uint32_t offset_of(uint32_t addr) { return addr - BF537_COREMMR_BASE; }

// Names of the numbered registers ("DCPLB_ADDR0" ...), built once and never
// freed: the bank keeps pointers to them.
const char* numbered_name(const char* stem, unsigned n) {
  static std::vector<std::string>* names = new std::vector<std::string>([] {
    std::vector<std::string> v;
    for (const char* st : {"DCPLB_ADDR", "DCPLB_DATA", "ICPLB_ADDR", "ICPLB_DATA", "EVT",
                           "DTEST_DATA", "ITEST_DATA"}) {
      for (unsigned k = 0; k < 16; ++k) v.push_back(st + std::to_string(k));
    }
    return v;
  }());
  const std::string want = stem + std::to_string(n);
  for (const std::string& s : *names) {
    if (s == want) return s.c_str();
  }
  return stem;
}

}  // namespace

void Cpu::RegisterBankDeleter::operator()(RegisterBank* bank) const { delete bank; }

void Cpu::build_core_mmrs() {
  auto bank = std::unique_ptr<RegisterBank, RegisterBankDeleter>(new RegisterBank("core MMRs"));
  auto mmu_word = [this](uint32_t addr) { return &mmu[BF537_MMU_INDEX(addr)]; };
  // A write to the memory-control and CPLB registers makes the core re-read
  // them (caches, CPLB checks) before its next access.
  auto mmu_rw = [&](const char* name, uint32_t addr, uint32_t reset = 0) {
    bank->add({name, offset_of(addr), 4, reset, Access::ReadWrite}, mmu_word(addr)).on_write =
        [this](uint32_t, uint32_t) { mmu_dirty_ = true; };
  };

  // --- memory management (0xFFE00000-0xFFE01FFF) ---
  // Status and fault-address registers are set by the core's checks; writes
  // to them are ignored. 0xFFE01000 (no register in the Programming
  // Reference) reads as stored and ignores writes, as in the GNU simulator.
  // SRAM_BASE_ADDRESS holds L1 data bank A's address.
  for (const auto& [name, addr, reset] :
       std::initializer_list<std::tuple<const char*, uint32_t, uint32_t>>{
           {"SRAM_BASE_ADDRESS", SRAM_BASE_ADDRESS, BF537_L1_DATA_A},
           {"DCPLB_STATUS", DCPLB_STATUS, 0},
           {"DCPLB_FAULT_ADDR", DCPLB_FAULT_ADDR, 0},
           {"MMU_RESERVED_1000", IMEM_CONTROL - 4, 0},
           {"ICPLB_STATUS", ICPLB_STATUS, 0},
           {"ICPLB_FAULT_ADDR", ICPLB_FAULT_ADDR, 0}}) {
    bank->add({name, offset_of(addr), 4, reset, Access::ReadOnly}, mmu_word(addr));
  }
  // Reset value 1: bit 0 is reserved and reads as set.
  mmu_rw("DMEM_CONTROL", DMEM_CONTROL, 1);
  mmu_rw("IMEM_CONTROL", IMEM_CONTROL, 1);
  mmu_rw("DTEST_COMMAND", DTEST_COMMAND);
  mmu_rw("ITEST_COMMAND", ITEST_COMMAND);
  for (unsigned n = 0; n < CPLB_ENTRIES; ++n) {
    mmu_rw(numbered_name("DCPLB_ADDR", n), DCPLB_ADDR0 + 4 * n);
    mmu_rw(numbered_name("DCPLB_DATA", n), DCPLB_DATA0 + 4 * n);
    mmu_rw(numbered_name("ICPLB_ADDR", n), ICPLB_ADDR0 + 4 * n);
    mmu_rw(numbered_name("ICPLB_DATA", n), ICPLB_DATA0 + 4 * n);
  }
  // xTEST_DATA0/1 are stored; a third word reads as stored and refuses
  // writes (the GNU simulator's dtest_data[2]).
  for (const uint32_t base : {DTEST_DATA0, ITEST_DATA0}) {
    const char* stem = base == DTEST_DATA0 ? "DTEST_DATA" : "ITEST_DATA";
    mmu_rw(numbered_name(stem, 0), base);
    mmu_rw(numbered_name(stem, 1), base + 4);
    bank->add({numbered_name(stem, 2), offset_of(base + 8), 4, 0, Access::ReadOnlyWriteError},
              mmu_word(base + 8));
  }

  // --- core event controller ---
  for (unsigned n = 0; n < 16; ++n) {
    bank->add({numbered_name("EVT", n), offset_of(EVT0 + 4 * n), 4, 0}, &evt[n]);
  }
  bank->add({"EVT_OVERRIDE", offset_of(EVT_OVERRIDE), 4, 0}, &evt_override);
  bank->add({"IMASK", offset_of(IMASK), 4, kImaskUnmaskable, Access::ReadWrite, kImaskMaskable},
            &imask);
  // Out of reset in the operating environment: RST and the global disable.
  bank->add({"IPEND", offset_of(IPEND), 4, 0x12, Access::ReadOnly}, &ipend);
  // Write 1 to clear, except EMU (bit 0) and IRPTEN (bit 4).
  bank->add({"ILAT", offset_of(ILAT), 4, 0, Access::W1C, 0xFFEE}, &ilat);
  bank->add({"IPRIO", offset_of(IPRIO), 4, 0, Access::ReadWrite, kImaskUnmaskable}, &iprio);

  // --- core timer ---
  constexpr uint32_t kTimerOn = TCNTL_TMPWR | TCNTL_TMREN;
  // TINT is sticky but not write-1-to-clear: a write stores all bits.
  bank->add({"TCNTL", offset_of(TCNTL), 4, 0}, &tcntl).on_write = [this](uint32_t old, uint32_t) {
    const bool was = (old & kTimerOn) == kTimerOn, now = (tcntl & kTimerOn) == kTimerOn;
    if (now && !was) timer_start();
    if (!now) timer_running_ = false;
  };
  // Writes are mirrored into TCOUNT.
  bank->add({"TPERIOD", offset_of(TPERIOD), 4, 0}, &tperiod).on_write = [this](uint32_t, uint32_t) {
    tcount = tperiod;
  };
  // Rescales a timer that TCNTL has enabled, even one that expired.
  bank->add({"TSCALE", offset_of(TSCALE), 4, 0}, &tscale).on_write = [this](uint32_t, uint32_t) {
    if ((tcntl & kTimerOn) == kTimerOn) timer_start();
  };
  bank->add({"TCOUNT", offset_of(TCOUNT), 4, 0}, &tcount);

  // --- identification, debug, trace unit ---
  bank->add({"DSPID", offset_of(DSPID), 4, 0xE5040000, Access::ReadOnly}, &dspid);
  bank->add({"DBGSTAT", offset_of(DBGSTAT), 4, 0, Access::ReadOnly}, &dbgstat);
  bank->add({"TBUFCTL", offset_of(TBUFCTL), 4, 0}, &tbufctl);
  bank->add({"TBUFSTAT", offset_of(TBUFSTAT), 4, 0, Access::ReadOnly}).on_read = [this] {
    return uint32_t(std::min(tbuf_top_ - tbuf_bottom_, 16));
  };
  // Reads pop the newest entry: destination first, then source.
  bank->add({"TBUF", offset_of(TBUF), 4, 0, Access::ReadOnly}).on_read = [this] {
    if (tbuf_top_ == tbuf_bottom_) return 0u;
    const TraceEntry& e = tbuf_[(tbuf_top_ - 1) & 63];
    uint32_t value = e.dst;
    if (tbuf_mid_) {
      value = e.src;
      --tbuf_top_;
    }
    tbuf_mid_ = !tbuf_mid_;
    return value;
  };
  core_mmrs_ = std::move(bank);
}

bool Cpu::core_mmr_access(uint32_t addr, void* data, unsigned size, bool write) {
  if (!core_mmrs_) build_core_mmrs();
  return core_mmrs_->access(addr - BF537_COREMMR_BASE, data, size, write) == BusError::None;
}

}  // namespace orgsim::isa
