// BF537 PLL and voltage regulator: CCLK and SCLK from CLKIN (VCO = CLKIN /
// (DF + 1) * MSEL, CCLK = VCO >> CSEL, SCLK = VCO / SSEL). PLL_DIV changes
// apply at once; a new PLL_CTL or VR_CTL takes effect through the relock
// sequence the Hardware Reference prescribes: the core executes IDLE, the
// PLL relocks for PLL_LOCKCNT cycles and wakes the core with the PLL wake-up
// interrupt (SIC input 0, enabled in SIC_IWR).
#pragma once

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class Pll : public Peripheral {
 public:
  SC_HAS_PROCESS(Pll);
  Pll(sc_core::sc_module_name name, Clocks& clocks);

  IrqLine wakeup_irq;  // SIC input 0
  // The core entered IDLE: a pending PLL_CTL/VR_CTL change relocks now.
  void core_idle();
  bool relock_pending() const { return relock_pending_; }
  // Programs PLL_CTL/PLL_DIV as a boot loader would (ELF loading with the
  // memory set up) and applies them at once.
  void preset(uint16_t pll_ctl, uint16_t pll_div);
  void reset() override;

 private:
  void apply();
  void relocked();
  void release() { wakeup_irq.set(false); }

  Property<Frequency> clkin_;
  Register* ctl_ = nullptr;
  Register* div_ = nullptr;
  Register* stat_ = nullptr;
  Register* lockcnt_ = nullptr;
  uint16_t active_ctl_ = 0;  // the PLL_CTL the clocks follow
  bool relock_pending_ = false;
  sc_core::sc_event relock_done_;
  sc_core::sc_event wake_release_;
};

}  // namespace orgsim::models
