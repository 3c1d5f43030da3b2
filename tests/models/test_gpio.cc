// GPIO ports F/G/H and the port control block on a whole Bf537Module:
// data/clear/set/toggle, direction, the output listeners, PORTx_FER taking a
// pin from the GPIO, level inputs with POLAR, edge latches (one edge and
// BOTH), interrupts A/B on their shared SIC inputs, and the flash page pin
// PF4 moving the flash window and the core's DMI to the upper 2 MB.
#include <gtest/gtest.h>

#include <systemc>
#include <utility>
#include <vector>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
namespace m = orgsim::models;

namespace {

constexpr uint32_t G = PORTGIO_BASE;

void settle() {
  for (int k = 0; k < 3; ++k) wait(SC_ZERO_TIME);
}

TEST(Gpio, PortsInterruptsFunctionEnableAndFlashPage) {
  m::PropertyStore::global().set("module.uart0.backend", "none");
  m::Bf537Module module("module");
  MmrInitiator cpu("cpu");
  cpu.socket.bind(module.bus.target);
  module.core.hold();  // no firmware: the core stays held

  // PG9 follows a signal (a sensor model's output).
  sc_signal<bool> sensor("sensor");
  module.gpio_g.connect_input(9, sensor);
  std::vector<std::pair<unsigned, bool>> g_out;
  module.gpio_g.add_output_listener([&](unsigned pin, bool level) {
    g_out.push_back({pin, level});
  });
  uint8_t* flash = module.ebiu.flash();
  flash[0] = 0x11;
  flash[m::Ebiu::kFlashWindow] = 0x22;

  auto stimulus = [&] {
    settle();  // the core maps its DMI regions, then holds
    ASSERT_NE(module.core.memory().host_read_ptr(BF537_ASYNC_BASE), nullptr);
    EXPECT_EQ(*module.core.memory().host_read_ptr(BF537_ASYNC_BASE), 0x11);

    // Outputs on port G.
    cpu.write16(G + PORTIO_DIR, 0x00F0);
    cpu.write16(G + PORTIO_SET, 0x0030);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA), 0x0030u);
    cpu.write16(G + PORTIO_TOGGLE, 0x0060);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA), 0x0050u);
    cpu.write16(G + PORTIO_CLEAR, 0x0010);
    EXPECT_EQ(cpu.read16(G + PORTIO_SET), 0x0040u);  // aliases read the data
    EXPECT_TRUE(module.gpio_g.output(6));
    const std::vector<std::pair<unsigned, bool>> expect = {
        {4, true}, {5, true}, {5, false}, {6, true}, {4, false}};
    EXPECT_EQ(g_out, expect);
    // PORTG_FER gives pin 6 to a peripheral: the GPIO stops driving it.
    cpu.write16(PORTG_FER, 0x0040);
    EXPECT_FALSE(module.gpio_g.output(6));
    EXPECT_EQ(g_out.back(), std::make_pair(6u, false));
    EXPECT_EQ(cpu.read16(PORTG_FER), 0x0040u);
    cpu.write16(PORTG_FER, 0);
    EXPECT_TRUE(module.gpio_g.output(6));

    // Level input with and without POLAR; no INEN: reads 0.
    module.gpio_g.set_input(2, true);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x4u, 0u);
    cpu.write16(G + PORTIO_INEN, 0x000C);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x4u, 0x4u);
    cpu.write16(G + PORTIO_POLAR, 0x0004);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x4u, 0u);
    module.gpio_g.set_input(2, false);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x4u, 0x4u);

    // A connected signal drives PG9.
    cpu.write16(G + PORTIO_INEN, 0x020C);
    sensor.write(true);
    settle();
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x200u, 0x200u);
    sensor.write(false);
    settle();
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x200u, 0u);

    // Edge input on pin 3: the rising edge latches until cleared; interrupt
    // A of port G on SIC input 27 (shared with port F), B on 28.
    cpu.write16(G + PORTIO_EDGE, 0x0008);
    cpu.write16(G + PORTIO_MASKA_SET, 0x0008);
    EXPECT_EQ(cpu.read16(G + PORTIO_MASKA), 0x0008u);
    EXPECT_EQ(cpu.read16(G + PORTIO_MASKA_TOGGLE), 0x0008u);
    EXPECT_FALSE(module.sic.isr() & (1u << IRQ_PORTFG_A));
    module.gpio_g.set_input(3, true);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_PORTFG_A));
    module.gpio_g.set_input(3, false);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x8u, 0x8u);  // still latched
    cpu.write16(G + PORTIO_CLEAR, 0x0008);
    EXPECT_FALSE(module.sic.isr() & (1u << IRQ_PORTFG_A));
    // The falling edge latches only with BOTH.
    module.gpio_g.set_input(3, true);
    cpu.write16(G + PORTIO_CLEAR, 0x0008);
    module.gpio_g.set_input(3, false);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x8u, 0u);
    cpu.write16(G + PORTIO_BOTH, 0x0008);
    module.gpio_g.set_input(3, true);
    cpu.write16(G + PORTIO_CLEAR, 0x0008);
    module.gpio_g.set_input(3, false);
    EXPECT_EQ(cpu.read16(G + PORTIO_DATA) & 0x8u, 0x8u);
    cpu.write16(G + PORTIO_MASKA_CLEAR, 0x0008);
    EXPECT_FALSE(module.sic.isr() & (1u << IRQ_PORTFG_A));
    // An output pin in MASKB: a software interrupt on input 28.
    cpu.write16(G + PORTIO_MASKB, 0x0040);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_PORTG_B));
    cpu.write16(G + PORTIO_MASKB, 0);
    // Port F interrupt B shares the watchdog's input 31, port H's the MAC's.
    cpu.write16(PORTFIO_BASE + PORTIO_DIR, 0x0001);
    cpu.write16(PORTFIO_BASE + PORTIO_SET, 0x0001);
    cpu.write16(PORTFIO_BASE + PORTIO_MASKB, 0x0001);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_WATCHDOG));
    cpu.write16(PORTFIO_BASE + PORTIO_MASKB, 0);
    cpu.write16(PORTHIO_BASE + PORTIO_DIR, 0x8000);
    cpu.write16(PORTHIO_BASE + PORTIO_DATA, 0x8000);
    cpu.write16(PORTHIO_BASE + PORTIO_MASKA, 0x8000);
    cpu.write16(PORTHIO_BASE + PORTIO_MASKB, 0x8000);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_MAC_RX));
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_MAC_TX));
    cpu.write16(PORTHIO_BASE + PORTIO_MASKA, 0);
    cpu.write16(PORTHIO_BASE + PORTIO_MASKB, 0);
    EXPECT_FALSE(module.sic.isr() & ((1u << IRQ_MAC_RX) | (1u << IRQ_MAC_TX)));

    // The flash page: PF4 high maps the upper 2 MB at 0x20000000, for the
    // debugger view and, after its DMI re-fetch, for the core.
    EXPECT_FALSE(module.ebiu.flash_upper_half());
    cpu.write16(PORTFIO_BASE + PORTIO_DIR, 0x0011);
    cpu.write16(PORTFIO_BASE + PORTIO_SET, 0x0010);
    EXPECT_TRUE(module.ebiu.flash_upper_half());
    uint8_t b = 0;
    ASSERT_TRUE(module.debug_read(BF537_ASYNC_BASE, &b, 1));
    EXPECT_EQ(b, 0x22);
    module.core.release();
    module.core.hold();
    settle();
    EXPECT_EQ(*module.core.memory().host_read_ptr(BF537_ASYNC_BASE), 0x22);
    cpu.write16(PORTFIO_BASE + PORTIO_CLEAR, 0x0010);
    EXPECT_FALSE(module.ebiu.flash_upper_half());
    module.core.release();
    module.core.hold();
    settle();
    EXPECT_EQ(*module.core.memory().host_read_ptr(BF537_ASYNC_BASE), 0x11);
    // A 32-bit access to a GPIO register: bus error.
    uint32_t v = 0;
    EXPECT_EQ(cpu.access(false, G + PORTIO_DIR, &v, 4), tlm::TLM_BURST_ERROR_RESPONSE);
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
