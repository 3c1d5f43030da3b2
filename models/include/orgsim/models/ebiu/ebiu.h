// The BF537 external bus interface unit: its registers (EBIU_AMGCTL,
// AMBCTL0/1, SDGCTL, SDBCTL, SDRRC, SDSTAT), the SDRAM and the parallel
// flash behind it, and the one timing model of that bus. Every master —
// the core (through the cycle model's external-latency hook) and the DMA
// controller (through mem_socket) — is timed by the same
// isa::ExtMemoryModel, so camera DMA and core accesses contend for SDRAM
// rows, banks and the bus, and refresh steals from both. The registers
// configure that model: firmware that reprograms them changes the cost of an
// access.
//
// Flash: a 4 MB CFI NOR part of which a 2 MB half is visible in async banks
// 0-1 at a time; a GPIO selects the half (as on the CM-BF537E). Async banks
// 2-3 are free for expansion-bus devices.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "orgsim/isa/ext_memory.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

// Host memory that the kernel zeroes lazily: calloc of a large block maps
// fresh zero pages, so a 32 MB SDRAM costs nothing at start-up until the
// firmware touches it.
class LazyZeroBytes {
 public:
  void assign(size_t n, uint8_t) {
    p_.reset(static_cast<uint8_t*>(std::calloc(n ? n : 1, 1)));
    if (!p_) throw std::bad_alloc();
    n_ = n;
  }
  uint8_t* data() { return p_.get(); }
  const uint8_t* data() const { return p_.get(); }
  size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }

 private:
  struct Free {
    void operator()(uint8_t* p) const { std::free(p); }
  };
  std::unique_ptr<uint8_t[], Free> p_;
  size_t n_ = 0;
};

// A device on an async bank (an FPGA on the expansion connector): it serves
// the bank's accesses. The EBIU times an access by the bank's AMBCTL
// fields as for memory; the device returns how much longer it held ARDY
// (zero when the bank does not sample ARDY).
class AsyncBankDevice {
 public:
  virtual ~AsyncBankDevice() = default;
  // `len` bytes at `offset` in the bank, the access starting at `at`.
  virtual sc_core::sc_time async_access(uint32_t offset, uint8_t* data, unsigned len, bool write,
                                        const sc_core::sc_time& at) = 0;
};

class Ebiu : public Peripheral {
 public:
  // SDRAM and async memory, for every bus master (address as on the chip).
  tlm_utils::simple_target_socket<Ebiu> mem_socket;

  Ebiu(sc_core::sc_module_name name, Clocks& clocks);

  // Core cycles a core access issued at `at` takes (the cycle model's
  // ExternalTiming hook): an uncached access of `bytes`, or a line fill.
  uint32_t core_latency(uint32_t addr, unsigned bytes, bool write, bool line_fill,
                        const sc_core::sc_time& at);
  // Time a DMA transfer of `bytes` at addr issued at `at` occupies the bus.
  sc_core::sc_time dma_access(uint32_t addr, unsigned bytes, bool write,
                              const sc_core::sc_time& at);

  // Puts a device on async bank 2 or 3 (banks 0-1 hold the flash).
  void attach_async_device(unsigned bank, AsyncBankDevice* device);
  // The bank's half of EBIU_AMBCTL0/1 (timing, ARDY enable and polarity).
  uint16_t ambctl_bank(unsigned bank);

  uint8_t* sdram() { return sdram_.data(); }
  uint32_t sdram_size() const { return uint32_t(sdram_.size()); }
  uint8_t* flash() { return flash_.data(); }
  uint32_t flash_size() const { return uint32_t(flash_.size()); }
  // The host pointer of the visible flash window (2 MB at 0x20000000).
  uint8_t* flash_window() { return flash_.data() + (flash_upper_ ? kFlashWindow : 0); }
  static constexpr uint32_t kFlashWindow = 0x00200000;
  void set_flash_upper_half(bool upper);
  bool flash_upper_half() const { return flash_upper_; }
  // Called when the flash window moves: DMI users must re-fetch pointers.
  std::function<void()> on_flash_window_change;
  // Writes by bus masters (DMA): observers such as the core's decoded code.
  std::function<void(uint32_t addr, unsigned len)> on_bus_write;

  // Presets the registers as boot code would (ELF loading with memory set
  // up): the board's SDRAM set-up.
  void preset_board_setup();
  isa::ExtMemoryModel& timing_model() { return ext_; }
  const isa::ExtMemoryModel& timing_model() const { return ext_; }
  // Accesses to SDRAM before the controller is enabled (SDSTAT.SDRS).
  uint64_t accesses_before_init() const { return early_accesses_; }
  void reset() override;

 private:
  void reconfigure();
  void mem_b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  bool mem_dmi(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi);
  unsigned mem_dbg(tlm::tlm_generic_payload& tx);
  // Host bytes for [addr, addr+len), or nullptr (and why).
  uint8_t* locate(uint32_t addr, unsigned len, bool write, bool* read_only);
  uint64_t cclk_at(const sc_core::sc_time& t) const {
    return t.value() / clocks_.cclk_period().value();
  }

  Property<Size> sdram_size_;
  Property<std::string> flash_image_;
  LazyZeroBytes sdram_;
  std::vector<uint8_t> flash_;
  bool flash_upper_ = false;
  isa::ExtMemoryModel ext_;
  uint64_t early_accesses_ = 0;
  AsyncBankDevice* async_devices_[4] = {};
};

}  // namespace orgsim::models
