// The BF537 TWI controller (two-wire interface, I2C and SCCB compatible) as
// a bus master: its registers (ADSP-BF537 Hardware Reference, chapter "Two
// Wire Interface"; names and bits in orgsim/bf537.h), transfers clocked bit
// by bit from SCLK, TWI_CONTROL.PRESCALE and TWI_CLKDIV, the 2-byte transmit
// and receive FIFOs with the service bits firmware polls, repeated start,
// SCCB mode and the TWI interrupt. Slave mode registers are stored; the
// controller never answers as a slave (docs/platform.md, "TWI").
#pragma once

#include <cstdint>
#include <deque>
#include <systemc>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"
#include "orgsim/models/twi/twi_bus.h"

namespace orgsim::models {

class Twi : public Peripheral {
 public:
  Twi(sc_core::sc_module_name name, Clocks& clocks, TwiBus& bus);

  IrqLine irq;  // IRQ_TWI: TWI_INT_STAT & TWI_INT_MASK

  // One SCL period from the registers: (CLKLOW + CLKHI) periods of the
  // reference clock SCLK / PRESCALE.
  sc_core::sc_time bit_time() const;
  void reset() override;

  // Completed master transfers (MCOMP or MERR), for tests and statistics.
  uint64_t transfers() const { return transfers_; }
  sc_core::sc_time last_completion() const { return last_completion_; }
  // When MCOMP or MERR was last set (a repeated start's MCOMP included).
  sc_core::sc_time last_status_time() const { return last_status_; }

 private:
  SC_HAS_PROCESS(Twi);
  void master_thread();
  void transfer();
  void wait_bits(unsigned bits);
  void finish(uint16_t int_bits);
  void set_int(uint16_t bits);
  void update_irq();
  void update_fifo_stat();
  void push_xmt(uint8_t byte);
  uint8_t pop_rcv();
  uint32_t dcnt() const;
  void set_dcnt(uint32_t n);

  TwiBus& bus_;
  Register *clkdiv_, *control_, *mctl_, *mstat_, *maddr_, *istat_, *imask_, *fctl_, *fstat_;
  std::deque<uint8_t> xmt_, rcv_;
  sc_core::sc_event start_ev_, ctl_ev_, fifo_ev_;
  bool start_pending_ = false;
  bool in_transfer_ = false;
  bool awaiting_restart_ = false;
  bool ctl_written_ = false;
  uint64_t transfers_ = 0;
  sc_core::sc_time last_completion_, last_status_;
};

}  // namespace orgsim::models
