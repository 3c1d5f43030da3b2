// One BF537 UART (UART0 at 0xFFC00400, UART1 at 0xFFC02000): the
// 16450/16550-like register set the Hardware Reference describes (THR/RBR/
// DLL, IER/DLH, IIR, LCR, MCR, LSR, MSR, SCR, GCTL; no FIFOs), with
// baud-rate timed transmission and reception. A character occupies the line
// for (1 start + data + parity + stop bits) * 16 * divisor SCLK cycles
// (baud = SCLK / (16 * divisor)). Transmit: a holding register in front of
// a shift register (LSR.THRE, LSR.TEMT). Receive: one receive buffer; a
// character that completes while LSR.DR is still set overruns (LSR.OE).
//
// Interrupts are level lines: RX (ERBFI and DR) and TX (ETBEI and THR empty,
// until IIR reports it or THR is written) on the UART's own SIC inputs
// (UART0 11/12, UART1 13/14); line status (ELSI and OE/PE/FE/BI) on the
// peripheral error input 2, as Linux's IRQ_UARTn_ERROR.
//
// State is brought up to the accessing initiator's local time on every
// register access (the core runs ahead of the kernel by up to a quantum), so
// a polling loop sees LSR.THRE at the exact simulated time the character
// leaves, whatever the quantum.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"
#include "orgsim/models/uart/uart_backend.h"

namespace orgsim::models {

class Uart : public Peripheral {
 public:
  SC_HAS_PROCESS(Uart);
  // default_backend: the backend property's default ("stdout", "none").
  Uart(sc_core::sc_module_name name, uint32_t base, Clocks& clocks,
       const std::string& default_backend);
  ~Uart() override;

  IrqLine rx_irq, tx_irq, status_irq;

  // --- DMA request side (for the DMA controller's peripheral channels) --
  // A received character waits in RBR.
  bool rx_ready();
  // Takes it (as a read of RBR: clears DR).
  uint8_t take_rx();
  // THR can take a character.
  bool tx_ready();
  // Writes THR.
  void put_tx(uint8_t byte);
  // Called when rx_ready() or tx_ready() may have become true.
  std::function<void()> on_dma_request;

  // --- host side ----------------------------------------------------------
  // Characters arrive on the RX pin from now on, one after the other at the
  // line rate (tests; the pty/tcp backends feed the same path).
  void receive(const std::string& bytes);
  // Everything the firmware transmitted (completed characters).
  const std::string& transmitted() const { return transmitted_; }
  // Simulated time each transmitted character's stop bit ended.
  const std::vector<sc_core::sc_time>& transmit_times() const { return tx_times_; }
  // Line time of one character with the current LCR, divisor and SCLK.
  sc_core::sc_time frame_time() const;
  uint32_t divisor() const;
  UartBackend& backend() { return *backend_; }

  void reset() override;

 private:
  void advance(const sc_core::sc_time& t);
  void start_tx(const sc_core::sc_time& t);
  void rx_complete(uint8_t byte);
  void write_thr(uint8_t byte, const sc_core::sc_time& t);
  uint8_t read_rbr();
  uint16_t lsr_value() const;
  uint16_t iir_value() const;
  void update_irqs();
  void schedule();
  void on_event();
  void poll();
  bool dlab() const;

  Property<std::string> backend_spec_;
  Property<sc_core::sc_time> poll_period_;
  std::unique_ptr<UartBackend> backend_;

  Register* lcr_ = nullptr;
  Register* mcr_ = nullptr;
  Register* gctl_ = nullptr;
  uint16_t dll_ = 1, dlh_ = 0, ier_ = 0;
  // Transmitter.
  bool thr_full_ = false;
  uint8_t thr_ = 0;
  bool tsr_busy_ = false;
  uint8_t tsr_ = 0;
  sc_core::sc_time tsr_done_;
  bool thre_acked_ = false;  // IIR reported the THR-empty interrupt
  // Receiver.
  uint8_t rbr_ = 0;
  bool dr_ = false;
  uint16_t line_errors_ = 0;        // OE, PE, FE, BI until LSR is read
  std::deque<uint8_t> rx_waiting_;  // not yet on the line
  bool rx_busy_ = false;
  uint8_t rx_char_ = 0;
  sc_core::sc_time rx_done_;
  sc_core::sc_time rx_line_free_;  // when the next character can start

  std::string transmitted_;
  std::vector<sc_core::sc_time> tx_times_;
  sc_core::sc_event event_;
  sc_core::sc_event poll_event_;
};

}  // namespace orgsim::models
