// The watchdog's events on a whole Bf537Module: NMI reaches the core (IVG 2
// latched or taken) and the reset event ends the run with
// kWatchdogResetExit, each at the expiry time. The core runs the NOPs of
// the zeroed SDRAM meanwhile.
#include <gtest/gtest.h>

#include <systemc>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
using orgsim::test::now_ps;
using orgsim::test::ps;
namespace m = orgsim::models;

namespace {

constexpr uint64_t kSclk = 10000;  // 100 MHz after the preset

void settle() {
  for (int k = 0; k < 3; ++k) wait(SC_ZERO_TIME);
}

TEST(WatchdogModule, NmiReachesTheCoreAndResetEndsTheRun) {
  m::PropertyStore::global().set("module.uart0.backend", "none");
  m::Bf537Module module("module");
  MmrInitiator cpu("cpu");
  cpu.socket.bind(module.bus.target);
  module.pll.preset(20 << 9, 0x0005);  // CCLK 500 MHz, SCLK 100 MHz
  uint64_t reset_at = 0;
  auto module_reset = module.wdog.on_reset;
  module.wdog.on_reset = [&] {
    reset_at = now_ps();
    module_reset();
  };

  auto stimulus = [&] {
    wait(ps(100 * kSclk));
    cpu.write32(WDOG_CNT, 2000);
    const uint64_t t0 = now_ps();
    cpu.write16(WDOG_CTL, WDOG_WDEV_NMI);
    wait(ps(2000 * kSclk - 1));
    EXPECT_EQ((module.core.cpu().ilat | module.core.cpu().ipend) & 4u, 0u);
    wait(ps(1));
    settle();
    EXPECT_EQ(module.wdog.expiries(), 1u);
    EXPECT_EQ(now_ps(), t0 + 2000 * kSclk);
    // The core, up to a quantum (1 us) ahead, takes it at its next chunk.
    wait(sc_time(2, SC_US));
    EXPECT_NE((module.core.cpu().ilat | module.core.cpu().ipend) & 4u, 0u);
    EXPECT_FALSE(module.core.finished());

    cpu.write16(WDOG_CTL, WDOG_DISABLE | WDOG_WDRO);
    cpu.write32(WDOG_CNT, 500);
    const uint64_t t1 = now_ps();
    cpu.write16(WDOG_CTL, WDOG_WDEV_RESET);
    wait(module.core.finished_event());
    EXPECT_EQ(reset_at, t1 + 500 * kSclk);
    EXPECT_TRUE(module.core.finished());
    EXPECT_EQ(module.core.exit_code(), m::Bf537Module::kWatchdogResetExit);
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
