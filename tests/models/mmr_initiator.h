// A tiny TLM initiator for the peripheral model tests: 16- and 32-bit MMR
// accesses at the caller's simulated time (delay 0, or a local-time offset
// as a temporally decoupled core would issue them).
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>

namespace orgsim::test {

struct MmrInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<MmrInitiator> socket{"socket"};
  explicit MmrInitiator(sc_core::sc_module_name n) : sc_module(n) {}

  tlm::tlm_response_status access(bool write, uint32_t addr, uint32_t* value, unsigned size,
                                  sc_core::sc_time ahead = sc_core::SC_ZERO_TIME) {
    tlm::tlm_generic_payload tx;
    tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    tx.set_address(addr);
    tx.set_data_ptr(reinterpret_cast<unsigned char*>(value));
    tx.set_data_length(size);
    tx.set_streaming_width(size);
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    socket->b_transport(tx, ahead);
    return tx.get_response_status();
  }
  uint32_t read16(uint32_t addr, sc_core::sc_time ahead = sc_core::SC_ZERO_TIME) {
    uint32_t v = 0;
    access(false, addr, &v, 2, ahead);
    return v & 0xFFFF;
  }
  uint32_t read32(uint32_t addr, sc_core::sc_time ahead = sc_core::SC_ZERO_TIME) {
    uint32_t v = 0;
    access(false, addr, &v, 4, ahead);
    return v;
  }
  void write16(uint32_t addr, uint32_t v, sc_core::sc_time ahead = sc_core::SC_ZERO_TIME) {
    access(true, addr, &v, 2, ahead);
  }
  void write32(uint32_t addr, uint32_t v, sc_core::sc_time ahead = sc_core::SC_ZERO_TIME) {
    access(true, addr, &v, 4, ahead);
  }
};

// Simulated time in picoseconds.
inline uint64_t now_ps() { return sc_core::sc_time_stamp().value(); }
inline sc_core::sc_time ps(uint64_t v) { return sc_core::sc_time(double(v), sc_core::SC_PS); }

}  // namespace orgsim::test
