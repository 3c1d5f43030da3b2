// GP timers: PWM_OUT edges at exact SCLK times, its interrupt at the period
// end, timer 0's PWM measured by timer 1 (WDTH_CAP, PERIOD_CNT = 1) and
// timer 2 (PERIOD_CNT = 0) through an explicit loopback connection, EXT_CLK
// counting those edges, single pulse, disable at the period end, TRUN W1C,
// OUT_DIS and the width error.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include <gtest/gtest.h>

#include <systemc>
#include <utility>
#include <vector>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/sic/sic.h"
#include "orgsim/models/timer/gp_timers.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
using orgsim::test::now_ps;
using orgsim::test::ps;
namespace m = orgsim::models;

namespace {

constexpr uint64_t kSclk = 10000;  // 100 MHz
uint32_t reg(unsigned n, uint32_t off) { return TIMER0_CONFIG + n * TIMER_STRIDE + off; }
// Lets the processes of this instant run (the timer's event, the pin's
// signal update, the capture) before the checks.
void settle() {
  for (int k = 0; k < 3; ++k) wait(SC_ZERO_TIME);
}

TEST(GpTimers, PwmCaptureExtClkSinglePulseAndErrors) {
  // TMR0 -> TMR1 and TMR2 through the board-connection property, TMR0 ->
  // TMR4 by an explicit connection below.
  m::PropertyStore::global().set("timers.wires", "0>1,0>2");
  m::Clocks clocks;
  clocks.set(25e6, 500e6, 100e6);
  m::Router bus("bus");
  MmrInitiator cpu("cpu");
  m::Sic sic("sic", clocks);
  m::GpTimers timers("timers", clocks);
  cpu.socket.bind(bus.target);
  bus.map(sic.socket, sic.base(), sic.size(), "sic");
  bus.map(timers.socket, timers.base(), timers.size(), "timers");
  for (unsigned n = 0; n < 8; ++n) timers.irq[n].connect(&sic, IRQ_TIMER0 + n);
  // The loopback a board would make with the pin multiplexer: TMR0 -> TMR1,
  // TMR2 and TMR4 inputs.
  timers.connect_input(4, timers.pwm_out[0]);

  std::vector<std::pair<uint64_t, bool>> edges0, edges3, edges6, edges7;
  auto monitor = [](sc_signal<bool>& s, std::vector<std::pair<uint64_t, bool>>& log) {
    sc_spawn_options o;
    o.spawn_method();
    o.set_sensitivity(&s.value_changed_event());
    o.dont_initialize();
    sc_spawn([&s, &log] { log.push_back({now_ps(), s.read()}); }, nullptr, &o);
  };
  monitor(timers.pwm_out[0], edges0);
  monitor(timers.pwm_out[3], edges3);
  monitor(timers.pwm_out[6], edges6);
  monitor(timers.pwm_out[7], edges7);

  auto stimulus = [&] {
    const uint32_t pwm = TMODE_PWM_OUT | TIMER_PULSE_HI | TIMER_PERIOD_CNT | TIMER_IRQ_ENA;
    const uint32_t cap = TMODE_WDTH_CAP | TIMER_PULSE_HI | TIMER_IRQ_ENA;
    wait(ps(1000 * kSclk));
    // Captures armed first.
    cpu.write16(reg(1, TIMER_CONFIG), cap | TIMER_PERIOD_CNT);
    cpu.write16(reg(2, TIMER_CONFIG), cap);
    cpu.write16(reg(4, TIMER_CONFIG),
                TMODE_EXT_CLK | TIMER_PULSE_HI | TIMER_IRQ_ENA | TIMER_PERIOD_CNT);
    cpu.write32(reg(4, TIMER_PERIOD), 3);
    cpu.write16(TIMER_ENABLE, 0x16);
    EXPECT_EQ(cpu.read16(TIMER_ENABLE), 0x16u);
    EXPECT_EQ(cpu.read32(TIMER_STATUS),
              TIMER_STATUS_TRUN(1) | TIMER_STATUS_TRUN(2) | TIMER_STATUS_TRUN(4));

    // Timer 0: PWM, period 1000 SCLK (10 us), width 250 (2.5 us).
    cpu.write16(reg(0, TIMER_CONFIG), pwm);
    cpu.write32(reg(0, TIMER_PERIOD), 1000);
    cpu.write32(reg(0, TIMER_WIDTH), 250);
    const uint64_t t0 = now_ps();
    cpu.write16(TIMER_ENABLE, 0x01);
    wait(ps(300 * kSclk));
    EXPECT_EQ(cpu.read32(reg(0, TIMER_COUNTER)), 301u);
    EXPECT_EQ(cpu.read32(reg(1, TIMER_COUNTER)), 300u);  // since the leading edge
    // Timer 2 (PERIOD_CNT = 0) captured the width at the trailing edge.
    EXPECT_EQ(cpu.read32(reg(2, TIMER_WIDTH)), 250u);
    EXPECT_TRUE(sic.isr() & (1u << (IRQ_TIMER0 + 2)));
    EXPECT_FALSE(sic.isr() & (1u << IRQ_TIMER0));
    cpu.write32(TIMER_STATUS, TIMER_STATUS_TIMIL(2));
    EXPECT_FALSE(sic.isr() & (1u << (IRQ_TIMER0 + 2)));
    // The period ends at t0 + 10 us: TIMIL0, and timer 1 captures both.
    wait(ps(t0 + 1000 * kSclk - 1 - now_ps()));
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(0));
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(1));
    wait(ps(1));
    settle();
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(0));
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(1));
    EXPECT_TRUE(sic.isr() & (1u << IRQ_TIMER0));
    EXPECT_EQ(cpu.read32(reg(1, TIMER_PERIOD)), 1000u);
    EXPECT_EQ(cpu.read32(reg(1, TIMER_WIDTH)), 250u);
    EXPECT_EQ(cpu.read32(reg(2, TIMER_PERIOD)), 1000u);
    cpu.write32(TIMER_STATUS, TIMER_STATUS_TIMIL(0) | TIMER_STATUS_TIMIL(1));
    EXPECT_FALSE(sic.isr() & ((1u << IRQ_TIMER0) | (1u << (IRQ_TIMER0 + 1))));
    // EXT_CLK: the third rising edge (t0 + 20 us) interrupts.
    EXPECT_EQ(cpu.read32(reg(4, TIMER_COUNTER)), 2u);
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(4));
    // A new width from the next period on.
    cpu.write32(reg(0, TIMER_WIDTH), 600);
    wait(ps(t0 + 2000 * kSclk - now_ps()));
    settle();
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(4));
    EXPECT_EQ(cpu.read32(reg(4, TIMER_COUNTER)), 0u);
    wait(ps(1000 * kSclk));  // t0 + 30 us: timer 1 measured the 600-cycle period
    settle();
    EXPECT_EQ(cpu.read32(reg(1, TIMER_PERIOD)), 1000u);
    EXPECT_EQ(cpu.read32(reg(1, TIMER_WIDTH)), 600u);
    EXPECT_EQ(cpu.read32(reg(2, TIMER_WIDTH)), 600u);

    // Disable in mid-period: the period completes, then TRUN clears.
    wait(ps(300 * kSclk));
    cpu.write16(TIMER_DISABLE, 0x01);
    EXPECT_EQ(cpu.read16(TIMER_ENABLE) & 1u, 0u);
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TRUN(0));
    wait(ps(t0 + 4000 * kSclk - 1 - now_ps()));
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TRUN(0));
    wait(ps(1));
    settle();
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TRUN(0));
    EXPECT_FALSE(timers.running(0));

    // Single pulse on timer 3: 500 cycles, TIMIL at its end, self-disabled.
    cpu.write16(reg(3, TIMER_CONFIG), TMODE_PWM_OUT | TIMER_PULSE_HI | TIMER_IRQ_ENA);
    cpu.write32(reg(3, TIMER_WIDTH), 500);
    const uint64_t t3 = now_ps();
    cpu.write16(TIMER_ENABLE, 0x08);
    wait(ps(500 * kSclk));
    settle();
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(3));
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TRUN(3));
    EXPECT_EQ(cpu.read16(TIMER_ENABLE) & 0x08u, 0u);

    // Width error: WIDTH >= PERIOD sets TOVF_ERR and ERR_TYP = 11.
    cpu.write16(reg(5, TIMER_CONFIG), pwm);
    cpu.write32(reg(5, TIMER_PERIOD), 100);
    cpu.write32(reg(5, TIMER_WIDTH), 100);
    cpu.write16(TIMER_ENABLE, 0x20);
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TOVF(5));
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TRUN(5));
    EXPECT_EQ(cpu.read16(reg(5, TIMER_CONFIG)) & TIMER_ERR_TYP_MASK, 0xC000u);
    EXPECT_TRUE(sic.isr() & (1u << (IRQ_TIMER0 + 5)));
    cpu.write32(TIMER_STATUS, TIMER_STATUS_TOVF(5));
    EXPECT_FALSE(sic.isr() & (1u << (IRQ_TIMER0 + 5)));

    // OUT_DIS: timer 6 runs and interrupts, its pin stays low; TRUN W1C
    // stops it at once.
    cpu.write16(reg(6, TIMER_CONFIG), pwm | TIMER_OUT_DIS);
    cpu.write32(reg(6, TIMER_PERIOD), 100);
    cpu.write32(reg(6, TIMER_WIDTH), 50);
    cpu.write16(TIMER_ENABLE, 0x40);
    wait(ps(100 * kSclk));
    settle();
    EXPECT_TRUE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(6));
    cpu.write32(TIMER_STATUS, TIMER_STATUS_TRUN(6) | TIMER_STATUS_TIMIL(6));
    EXPECT_FALSE(timers.running(6));
    wait(ps(1000 * kSclk));
    EXPECT_FALSE(cpu.read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(6));

    // A decoupled initiator ahead of the kernel (a core within its quantum)
    // sees timer 7's period end and COUNTER on its own clock; the pin still
    // changes at the exact kernel times.
    cpu.write16(reg(7, TIMER_CONFIG), pwm);
    cpu.write32(reg(7, TIMER_PERIOD), 100);
    cpu.write32(reg(7, TIMER_WIDTH), 50);
    const uint64_t t7 = now_ps();
    cpu.write16(TIMER_ENABLE, 0x80);
    EXPECT_FALSE(cpu.read32(TIMER_STATUS, ps(100 * kSclk - 1)) & TIMER_STATUS_TIMIL(7));
    EXPECT_TRUE(cpu.read32(TIMER_STATUS, ps(100 * kSclk)) & TIMER_STATUS_TIMIL(7));
    EXPECT_EQ(cpu.read32(reg(7, TIMER_COUNTER), ps(160 * kSclk)), 61u);
    EXPECT_TRUE(edges7.empty());  // the kernel is still at t7
    wait(ps(170 * kSclk));
    cpu.write32(TIMER_STATUS, TIMER_STATUS_TRUN(7) | TIMER_STATUS_TIMIL(7));
    settle();
    const std::vector<std::pair<uint64_t, bool>> expect7 = {
        {t7, true},
        {t7 + 50 * kSclk, false},
        {t7 + 100 * kSclk, true},
        {t7 + 150 * kSclk, false},
    };
    EXPECT_EQ(edges7, expect7);

    // Every edge of timer 0 at its exact time.
    const std::vector<std::pair<uint64_t, bool>> expect0 = {
        {t0, true},
        {t0 + 250 * kSclk, false},
        {t0 + 1000 * kSclk, true},
        {t0 + 1250 * kSclk, false},
        {t0 + 2000 * kSclk, true},
        {t0 + 2600 * kSclk, false},
        {t0 + 3000 * kSclk, true},
        {t0 + 3600 * kSclk, false},
    };
    EXPECT_EQ(edges0, expect0);
    const std::vector<std::pair<uint64_t, bool>> expect3 = {{t3, true}, {t3 + 500 * kSclk, false}};
    EXPECT_EQ(edges3, expect3);
    EXPECT_TRUE(edges6.empty());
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
