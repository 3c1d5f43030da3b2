// The FPGA vision accelerator on the module's expansion bus: the Verilated
// rtl/accel/hessian_accel.sv on an async bank of the EBIU (module.accel.*,
// docs/rtl.md "FPGA vision accelerator"). Core loads/stores and memory DMA
// reach it through the EBIU, which times each access by the bank's AMBCTL
// fields; this model drives the block's bus pins for every 16-bit bus beat
// (address and data at the start, the strobe after the setup cycles, held
// for the access cycles and, when the bank samples ARDY, until the block
// raises it), so a full input FIFO or an empty output FIFO lengthens the
// access as ARDY would. The block's interrupt output drives a GPIO pin.
//
// Time: the block runs on its own clock (module.accel.clock). Its clock
// edges are simulated lazily: an access runs it up to the access's time
// (which may lie ahead of SystemC time: the DMA and the core are
// temporally decoupled), and a background process keeps it moving while
// it has work of its own (its `quiet` output low), so that its interrupt
// is seen without bus traffic; quiet stretches are skipped without
// evaluating. An access that arrives with a time stamp earlier than the
// block's clock is served at the block's time (the bus is one resource).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <systemc>
#include <utility>

#include "orgsim/models/common/clocks.h"
#include "orgsim/models/ebiu/ebiu.h"

class Vhessian_accel;
class VerilatedContext;

namespace orgsim::models {

class RtlAccel : public sc_core::sc_module, public AsyncBankDevice {
 public:
  // On `bank` (2 or 3) of `ebiu`; the block's clock at `clock_hz`.
  // skip_quiet false: every clock edge is evaluated (when the block next
  // has to catch up), to check that skipping quiet clocks changes nothing.
  RtlAccel(sc_core::sc_module_name name, Clocks& clocks, Ebiu& ebiu, unsigned bank, double clock_hz,
           bool skip_quiet = true);
  ~RtlAccel() override;

  sc_core::sc_time async_access(uint32_t offset, uint8_t* data, unsigned len, bool write,
                                const sc_core::sc_time& at) override;

  // Called with the interrupt output's level at the simulated time it
  // changes (the module connects a GPIO input).
  std::function<void(bool level)> on_irq;

  // Statistics: block clocks evaluated, clocks skipped while quiet, bus
  // beats, bus time the block held ARDY beyond the programmed access.
  uint64_t clocks_evaluated() const { return evaluated_; }
  uint64_t clocks_skipped() const { return skipped_; }
  uint64_t beats() const { return beats_; }
  sc_core::sc_time ardy_hold() const { return ardy_hold_; }
  // Accesses that sampled the previous access's ARDY (bus timing too short
  // for the block's synchroniser; warned once).
  uint64_t timing_violations() const { return timing_violations_; }

 private:
  SC_HAS_PROCESS(RtlAccel);
  void background();
  void apply_irq();
  void clock();
  // Runs the block through every clock edge at or before t.
  void advance_to(const sc_core::sc_time& t);
  sc_core::sc_time now() const { return period_ * double(cycle_); }
  // One 16-bit bus beat starting at t; returns when it ends (strobe off).
  sc_core::sc_time beat(uint32_t offset, uint16_t* data, bool write, sc_core::sc_time t);

  Clocks& clocks_;
  Ebiu& ebiu_;
  unsigned bank_;
  bool skip_quiet_;
  sc_core::sc_time period_;
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Vhessian_accel> top_;
  uint64_t cycle_ = 0;
  uint64_t evaluated_ = 0, skipped_ = 0, beats_ = 0;
  sc_core::sc_time ardy_hold_ = sc_core::SC_ZERO_TIME;
  sc_core::sc_time bus_free_ = sc_core::SC_ZERO_TIME;
  bool irq_level_ = false;
  std::deque<std::pair<sc_core::sc_time, bool>> irq_changes_;
  sc_core::sc_event irq_ev_, kick_;
  bool warned_timing_ = false, warned_polarity_ = false, warned_stale_ = false;
  // ARDY still high from the access that ended last (it falls when the
  // block's synchroniser has seen the strobe go).
  bool stale_ardy_ = false;
  uint64_t timing_violations_ = 0;
};

}  // namespace orgsim::models
