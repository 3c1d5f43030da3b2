#include "orgsim/models/wdog/watchdog.h"

#include "orgsim/bf537.h"
#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = WDOG_CTL;
constexpr uint32_t kCtlBits = WDOG_WDEV_MASK | WDOG_WDEN_MASK;
}  // namespace

// Register map: ADSP-BF537 Hardware Reference, "Watchdog Timer" (WDOG_CTL
// 16 bits, reset 0x0AD0: disabled, WDEV = reset; WDOG_CNT and WDOG_STAT 32
// bits, reset 0). CNT writes while enabled are ignored and a CNT write
// preloads STAT, as the GNU simulator's dv-bfin_wdog.c also models.
Watchdog::Watchdog(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, 0x0C, clocks) {
  regs_.add({
      {"WDOG_CTL", WDOG_CTL - kBase, 2, WDOG_DISABLE},
      {"WDOG_CNT", WDOG_CNT - kBase, 4, 0},
      {"WDOG_STAT", WDOG_STAT - kBase, 4, 0},
  });
  ctl_ = regs_.find(WDOG_CTL - kBase);
  cnt_ = regs_.find(WDOG_CNT - kBase);
  stat_ = regs_.find(WDOG_STAT - kBase);
  ctl_->on_read = [this] {
    advance(now());
    return ctl_->get();
  };
  ctl_->on_raw_write = [this](uint32_t v) {
    const sc_core::sc_time t = now();
    advance(t);
    const bool was = enabled();
    uint32_t wdro = ctl_->get() & WDOG_WDRO;
    if (v & WDOG_WDRO) wdro = 0;  // W1C
    ctl_->set((v & kCtlBits) | wdro);
    if (!was && enabled()) start(t, stat_->get());
    if (was && !enabled()) freeze(t);
    update_irq();
  };
  cnt_->on_raw_write = [this](uint32_t v) {
    if (enabled()) return;  // locked while the watchdog runs
    cnt_->set(v);
    stat_->set(v);
  };
  stat_->on_read = [this] {
    advance(now());
    return count_at(now());
  };
  stat_->on_raw_write = [this](uint32_t) {
    const sc_core::sc_time t = now();
    advance(t);
    if (enabled()) start(t, cnt_->get());  // any write reloads from WDOG_CNT
  };
  SC_METHOD(on_event);
  sensitive << event_;
  dont_initialize();
}

bool Watchdog::enabled() const { return (ctl_->get() & WDOG_WDEN_MASK) != WDOG_DISABLE; }

uint32_t Watchdog::count_at(const sc_core::sc_time& t) const {
  if (!counting_) return stat_->get();
  const uint64_t gone = t > start_ ? (t - start_).value() / clocks_.sclk_period().value() : 0;
  return gone >= start_count_ ? 0 : uint32_t(start_count_ - gone);
}

void Watchdog::start(const sc_core::sc_time& t, uint32_t from) {
  counting_ = true;
  start_ = t;
  start_count_ = from;
  expiry_ = t + clocks_.sclks(from);
  stat_->set(from);
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  event_.notify(expiry_ > stamp ? expiry_ - stamp : sc_core::SC_ZERO_TIME);
}

void Watchdog::freeze(const sc_core::sc_time& t) {
  stat_->set(count_at(t));
  counting_ = false;
}

void Watchdog::advance(const sc_core::sc_time& t) {
  if (counting_ && t >= expiry_) expire();
}

void Watchdog::expire() {
  counting_ = false;
  stat_->set(0);
  ctl_->set_bits(WDOG_WDRO);
  ++expiries_;
  switch (ctl_->get() & WDOG_WDEV_MASK) {
    case WDOG_WDEV_RESET:
      log(LogLevel::Error, this, "expired: watchdog reset");
      if (on_reset) on_reset();
      break;
    case WDOG_WDEV_NMI:
      log_info(this, "expired: NMI");
      if (on_nmi) on_nmi();
      break;
    case WDOG_WDEV_GPI: log_info(this, "expired: general-purpose interrupt"); break;
    default: break;  // WDEV = none: only WDRO
  }
  update_irq();
}

void Watchdog::update_irq() {
  irq.set((ctl_->get() & WDOG_WDRO) && (ctl_->get() & WDOG_WDEV_MASK) == WDOG_WDEV_GPI);
}

void Watchdog::on_event() {
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  advance(stamp);
  if (counting_) event_.notify(expiry_ > stamp ? expiry_ - stamp : sc_core::SC_ZERO_TIME);
}

void Watchdog::reset() {
  Peripheral::reset();
  counting_ = false;
  update_irq();
}

}  // namespace orgsim::models
