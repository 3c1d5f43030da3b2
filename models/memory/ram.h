// A RAM as a TLM-2.0 target: blocking transport with a fixed access latency
// and DMI, so the core wrapper can hand the ISS a direct host pointer.
#pragma once

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace orgsim::models {

class Ram : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Ram> socket;

  // base: the address the RAM answers at (addresses reach it undecoded
  // through a Router).
  Ram(sc_core::sc_module_name name, uint64_t size, sc_core::sc_time read_latency,
      sc_core::sc_time write_latency, uint64_t base = 0);

  uint8_t* data() { return bytes_.data(); }
  uint64_t size() const { return bytes_.size(); }
  uint64_t base() const { return base_; }
  // Bus writes (DMA, debugger) for observers such as the core's decoded-code
  // cache; the core's own DMI stores do not come here.
  std::function<void(uint64_t addr, unsigned len)> on_bus_write;

 private:
  void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi);
  unsigned transport_dbg(tlm::tlm_generic_payload& tx);

  std::vector<uint8_t> bytes_;
  sc_core::sc_time read_latency_, write_latency_;
  uint64_t base_;
};

}  // namespace orgsim::models
