#include "orgsim/models/ebiu/ebiu.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = EBIU_AMGCTL;
constexpr uint32_t kFlashSize = 4u << 20;
}  // namespace

// Reset values: ADSP-BF537 Hardware Reference, "External Bus Interface
// Unit" register descriptions (AMGCTL 0x00F2, AMBCTL0/1 0xFFC2FFC2, SDGCTL
// 0x8411998D, SDBCTL 0x0000, SDRRC 0x081A, SDSTAT 0x0008: SDRS, SDRAM not
// yet powered up).
Ebiu::Ebiu(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, 0x20, clocks),
      mem_socket("mem_socket"),
      sdram_size_(this, "sdram_size", Size{32u << 20}, "SDRAM size (CM-BF537E: 32 MB)"),
      flash_image_(this, "flash_image", std::string(), "file loaded into the 4 MB flash") {
  regs_.add({
      {"EBIU_AMGCTL", EBIU_AMGCTL - kBase, 2, 0x00F2, Access::ReadWrite, 0x01FF},
      {"EBIU_AMBCTL0", EBIU_AMBCTL0 - kBase, 4, 0xFFC2FFC2},
      {"EBIU_AMBCTL1", EBIU_AMBCTL1 - kBase, 4, 0xFFC2FFC2},
      {"EBIU_SDGCTL", EBIU_SDGCTL - kBase, 4, 0x8411998D},
      {"EBIU_SDBCTL", EBIU_SDBCTL - kBase, 2, 0x0000, Access::ReadWrite, 0x003F},
      {"EBIU_SDRRC", EBIU_SDRRC - kBase, 2, 0x081A, Access::ReadWrite, 0x0FFF},
      {"EBIU_SDSTAT", EBIU_SDSTAT - kBase, 2, 0x0008, Access::W1C, EBIU_SDSTAT_SDEASE},
  });
  for (uint32_t a : {EBIU_AMBCTL0, EBIU_AMBCTL1, EBIU_SDGCTL, EBIU_SDBCTL, EBIU_SDRRC}) {
    regs_[a - kBase].on_write = [this](uint32_t, uint32_t) { reconfigure(); };
  }
  // Enabling the controller (SCTLE with EBE) powers the SDRAM up.
  regs_[EBIU_SDBCTL - kBase].on_write = [this](uint32_t, uint32_t v) {
    if (v & 1) regs_[EBIU_SDSTAT - kBase].clear_bits(EBIU_SDSTAT_SDRS);
    reconfigure();
  };
  // SDGCTL.SRFS puts the SDRAM into self-refresh and SDSTAT.SDSRA reports
  // it (boot code waits for SDSRA before a PLL change); clearing SRFS leaves
  // it. The entry is taken as immediate (no access in flight is modelled);
  // accesses during self-refresh are not refused.
  regs_[EBIU_SDGCTL - kBase].on_write = [this](uint32_t, uint32_t v) {
    Register& stat = regs_[EBIU_SDSTAT - kBase];
    if (v & EBIU_SDGCTL_SRFS) {
      stat.set_bits(EBIU_SDSTAT_SDSRA);
    } else {
      stat.clear_bits(EBIU_SDSTAT_SDSRA);
    }
    reconfigure();
  };
  const uint64_t size = sdram_size_.get().bytes;
  if (size < (1u << 20) || size > (512u << 20) || (size & (size - 1))) {
    throw std::invalid_argument(sdram_size_.key() +
                                ": SDRAM size must be a power of two from 1 MB to 512 MB");
  }
  sdram_.assign(size, 0);
  flash_.assign(kFlashSize, 0xFF);  // erased NOR
  if (!flash_image_.get().empty()) {
    std::ifstream in(flash_image_.get(), std::ios::binary);
    if (!in)
      throw std::invalid_argument(flash_image_.key() + ": cannot read " + flash_image_.get());
    in.read(reinterpret_cast<char*>(flash_.data()), kFlashSize);
  }
  mem_socket.register_b_transport(this, &Ebiu::mem_b_transport);
  mem_socket.register_get_direct_mem_ptr(this, &Ebiu::mem_dmi);
  mem_socket.register_transport_dbg(this, &Ebiu::mem_dbg);
  clocks.on_change([this] { reconfigure(); });
  reconfigure();
}

void Ebiu::reconfigure() {
  isa::ExtMemoryConfig c = isa::ext_memory_config_from_mmrs(
      clocks_.cclk_per_sclk(), regs_[EBIU_SDGCTL - kBase].get(), regs_[EBIU_SDBCTL - kBase].get(),
      regs_[EBIU_SDRRC - kBase].get(), regs_[EBIU_AMBCTL0 - kBase].get(),
      regs_[EBIU_AMBCTL1 - kBase].get());
  // The timing follows the registers; the decoder maps addresses with the
  // part actually fitted (EBSZ larger than the part aliases on hardware).
  c.sdram.size_bytes = uint32_t(sdram_.empty() ? sdram_size_.get().bytes : sdram_.size());
  ext_.configure(c);
}

void Ebiu::preset_board_setup() {
  // CM-BF537E (U-Boot include/configs/cm-bf537e.h): SDGCTL 0x9111CD,
  // SDRRC 0x3F8; SDBCTL for the fitted size with 9 (32 MB) or 10 column bits.
  const uint32_t size = sdram_size();
  uint32_t ebsz = 0;
  while ((16u << 20) << ebsz < size && ebsz < 5) ++ebsz;
  const uint32_t ebcaw = size <= (32u << 20) ? 1 : 2;
  regs_[EBIU_SDGCTL - kBase].set(0x009111CD);
  regs_[EBIU_SDRRC - kBase].set(0x03F8);
  regs_[EBIU_SDBCTL - kBase].set(1 | ebsz << 1 | ebcaw << 4);
  regs_[EBIU_AMGCTL - kBase].set(0x00FF);
  regs_[EBIU_SDSTAT - kBase].clear_bits(EBIU_SDSTAT_SDRS);
  reconfigure();
}

void Ebiu::reset() {
  Peripheral::reset();
  reconfigure();
}

void Ebiu::set_flash_upper_half(bool upper) {
  if (upper == flash_upper_) return;
  flash_upper_ = upper;
  if (on_flash_window_change) on_flash_window_change();
}

uint32_t Ebiu::core_latency(uint32_t addr, unsigned bytes, bool write, bool line_fill,
                            const sc_core::sc_time& at) {
  const uint64_t now = cclk_at(at);
  if (line_fill) return ext_.line_fill(addr, now).critical_cycles;
  return ext_.access_cycles(addr, bytes, write, now);
}

sc_core::sc_time Ebiu::dma_access(uint32_t addr, unsigned bytes, bool write,
                                  const sc_core::sc_time& at) {
  const uint64_t now = cclk_at(at);
  const uint32_t cycles = ext_.access_cycles(addr, bytes, write, now);
  return clocks_.cclks(cycles);
}

void Ebiu::attach_async_device(unsigned bank, AsyncBankDevice* device) {
  if (bank < 2 || bank > 3)
    throw std::invalid_argument("async bank " + std::to_string(bank) +
                                ": devices go on bank 2 or 3 (banks 0-1 hold the flash)");
  async_devices_[bank] = device;
}

uint16_t Ebiu::ambctl_bank(unsigned bank) {
  const uint32_t r = regs_[(bank < 2 ? EBIU_AMBCTL0 : EBIU_AMBCTL1) - kBase].get();
  return uint16_t(bank & 1 ? r >> 16 : r);
}

uint8_t* Ebiu::locate(uint32_t addr, unsigned len, bool write, bool* read_only) {
  *read_only = false;
  if (addr < sdram_.size() && len <= sdram_.size() - addr) return sdram_.data() + addr;
  const uint32_t off = addr - BF537_ASYNC_BASE;
  if (addr >= BF537_ASYNC_BASE && off < kFlashWindow && len <= kFlashWindow - off) {
    *read_only = true;
    (void)write;
    return flash_window() + off;
  }
  return nullptr;
}

void Ebiu::mem_b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const uint32_t addr = uint32_t(tx.get_address());
  const unsigned len = tx.get_data_length();
  const uint32_t async_off = addr - BF537_ASYNC_BASE;
  if (addr >= BF537_ASYNC_BASE && async_off < 4 * BF537_ASYNC_BANK_SIZE) {
    const unsigned bank = async_off / BF537_ASYNC_BANK_SIZE;
    const uint32_t off = async_off % BF537_ASYNC_BANK_SIZE;
    if (AsyncBankDevice* d = async_devices_[bank]) {
      if (len > BF537_ASYNC_BANK_SIZE - off) {
        tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
      }
      const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
      const sc_core::sc_time bus = dma_access(addr, len, tx.is_write(), at);
      delay += bus + d->async_access(off, tx.get_data_ptr(), len, tx.is_write(), at);
      tx.set_dmi_allowed(false);
      tx.set_response_status(tlm::TLM_OK_RESPONSE);
      return;
    }
  }
  bool read_only = false;
  uint8_t* p = locate(addr, len, tx.is_write(), &read_only);
  if (!p) {
    tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (addr < sdram_.size() && (regs_[EBIU_SDSTAT - kBase].get() & EBIU_SDSTAT_SDRS))
    ++early_accesses_;
  const sc_core::sc_time at = sc_core::sc_time_stamp() + delay;
  if (tx.is_write()) {
    if (read_only) {
      // Flash programming (CFI command sequences) is not modelled: the
      // array keeps its contents, as a write without the unlock cycles.
      log_warning(this, "write to flash at " + hex32(addr) + " ignored (programming not modelled)");
    } else {
      std::memcpy(p, tx.get_data_ptr(), len);
      if (on_bus_write) on_bus_write(addr, len);
    }
  } else {
    std::memcpy(tx.get_data_ptr(), p, len);
  }
  delay += dma_access(addr, len, tx.is_write(), at);
  tx.set_dmi_allowed(true);
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool Ebiu::mem_dmi(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi) {
  const uint32_t addr = uint32_t(tx.get_address());
  if (addr < sdram_.size()) {
    dmi.set_dmi_ptr(sdram_.data());
    dmi.set_start_address(0);
    dmi.set_end_address(sdram_.size() - 1);
    dmi.allow_read_write();
    return true;
  }
  if (addr >= BF537_ASYNC_BASE && addr - BF537_ASYNC_BASE < kFlashWindow) {
    dmi.set_dmi_ptr(flash_window());
    dmi.set_start_address(BF537_ASYNC_BASE);
    dmi.set_end_address(BF537_ASYNC_BASE + kFlashWindow - 1);
    dmi.allow_read();
    return true;
  }
  return false;
}

unsigned Ebiu::mem_dbg(tlm::tlm_generic_payload& tx) {
  const uint32_t addr = uint32_t(tx.get_address());
  const unsigned len = tx.get_data_length();
  bool read_only = false;
  uint8_t* p = locate(addr, len, tx.is_write(), &read_only);
  if (!p) return 0;
  if (tx.is_write()) {
    std::memcpy(p, tx.get_data_ptr(), len);  // a debugger may write flash
    if (on_bus_write) on_bus_write(addr, len);
  } else {
    std::memcpy(tx.get_data_ptr(), p, len);
  }
  return len;
}

}  // namespace orgsim::models
