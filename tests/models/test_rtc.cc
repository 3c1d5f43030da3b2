// RTC: posted writes (WRITE_PENDING until the next RTC tick, then
// WRITE_COMPLETE) with the prescaler off (a tick per 32.768 kHz clock) and
// on (1 Hz), RTC_STAT's second/minute/hour/day roll-over with its flags,
// the per-second interrupt on the SIC, the alarms and the stopwatch, each at
// its exact simulated time.
#include <gtest/gtest.h>

#include <systemc>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/rtc/rtc.h"
#include "orgsim/models/sic/sic.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
using orgsim::test::now_ps;
using orgsim::test::ps;
namespace m = orgsim::models;

namespace {

constexpr uint64_t kSecond = 1000000000000ull;
// First RTC clock edge: ceil(1e12 / 32768) ps.
constexpr uint64_t kFirstClock = 30517579;

uint32_t pack(uint32_t d, uint32_t h, uint32_t mi, uint32_t s) {
  return d << RTC_DAYS_SHIFT | h << RTC_HOURS_SHIFT | mi << RTC_MINUTES_SHIFT | s;
}

TEST(Rtc, PostedWritesTicksFlagsAlarmAndStopwatch) {
  m::Clocks clocks;
  clocks.set(25e6, 500e6, 100e6);
  m::Router bus("bus");
  MmrInitiator cpu("cpu");
  m::Sic sic("sic", clocks);
  m::Rtc rtc("rtc", clocks);
  cpu.socket.bind(bus.target);
  bus.map(sic.socket, sic.base(), sic.size(), "sic");
  bus.map(rtc.socket, rtc.base(), rtc.size(), "rtc");
  rtc.irq.connect(&sic, IRQ_RTC);
  const uint32_t all_events = 0x807F;

  auto stimulus = [&] {
    EXPECT_EQ(rtc.clock_time(1).value(), kFirstClock);
    EXPECT_EQ(rtc.clock_time(32768).value(), kSecond);
    // Prescaler off after reset: the write completes at the next RTC clock.
    cpu.write16(RTC_PREN, RTC_PREN_EN);
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_PENDING);
    EXPECT_EQ(cpu.read16(RTC_PREN), 0u);  // the RTC domain's value until then
    wait(ps(kFirstClock - 1));
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_PENDING);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_COMPLETE | RTC_SECOND_EVENT);
    EXPECT_EQ(cpu.read16(RTC_PREN), RTC_PREN_EN);
    EXPECT_EQ(cpu.read32(RTC_STAT), 1u);  // that clock was a tick of its own
    cpu.write16(RTC_ISTAT, all_events);
    EXPECT_EQ(cpu.read16(RTC_ISTAT), 0u);

    // Set the time, the alarm and the per-second interrupt: all posted to
    // the 1 Hz tick at t = 1 s.
    wait(ps(100000000 - now_ps()));
    cpu.write32(RTC_STAT, pack(5, 23, 59, 58));
    cpu.write32(RTC_ALARM, pack(6, 0, 0, 2));
    cpu.write16(RTC_ICTL, RTC_SECOND_EVENT);
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_PENDING);
    wait(ps(kSecond - 1 - now_ps()));
    EXPECT_EQ(cpu.read32(RTC_STAT), 1u);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_RTC));
    wait(ps(1));
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_COMPLETE | RTC_SECOND_EVENT);
    EXPECT_EQ(cpu.read32(RTC_STAT), pack(5, 23, 59, 58));
    EXPECT_EQ(cpu.read16(RTC_ICTL), RTC_SECOND_EVENT);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_RTC));
    cpu.write16(RTC_ISTAT, all_events);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_RTC));

    // Stopwatch of 3 s, written at 1.5 s: loaded at 2 s, zero at 5 s.
    wait(ps(kSecond / 2));
    cpu.write16(RTC_SWCNT, 3);
    wait(ps(2 * kSecond - 1 - now_ps()));
    EXPECT_FALSE(sic.isr() & (1u << IRQ_RTC));
    wait(ps(1));
    EXPECT_EQ(cpu.read16(RTC_ISTAT), RTC_WRITE_COMPLETE | RTC_SECOND_EVENT);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_RTC));
    EXPECT_EQ(cpu.read32(RTC_STAT), pack(5, 23, 59, 59));
    EXPECT_EQ(cpu.read16(RTC_SWCNT), 3u);
    cpu.write16(RTC_ISTAT, all_events);

    // 3 s: midnight of day 6, with the minute, hour and day flags.
    wait(ps(3 * kSecond - now_ps()));
    EXPECT_EQ(cpu.read32(RTC_STAT), pack(6, 0, 0, 0));
    EXPECT_EQ(cpu.read16(RTC_ISTAT),
              RTC_SECOND_EVENT | RTC_MINUTE_EVENT | RTC_HOUR_EVENT | RTC_DAY_EVENT);
    EXPECT_EQ(cpu.read16(RTC_SWCNT), 2u);
    cpu.write16(RTC_ISTAT, all_events);

    // 5 s: the alarm (daily and day alarm) and the stopwatch, together.
    wait(ps(5 * kSecond - 1 - now_ps()));
    EXPECT_EQ(cpu.read16(RTC_ISTAT) & (RTC_ALARM_EVENT | RTC_DAY_ALARM | RTC_STOPWATCH), 0u);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(RTC_ISTAT) & (RTC_ALARM_EVENT | RTC_DAY_ALARM | RTC_STOPWATCH),
              uint32_t(RTC_ALARM_EVENT | RTC_DAY_ALARM | RTC_STOPWATCH));
    EXPECT_EQ(cpu.read32(RTC_STAT), pack(6, 0, 0, 2));
    EXPECT_EQ(cpu.read16(RTC_SWCNT), 0u);
    // 32-bit access to a 16-bit register: bus error.
    uint32_t v = 0;
    EXPECT_EQ(cpu.access(false, RTC_ICTL, &v, 4), tlm::TLM_BURST_ERROR_RESPONSE);
    sc_stop();
  };
  sc_spawn(stimulus);
  sc_start();
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
