#include <gtest/gtest.h>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "memory/ram.h"

using namespace sc_core;

namespace {

struct Initiator : sc_module {
  tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
  explicit Initiator(sc_module_name n) : sc_module(n) {}

  tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t addr, uint32_t& value,
                                  sc_time& delay) {
    tlm::tlm_generic_payload tx;
    tx.set_command(cmd);
    tx.set_address(addr);
    tx.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    tx.set_data_length(4);
    tx.set_streaming_width(4);
    socket->b_transport(tx, delay);
    return tx.get_response_status();
  }
};

// SystemC allows one elaboration per process: one fixture for all checks.
TEST(Ram, TransportLatencyDmiAndBounds) {
  Initiator init("init");
  orgsim::models::Ram ram("ram", 4096, sc_time(10, SC_NS), sc_time(7, SC_NS));
  init.socket.bind(ram.socket);

  sc_time delay = SC_ZERO_TIME;
  uint32_t v = 0xCAFEF00D;
  EXPECT_EQ(init.access(tlm::TLM_WRITE_COMMAND, 0x100, v, delay), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(delay, sc_time(7, SC_NS));
  uint32_t r = 0;
  EXPECT_EQ(init.access(tlm::TLM_READ_COMMAND, 0x100, r, delay), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r, 0xCAFEF00Du);
  EXPECT_EQ(delay, sc_time(17, SC_NS));
  EXPECT_EQ(init.access(tlm::TLM_READ_COMMAND, 4094, r, delay), tlm::TLM_ADDRESS_ERROR_RESPONSE);

  tlm::tlm_generic_payload tx;
  tlm::tlm_dmi dmi;
  tx.set_address(0);
  ASSERT_TRUE(init.socket->get_direct_mem_ptr(tx, dmi));
  EXPECT_EQ(dmi.get_end_address(), 4095u);
  EXPECT_EQ(dmi.get_dmi_ptr()[0x100], 0x0D);
  EXPECT_EQ(dmi.get_read_latency(), sc_time(10, SC_NS));
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
