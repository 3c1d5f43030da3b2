// The BF537 watchdog timer (0xFFC00200): WDOG_CTL (WDEV b2:1 chooses the
// event on expiry: reset, NMI, general-purpose interrupt or none; WDEN
// b11:4, 0xAD disables; WDRO b15 latches the roll-over, W1C), WDOG_CNT (the
// count; written only while disabled, which also loads WDOG_STAT) and
// WDOG_STAT (counts down at SCLK while enabled; a write reloads it from
// WDOG_CNT). The watchdog expires when WDOG_STAT reaches 0: WDRO is set and
// the chosen event raised. Event-driven: the expiry time is computed when
// counting starts; reads compute WDOG_STAT from the access time.
//
// Events: the general-purpose interrupt is a level line (SIC input 31,
// shared with port F interrupt B) held while WDRO is set; NMI and reset are
// hooks the module wires to the core (NMI = IVG 2; a reset ends the run,
// as a core reset through the boot ROM is not modelled).
#pragma once

#include <functional>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class Watchdog : public Peripheral {
 public:
  SC_HAS_PROCESS(Watchdog);
  Watchdog(sc_core::sc_module_name name, Clocks& clocks);

  IrqLine irq;                     // WDEV = GP interrupt
  std::function<void()> on_nmi;    // WDEV = NMI
  std::function<void()> on_reset;  // WDEV = reset

  bool enabled() const;
  uint32_t count_at(const sc_core::sc_time& t) const;
  // Simulated time of the expiry in progress (SC_ZERO_TIME if not counting).
  sc_core::sc_time expiry_time() const { return counting_ ? expiry_ : sc_core::SC_ZERO_TIME; }
  uint64_t expiries() const { return expiries_; }
  void reset() override;

 private:
  void start(const sc_core::sc_time& t, uint32_t from);
  void freeze(const sc_core::sc_time& t);
  void advance(const sc_core::sc_time& t);
  void expire();
  void update_irq();
  void on_event();

  Register* ctl_ = nullptr;
  Register* cnt_ = nullptr;
  Register* stat_ = nullptr;
  bool counting_ = false;
  sc_core::sc_time start_, expiry_;
  uint32_t start_count_ = 0;
  uint64_t expiries_ = 0;
  sc_core::sc_event event_;
};

}  // namespace orgsim::models
