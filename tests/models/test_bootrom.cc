// The boot ROM on a whole module, SPI master boot: a stream made by the
// project's LDR writer (an init block of one RTS, the program at
// 0xFFA00100 and the jump block the writer adds at 0xFFA00000) goes into
// the serial flash; the ROM reads it through the SPI controller at
// SPI_BAUD 0x85 (SCK = 50 MHz / 266 at reset: 42.56 us a byte), calls the
// init block, which returns into the ROM's stub, and starts the program,
// which ends the run with exit code 7 through the simulation-control
// block. The stream's byte count fixes the start time.
#include <gtest/gtest.h>

#include <systemc>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/models/bootrom/ldr.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using namespace orgsim;
using namespace orgsim::models;

namespace {

// Halfwords of code as bytes (little-endian).
std::vector<uint8_t> code(std::initializer_list<uint16_t> hw) {
  std::vector<uint8_t> b;
  for (uint16_t h : hw) {
    b.push_back(uint8_t(h));
    b.push_back(uint8_t(h >> 8));
  }
  return b;
}

isa::ElfImage image_of(uint32_t addr, const std::vector<uint8_t>& bytes, uint32_t bss = 0) {
  isa::ElfImage e;
  e.entry = addr;
  e.bytes = bytes;
  isa::ElfSegment s;
  s.offset = 0;
  s.vaddr = s.paddr = addr;
  s.filesz = uint32_t(bytes.size());
  s.memsz = s.filesz + bss;
  e.segments.push_back(s);
  return e;
}

}  // namespace

TEST(BootRom, SpiMasterBootWithInitBlock) {
  // P0 = ORGSIM_CTL_EXIT; R0 = 7; [P0] = R0; SSYNC; IDLE; JUMP.S -2
  const uint32_t entry = 0xFFA00100;
  const isa::ElfImage app =
      image_of(entry,
               code({0xE108, uint16_t(ORGSIM_CTL_EXIT), 0xE148, uint16_t(ORGSIM_CTL_EXIT >> 16),
                     0x6038, 0x9300, 0x0024, 0x0020, 0x2FFF}),
               64);
  const isa::ElfImage init = image_of(0xFFA08000, code({0x0010}));  // RTS
  ldr::WriterOptions opt;
  opt.init = &init;
  const std::vector<uint8_t> stream = ldr::make_stream(app, opt);
  // ignore (10) + init (10 + 2) + program (10 + 18) + its .bss (10) +
  // jump (10 + 10, FINAL)
  ASSERT_EQ(stream.size(), 80u);
  EXPECT_EQ(ldr::parse_header(stream.data() + 60).flags, ldr::kResVect | ldr::kFinal);
  EXPECT_EQ(ldr::parse_header(stream.data() + 10).flags, ldr::kResVect | ldr::kInit);

  Bf537Module module("module");
  EXPECT_EQ(module.bootrom.mode(), BootRom::Mode::Spi);
  module.boot(stream);
  sc_start(sc_time(1, SC_SEC));

  EXPECT_TRUE(module.core.finished());
  EXPECT_EQ(module.core.stop_reason(), isa::StopReason::Exited);
  EXPECT_EQ(module.core.exit_code(), 7);
  EXPECT_EQ(module.bootrom.error(), "");
  EXPECT_TRUE(module.bootrom.started());
  EXPECT_EQ(module.bootrom.start_address(), 0xFFA00000u);
  EXPECT_EQ(module.core.cpu().evt[1], 0xFFA00000u);
  EXPECT_EQ(module.bootrom.blocks(), 5u);
  EXPECT_EQ(module.bootrom.init_calls(), 1u);
  // The .bss after the program was zero-filled.
  uint32_t bss = 0xFFFFFFFF;
  ASSERT_TRUE(module.debug_read(entry + 18, &bss, 4));
  EXPECT_EQ(bss, 0u);
  // Two READ sequences (4 bytes each: before the stream and after the init
  // call) and the 80 bytes of the stream, 8 SCK periods of 5.32 us a byte,
  // plus the init call on the core (an RTS and the stub's IDLE at the reset
  // CCLK of 250 MHz: well under a microsecond).
  const sc_time bytes_time = sc_time(42560, SC_NS) * double(4 + 4 + 80);
  EXPECT_GE(module.bootrom.start_time(), bytes_time);
  EXPECT_LT(module.bootrom.start_time(), bytes_time + sc_time(1, SC_US));
  // The ROM leaves the SPI as after reset, SPI_BAUD at its boot value.
  EXPECT_EQ(module.spi.registers()[SPI_CTL - SPI_CTL].get(), 0x0400u);
  EXPECT_EQ(module.spi.registers()[SPI_BAUD - SPI_CTL].get(), 0x85u);
  EXPECT_EQ(module.spi.selected(), 0u);
}

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
