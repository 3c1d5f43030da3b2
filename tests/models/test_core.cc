// The core wrapper on a whole BF537 module: IDLE woken by the core timer
// (idle cycles counted, not stepped), a system MMR error turned into a
// hardware-error interrupt, the PLL relock sequence (IDLE until the PLL
// wakes the core, CCLK halved afterwards), and the end of the program at the
// core's own simulated time. Programs are assembled with bfin-elf-as.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "isa/asm_harness.h"
#include "orgsim/bf537.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using orgsim::models::Bf537Module;

namespace {

// Leaves the reset level for IVG15 with interrupts enabled, as start-up
// code does; `main` follows.
const char* const kPrologue = R"(
        .text
        .global _start
_start:
        SP.H = 0xFFB0; SP.L = 0x0F00;
        P0.H = 0xFFE0; P0.L = 0x203C;      /* EVT15 */
        R0.H = main; R0.L = main;
        [P0] = R0;
        R0.H = 0; R0.L = 0x8000;           /* IMASK: IVG15 */
        STI R0;
        RAISE 15;
        P0.H = spin; P0.L = spin;
        RETI = P0;
        RTI;
spin:   JUMP spin;
main:   [--SP] = RETI;                     /* nesting on: IVG < 15 may interrupt */
)";

// Ends the run with the exit code in R0 (the simulation-control block).
const char* const kExit = R"(
exit:   P5.H = 0xFFC0; P5.L = 0x7F08;
        [P5] = R0;
        JUMP exit;
)";

std::unique_ptr<Bf537Module> make(const std::string& name, const std::string& body) {
  auto m = std::make_unique<Bf537Module>(name.c_str());
  const std::string source = std::string(kPrologue) + body + kExit;
  const std::vector<uint8_t> code = orgsim::test::assemble(source, BF537_L1_CODE);
  EXPECT_TRUE(m->debug_write(BF537_L1_CODE, code.data(), uint32_t(code.size())));
  m->pll.preset(20 << PLL_CTL_MSEL_SHIFT, 0x0005);  // 500 MHz / 100 MHz
  m->core.cpu().set_environment(orgsim::isa::Environment::Operating);
  m->core.cpu().reset(BF537_L1_CODE);
  return m;
}

TEST(Core, IdleTimerMmrErrorPllRelock) {
  // 1. Core timer: TPERIOD 10000 cycles, auto-reload; main idles three times
  //    and exits with the number of ticks its handler counted.
  auto timer = make("timer", R"(
        P0.H = 0xFFE0; P0.L = 0x2018;      /* EVT6 */
        R0.H = tick; R0.L = tick;
        [P0] = R0;
        R7 = 0;
        P0.H = 0xFFE0; P0.L = 0x3004;      /* TPERIOD */
        R0.H = 0; R0.L = 10000;
        [P0] = R0;
        P0.L = 0x300C; [P0] = R0;          /* TCOUNT */
        P0.L = 0x3008; R0 = 0; [P0] = R0;  /* TSCALE 0: one count per cycle */
        P0.L = 0x3000; R0 = 7; [P0] = R0;  /* TCNTL: TMPWR | TMREN | TAUTORLD */
        P0.H = 0xFFE0; P0.L = 0x2104;      /* IMASK */
        R0 = [P0]; BITSET(R0, 6); [P0] = R0;
wait:   IDLE;
        R0 = 3;
        CC = R7 < R0;
        IF CC JUMP wait;
        R0 = R7;
        JUMP exit;
tick:   R7 += 1;
        RTI;
)");
  // 2. A 16-bit write to the 32-bit SIC_IMASK: a system MMR error, taken as a
  //    hardware error (IVG5); the handler exits with HWERRCAUSE.
  auto mmr = make("mmr", R"(
        P0.H = 0xFFE0; P0.L = 0x2014;      /* EVT5 */
        R0.H = hwerr; R0.L = hwerr;
        [P0] = R0;
        P0.H = 0xFFE0; P0.L = 0x2104;      /* IMASK */
        R0 = [P0]; BITSET(R0, 5); [P0] = R0;
        P1.H = 0xFFC0; P1.L = 0x010C;      /* SIC_IMASK */
        R1 = 0;
        W[P1] = R1;
        NOP; NOP; NOP; NOP;
        R0 = 99;                            /* not reached when the error is taken */
        JUMP exit;
hwerr:  R0 = SEQSTAT;
        R0 >>= 14;
        R1 = 0x1F;
        R0 = R0 & R1;
        JUMP exit;
)");
  // 3. PLL: MSEL 20 -> 10 through the relock sequence (SIC_IWR = PLL wake-up
  //    only, interrupts off, IDLE); exits with 1 after the wake-up.
  auto pll = make("pll", R"(
        P0.H = 0xFFC0; P0.L = 0x0124;      /* SIC_IWR */
        R0 = 1; [P0] = R0;
        CLI R2;
        P0.L = 0x0000;                      /* PLL_CTL */
        R0 = 0x1400;
        W[P0] = R0;
        IDLE;
        STI R2;
        R0 = 1;
        JUMP exit;
)");

  sc_start(sc_time(1, SC_MS));

  ASSERT_TRUE(timer->core.finished());
  EXPECT_EQ(timer->core.exit_code(), 3);
  // Three expiries at 10000-cycle intervals from the TCNTL write: the run
  // ends a few instructions after the third, 30000 cycles (60 us) on; the
  // core slept through almost all of it.
  const orgsim::models::CoreUsage tu = timer->core.usage();
  EXPECT_GE(tu.busy_cycles + tu.idle_cycles, 30000u);
  EXPECT_LT(tu.busy_cycles + tu.idle_cycles, 30000u + 200u);
  EXPECT_GT(tu.idle_cycles, 29000u);
  EXPECT_EQ(timer->core.cpu().stats().cycles, tu.busy_cycles + tu.idle_cycles);

  ASSERT_TRUE(mmr->core.finished());
  EXPECT_EQ(mmr->core.exit_code(), 0x02);  // HWERRCAUSE: system MMR error
  EXPECT_EQ(mmr->core.mmr_errors(), 1u);
  EXPECT_EQ(mmr->sic.registers()[SIC_IMASK - SWRST].get(), 0u);  // the write had no effect

  ASSERT_TRUE(pll->core.finished());
  EXPECT_EQ(pll->core.exit_code(), 1);
  EXPECT_DOUBLE_EQ(pll->clocks.cclk_hz(), 250e6);
  EXPECT_DOUBLE_EQ(pll->clocks.sclk_hz(), 50e6);
  // The relock takes PLL_LOCKCNT (0x200) CLKIN cycles at 25 MHz: 20.48 us,
  // slept at 500 MHz: 10240 idle cycles.
  EXPECT_EQ(pll->core.usage().idle_cycles, 10240u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
