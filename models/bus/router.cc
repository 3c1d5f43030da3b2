#include "orgsim/models/bus/router.h"

namespace orgsim::models {

Router::Router(sc_core::sc_module_name name)
    : sc_module(name), target("target"), initiator("initiator") {
  target.register_b_transport(this, &Router::b_transport);
  target.register_get_direct_mem_ptr(this, &Router::get_direct_mem_ptr);
  target.register_transport_dbg(this, &Router::transport_dbg);
  initiator.register_invalidate_direct_mem_ptr(this, &Router::invalidate_direct_mem_ptr);
}

const Router::Range* Router::decode(uint64_t addr) const {
  for (const Range& r : ranges_) {
    if (addr >= r.base && addr - r.base < r.size) return &r;
  }
  return nullptr;
}

std::string Router::describe(uint64_t addr) const {
  const Range* r = decode(addr);
  return r ? r->what : std::string();
}

void Router::b_transport(int, tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const Range* r = decode(tx.get_address());
  if (!r) {
    ++unmapped_;
    tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  initiator[r->port]->b_transport(tx, delay);
}

bool Router::get_direct_mem_ptr(int, tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi) {
  const Range* r = decode(tx.get_address());
  if (!r) return false;
  const bool ok = initiator[r->port]->get_direct_mem_ptr(tx, dmi);
  // Never grant beyond the range this port serves.
  if (dmi.get_start_address() < r->base) {
    dmi.set_dmi_ptr(dmi.get_dmi_ptr() + (r->base - dmi.get_start_address()));
    dmi.set_start_address(r->base);
  }
  if (dmi.get_end_address() > r->base + r->size - 1) dmi.set_end_address(r->base + r->size - 1);
  return ok;
}

unsigned Router::transport_dbg(int, tlm::tlm_generic_payload& tx) {
  const Range* r = decode(tx.get_address());
  if (!r) return 0;
  return initiator[r->port]->transport_dbg(tx);
}

void Router::invalidate_direct_mem_ptr(int, sc_dt::uint64 start, sc_dt::uint64 end) {
  for (unsigned k = 0; k < target.size(); ++k) target[k]->invalidate_direct_mem_ptr(start, end);
}

}  // namespace orgsim::models
