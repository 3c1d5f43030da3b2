// The BF537 SPI controller as a master (ADSP-BF537 Hardware Reference,
// chapter "SPI Compatible Port Controllers"; names and bits in
// orgsim/bf537.h): SPI_CTL, SPI_FLG, SPI_STAT, SPI_TDBR, SPI_RDBR, SPI_BAUD,
// SPI_SHADOW, all 16 bits wide. SCK = SCLK / (2 * SPI_BAUD); a word of 8 or
// 16 bits (SIZE) takes that many SCK periods, MSB or LSB first (LSBF).
//
// Core-driven transfers (TIMOD 01: start on a TDBR write, TIMOD 00: start on
// an RDBR read) are resolved at the time of each register access (the
// core's local time under temporal decoupling), so what firmware polls
// (SPIF, TXS, RXS, RBSY, TXE) is exact to the SCK period whatever the
// quantum; IRQ_SPI follows at the kernel's time. DMA modes (TIMOD 10/11)
// move words through the DMA controller's peripheral side (the channel
// mapped to DMA_PMAP_SPI). Slave mode, MODF detection (no other master on
// the bus), WOM and CPOL/clock-edge detail are stored, not modelled
// (docs/platform.md, "SPI").
#pragma once

#include <array>
#include <cstdint>
#include <systemc>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class DmaController;

// A device on the SPI bus, behind one of the seven slave selects. It sees
// its select and the bytes in wire order (the first bit on the wire is the
// byte's bit 7); `at` is the time the select changed or the byte's last bit
// was clocked.
class SpiDevice {
 public:
  virtual ~SpiDevice() = default;
  virtual void spi_select(bool active, const sc_core::sc_time& at) = 0;
  // The byte the master shifts out (MOSI); returns the device's byte (MISO).
  virtual uint8_t spi_exchange(uint8_t mosi, const sc_core::sc_time& at) = 0;
};

// The wires between the controller and its devices: SPISSEL1-7.
class SpiBus {
 public:
  static constexpr unsigned kSelects = 7;
  // select: 1-7 (SPISSEL1 is PF10, the SPI boot device's select).
  bool attach(unsigned select, SpiDevice* device) {
    if (select < 1 || select > kSelects || devices_[select]) return false;
    devices_[select] = device;
    return true;
  }
  SpiDevice* device(unsigned select) const {
    return select <= kSelects ? devices_[select] : nullptr;
  }

 private:
  std::array<SpiDevice*, kSelects + 1> devices_{};
};

class Spi : public Peripheral {
 public:
  SC_HAS_PROCESS(Spi);
  Spi(sc_core::sc_module_name name, Clocks& clocks, SpiBus& bus);

  IrqLine irq;  // IRQ_SPI: TIMOD 00 RDBR full, TIMOD 01 TDBR empty (SPE set)
  // The DMA controller for TIMOD 10/11 (the channel mapped to DMA_PMAP_SPI).
  void connect_dma(DmaController* dma);

  // One SCK period (zero while SPI_BAUD < 2: the clock is off).
  sc_core::sc_time sck_period() const;
  // Time one word of the current SIZE takes on the wire.
  sc_core::sc_time word_time() const;
  // Slave selects currently asserted (bit n = SPISSELn).
  unsigned selected() const { return selected_; }

  // For the boot ROM model (which drives the controller as its code does
  // through the registers): one word out and in at `at`, the registers'
  // SIZE, LSBF and selects; returns the received word, *done its end.
  uint32_t master_transfer(uint32_t word, const sc_core::sc_time& at, sc_core::sc_time* done);
  void reset() override;

  // Completed words, for tests.
  uint64_t words() const { return words_; }

 private:
  void advance(const sc_core::sc_time& t);
  void start(const sc_core::sc_time& t);
  void complete();
  uint32_t exchange(uint32_t word, const sc_core::sc_time& start);
  void update_selects(const sc_core::sc_time& at, bool in_word);
  void update_irq();
  void irq_method();
  void dma_thread();
  uint16_t timod() const { return uint16_t(ctl_->get() & 3u); }
  // SPE and MSTR: the controller drives SCK and the selects.
  bool enabled() const;

  SpiBus& bus_;
  DmaController* dma_ = nullptr;
  Register *ctl_, *flg_, *stat_, *tdbr_, *rdbr_, *baud_, *shadow_;
  bool tdbr_full_ = false;  // TXS
  bool rxs_ = false;        // RXS
  bool shifting_ = false;   // a word is on the wire (SPIF clear)
  sc_core::sc_time shift_end_;
  uint32_t shift_in_ = 0;   // the word being received
  uint32_t last_sent_ = 0;  // sent again when TDBR is empty and SZ is 0
  unsigned selected_ = 0;
  bool clock_off_warned_ = false;
  uint64_t words_ = 0;
  sc_core::sc_event irq_event_, dma_kick_;
};

}  // namespace orgsim::models
