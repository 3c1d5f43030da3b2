// Program control, stack, debug instructions and the core event controller,
// on snippets assembled with bfin-elf-as (tests/isa/asm_harness.h).
#include <gtest/gtest.h>

#include <string>

#include "asm_harness.h"

namespace orgsim::isa {
namespace {

using test::AsmMachine;

constexpr uint32_t kCode = AsmMachine::kCodeBase;

uint32_t word_at(AsmMachine& m, uint32_t addr) {
  uint32_t v = 0;
  EXPECT_TRUE(m.mem.read_block(addr, &v, 4));
  return v;
}

TEST(Control, LoopSetupCountsFromPreg) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0; R1 = 0;
    P0 = 10;
    LSETUP (1f, 2f) LC0 = P0;
1:  R0 += 1;
2:  R1 += 2;
    R2 = LC0;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(0), 10u);
  EXPECT_EQ(m.cpu.s.r(1), 20u);
  EXPECT_EQ(m.cpu.s.r(2), 0u);
  EXPECT_EQ(m.cpu.s.lc[0], 0u);
}

TEST(Control, LoopSetupHalfCountAndNestedLoops) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0; R1 = 0;
    P0 = 7;   // LC1 = 7 >> 1 = 3
    P1 = 4;
    LSETUP (1f, 4f) LC1 = P0 >> 1;
1:  R1 += 1;
    LSETUP (3f, 3f) LC0 = P1;
3:  R0 += 1;
4:  NOP;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1), 3u);
  EXPECT_EQ(m.cpu.s.r(0), 12u);
  EXPECT_EQ(m.cpu.s.lc[0], 0u);
  EXPECT_EQ(m.cpu.s.lc[1], 0u);
}

TEST(Control, LoopRegistersWithoutCount) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0;
    R1 = 3;
    LC1 = R1;
    LSETUP (1f, 1f) LC1;
1:  R0 += 5;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(0), 15u);
  EXPECT_EQ(m.cpu.s.lt[1], m.cpu.s.lb[1]);
}

TEST(Control, CallAndReturn) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 1;
    CALL sub;
back:
    R0 += 10;
    JUMP.S done;
sub:
    R1 = RETS;
    R0 = 5;
    RTS;
done:
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(0), 15u);
  EXPECT_EQ(m.cpu.s.r(1), kCode + 6);  // "back": after the 2-byte R0 = 1 and 4-byte CALL
}

TEST(Control, IndirectCallsAndJumps) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    P0.L = sub; P0.H = sub;
    CALL (P0);
    P1 = 4;
    JUMP (PC + P1);   // skips "R0 = 9" and lands on "R0 = 8"
    R0 = 9;
    R0 = 8;
    R3 = 7;
    JUMP.S out;
sub:
    R2 = 3;
    RTS;
out:
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(2), 3u);
  EXPECT_EQ(m.cpu.s.r(3), 7u);
  EXPECT_EQ(m.cpu.s.r(0), 8u);
}

TEST(Control, ConditionalBranches) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0;
    R1 = 5;
    R2 = 5;
    CC = R1 == R2;
    IF CC JUMP 1f;
    R0 += 1;
1:  IF !CC JUMP 2f (BP);
    R0 += 2;
2:  CC = R1 < R2;
    IF CC JUMP 3f;
    R0 += 4;
3:
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(0), 6u);
}

TEST(Control, LinkAndUnlink) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0.L = 0x1234; R0.H = 0xabcd;
    RETS = R0;
    FP = 0x40;
    R5 = SP;
    LINK 8;
    R6 = SP;
    R7 = FP;
    P0 = 0;
    RETS = P0;
    UNLINK;
    R3 = SP;
    R4 = RETS;
    R2 = FP;
  )"),
            StopReason::Exited);
  const uint32_t sp0 = m.cpu.s.r(5);
  EXPECT_EQ(m.cpu.s.r(6), sp0 - 16);  // RETS, FP, then the 8-byte frame
  EXPECT_EQ(m.cpu.s.r(7), sp0 - 8);
  EXPECT_EQ(word_at(m, sp0 - 4), 0xabcd1234u);
  EXPECT_EQ(word_at(m, sp0 - 8), 0x40u);
  EXPECT_EQ(m.cpu.s.r(3), sp0);
  EXPECT_EQ(m.cpu.s.r(4), 0xabcd1234u);
  EXPECT_EQ(m.cpu.s.r(2), 0x40u);
}

TEST(Control, PushPopMultipleOrder) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R5 = 5; R6 = 6; R7 = 7;
    P4 = 44; P5 = 55;
    R0 = SP;
    [--SP] = (R7:5, P5:4);
    R1 = SP;
    R5 = 0; R6 = 0; R7 = 0; P4 = 0; P5 = 0;
    (R7:5, P5:4) = [SP++];
    R2 = SP;
  )"),
            StopReason::Exited);
  const uint32_t sp0 = m.cpu.s.r(0);
  EXPECT_EQ(m.cpu.s.r(1), sp0 - 20);
  EXPECT_EQ(m.cpu.s.r(2), sp0);
  // R5 is pushed first (highest address), then R6, R7, P4 and P5 last.
  EXPECT_EQ(word_at(m, sp0 - 4), 5u);
  EXPECT_EQ(word_at(m, sp0 - 8), 6u);
  EXPECT_EQ(word_at(m, sp0 - 12), 7u);
  EXPECT_EQ(word_at(m, sp0 - 16), 44u);
  EXPECT_EQ(word_at(m, sp0 - 20), 55u);
  EXPECT_EQ(m.cpu.s.r(5), 5u);
  EXPECT_EQ(m.cpu.s.r(7), 7u);
  EXPECT_EQ(m.cpu.s.p(4), 44u);
  EXPECT_EQ(m.cpu.s.p(5), 55u);
}

TEST(Control, PushPopSystemRegisters) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0x21;
    ASTAT = R0;
    [--SP] = ASTAT;
    R1 = 0;
    ASTAT = R1;
    ASTAT = [SP++];
    R2 = ASTAT;
    R3 = 0x123;
    LC0 = R3;
    [--SP] = LC0;
    R4 = [SP++];
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(2), 0x21u);
  EXPECT_EQ(m.cpu.s.r(4), 0x123u);
}

TEST(Control, RegisterMovesAndReservedRegisters) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    R0 = 0x55;
    I1 = R0;
    B2 = I1;
    R1 = B2;
    A0.X = R0;
    R2 = A0.X;
    R3 = 0x13;
    LT0 = R3;    // bit 0 of LT always reads back clear
    R4 = LT0;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1), 0x55u);
  EXPECT_EQ(m.cpu.s.r(2), 0x55u);
  EXPECT_EQ(m.cpu.s.r(4), 0x12u);
  // A0.X = 0x80 reads back sign-extended.
  AsmMachine n;
  ASSERT_EQ(n.run("R0 = 0x80; A0.X = R0; R1 = A0.X;"), StopReason::Exited);
  EXPECT_EQ(n.cpu.s.r(1), 0xFFFFFF80u);
  // A DAG register into a system register has no move: undefined.
  AsmMachine k;
  EXPECT_EQ(k.run(".dw 0x3e90;"), StopReason::Fault);  // SYSCFG = I0 (gd=7, gs=2)
  EXPECT_EQ(k.cpu.fault_excause(), EXC_UNDEF_INSN);
}

TEST(Control, OutcAndDbgPrintToTheConsole) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    OUTC 'h';
    R0 = 'i';
    OUTC R0;
    OUTC '\n';
    R1 = 0x1234;
    DBG R1;
    DBG ASTAT;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.console, "hi\nDBG : R1 = 0x00001234\nDBG : ASTAT = 0x00000000\n");
}

TEST(Control, DbgaPassesSilentlyAndFailsWithStatus2) {
  AsmMachine m;
  ASSERT_EQ(m.run("R0.L = 0x5678; R0.H = 0x1234; DBGA (R0.L, 0x5678); DBGAH (R0, 0x1234);"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.exit_code(), 0);
  EXPECT_EQ(m.console, "");
  AsmMachine f;
  ASSERT_EQ(f.run("R0 = 7; DBGA (R0.L, 0x8);"), StopReason::Exited);
  EXPECT_EQ(f.cpu.exit_code(), 2);
  EXPECT_EQ(f.console, "FAIL at 0xffa00002: DBGA (R0.L, 0x0008); actual value 0x7\n");
}

TEST(Control, HltAndAbortExitCodes) {
  AsmMachine h;
  ASSERT_EQ(h.run("R0 = 1; HLT; R0 = 2;"), StopReason::Exited);
  EXPECT_EQ(h.cpu.exit_code(), 0);
  EXPECT_EQ(h.cpu.s.r(0), 1u);
  AsmMachine a;
  ASSERT_EQ(a.run("ABORT;"), StopReason::Exited);
  EXPECT_EQ(a.cpu.exit_code(), 1);
}

TEST(Control, TestsetSetsCcAndBit7) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    P0.L = 0x0000; P0.H = 0xff80;
    R0 = 0;
    [P0] = R0;
    TESTSET (P0);
    R1 = CC;
    TESTSET (P0);
    R2 = CC;
    R3 = B[P0] (Z);
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1), 1u);
  EXPECT_EQ(m.cpu.s.r(2), 0u);
  EXPECT_EQ(m.cpu.s.r(3), 0x80u);
}

TEST(Control, CacheInstructionsPostIncrementByALine) {
  AsmMachine m;
  ASSERT_EQ(m.run(R"(
    P0.L = 0x1000; P0.H = 0x0000;
    FLUSH [P0++];
    PREFETCH [P0++];
    FLUSHINV [P0];
    IFLUSH [P0++];
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.p(0), 0x1060u);
}

TEST(Control, VirtualEnvironmentFaultsStopTheRun) {
  AsmMachine m;
  EXPECT_EQ(m.run(".dw 0x0001;"), StopReason::Fault);  // undefined ProgCtrl encoding
  EXPECT_EQ(m.cpu.fault_excause(), EXC_UNDEF_INSN);
  EXPECT_EQ(m.cpu.fault_pc(), kCode);
  AsmMachine x;
  EXPECT_EQ(x.run("EXCPT 3;"), StopReason::Fault);
  EXPECT_EQ(x.cpu.fault_excause(), 3);
  AsmMachine p;  // RTS in a parallel bundle is an illegal combination
  EXPECT_EQ(p.run(".dw 0xc803, 0x1800, 0x0010, 0x0000;"), StopReason::Fault);
  EXPECT_EQ(p.cpu.fault_excause(), EXC_ILLEGAL_COMBINATION);
  AsmMachine a;
  EXPECT_EQ(a.run("P0 = 2; R0 = [P0];"), StopReason::Fault);
  EXPECT_EQ(a.cpu.fault_excause(), EXC_DATA_MISALIGNED);
}

// --- operating environment: the core event controller -----------------------

// Leaves the reset event for IVG15 (supervisor) at label `main`.
const std::string kBoot = orgsim::test::supervisor_boot();

TEST(Cec, StartsInResetAndLeavesItWithRti) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx: HLT;
main:
    P4.L = 0x2108; P4.H = 0xffe0;
    R6 = [P4];                       // IPEND
  )"),
            StopReason::Exited);
  // Reset is gone; IVG15 is active, and entering it set the global disable.
  EXPECT_EQ(m.cpu.s.r(6), 0x8010u);
  EXPECT_TRUE(m.cpu.is_supervisor());
}

TEST(Cec, ExcptVectorsThroughEvt3AndRtxReturns) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx:
    R1 = SEQSTAT;
    R2 = RETX;
    P4.L = 0x2108; P4.H = 0xffe0;
    R3 = [P4];                       // IPEND inside the handler
    RTX;
main:
    R0 = 0;
    EXCPT 5;
after:
    R0 += 1;
    R4.L = after; R4.H = after;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1) & 0x3F, 5u);
  EXPECT_EQ(m.cpu.s.r(2), m.cpu.s.r(4));  // RETX: the instruction after EXCPT
  EXPECT_EQ(m.cpu.s.r(3), 0x8018u);       // EVX over IVG15 (global disable still set)
  EXPECT_EQ(m.cpu.s.r(0), 1u);
  EXPECT_EQ(m.cpu.ipend, 0x8010u);
}

TEST(Cec, ErrorExceptionReturnsToTheFaultingInstruction) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx:
    R1 = SEQSTAT;
    R2 = RETX;
    P0 = 0;                          // fix the pointer and retry
    RTX;
main:
    P0 = 1;
bad:
    R0 = [P0];
    R4.L = bad; R4.H = bad;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1) & 0x3F, EXC_DATA_MISALIGNED);
  EXPECT_EQ(m.cpu.s.r(2), m.cpu.s.r(4));
  EXPECT_EQ(m.cpu.s.p(0), 0u);
}

TEST(Cec, ExceptionInResetIsADoubleFault) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  EXPECT_EQ(m.run("EXCPT 0;"), StopReason::Fault);
  EXPECT_EQ(m.cpu.fault_excause(), EXC_UNRECOVERABLE);
}

TEST(Cec, ExceptionInTheExceptionHandlerIsADoubleFault) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  EXPECT_EQ(m.run(kBoot + R"(
evx:
    EXCPT 1;
main:
    EXCPT 2;
  )"),
            StopReason::Fault);
  EXPECT_EQ(m.cpu.fault_excause(), EXC_UNRECOVERABLE);
  EXPECT_EQ(m.cpu.s.seqstat & 0x3F, EXC_UNRECOVERABLE);
}

TEST(Cec, SoftwareInterruptNestingAndReti) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx: HLT;
ivg14:
    R1 = RETI;
    P3.L = 0x2108; P3.H = 0xffe0;
    R2 = [P3];                       // IPEND in the IVG14 handler
    RTI;
main:
    P5.L = 0x2000; P5.H = 0xffe0;
    R0.L = ivg14; R0.H = ivg14;
    [P5 + 56] = R0;                  // EVT14
    P4.L = 0x2104; P4.H = 0xffe0;
    [--SP] = RETI;                   // allow nesting in IVG15
    RAISE 14;
next:
    R3.L = next; R3.H = next;
    RETI = [SP++];
    R5 = [P4 + 4];                   // IPEND back in IVG15
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1), m.cpu.s.r(3));  // RETI: where IVG15 was interrupted
  EXPECT_EQ(m.cpu.s.r(2), 0xC010u);       // IVG14 over IVG15, global disable
  EXPECT_EQ(m.cpu.s.r(5), 0x8010u);       // RETI popped: disabled again
}

TEST(Cec, GlobalDisableHoldsInterruptsUntilRetiIsPushed) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx: HLT;
ivg14:
    R7 += 1;
    RTI;
main:
    R7 = 0;
    P5.L = 0x2000; P5.H = 0xffe0;
    R0.L = ivg14; R0.H = ivg14;
    [P5 + 56] = R0;
    RAISE 14;                        // latched: IVG15 entry set IPEND[4]
    NOP;
    R1 = R7;
    [--SP] = RETI;                   // clears IPEND[4]: IVG14 is taken now
    NOP;
    R2 = R7;
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(1), 0u);
  EXPECT_EQ(m.cpu.s.r(2), 1u);
}

TEST(Cec, UserModeAndSupervisorChecks) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(R"(
    P5.L = 0x2000; P5.H = 0xffe0;
    R0.L = evx; R0.H = evx;
    [P5 + 12] = R0;
    R0.L = user; R0.H = user;
    RETI = R0;
    R0.L = 0x1000; R0.H = 0xff80;
    USP = R0;                        // user stack
    RTI;                             // from reset straight to user mode
evx:
    R1 = SEQSTAT;
    R2 = RETX;
    R3 = SP;
    R4 = USP;
    HLT;
user:
    R5 = SP;
bad:
    R0 = SEQSTAT;                    // supervisor register
  )"),
            StopReason::Exited);
  EXPECT_EQ(m.cpu.s.r(5), 0xFF801000u);  // SP became the user stack
  EXPECT_EQ(m.cpu.s.r(1) & 0x3F, EXC_ILLEGAL_SUPERVISOR);
  EXPECT_EQ(m.cpu.s.r(4), 0xFF801000u);  // USP kept the user SP
  EXPECT_EQ(m.cpu.s.r(3), 0xFFB00FFCu);  // the kernel SP (the harness's) back in SP
}

TEST(Cec, CoreTimerInterrupt) {
  AsmMachine m;
  m.cpu.set_environment(Environment::Operating);
  ASSERT_EQ(m.run(kBoot + R"(
evx: HLT;
tmr:
    R7 += 1;
    RTI;
main:
    R7 = 0;
    P5.L = 0x2000; P5.H = 0xffe0;
    R0.L = tmr; R0.H = tmr;
    [P5 + 24] = R0;                  // EVT6
    [--SP] = RETI;
    P3.L = 0x3000; P3.H = 0xffe0;
    R0 = 1; [P3] = R0;               // TCNTL: power
    R0 = 20; [P3 + 4] = R0;          // TPERIOD (and TCOUNT)
    R0 = 0; [P3 + 8] = R0;           // TSCALE: every clock
    R0 = 7; [P3] = R0;               // enable, auto-reload
    P0 = 100;
    LSETUP (1f, 1f) LC0 = P0;
1:  NOP;
    R0 = 0; [P3] = R0;
    R1 = R7;
  )"),
            StopReason::Exited);
  // 100 loop clocks plus the setup, 20 clocks a period (the handler's own
  // clocks count too).
  EXPECT_GE(m.cpu.s.r(1), 4u);
  EXPECT_LE(m.cpu.s.r(1), 7u);
}

}  // namespace
}  // namespace orgsim::isa
