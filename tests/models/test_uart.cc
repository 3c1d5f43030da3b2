// UART0/UART1: register reset values, DLAB, baud-rate timed TX and RX to the
// picosecond, THRE/TEMT, overrun, IIR priorities, interrupt lines on the SIC,
// loopback, catch-up to a decoupled initiator's local time, the file and
// TCP backends, and the DMA request hooks.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <systemc>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/sic/sic.h"
#include "orgsim/models/uart/uart.h"

using namespace sc_core;
using orgsim::test::MmrInitiator;
using orgsim::test::now_ps;
using orgsim::test::ps;
namespace m = orgsim::models;

namespace {

constexpr uint32_t U0 = UART0_BASE;
constexpr uint32_t U1 = UART1_BASE;
// SCLK 100 MHz (10 000 ps), divisor 54 (115 741 baud, "115200"): one 8N1
// character is 160 sixteenths * 54 * 10 ns = 86.4 us.
constexpr uint64_t kFrame8N1 = 160ull * 54 * 10000;
// 7 data bits, parity, 2 stop bits: 16 * (1 + 7 + 1) + 32 = 176 sixteenths.
constexpr uint64_t kFrame7P2 = 176ull * 54 * 10000;

std::string temp_path() {
  std::ostringstream s;
  s << "/tmp/orgsim_test_uart_" << getpid() << ".txt";
  return s.str();
}

TEST(Uart, TimingStatusInterruptsAndBackends) {
  const std::string file = temp_path();
  const unsigned port = 20000 + unsigned(getpid() % 20000);
  m::PropertyStore::global().set("uart1.backend", "file:" + file);
  m::PropertyStore::global().set("uart0.backend", "tcp:" + std::to_string(port));
  m::Clocks clocks;
  clocks.set(25e6, 500e6, 100e6);
  m::Router bus("bus");
  MmrInitiator cpu("cpu");
  m::Sic sic("sic", clocks);
  m::Uart uart0("uart0", U0, clocks, "stdout");
  m::Uart uart1("uart1", U1, clocks, "none");
  // A third UART, only for the pty backend (its registers at a free address).
  constexpr uint32_t U2 = 0xFFC02100;
  const bool have_pty = access("/dev/ptmx", R_OK | W_OK) == 0;
  if (have_pty) m::PropertyStore::global().set("uart2.backend", "pty");
  m::Uart uart2("uart2", U2, clocks, "none");
  cpu.socket.bind(bus.target);
  bus.map(sic.socket, sic.base(), sic.size(), "sic");
  bus.map(uart0.socket, uart0.base(), uart0.size(), "uart0");
  bus.map(uart1.socket, uart1.base(), uart1.size(), "uart1");
  bus.map(uart2.socket, uart2.base(), uart2.size(), "uart2");
  uart0.rx_irq.connect(&sic, IRQ_UART0_RX);
  uart0.tx_irq.connect(&sic, IRQ_UART0_TX);
  uart0.status_irq.connect(&sic, IRQ_PERIPHERAL_ERROR, 4);
  uart1.rx_irq.connect(&sic, IRQ_UART1_RX);
  uart1.tx_irq.connect(&sic, IRQ_UART1_TX);
  EXPECT_EQ(uart0.backend().describe(), "tcp 127.0.0.1:" + std::to_string(port));

  int client = -1;
  auto stimulus = [&] {
    // Reset values.
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), 0x60u);
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), 0x01u);
    EXPECT_EQ(cpu.read16(U0 + UART_LCR), 0x00u);
    cpu.write16(U0 + UART_LCR, UART_LCR_DLAB);
    EXPECT_EQ(cpu.read16(U0 + UART_DLL), 0x01u);
    EXPECT_EQ(cpu.read16(U0 + UART_DLH), 0x00u);
    // 32-bit access to a 16-bit register: bus error.
    uint32_t v = 0;
    EXPECT_EQ(cpu.access(false, U0 + UART_LSR, &v, 4), tlm::TLM_BURST_ERROR_RESPONSE);

    // 115200-ish: DLAB, divisor 54, 8N1, clocks on.
    cpu.write16(U0 + UART_DLL, 54);
    cpu.write16(U0 + UART_DLH, 0);
    cpu.write16(U0 + UART_LCR, 0x03);
    EXPECT_EQ(cpu.read16(U0 + UART_IER), 0u);  // DLAB off: IER again
    cpu.write16(U0 + UART_GCTL, UART_GCTL_UCEN);
    EXPECT_EQ(uart0.divisor(), 54u);
    EXPECT_EQ(uart0.frame_time(), ps(kFrame8N1));

    // TX: 'A' goes straight to the shift register, 'B' waits in THR.
    wait(ps(1000000));
    const uint64_t t0 = now_ps();
    cpu.write16(U0 + UART_THR, 'A');
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_THRE);  // THR empty, shifting
    cpu.write16(U0 + UART_THR, 'B');
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), 0u);
    wait(ps(kFrame8N1 - 1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), 0u);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_THRE);  // 'A' out, 'B' shifting
    wait(ps(kFrame8N1 - 1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_THRE);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_THRE | UART_LSR_TEMT);
    EXPECT_EQ(uart0.transmitted(), "AB");
    ASSERT_EQ(uart0.transmit_times().size(), 2u);
    EXPECT_EQ(uart0.transmit_times()[0].value(), t0 + kFrame8N1);
    EXPECT_EQ(uart0.transmit_times()[1].value(), t0 + 2 * kFrame8N1);

    // A decoupled initiator 86.4 us ahead of the kernel sees the character
    // gone at its own local time.
    cpu.write16(U0 + UART_THR, 'C');
    EXPECT_EQ(cpu.read16(U0 + UART_LSR, ps(kFrame8N1 - 1)), UART_LSR_THRE);
    EXPECT_EQ(cpu.read16(U0 + UART_LSR, ps(kFrame8N1)), UART_LSR_THRE | UART_LSR_TEMT);
    wait(ps(kFrame8N1));

    // 7 data bits, even parity, 2 stop bits.
    cpu.write16(U0 + UART_LCR, 0x02 | UART_LCR_PEN | UART_LCR_EPS | UART_LCR_STB);
    EXPECT_EQ(uart0.frame_time(), ps(kFrame7P2));
    const uint64_t t1 = now_ps();
    cpu.write16(U0 + UART_THR, 'D');
    wait(ps(kFrame7P2));
    EXPECT_EQ(uart0.transmit_times().back().value(), t1 + kFrame7P2);
    cpu.write16(U0 + UART_LCR, 0x03);

    // RX: two characters at the line rate, the first not read: overrun.
    cpu.write16(U0 + UART_IER, UART_IER_ERBFI | UART_IER_ELSI);
    const uint64_t t2 = now_ps();
    uart0.receive("xy");
    wait(ps(kFrame8N1 - 1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR) & UART_LSR_DR, 0u);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_UART0_RX));
    wait(ps(1));
    EXPECT_EQ(now_ps(), t2 + kFrame8N1);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_UART0_RX));
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), UART_IIR_RDR);
    wait(ps(kFrame8N1));
    // Overrun: line status first, then data ready, then (ETBEI) THR empty.
    cpu.write16(U0 + UART_IER, UART_IER_ERBFI | UART_IER_ELSI | UART_IER_ETBEI);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_PERIPHERAL_ERROR));
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), UART_IIR_RLS);
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_DR | UART_LSR_OE | UART_LSR_THRE | UART_LSR_TEMT);
    EXPECT_FALSE(sic.isr() & (1u << IRQ_PERIPHERAL_ERROR));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR), UART_LSR_DR | UART_LSR_THRE | UART_LSR_TEMT);
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), UART_IIR_RDR);
    EXPECT_EQ(cpu.read16(U0 + UART_RBR), uint32_t('y'));  // the newer character
    EXPECT_FALSE(sic.isr() & (1u << IRQ_UART0_RX));
    EXPECT_TRUE(sic.isr() & (1u << IRQ_UART0_TX));
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), UART_IIR_THRE);  // this read clears it
    EXPECT_FALSE(sic.isr() & (1u << IRQ_UART0_TX));
    EXPECT_EQ(cpu.read16(U0 + UART_IIR), UART_IIR_NINT);
    // A THR write re-arms the TX request once the character moved on.
    cpu.write16(U0 + UART_THR, 'E');
    EXPECT_TRUE(sic.isr() & (1u << IRQ_UART0_TX));
    cpu.write16(U0 + UART_IER, 0);
    wait(ps(kFrame8N1));

    // Loopback: TX feeds RX, nothing reaches the backend.
    cpu.write16(U0 + UART_MCR, UART_MCR_LOOP_ENA);
    const size_t sent = uart0.transmitted().size();
    cpu.write16(U0 + UART_THR, 'Z');
    wait(ps(kFrame8N1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR) & UART_LSR_DR, UART_LSR_DR);
    EXPECT_EQ(cpu.read16(U0 + UART_RBR), uint32_t('Z'));
    EXPECT_EQ(uart0.transmitted().size(), sent + 1);
    cpu.write16(U0 + UART_MCR, 0);

    // DMA request hooks.
    EXPECT_TRUE(uart0.tx_ready());
    uart0.put_tx('F');
    EXPECT_TRUE(uart0.tx_ready());
    uart0.put_tx('G');
    EXPECT_FALSE(uart0.tx_ready());
    wait(ps(2 * kFrame8N1));
    EXPECT_EQ(uart0.transmitted().substr(uart0.transmitted().size() - 2), "FG");
    uart0.receive("q");
    wait(ps(kFrame8N1));
    EXPECT_TRUE(uart0.rx_ready());
    EXPECT_EQ(uart0.take_rx(), uint8_t('q'));
    EXPECT_FALSE(uart0.rx_ready());

    // UART1 on the file backend; SIC inputs 13/14.
    cpu.write16(U1 + UART_LCR, UART_LCR_DLAB | UART_LCR_WLS_8);
    cpu.write16(U1 + UART_DLL, 54);
    cpu.write16(U1 + UART_LCR, 0x03);
    cpu.write16(U1 + UART_GCTL, UART_GCTL_UCEN);
    cpu.write16(U1 + UART_IER, UART_IER_ETBEI);
    EXPECT_TRUE(sic.isr() & (1u << IRQ_UART1_TX));
    for (char c : std::string("log\n")) {
      while (!(cpu.read16(U1 + UART_LSR) & UART_LSR_THRE)) wait(ps(10000));
      cpu.write16(U1 + UART_THR, uint8_t(c));
    }
    while (!(cpu.read16(U1 + UART_LSR) & UART_LSR_TEMT)) wait(ps(10000));
    EXPECT_EQ(uart1.transmitted(), "log\n");

    // TCP: a client's bytes enter at the next poll boundary (1 ms grid) and
    // arrive one frame later; the firmware's output reaches the client.
    client = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(connect(client, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    ASSERT_EQ(send(client, "hi", 2, 0), 2);
    const uint64_t next_poll = (now_ps() / 1000000000ull + 1) * 1000000000ull;
    wait(ps(next_poll - now_ps() + kFrame8N1 - 1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR) & UART_LSR_DR, 0u);
    wait(ps(1));
    EXPECT_EQ(cpu.read16(U0 + UART_LSR) & UART_LSR_DR, UART_LSR_DR);
    EXPECT_EQ(cpu.read16(U0 + UART_RBR), uint32_t('h'));
    wait(ps(kFrame8N1));
    EXPECT_EQ(cpu.read16(U0 + UART_RBR), uint32_t('i'));
    cpu.write16(U0 + UART_THR, '!');
    wait(ps(kFrame8N1));
    char got = 0;
    EXPECT_EQ(recv(client, &got, 1, 0), 1);
    EXPECT_EQ(got, '!');

    // pty: the slave named by the backend is a serial line to the firmware.
    if (!have_pty) {
      sc_stop();
      return;
    }
    const std::string desc = uart2.backend().describe();
    ASSERT_EQ(desc.rfind("pty /dev/", 0), 0u) << desc;
    const int slave = open(desc.substr(4).c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(slave, 0);
    cpu.write16(U2 + UART_LCR, UART_LCR_DLAB | UART_LCR_WLS_8);
    cpu.write16(U2 + UART_DLL, 54);
    cpu.write16(U2 + UART_LCR, UART_LCR_WLS_8);
    cpu.write16(U2 + UART_GCTL, UART_GCTL_UCEN);
    ASSERT_EQ(write(slave, "k", 1), 1);
    const uint64_t poll2 = (now_ps() / 1000000000ull + 1) * 1000000000ull;
    wait(ps(poll2 - now_ps() + kFrame8N1));
    EXPECT_EQ(cpu.read16(U2 + UART_LSR) & UART_LSR_DR, UART_LSR_DR);
    EXPECT_EQ(cpu.read16(U2 + UART_RBR), uint32_t('k'));
    cpu.write16(U2 + UART_THR, 'p');
    wait(ps(kFrame8N1));
    char echo = 0;
    EXPECT_EQ(read(slave, &echo, 1), 1);
    EXPECT_EQ(echo, 'p');
    close(slave);
    sc_stop();
  };
  sc_spawn(stimulus);
  sc_start();
  if (client >= 0) close(client);

  std::ifstream in(file);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "log\n");
  std::remove(file.c_str());
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
