// The core MMRs (isa/src/core_mmrs.cc, a register bank over the core's own
// fields): each register's access rule through Cpu::core_mmr_access, and
// the exception a program takes for an access the bank refuses.
#include <gtest/gtest.h>

#include <string>

#include "asm_harness.h"
#include "orgsim/bf537.h"

namespace orgsim::isa {
namespace {

using test::AsmMachine;

struct Core {
  Core() {
    cpu.set_environment(Environment::Operating);
    cpu.reset(0);
  }
  bool read(uint32_t addr, uint32_t* v, unsigned size = 4) {
    *v = 0xDEADBEEF;
    return cpu.core_mmr_access(addr, v, size, false);
  }
  uint32_t read(uint32_t addr) {
    uint32_t v = 0;
    EXPECT_TRUE(read(addr, &v)) << std::hex << addr;
    return v;
  }
  bool write(uint32_t addr, uint32_t v, unsigned size = 4) {
    return cpu.core_mmr_access(addr, &v, size, true);
  }
  Memory mem;
  Cpu cpu{mem, 8};
};

TEST(CoreMmrs, ResetValuesReadBack) {
  Core c;
  EXPECT_EQ(c.read(SRAM_BASE_ADDRESS), BF537_L1_DATA_A);
  EXPECT_EQ(c.read(DMEM_CONTROL), 1u);
  EXPECT_EQ(c.read(IMEM_CONTROL), 1u);
  EXPECT_EQ(c.read(IMASK), 0x1Fu);
  EXPECT_EQ(c.read(IPEND), 0x12u);  // reset event, global disable
  EXPECT_EQ(c.read(DSPID), 0xE5040000u);
  EXPECT_EQ(c.read(TBUFSTAT), 0u);
}

TEST(CoreMmrs, EventControllerRules) {
  Core c;
  // IMASK: bits 4:0 stay set, 15:5 follow the write.
  EXPECT_TRUE(c.write(IMASK, 0));
  EXPECT_EQ(c.cpu.imask, 0x1Fu);
  EXPECT_TRUE(c.write(IMASK, 0xFFFFFFFF));
  EXPECT_EQ(c.cpu.imask, 0xFFFFu);
  // ILAT: write 1 to clear, except EMU (bit 0) and IRPTEN (bit 4).
  c.cpu.ilat = 0x8011;
  EXPECT_TRUE(c.write(ILAT, 0xFFFFFFFF));
  EXPECT_EQ(c.cpu.ilat, 0x0011u);
  // IPEND is read-only: the write is accepted and has no effect.
  EXPECT_TRUE(c.write(IPEND, 0));
  EXPECT_EQ(c.cpu.ipend, 0x12u);
  // IPRIO keeps bits 4:0.
  EXPECT_TRUE(c.write(IPRIO, 0xFF));
  EXPECT_EQ(c.read(IPRIO), 0x1Fu);
  EXPECT_TRUE(c.write(EVT0 + 4 * 15, 0x1234));
  EXPECT_EQ(c.cpu.evt[15], 0x1234u);
  EXPECT_EQ(c.read(EVT0 + 4 * 15), 0x1234u);
  EXPECT_TRUE(c.write(EVT_OVERRIDE, 0x100));
  EXPECT_EQ(c.cpu.evt_override, 0x100u);
}

TEST(CoreMmrs, TimerAndMemoryControl) {
  Core c;
  // TPERIOD writes are mirrored into TCOUNT.
  EXPECT_TRUE(c.write(TPERIOD, 1234));
  EXPECT_EQ(c.cpu.tcount, 1234u);
  EXPECT_EQ(c.read(TCOUNT), 1234u);
  EXPECT_EQ(c.cpu.core_timer_cycles_left(), UINT64_MAX);  // not enabled yet
  EXPECT_TRUE(c.write(TCNTL, TCNTL_TMPWR | TCNTL_TMREN));
  EXPECT_EQ(c.cpu.core_timer_cycles_left(), 1234u);
  EXPECT_TRUE(c.write(TSCALE, 1));  // rescales the running timer: 2 clocks a count
  EXPECT_EQ(c.cpu.core_timer_cycles_left(), 2468u);
  EXPECT_TRUE(c.write(TCNTL, 0));
  EXPECT_EQ(c.cpu.core_timer_cycles_left(), UINT64_MAX);
  // CPLB descriptors land in the words the access checks read.
  EXPECT_TRUE(c.write(DCPLB_DATA0 + 4 * 3, CPLB_VALID | PAGE_SIZE_4MB));
  EXPECT_EQ(c.cpu.mmu[BF537_MMU_INDEX(DCPLB_DATA0) + 3], CPLB_VALID | PAGE_SIZE_4MB);
  EXPECT_TRUE(c.write(ICPLB_ADDR0 + 4 * 15, 0x20000000));
  EXPECT_EQ(c.read(ICPLB_ADDR0 + 4 * 15), 0x20000000u);
  // Status and fault registers ignore writes.
  c.cpu.mmu[BF537_MMU_INDEX(DCPLB_STATUS)] = 0x80001;
  EXPECT_TRUE(c.write(DCPLB_STATUS, 0));
  EXPECT_EQ(c.read(DCPLB_STATUS), 0x80001u);
  EXPECT_TRUE(c.write(DSPID, 0));
  EXPECT_EQ(c.read(DSPID), 0xE5040000u);
}

TEST(CoreMmrs, RefusedAccesses) {
  Core c;
  uint32_t v = 0;
  EXPECT_FALSE(c.read(IMASK, &v, 2));  // 32-bit registers only
  EXPECT_FALSE(c.write(IMASK, 0, 2));
  EXPECT_FALSE(c.read(IMASK + 2, &v, 4));        // misaligned
  EXPECT_FALSE(c.read(IPRIO + 4, &v));           // hole after IPRIO
  EXPECT_FALSE(c.read(DCPLB_DATA0 + 0x40, &v));  // past the 16 descriptors
  EXPECT_FALSE(c.read(0xFFE07000, &v));
  // DTEST_DATA2 / ITEST_DATA2: readable, a write is refused.
  EXPECT_TRUE(c.read(DTEST_DATA0 + 8, &v));
  EXPECT_FALSE(c.write(DTEST_DATA0 + 8, 1));
  EXPECT_FALSE(c.write(ITEST_DATA0 + 8, 1));
  EXPECT_TRUE(c.write(ITEST_DATA0 + 4, 7));
  EXPECT_EQ(c.read(ITEST_DATA0 + 4), 7u);
}

// A refused core MMR access in a program: EXCAUSE 0x2E (illegal use of a
// supervisor resource), vectored through EVX.
const std::string kBoot = orgsim::test::supervisor_boot() + R"(
evx:
    R1 = SEQSTAT;
    R2 = RETX;
    HLT;
)";

void expect_refused(const std::string& access) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + "main:\n R4.L = bad; R4.H = bad;\n R1 = 0;\n" + access + "\n HLT;\n"),
            StopReason::Exited)
      << access;
  EXPECT_EQ(m.cpu.s.r(1) & 0x3F, EXC_ILLEGAL_SUPERVISOR) << access;
  EXPECT_EQ(m.cpu.s.r(2), m.cpu.s.r(4)) << access;  // RETX: the refused access
}

TEST(CoreMmrs, RefusedAccessRaisesIllegalSupervisor) {
  expect_refused("P0.L = 0x2104; P0.H = 0xffe0;\nbad: R0 = W[P0] (Z);");  // 16-bit IMASK
  expect_refused("P0.L = 0x2114; P0.H = 0xffe0;\nbad: R0 = [P0];");       // hole
  expect_refused("P0.L = 0x0408; P0.H = 0xffe0;\nbad: [P0] = R0;");       // DTEST_DATA2
}

}  // namespace
}  // namespace orgsim::isa
