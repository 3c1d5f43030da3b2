// An M25P32-style serial NOR flash on the SPI bus (the SRV-1's boot flash):
// 4 MB in 64 sectors of 64 KB, 256-byte pages, 24-bit addresses. Commands
// per the M25P32 datasheet (Numonyx/Micron, rev. 15): WREN 06, WRDI 04,
// RDID 9F (20 20 16), RDSR 05 (WIP, WEL, BP0-2, SRWD; read repeatedly while
// selected), WRSR 01, READ 03, FAST_READ 0B (one dummy byte), PP 02, SE D8,
// BE C7, DP B9, RES AB (signature 15). Program and erase start when the
// select rises, set WIP for their time (properties, the datasheet's typical
// values; docs/timing.md) and then clear WIP and WEL; while WIP is set only
// RDSR is accepted. Programming only clears bits (1 -> 0), as on the chip.
// Contents: property image (a file, loaded at offset 0; the rest erased,
// 0xFF) and write()/data() from C++. Not modelled: block protection (BP
// bits are stored only), W# and HOLD#, the SCK frequency limits.
#pragma once

#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/common/properties.h"
#include "orgsim/models/spi/spi.h"

namespace orgsim::models {

class SpiFlash : public sc_core::sc_module, public SpiDevice {
 public:
  static constexpr uint32_t kSize = 4u << 20;
  static constexpr uint32_t kPage = 256;
  static constexpr uint32_t kSector = 64u << 10;
  static constexpr uint8_t kWip = 0x01, kWel = 0x02;

  explicit SpiFlash(sc_core::sc_module_name name);

  void spi_select(bool active, const sc_core::sc_time& at) override;
  uint8_t spi_exchange(uint8_t mosi, const sc_core::sc_time& at) override;

  // Contents (host side: the boot test writes an LDR stream here).
  uint8_t* data() { return mem_.data(); }
  uint32_t size() const { return uint32_t(mem_.size()); }
  // Copies bytes at offset (bounded by the array); false when they do not fit.
  bool write(uint32_t offset, const void* bytes, uint32_t len);
  // The status register as RDSR reads it at time t.
  uint8_t status(const sc_core::sc_time& t) const;
  sc_core::sc_time busy_until() const { return busy_until_; }

 private:
  void begin_internal(const sc_core::sc_time& at, const sc_core::sc_time& duration);

  Property<std::string> image_;
  Property<sc_core::sc_time> page_program_time_, sector_erase_time_, bulk_erase_time_,
      write_status_time_;
  std::vector<uint8_t> mem_;
  uint8_t status_ = 0;  // WEL and the BP/SRWD bits (WIP comes from busy_until_)
  sc_core::sc_time busy_until_;
  bool selected_ = false;
  bool deep_power_down_ = false;
  // The command of the current selection and its progress.
  uint8_t cmd_ = 0;
  unsigned count_ = 0;  // bytes since the command byte
  uint32_t addr_ = 0;
  std::vector<uint8_t> page_buf_;
  std::vector<bool> page_mask_;
  bool wel_clears_at_busy_end_ = false;
  bool ignored_ = false;  // command refused (busy, no WEL): the rest of the selection is ignored
};

}  // namespace orgsim::models
