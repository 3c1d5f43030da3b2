// Base of every memory-mapped system peripheral: a TLM-2.0 target socket on
// the peripheral bus and a register bank. Subclasses declare their register
// table and behaviour; this class decodes the bus access, applies the bus
// rules (wrong width or a hole: error response, which the core turns into a
// hardware error) and charges the access time on the peripheral bus.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>

#include "orgsim/models/common/clocks.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/common/register_bank.h"

namespace orgsim::models {

class Peripheral : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Peripheral> socket;

  Peripheral(sc_core::sc_module_name name, uint32_t base, uint32_t size, Clocks& clocks);

  uint32_t base() const { return base_; }
  uint32_t size() const { return size_; }
  RegisterBank& registers() { return regs_; }
  // Back to the reset state (registers and the model's own state).
  virtual void reset() { regs_.reset(); }

 protected:
  Clocks& clocks_;
  RegisterBank regs_;
  // SCLK cycles one core access to this block occupies the peripheral bus.
  Property<uint64_t> access_sclk_;
  // The simulated time of the bus access being served: the initiator's
  // local time (temporal decoupling), not sc_time_stamp(). Register
  // callbacks schedule from here.
  const sc_core::sc_time& access_time() const { return access_time_; }
  // Time of the current access, or sc_time_stamp() outside an access.
  sc_core::sc_time now() const { return in_access_ ? access_time_ : sc_core::sc_time_stamp(); }
  // Extra delay a callback adds to the access in flight (a slow register).
  void add_access_delay(const sc_core::sc_time& t) { extra_delay_ += t; }

 private:
  void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& tx);
  uint32_t base_, size_;
  sc_core::sc_time access_time_, extra_delay_;
  bool in_access_ = false;
};

}  // namespace orgsim::models
