// Watchdog: WDOG_STAT counting down at SCLK, expiry at the exact SCLK count
// with WDRO and the chosen event (GP interrupt on SIC input 31, NMI and
// reset hooks, none), reload by a STAT write, CNT locked while enabled,
// disable with WDEN = 0xAD freezing the count.
#include <gtest/gtest.h>

#include <systemc>
#include <vector>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/sic/sic.h"
#include "orgsim/models/wdog/watchdog.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
using orgsim::test::now_ps;
using orgsim::test::ps;
namespace m = orgsim::models;

namespace {

constexpr uint64_t kSclk = 10000;  // 100 MHz

TEST(Watchdog, CountdownExpiryEventsReloadAndDisable) {
  m::Clocks clocks;
  clocks.set(25e6, 500e6, 100e6);
  m::Router bus("bus");
  MmrInitiator cpu("cpu");
  m::Sic sic("sic", clocks);
  m::Watchdog wdog("wdog", clocks);
  cpu.socket.bind(bus.target);
  bus.map(sic.socket, sic.base(), sic.size(), "sic");
  bus.map(wdog.socket, wdog.base(), wdog.size(), "wdog");
  wdog.irq.connect(&sic, IRQ_WATCHDOG);
  std::vector<uint64_t> nmis, resets;
  wdog.on_nmi = [&] { nmis.push_back(now_ps()); };
  wdog.on_reset = [&] { resets.push_back(now_ps()); };

  auto stimulus = [&] {
    EXPECT_EQ(cpu.read16(WDOG_CTL), WDOG_DISABLE);
    EXPECT_EQ(cpu.read32(WDOG_STAT), 0u);
    wait(ps(100 * kSclk));
    // GP interrupt after 1000 SCLK cycles.
    cpu.write32(WDOG_CNT, 1000);
    EXPECT_EQ(cpu.read32(WDOG_STAT), 1000u);  // a CNT write preloads STAT
    const uint64_t t0 = now_ps();
    cpu.write16(WDOG_CTL, WDOG_WDEV_GPI);  // WDEN = 0x00: enabled
    EXPECT_TRUE(wdog.enabled());
    wait(ps(250 * kSclk));
    EXPECT_EQ(cpu.read32(WDOG_STAT), 750u);
    cpu.write32(WDOG_CNT, 5);  // locked while enabled
    EXPECT_EQ(cpu.read32(WDOG_CNT), 1000u);
    wait(ps(t0 + 1000 * kSclk - 1 - now_ps()));
    EXPECT_EQ(cpu.read16(WDOG_CTL) & WDOG_WDRO, 0u);
    EXPECT_EQ(cpu.read32(WDOG_STAT), 1u);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(WDOG_CTL) & WDOG_WDRO, WDOG_WDRO);
    EXPECT_EQ(cpu.read32(WDOG_STAT), 0u);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_WATCHDOG));
    cpu.write16(WDOG_CTL, WDOG_WDEV_GPI | WDOG_WDRO);  // W1C
    EXPECT_FALSE(sic.isr() & (1u << IRQ_WATCHDOG));

    // A STAT write reloads from CNT: the expiry moves.
    cpu.write32(WDOG_STAT, 0);
    EXPECT_EQ(cpu.read32(WDOG_STAT), 1000u);
    wait(ps(600 * kSclk));
    const uint64_t t1 = now_ps();
    cpu.write32(WDOG_STAT, 0);
    EXPECT_EQ(wdog.expiry_time().value(), t1 + 1000 * kSclk);
    // Disabling freezes the count.
    wait(ps(400 * kSclk));
    cpu.write16(WDOG_CTL, WDOG_DISABLE);
    wait(ps(2000 * kSclk));
    EXPECT_EQ(cpu.read32(WDOG_STAT), 600u);
    EXPECT_EQ(wdog.expiries(), 1u);

    // NMI: the hook at the exact time.
    cpu.write32(WDOG_CNT, 300);
    const uint64_t t2 = now_ps();
    cpu.write16(WDOG_CTL, WDOG_WDEV_NMI);
    wait(ps(300 * kSclk));
    cpu.read16(WDOG_CTL);  // the access brings the model to this instant
    ASSERT_EQ(nmis.size(), 1u);
    EXPECT_EQ(nmis[0], t2 + 300 * kSclk);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_WATCHDOG));  // no GP interrupt
    cpu.write16(WDOG_CTL, WDOG_DISABLE | WDOG_WDRO);

    // Reset: the hook the module ends the run with.
    cpu.write32(WDOG_CNT, 50);
    const uint64_t t3 = now_ps();
    cpu.write16(WDOG_CTL, WDOG_WDEV_RESET);
    wait(ps(50 * kSclk));
    cpu.read16(WDOG_CTL);
    ASSERT_EQ(resets.size(), 1u);
    EXPECT_EQ(resets[0], t3 + 50 * kSclk);
    cpu.write16(WDOG_CTL, WDOG_DISABLE | WDOG_WDRO);

    // None: only WDRO.
    cpu.write32(WDOG_CNT, 10);
    cpu.write16(WDOG_CTL, WDOG_WDEV_NONE);
    wait(ps(10 * kSclk));
    EXPECT_EQ(cpu.read16(WDOG_CTL) & WDOG_WDRO, WDOG_WDRO);
    EXPECT_EQ(wdog.expiries(), 4u);
    EXPECT_EQ(nmis.size() + resets.size(), 2u);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_WATCHDOG));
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
