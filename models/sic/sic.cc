#include "orgsim/models/sic/sic.h"

#include "orgsim/bf537.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = SWRST;
}

// Reset values: ADSP-BF537 Hardware Reference, "System Interrupt
// Controller Registers" (IAR defaults give the priority table of the
// peripheral IDs); SIC_IWR resets to all enabled.
Sic::Sic(sc_core::sc_module_name name, Clocks& clocks) : Peripheral(name, kBase, 0x28, clocks) {
  regs_.add({
      {"SWRST", SWRST - kBase, 2, 0x0000},
      {"SYSCR", SYSCR - kBase, 2, 0x0000},
      {"SIC_RVECT", SIC_RVECT - kBase, 2, 0x0000, Access::ReadOnly},
      {"SIC_IMASK", SIC_IMASK - kBase, 4, 0x00000000},
      {"SIC_IAR0", SIC_IAR0 - kBase, 4, 0x22211000},
      {"SIC_IAR1", SIC_IAR1 - kBase, 4, 0x43333332},
      {"SIC_IAR2", SIC_IAR2 - kBase, 4, 0x55555444},
      {"SIC_IAR3", SIC_IAR3 - kBase, 4, 0x66655555},
      {"SIC_ISR", SIC_ISR - kBase, 4, 0x00000000, Access::ReadOnly},
      {"SIC_IWR", SIC_IWR - kBase, 4, 0xFFFFFFFF},
  });
  imask_ = regs_.find(SIC_IMASK - kBase);
  iwr_ = regs_.find(SIC_IWR - kBase);
  for (unsigned k = 0; k < 4; ++k) iar_[k] = regs_.find(SIC_IAR0 - kBase + 4 * k);
  regs_[SIC_ISR - kBase].on_read = [this] { return isr_; };
  for (Register* r : {imask_, iwr_, iar_[0], iar_[1], iar_[2], iar_[3]}) {
    r->on_write = [this](uint32_t, uint32_t) { update(); };
  }
}

unsigned Sic::ivg_of(unsigned id) const {
  id &= 31;
  const uint32_t nibble = (iar_[id / 8]->get() >> (4 * (id % 8))) & 0xF;
  return 7 + (nibble > 8 ? 8 : nibble);
}

void Sic::set_irq(unsigned id, unsigned source, bool level) {
  id &= 31;
  if (level) {
    sources_[id] |= 1u << (source & 31);
  } else {
    sources_[id] &= ~(1u << (source & 31));
  }
  update();
}

void Sic::update() {
  uint32_t isr = 0;
  for (unsigned id = 0; id < 32; ++id) {
    if (sources_[id]) isr |= 1u << id;
  }
  isr_ = isr;
  const uint32_t active = isr & imask_->get();
  uint32_t levels = 0;
  for (unsigned id = 0; id < 32; ++id) {
    if (active & (1u << id)) levels |= 1u << ivg_of(id);
  }
  const bool wake = wakeup();
  if (levels != ivg_levels_ || wake != last_wakeup_) {
    ivg_levels_ = levels;
    last_wakeup_ = wake;
    if (on_change) on_change();
  }
}

void Sic::reset() {
  Peripheral::reset();
  update();
}

}  // namespace orgsim::models
