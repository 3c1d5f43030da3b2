// The BF537 real-time clock (0xFFC00300): RTC_STAT (days b31:17, hours
// b16:12, minutes b11:6, seconds b5:0), the stopwatch RTC_SWCNT, RTC_ALARM,
// the event flags RTC_ISTAT with their enables RTC_ICTL, and the prescaler
// enable RTC_PREN. The RTC counts a 32.768 kHz clock (a property): with
// PREN = 1 the prescaler makes a 1 Hz tick of it, with PREN = 0 every RTC
// clock is a tick. Each tick advances RTC_STAT by one second, decrements a
// running stopwatch and sets the second/minute/hour/day, alarm and
// stopwatch flags; RTC_IRQ (SIC input 3) requests while a flag is set and
// enabled.
//
// Writes to RTC_STAT, SWCNT, ALARM, ICTL and PREN are posted to the RTC's
// clock domain: RTC_ISTAT.WRITE_PENDING reads 1 until the next tick, which
// applies them and sets WRITE_COMPLETE; reads return the RTC domain's
// values. Writes to RTC_ISTAT (W1C) act at once.
//
// Event-driven: ticks are computed, not clocked; the model schedules an
// event only for the next tick that can change an interrupt request or
// complete a write, and brings the count up to date on every access.
#pragma once

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class Rtc : public Peripheral {
 public:
  SC_HAS_PROCESS(Rtc);
  Rtc(sc_core::sc_module_name name, Clocks& clocks);

  IrqLine irq;  // SIC input IRQ_RTC

  // Simulated time of RTC clock edge n (n = 0 at power-up, time 0).
  sc_core::sc_time clock_time(uint64_t n) const;
  uint32_t stat() { return synced(now()).stat; }
  void reset() override;

 private:
  struct State {
    uint32_t stat = 0, alarm = 0;
    uint16_t swcnt = 0, ictl = 0, pren = 0;
  };
  void advance(const sc_core::sc_time& t);
  const State& synced(const sc_core::sc_time& t) {
    advance(t);
    return cur_;
  }
  void tick();
  void post(uint32_t bit, uint32_t value);
  uint64_t clocks_per_tick() const { return (cur_.pren & 1) ? 32768 : 1; }
  uint64_t next_tick_clock() const;
  void update_irq();
  void schedule();
  void on_event();

  Property<Frequency> rtc_clock_;
  uint64_t hz_ = 32768;
  State cur_;
  uint16_t istat_ = 0;
  // Posted writes, by register (bits: kStat, kSwcnt, ...).
  uint32_t pending_ = 0;
  State posted_;
  uint64_t processed_clock_ = 0;  // RTC clock of the last tick processed
  sc_core::sc_event event_;
};

}  // namespace orgsim::models
