// An address-decoding TLM-2.0 interconnect: any number of initiators, and
// targets bound with their address range. Addresses are passed through
// unchanged (targets decode the chip address). An address no target claims
// gets an address error. DMI requests and invalidations pass through.
#pragma once

#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

namespace orgsim::models {

class Router : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Router> target;        // initiators bind here
  tlm_utils::multi_passthrough_initiator_socket<Router> initiator;  // to targets

  explicit Router(sc_core::sc_module_name name);

  // Serves [base, base + size) by `socket`; a socket may serve several
  // ranges (it is bound once).
  template <typename Socket>
  void map(Socket& socket, uint64_t base, uint64_t size, const std::string& what) {
    for (const auto& [bound, port] : bound_) {
      if (bound == static_cast<const void*>(&socket)) {
        ranges_.push_back({base, size, port, what});
        return;
      }
    }
    const unsigned port = unsigned(bound_.size());
    bound_.emplace_back(static_cast<const void*>(&socket), port);
    ranges_.push_back({base, size, port, what});
    initiator.bind(socket);
  }
  // The name of the target serving addr, or "" (for diagnostics).
  std::string describe(uint64_t addr) const;
  uint64_t unmapped_accesses() const { return unmapped_; }

 private:
  struct Range {
    uint64_t base, size;
    unsigned port;
    std::string what;
  };
  const Range* decode(uint64_t addr) const;
  void b_transport(int id, tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
  bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi);
  unsigned transport_dbg(int id, tlm::tlm_generic_payload& tx);
  void invalidate_direct_mem_ptr(int id, sc_dt::uint64 start, sc_dt::uint64 end);

  std::vector<Range> ranges_;
  std::vector<std::pair<const void*, unsigned>> bound_;
  uint64_t unmapped_ = 0;
};

}  // namespace orgsim::models
