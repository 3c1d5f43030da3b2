#include "memory/ram.h"

#include <cstring>

namespace orgsim::models {

Ram::Ram(sc_core::sc_module_name name, uint64_t size, sc_core::sc_time read_latency,
         sc_core::sc_time write_latency, uint64_t base)
    : sc_module(name),
      socket("socket"),
      bytes_(size, 0),
      read_latency_(read_latency),
      write_latency_(write_latency),
      base_(base) {
  socket.register_b_transport(this, &Ram::b_transport);
  socket.register_get_direct_mem_ptr(this, &Ram::get_direct_mem_ptr);
  socket.register_transport_dbg(this, &Ram::transport_dbg);
}

void Ram::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
  const uint64_t addr = tx.get_address() - base_;
  const unsigned len = tx.get_data_length();
  if (tx.get_byte_enable_ptr() || tx.get_streaming_width() < len) {
    tx.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }
  if (addr >= bytes_.size() || len > bytes_.size() - addr) {
    tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (tx.is_read()) {
    std::memcpy(tx.get_data_ptr(), &bytes_[addr], len);
    delay += read_latency_;
  } else if (tx.is_write()) {
    std::memcpy(&bytes_[addr], tx.get_data_ptr(), len);
    delay += write_latency_;
    if (on_bus_write) on_bus_write(base_ + addr, len);
  }
  tx.set_dmi_allowed(true);
  tx.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool Ram::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  dmi.set_dmi_ptr(bytes_.data());
  dmi.set_start_address(base_);
  dmi.set_end_address(base_ + bytes_.size() - 1);
  dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ_WRITE);
  dmi.set_read_latency(read_latency_);
  dmi.set_write_latency(write_latency_);
  return true;
}

unsigned Ram::transport_dbg(tlm::tlm_generic_payload& tx) {
  const uint64_t addr = tx.get_address() - base_;
  if (addr >= bytes_.size()) return 0;
  const unsigned len = unsigned(std::min<uint64_t>(tx.get_data_length(), bytes_.size() - addr));
  if (tx.is_read()) {
    std::memcpy(tx.get_data_ptr(), &bytes_[addr], len);
  } else {
    std::memcpy(&bytes_[addr], tx.get_data_ptr(), len);
    if (on_bus_write) on_bus_write(base_ + addr, len);
  }
  return len;
}

}  // namespace orgsim::models
