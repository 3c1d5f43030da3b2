#include "orgsim/models/common/peripheral.h"

#include "orgsim/models/common/log.h"

namespace orgsim::models {

Peripheral::Peripheral(sc_core::sc_module_name name, uint32_t base, uint32_t size, Clocks& clocks)
    : sc_module(name),
      socket("socket"),
      clocks_(clocks),
      regs_(this->name()),
      access_sclk_(this, "access_sclk", 4,
                   "SCLK cycles of one core access on the peripheral bus (docs/timing.md)"),
      base_(base),
      size_(size) {
  socket.register_b_transport(this, &Peripheral::b_transport);
  socket.register_transport_dbg(this, &Peripheral::transport_dbg);
}

void Peripheral::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const uint64_t addr = tx.get_address();
  const unsigned len = tx.get_data_length();
  const uint32_t offset = uint32_t(addr - base_);
  access_time_ = sc_core::sc_time_stamp() + delay;
  extra_delay_ = sc_core::SC_ZERO_TIME;
  in_access_ = true;
  BusError e = BusError::NoRegister;
  if (addr >= base_ && offset < size_ && (len == 2 || len == 4)) {
    e = regs_.access(offset, tx.get_data_ptr(), len, tx.is_write());
  } else if (addr >= base_ && offset < size_) {
    e = BusError::WrongWidth;
  }
  in_access_ = false;
  delay += clocks_.sclks(access_sclk_.get()) + extra_delay_;
  switch (e) {
    case BusError::None: tx.set_response_status(tlm::TLM_OK_RESPONSE); break;
    case BusError::NoRegister: tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE); break;
    case BusError::WrongWidth: tx.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE); break;
    case BusError::ReadOnly: tx.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE); break;
  }
}

// Debug access (GDB, tests): reads and writes the stored values without
// side effects, any width.
unsigned Peripheral::transport_dbg(tlm::tlm_generic_payload& tx) {
  const uint32_t offset = uint32_t(tx.get_address() - base_);
  unsigned char* p = tx.get_data_ptr();
  const unsigned len = tx.get_data_length();
  for (unsigned k = 0; k < len; ++k) {
    const uint32_t o = offset + k;
    Register* r = nullptr;
    for (unsigned back = 0; back < 4 && !r; ++back) {
      Register* c = o >= back ? regs_.find(o - back) : nullptr;
      if (c && back < c->width()) r = c;
    }
    const unsigned shift = r ? 8 * (o - r->offset()) : 0;
    if (tx.is_read()) {
      p[k] = r ? uint8_t(r->get() >> shift) : 0;
    } else if (r) {
      r->set((r->get() & ~(0xFFu << shift)) | uint32_t(p[k]) << shift);
    }
  }
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
  return len;
}

}  // namespace orgsim::models
