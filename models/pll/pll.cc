#include "orgsim/models/pll/pll.h"

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = PLL_CTL;
}

// Reset values: ADSP-BF537 Hardware Reference, "Dynamic Power Management"
// (PLL_CTL 0x1400: MSEL 10; PLL_DIV 0x0005: CSEL 0, SSEL 5; VR_CTL 0x40DB;
// PLL_STAT 0x00A2; PLL_LOCKCNT 0x0200), as the GNU simulator's
// dv-bfin_pll.c lists them. CHIPID: docs/platform.md.
Pll::Pll(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, 0x18, clocks),
      clkin_(this, "clkin", Frequency{25e6}, "CLKIN of the board (CM-BF537E: 25 MHz)") {
  regs_.add({
      {"PLL_CTL", PLL_CTL - kBase, 2, 0x1400},
      {"PLL_DIV", PLL_DIV - kBase, 2, 0x0005, Access::ReadWrite, 0x003F},
      {"VR_CTL", VR_CTL - kBase, 2, 0x40DB},
      {"PLL_STAT", PLL_STAT - kBase, 2, 0x00A2, Access::ReadOnly},
      {"PLL_LOCKCNT", PLL_LOCKCNT - kBase, 2, 0x0200},
      {"CHIPID", CHIPID - kBase, 4, 0x227C80CB, Access::ReadOnly},
  });
  ctl_ = regs_.find(PLL_CTL - kBase);
  div_ = regs_.find(PLL_DIV - kBase);
  stat_ = regs_.find(PLL_STAT - kBase);
  lockcnt_ = regs_.find(PLL_LOCKCNT - kBase);
  ctl_->on_write = [this](uint32_t old, uint32_t) {
    if (ctl_->get() != old) relock_pending_ = true;
  };
  regs_[VR_CTL - kBase].on_write = [this](uint32_t old, uint32_t v) {
    if (v != old) relock_pending_ = true;
  };
  div_->on_write = [this](uint32_t, uint32_t) { apply(); };
  active_ctl_ = uint16_t(ctl_->get());
  SC_METHOD(relocked);
  sensitive << relock_done_;
  dont_initialize();
  SC_METHOD(release);
  sensitive << wake_release_;
  dont_initialize();
  apply();
}

void Pll::apply() {
  const uint32_t ctl = active_ctl_;
  uint32_t msel = (ctl & PLL_CTL_MSEL_MASK) >> PLL_CTL_MSEL_SHIFT;
  if (msel == 0) msel = 64;
  const double clkin = clkin_.get().hz;
  double vco = (ctl & PLL_CTL_DF ? clkin / 2 : clkin) * msel;
  if (ctl & PLL_CTL_BYPASS) vco = clkin;
  const uint32_t div = div_->get();
  const uint32_t csel = (div & PLL_DIV_CSEL_MASK) >> PLL_DIV_CSEL_SHIFT;
  uint32_t ssel = div & PLL_DIV_SSEL_MASK;
  if (ssel == 0) ssel = 1;  // reserved: the Hardware Reference forbids it
  const double cclk = vco / double(1u << csel);
  double sclk = vco / ssel;
  if (sclk > cclk) sclk = cclk;  // SCLK cannot exceed CCLK
  clocks_.set(clkin, cclk, sclk);
}

void Pll::core_idle() {
  if (!relock_pending_) return;
  relock_pending_ = false;
  stat_->clear_bits(PLL_STAT_PLL_LOCKED);
  // PLL_LOCKCNT counts CLKIN cycles of the relock (docs/timing.md).
  const double seconds = double(lockcnt_->get()) / clkin_.get().hz;
  relock_done_.notify(sc_core::sc_time(seconds, sc_core::SC_SEC));
}

void Pll::relocked() {
  active_ctl_ = uint16_t(ctl_->get());
  stat_->set_bits(PLL_STAT_PLL_LOCKED);
  apply();
  log_info(this, "relocked: CCLK " + std::to_string(clocks_.cclk_hz() / 1e6) + " MHz, SCLK " +
                     std::to_string(clocks_.sclk_hz() / 1e6) + " MHz");
  wakeup_irq.set(true);
  wake_release_.notify(clocks_.sclks(1));
}

void Pll::preset(uint16_t pll_ctl, uint16_t pll_div) {
  ctl_->set(pll_ctl);
  div_->set(pll_div);
  active_ctl_ = pll_ctl;
  relock_pending_ = false;
  apply();
}

void Pll::reset() {
  Peripheral::reset();
  active_ctl_ = uint16_t(ctl_->get());
  relock_pending_ = false;
  apply();
}

}  // namespace orgsim::models
