// UART0 on a whole Bf537Module driven by real Blackfin code: a polling
// transmit loop (LSR.THRE before each THR write, LSR.TEMT before the exit).
// The characters leave back to back, exactly one character time apart, and
// the core sees TEMT within a few bus accesses of the last stop bit even
// with a 10 us quantum, because the UART brings its state up to the core's
// local time on every access.
#include <gtest/gtest.h>

#include <systemc>

#include "orgsim/bf537.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
namespace m = orgsim::models;

namespace {

// bfin-elf-as of (at 0xFFA00000):
//   P0 = 0xFFC00400 (UART0); LCR = 0x83; DLL = 54; DLH = 0; LCR = 0x03;
//   GCTL = UCEN; P1 = 0xFF800000 (the message)
//   next: R1 = B[P1++] (Z); CC = R1 == 0; IF CC JUMP done;
//   wait_thre: R2 = W[P0 + 0x14] (Z); CC = BITTST(R2, 5); IF !CC JUMP wait_thre;
//   W[P0] = R1; JUMP next;
//   done: R2 = W[P0 + 0x14] (Z); CC = BITTST(R2, 6); IF !CC JUMP done;
//   [0xFFC07F08] = 7 (ORGSIM_CTL_EXIT); forever: JUMP forever;
const uint8_t kProgram[] = {
    0x08, 0xe1, 0x00, 0x04, 0x48, 0xe1, 0xc0, 0xff, 0x80, 0xe1, 0x83, 0x00, 0x80, 0xb5, 0x80,
    0xe1, 0x36, 0x00, 0x00, 0xb4, 0x80, 0xe1, 0x00, 0x00, 0x80, 0xb4, 0x80, 0xe1, 0x03, 0x00,
    0x80, 0xb5, 0x80, 0xe1, 0x01, 0x00, 0x40, 0xe6, 0x12, 0x00, 0x09, 0xe1, 0x00, 0x00, 0x49,
    0xe1, 0x80, 0xff, 0x09, 0x98, 0x01, 0x0c, 0x06, 0x18, 0x82, 0xa6, 0x2a, 0x49, 0xfe, 0x13,
    0x01, 0xb4, 0xf9, 0x2f, 0x82, 0xa6, 0x32, 0x49, 0xfe, 0x13, 0x0a, 0xe1, 0x08, 0x7f, 0x4a,
    0xe1, 0xc0, 0xff, 0x80, 0xe1, 0x07, 0x00, 0x10, 0x93, 0x00, 0x20, 0x00, 0x00};

// 8N1 at divisor 54, SCLK 100 MHz.
constexpr uint64_t kFrame = 160ull * 54 * 10000;

TEST(UartModule, PollingFirmwareTransmitsAtTheLineRate) {
  m::PropertyStore::global().set("module.uart0.backend", "none");
  m::PropertyStore::global().set("module.core.quantum", "10us");
  m::Bf537Module module("module");
  module.pll.preset(20 << 9, 0x0005);  // CCLK 500 MHz, SCLK 100 MHz
  ASSERT_TRUE(module.debug_write(BF537_L1_CODE, kProgram, sizeof kProgram));
  const char message[] = "OK\n";
  ASSERT_TRUE(module.debug_write(BF537_L1_DATA_A, message, sizeof message));
  module.core.cpu().reset(BF537_L1_CODE);
  // The core's local time when it writes ORGSIM_CTL_EXIT.
  sc_time exit_at;
  auto module_exit = module.simctl.on_exit;
  module.simctl.on_exit = [&](int code) {
    exit_at = module.core.local_time();
    module_exit(code);
  };

  while (!module.core.finished() && sc_time_stamp() < sc_time(10, SC_MS)) {
    sc_start(sc_time(100, SC_US));
  }
  ASSERT_TRUE(module.core.finished());
  EXPECT_EQ(module.core.exit_code(), 7);
  EXPECT_EQ(module.uart0.transmitted(), "OK\n");
  const auto& t = module.uart0.transmit_times();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].value() - t[0].value(), kFrame);
  EXPECT_EQ(t[2].value() - t[1].value(), kFrame);
  // The first character left one frame after the core wrote it, within the
  // first microseconds of the program.
  EXPECT_LT(t[0].value(), kFrame + 2000000);
  // The exit follows TEMT by a few LSR reads, not by a quantum.
  EXPECT_GE(exit_at, t[2]);
  EXPECT_LT(exit_at.value() - t[2].value(), 200000u) << "core saw TEMT late";
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
