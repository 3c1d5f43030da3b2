// The BF537 DMA controller: 12 peripheral channels (DMA0-11 at 0xFFC00C00 +
// n * 0x40), 2 memory-DMA streams (MDMA_D0/S0/D1/S1 at 0xFFC00F00..0xFC0)
// and the traffic-control registers DMA_TC_PER/DMA_TC_CNT, one register
// bank (ADSP-BF537 Hardware Reference, "Direct Memory Access"; register
// list U-Boot BF534_def.h; docs/platform.md "DMA controller").
//
// Work units: 1D and 2D (DMA2D) with signed X/Y_MODIFY, WDSIZE 8/16/32,
// DI_EN with DI_SEL (interrupt after the work unit or after each row),
// FLOW stop / autobuffer / descriptor array / small and large descriptor
// lists (NDSIZE halfwords: NDPL, NDPH, SAL, SAH, CONFIG, X_COUNT, X_MODIFY,
// Y_COUNT, Y_MODIFY; small lists start at NDPL, arrays at SAL).
//
// Memory traffic leaves through `mem`, bound to the module's bus router: L1
// writes reach the RAM models (which invalidate decoded code), SDRAM goes
// through the EBIU and is timed by the one SDRAM model that also times the
// core, so DMA and core contend for rows and the bus. Data moves in bursts
// (at most burst_bytes per bus transaction, one row at most), one
// scheduled step per burst, timed by the delays the bus returns.
//
// Errors (DMA_ERR, the channel stops, IRQ_DMA_ERROR asserted while any
// channel's DMA_ERR is set, a log line with channel, address and CONFIG):
// a descriptor or data address no memory serves or DMA may not reach
// (system/core MMRs, the scratchpad, L1 configured as cache), an address
// not aligned to the word size, a FLOW/NDSIZE combination the Hardware
// Reference does not allow, and writing CONFIG with DMAEN while the channel
// runs. DMA into L1 instruction SRAM is allowed, as on the chip (the boot
// ROM loads code that way; the core's stores cannot).
//
// Peripheral side (PPI, EMAC, SPI, UART models): a peripheral talks to
// the channel its PERIPHERAL_MAP names, by its PMAP number (DMA_PMAP_* in
// orgsim/bf537.h):
//   - receive (peripheral -> memory): peripheral_write() hands the channel
//     bytes the peripheral has at time `at`; the channel stores them along
//     its work unit(s), crossing rows, work units and descriptors, and
//     returns how many bytes it took (the rest has no place: the channel is
//     off, in the wrong direction, or stopped at the end of a FLOW=stop
//     work unit — the peripheral's overrun).
//   - transmit (memory -> peripheral): peripheral_read() fetches up to
//     `bytes` from memory along the work unit, same rules.
//   - both return, in *done, the time the last byte moved (memory timing
//     from the bus); a peripheral should not offer more data before then.
//   - on_work_unit_done(pmap, fn): fn(time) when a work unit of the channel
//     mapped to pmap completes (after its data is in memory), whether or
//     not DI_EN asks for an interrupt. on_enable(pmap, fn): fn(time) when
//     firmware enables that channel (a transmit peripheral starts pulling).
// Transfers are whole words of the channel's WDSIZE; `bytes` is rounded
// down to whole words. The DMA_DONE interrupt goes to the SIC input of the
// peripheral the channel is mapped to (PPI 4, MAC RX 17, ... as the
// Hardware Reference's interrupt table; MDMA streams IRQ_MDMA0/1); channel n
// drives source kIrqSourceBase + n there, so a peripheral's own status
// interrupt on the same input uses sources 0-7.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class DmaController : public Peripheral {
 public:
  SC_HAS_PROCESS(DmaController);
  static constexpr unsigned kPeripheralChannels = 12;
  static constexpr unsigned kChannels = 16;  // + MDMA D0, S0, D1, S1
  static constexpr unsigned kIrqSourceBase = 8;

  tlm_utils::simple_initiator_socket<DmaController> mem;  // to the system bus

  DmaController(sc_core::sc_module_name name, Clocks& clocks);

  // Connects every channel's DMA_DONE line and the error line to the SIC.
  void connect_irqs(IrqSink* sic);
  // L1 regions configured as cache (the core's IMEM/DMEM_CONTROL): DMA
  // there is an error. Unset: no region is cache.
  std::function<bool(uint32_t addr)> is_cache;

  // --- peripheral side (see the header comment) ---------------------------
  unsigned peripheral_write(unsigned pmap, const uint8_t* data, unsigned bytes,
                            const sc_core::sc_time& at, sc_core::sc_time* done = nullptr);
  unsigned peripheral_read(unsigned pmap, uint8_t* data, unsigned bytes, const sc_core::sc_time& at,
                           sc_core::sc_time* done = nullptr);
  // The channel mapped to pmap is enabled, running, and moves data in the
  // given direction (to_memory: WNR set).
  bool peripheral_ready(unsigned pmap, bool to_memory) const;
  // Word size in bytes of the channel mapped to pmap (its current CONFIG).
  unsigned peripheral_word_size(unsigned pmap) const;
  // The peripheral ends the channel's current work unit at `at`, as if its
  // counts had run out after the last element moved (the EMAC ends a unit
  // with the frame, whatever X_COUNT says): DMA_DONE if DI_EN, then FLOW.
  // False when no work unit was active.
  bool peripheral_end_work_unit(unsigned pmap, const sc_core::sc_time& at);
  void on_work_unit_done(unsigned pmap, std::function<void(const sc_core::sc_time&)> fn);
  void on_enable(unsigned pmap, std::function<void(const sc_core::sc_time&)> fn);

  // --- for tests and tools ------------------------------------------------
  // Register block base of channel n (0-11 peripheral, 12-15 MDMA D0 S0 D1 S1).
  static uint32_t channel_base(unsigned n);
  uint32_t irq_status(unsigned channel) const;
  uint64_t errors() const { return errors_; }
  uint64_t bytes_moved() const { return bytes_moved_; }
  void reset() override;

 private:
  struct Channel {
    unsigned index = 0;
    std::string name;
    Register *next_desc, *start_addr, *config, *x_count, *x_modify, *y_count, *y_modify;
    Register *curr_desc, *curr_addr, *irq_status, *pmap, *curr_x, *curr_y;
    IrqLine done_irq, err_irq;
    bool active = false;         // a work unit is loaded and has elements left
    bool start_pending = false;  // MDMA: enabled, the stream thread starts it
    unsigned esize = 1;
    uint32_t x_left = 0, y_left = 0;  // as CURR_X/Y_COUNT, but 65536 fits
    sc_core::sc_time busy_until;      // peripheral channels: last access done
    std::vector<std::function<void(const sc_core::sc_time&)>> done_listeners, enable_listeners;
  };
  struct Stream {
    Channel* dst;
    Channel* src;
    std::deque<uint8_t> fifo;
    sc_core::sc_event kick;
    sc_core::sc_time read_free, write_free;  // when each side's bus is free again
  };
  // A status change due at a later time (DMA_DONE after the data is in).
  struct Pending {
    sc_core::sc_time when;
    unsigned channel;
    uint16_t set_bits, clear_bits;
    bool stop;
  };

  void add_channel_registers(unsigned n);
  void config_written(Channel& c, uint32_t old, uint32_t value);
  void notify_enable(Channel& c, const sc_core::sc_time& t);
  // Work-unit sequencing; t is the channel's time and moves on with the
  // bus time of descriptor fetches. False after an error or a stop.
  bool legal_flow(Channel& c, const sc_core::sc_time& t);
  bool start_work_unit(Channel& c, sc_core::sc_time& t);
  bool fetch_descriptor(Channel& c, sc_core::sc_time& t);
  bool load_work_unit(Channel& c, sc_core::sc_time& t);
  bool next_work_unit(Channel& c, sc_core::sc_time& t);
  // n elements of the current row have moved, the last one done at t: the
  // address and counts step on; rows and work units end here.
  void advance(Channel& c, uint32_t n, sc_core::sc_time& t);
  // The work unit is complete at t: DMA_DONE (DI_EN), listeners, FLOW.
  void end_work_unit(Channel& c, sc_core::sc_time& t);
  // Moves n elements (within the current row) between memory and buf,
  // starting at `at`; *took is their bus time. False: DMA_ERR raised.
  bool move(Channel& c, uint8_t* buf, uint32_t n, bool write, const sc_core::sc_time& at,
            sc_core::sc_time* took);
  bool bus_access(Channel& c, uint32_t addr, uint8_t* data, unsigned len, bool write,
                  const sc_core::sc_time& at, sc_core::sc_time* took, const char* what);
  bool reachable(uint32_t addr, unsigned len) const;
  void error(Channel& c, uint32_t addr, const std::string& why, const sc_core::sc_time& t);
  // IRQ_STATUS bits change at t (now, or by the pending queue later).
  void set_status_at(Channel& c, const sc_core::sc_time& t, uint16_t set, uint16_t clear,
                     bool stop);
  void apply_pending();
  void update_irqs(Channel& c);
  Channel* by_pmap(unsigned pmap);
  const Channel* by_pmap(unsigned pmap) const;
  unsigned peripheral_transfer(unsigned pmap, uint8_t* data, unsigned bytes, bool to_memory,
                               const sc_core::sc_time& at, sc_core::sc_time* done);
  void stream_thread(unsigned s);
  bool is_mdma(const Channel& c) const { return c.index >= kPeripheralChannels; }
  Stream* stream_of(Channel& c);
  sc_core::sc_time delay_from_now(const sc_core::sc_time& t) const {
    return t > sc_core::sc_time_stamp() ? t - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME;
  }

  Property<uint64_t> burst_bytes_;
  Property<uint64_t> word_sclk_;
  std::deque<std::string> reg_names_;  // RegisterSpec keeps a const char*
  std::array<Channel, kChannels> ch_;
  std::array<Stream, 2> streams_;
  std::vector<Pending> pending_;
  sc_core::sc_event pending_event_;
  IrqSink* sic_ = nullptr;
  uint64_t errors_ = 0;
  uint64_t bytes_moved_ = 0;
};

}  // namespace orgsim::models
