#include "orgsim/models/rtc/rtc.h"

#include <cmath>
#include <stdexcept>

#include "orgsim/bf537.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBase = RTC_STAT;
// Posted-write bits.
constexpr uint32_t kStat = 1, kSwcnt = 2, kAlarm = 4, kIctl = 8, kPren = 16;
// ISTAT flags that are W1C events (b6:0 and WRITE_COMPLETE).
constexpr uint16_t kEvents = 0x007F | RTC_WRITE_COMPLETE;

uint32_t secs_of(uint32_t v) { return v & RTC_SECONDS_MASK; }
uint32_t mins_of(uint32_t v) { return (v >> RTC_MINUTES_SHIFT) & 0x3F; }
uint32_t hours_of(uint32_t v) { return (v >> RTC_HOURS_SHIFT) & 0x1F; }
uint32_t days_of(uint32_t v) { return v >> RTC_DAYS_SHIFT; }
uint32_t pack(uint32_t d, uint32_t h, uint32_t m, uint32_t s) {
  return d << RTC_DAYS_SHIFT | h << RTC_HOURS_SHIFT | m << RTC_MINUTES_SHIFT | s;
}
}  // namespace

// Register map: ADSP-BF537 Hardware Reference, "Real-Time Clock" (RTC_STAT
// and RTC_ALARM 32 bits, the others 16; the RTC is not reset with the core
// (its own supply): the model starts at 0).
Rtc::Rtc(sc_core::sc_module_name name, Clocks& clocks)
    : Peripheral(name, kBase, 0x18, clocks),
      rtc_clock_(this, "clock", Frequency{32768}, "RTC crystal (32.768 kHz)") {
  const double hz = rtc_clock_.get().hz;
  if (hz < 1 || hz != std::floor(hz)) {
    throw std::invalid_argument(rtc_clock_.key() + ": a whole number of Hz is required");
  }
  hz_ = uint64_t(hz);
  regs_.add({
      {"RTC_STAT", RTC_STAT - kBase, 4, 0},
      {"RTC_ICTL", RTC_ICTL - kBase, 2, 0, Access::ReadWrite, 0x807F},
      {"RTC_ISTAT", RTC_ISTAT - kBase, 2, 0, Access::W1C, kEvents},
      {"RTC_SWCNT", RTC_SWCNT - kBase, 2, 0},
      {"RTC_ALARM", RTC_ALARM - kBase, 4, 0},
      {"RTC_PREN", RTC_PREN - kBase, 2, 0, Access::ReadWrite, RTC_PREN_EN},
  });
  regs_[RTC_STAT - kBase].on_read = [this] { return synced(now()).stat; };
  regs_[RTC_STAT - kBase].on_raw_write = [this](uint32_t v) { post(kStat, v); };
  regs_[RTC_ALARM - kBase].on_read = [this] { return synced(now()).alarm; };
  regs_[RTC_ALARM - kBase].on_raw_write = [this](uint32_t v) { post(kAlarm, v); };
  regs_[RTC_SWCNT - kBase].on_read = [this] { return uint32_t(synced(now()).swcnt); };
  regs_[RTC_SWCNT - kBase].on_raw_write = [this](uint32_t v) { post(kSwcnt, v); };
  regs_[RTC_ICTL - kBase].on_read = [this] { return uint32_t(synced(now()).ictl); };
  regs_[RTC_ICTL - kBase].on_raw_write = [this](uint32_t v) { post(kIctl, v & 0x807F); };
  regs_[RTC_PREN - kBase].on_read = [this] { return uint32_t(synced(now()).pren); };
  regs_[RTC_PREN - kBase].on_raw_write = [this](uint32_t v) { post(kPren, v & RTC_PREN_EN); };
  regs_[RTC_ISTAT - kBase].on_read = [this] {
    advance(now());
    return uint32_t(istat_ | (pending_ ? RTC_WRITE_PENDING : 0));
  };
  regs_[RTC_ISTAT - kBase].on_raw_write = [this](uint32_t v) {
    advance(now());
    istat_ &= uint16_t(~(v & kEvents));
    update_irq();
  };
  SC_METHOD(on_event);
  sensitive << event_;
  dont_initialize();
}

sc_core::sc_time Rtc::clock_time(uint64_t n) const {
  // ceil(n * 1e12 / hz) picoseconds: the first kernel instant at or after
  // the edge.
  const unsigned __int128 num = (unsigned __int128)n * 1000000000000ull;
  const uint64_t ps = uint64_t((num + hz_ - 1) / hz_);
  return sc_core::sc_time::from_value(ps);
}

uint64_t Rtc::next_tick_clock() const {
  const uint64_t cpt = clocks_per_tick();
  return (processed_clock_ / cpt + 1) * cpt;
}

void Rtc::advance(const sc_core::sc_time& t) {
  for (;;) {
    const uint64_t m = next_tick_clock();
    if (clock_time(m) > t) break;
    processed_clock_ = m;
    tick();
  }
  update_irq();
}

void Rtc::tick() {
  // One second (or one RTC clock with the prescaler off) of the counter.
  uint32_t s = secs_of(cur_.stat) + 1, m = mins_of(cur_.stat), h = hours_of(cur_.stat),
           d = days_of(cur_.stat);
  istat_ |= RTC_SECOND_EVENT;
  if (s >= 60) {
    s = 0;
    ++m;
    istat_ |= RTC_MINUTE_EVENT;
    if (m >= 60) {
      m = 0;
      ++h;
      istat_ |= RTC_HOUR_EVENT;
      if (h >= 24) {
        h = 0;
        d = (d + 1) & 0x7FFF;
        istat_ |= RTC_DAY_EVENT;
      }
    }
  }
  cur_.stat = pack(d, h, m, s);
  if (cur_.swcnt > 0 && --cur_.swcnt == 0) istat_ |= RTC_STOPWATCH;
  // Posted writes reach the RTC domain at the tick.
  if (pending_) {
    if (pending_ & kStat) cur_.stat = posted_.stat;
    if (pending_ & kSwcnt) cur_.swcnt = posted_.swcnt;
    if (pending_ & kAlarm) cur_.alarm = posted_.alarm;
    if (pending_ & kIctl) cur_.ictl = posted_.ictl;
    if (pending_ & kPren) cur_.pren = posted_.pren;
    pending_ = 0;
    istat_ |= RTC_WRITE_COMPLETE;
  }
  const uint32_t hms_mask = (1u << RTC_DAYS_SHIFT) - 1;
  if ((cur_.stat & hms_mask) == (cur_.alarm & hms_mask)) istat_ |= RTC_ALARM_EVENT;
  if (cur_.stat == cur_.alarm) istat_ |= RTC_DAY_ALARM;
}

void Rtc::post(uint32_t bit, uint32_t value) {
  advance(now());
  switch (bit) {
    case kStat: posted_.stat = value; break;
    case kSwcnt: posted_.swcnt = uint16_t(value); break;
    case kAlarm: posted_.alarm = value; break;
    case kIctl: posted_.ictl = uint16_t(value); break;
    case kPren: posted_.pren = uint16_t(value); break;
  }
  pending_ |= bit;
  schedule();
}

void Rtc::update_irq() {
  irq.set((istat_ & cur_.ictl & kEvents) != 0);
  regs_[RTC_STAT - kBase].set(cur_.stat);  // stored values follow, for debuggers
  regs_[RTC_ISTAT - kBase].set(istat_ | (pending_ ? RTC_WRITE_PENDING : 0));
}

// Only ticks that can raise an enabled interrupt or complete a write need
// an event; the others are counted when somebody looks.
void Rtc::schedule() {
  if (!pending_ && !(cur_.ictl & kEvents)) return;
  const sc_core::sc_time at = clock_time(next_tick_clock());
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  event_.notify(at > stamp ? at - stamp : sc_core::SC_ZERO_TIME);
}

void Rtc::on_event() {
  advance(sc_core::sc_time_stamp());
  schedule();
}

void Rtc::reset() {
  // The RTC keeps running through a processor reset (its own power domain);
  // only a model reset starts it again from 0.
  Peripheral::reset();
  cur_ = State{};
  posted_ = State{};
  pending_ = 0;
  istat_ = 0;
  processed_clock_ = 0;
  update_irq();
}

}  // namespace orgsim::models
