// BF537 system interrupt controller: 32 peripheral interrupt inputs
// (SIC_ISR), their masks (SIC_IMASK), wake-up enables (SIC_IWR) and the
// mapping of each input onto a core interrupt level IVG7-IVG15 (SIC_IAR0-3).
// The core side is level-sensitive: the core wrapper reads ivg_levels() and
// learns of every change through on_change.
#pragma once

#include <functional>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class Sic : public Peripheral, public IrqSink {
 public:
  Sic(sc_core::sc_module_name name, Clocks& clocks);

  void set_irq(unsigned id, unsigned source, bool level) override;
  // Bit n set: IVGn is asserted towards the core (n = 7..15).
  uint32_t ivg_levels() const { return ivg_levels_; }
  // Some asserted input is enabled in SIC_IWR: the core wakes from IDLE.
  bool wakeup() const { return (isr_ & iwr_->get()) != 0; }
  uint32_t isr() const { return isr_; }
  // The core level input `id` is routed to now.
  unsigned ivg_of(unsigned id) const;
  // Called after each change of ivg_levels() or wakeup().
  std::function<void()> on_change;

  void reset() override;

 private:
  void update();

  uint32_t sources_[32] = {};  // per input, the asserting sources
  uint32_t isr_ = 0;
  uint32_t ivg_levels_ = 0;
  bool last_wakeup_ = false;
  Register* imask_ = nullptr;
  Register* iwr_ = nullptr;
  Register* iar_[4] = {};
};

}  // namespace orgsim::models
