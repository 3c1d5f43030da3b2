// BF537 general-purpose I/O: ports F, G and H (16 pins each; PORTxIO with
// its clear/set/toggle aliases, MASKA/MASKB with theirs, DIR, POLAR, EDGE,
// BOTH, INEN) and the port control block (PORTF_FER, PORTG_FER, PORTH_FER,
// PORT_MUX) that gives pins to peripherals.
//
// Pin model: an output pin (DIR = 1, FER = 0) drives the PORTxIO latch; an
// input pin is sensed only with INEN = 1. Level-sensitive inputs read as
// pin XOR POLAR; edge-sensitive inputs (EDGE = 1) latch their active edge
// (rising, or falling with POLAR; either with BOTH) in PORTxIO until software
// clears it. Interrupt A and B request while PORTxIO AND MASKA (MASKB) is
// non-zero, as the Hardware Reference describes ("the interrupt is generated
// from the data register contents"), so output pins can raise software
// interrupts too.
//
// Host side: outputs are observable through listeners (pin, level) and
// driven(); inputs are set from C++ with set_input() or follow a signal
// (connect_input()).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

class GpioPort : public Peripheral {
 public:
  // letter: 'F', 'G' or 'H'.
  GpioPort(sc_core::sc_module_name name, char letter, uint32_t base, Clocks& clocks);

  IrqLine irq_a, irq_b;

  char letter() const { return letter_; }
  // The level an external circuit drives on `pin` (0-15).
  void set_input(unsigned pin, bool level);
  // `pin` follows a signal of another model (elaboration only).
  void connect_input(unsigned pin, const sc_core::sc_signal_in_if<bool>& signal);
  // Pins this port drives, and their levels (1 = high).
  uint16_t driven() const { return dir() & ~fer_; }
  bool output(unsigned pin) const { return (driven() & latch_ & (1u << pin)) != 0; }
  // Called with (pin, level) when the level a pin is driven to changes; a
  // pin that stops being driven reports low (the board's pull-downs,
  // an assumption).
  void add_output_listener(std::function<void(unsigned pin, bool level)> f) {
    listeners_.push_back(std::move(f));
  }
  // PORTx_FER from the port control block: pins given to peripherals.
  void set_function_enable(uint16_t fer);
  uint16_t data() const;
  void reset() override;

 private:
  uint16_t dir() const { return uint16_t(dir_->get()); }
  void write_latch(uint16_t v);
  void update();

  char letter_;
  uint16_t latch_ = 0;    // the PORTxIO flip-flops (outputs, edge latches)
  uint16_t pins_in_ = 0;  // what the outside drives
  uint16_t fer_ = 0;
  uint16_t last_out_ = 0;  // driven-high pins last reported
  Register* data_ = nullptr;
  Register* maska_ = nullptr;
  Register* maskb_ = nullptr;
  Register* dir_ = nullptr;
  Register* polar_ = nullptr;
  Register* edge_ = nullptr;
  Register* both_ = nullptr;
  Register* inen_ = nullptr;
  std::vector<std::function<void(unsigned, bool)>> listeners_;
};

class PortControl : public Peripheral {
 public:
  PortControl(sc_core::sc_module_name name, Clocks& clocks, GpioPort& f, GpioPort& g, GpioPort& h);
  uint16_t port_mux() { return uint16_t(regs_[PORT_MUX_OFFSET].get()); }
  void reset() override;

 private:
  static constexpr uint32_t PORT_MUX_OFFSET = 0x0C;
  GpioPort* ports_[3];
};

// "PF4" -> port 'F', pin 4. Throws std::invalid_argument.
void parse_gpio_pin(const std::string& text, char* port, unsigned* pin);

}  // namespace orgsim::models
