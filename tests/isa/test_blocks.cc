// The fast engine's basic blocks (docs/performance.md, "Basic blocks"):
// code written while it runs, bundle and cycle limits that fall inside a
// block, the core timer expiring inside one, and CYCLES read inside one give
// exactly what the reference engine (one bundle at a time) gives.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "asm_harness.h"

namespace orgsim::isa {
namespace {

constexpr uint32_t kSdramCode = 0x1000;   // code that stores can write
constexpr uint32_t kL1Code = 0xFFA00000;  // code of the operating-environment tests

struct Machine {
  explicit Machine(Engine engine, bool timing = false, Environment env = Environment::Virtual) {
    mem.map_ram(0, 0x10000);
    mem.map_ram(0xFF800000, 0x8000);
    mem.map_ram(0xFFA00000, 0x10000);
    mem.map_ram(0xFFB00000, 0x1000);
    cpu.set_engine(engine);
    cpu.enable_timing(timing);
    cpu.set_environment(env);
  }
  void load(const std::vector<uint8_t>& code, uint32_t base = kSdramCode) {
    ASSERT_TRUE(mem.write_block(base, code.data(), uint32_t(code.size())));
    cpu.reset(base);
    cpu.state().sp() = 0xFFB00FFC;
  }
  void load(const std::string& source, uint32_t base = kSdramCode) {
    load(program(source, base), base);
  }
  static std::vector<uint8_t> program(const std::string& source, uint32_t base) {
    return test::assemble(source + "\n\tdbghalt;\n", base);
  }
  Memory mem;
  Cpu cpu{mem};
};

// Everything an engine could get wrong: the registers, the PC, the loop
// and event registers, CYCLES, the core timer, the statistics and the cycle
// model's stall counts.
std::vector<uint64_t> snapshot(Cpu& cpu) {
  const CpuState& s = cpu.state();
  std::vector<uint64_t> v(std::begin(s.dpreg), std::end(s.dpreg));
  for (const uint32_t* a : {s.i, s.m, s.b, s.l}) v.insert(v.end(), a, a + 4);
  v.insert(v.end(), {s.aw[0],  s.aw[1],   s.ax[0],    s.ax[1],  s.astat.pack(), s.rets,
                     s.reti,   s.retx,    s.lc[0],    s.lc[1],  s.lt[0],        s.lt[1],
                     s.lb[0],  s.lb[1],   s.seqstat,  s.cycles, s.pc,           uint64_t(s.idle),
                     cpu.ilat, cpu.ipend, cpu.tcount, cpu.tcntl});
  v.insert(v.end(), {cpu.stats().bundles, cpu.stats().instructions, cpu.stats().cycles});
  const TimingStats& t = cpu.timing().stats();
  v.push_back(t.bundles);
  v.insert(v.end(), std::begin(t.stall), std::end(t.stall));
  return v;
}

uint16_t encode16(const std::string& insn) {
  const std::vector<uint8_t> b = test::assemble(insn + ";");
  EXPECT_GE(b.size(), 2u);
  return b.size() >= 2 ? uint16_t(b[0] | b[1] << 8) : 0;
}

// A store patches an instruction two bundles further on in the same
// straight-line run: the new instruction runs.
TEST(Blocks, StoreIntoTheRunningBlockRunsTheNewCode) {
  const std::string src = R"(
    P0.L = 2f; P0.H = 2f;
    P1.L = 3f; P1.H = 3f;
    R0 = W[P1] (Z);
    W[P0] = R0;
    R1 = 1;
2:  R2 = 5;
    R3 = R2;
    JUMP 4f;
3:  R2 = 7;
4:  NOP;
)";
  for (Engine e : {Engine::Reference, Engine::Fast}) {
    Machine m(e);
    m.load(src);
    ASSERT_EQ(m.cpu.run(1000), StopReason::Exited);
    EXPECT_EQ(m.cpu.s.r(2), 7u);
    EXPECT_EQ(m.cpu.s.r(3), 7u);
  }
}

// A hardware loop's body patches itself on its second pass: the first pass
// adds 1, the other four add 3.
TEST(Blocks, LoopBodyPatchedByItselfRunsTheNewCodeFromTheNextPass) {
  const std::string src = R"(
    P0.L = 2f; P0.H = 2f;
    P1.L = 3f; P1.H = 3f;
    R0 = W[P0] (Z);            // the body's own word: the first store changes nothing
    R5 = W[P1] (Z);
    R1 = 0;
    P2 = 5;
    LSETUP (1f, 2f) LC0 = P2;
1:  W[P0] = R0;
    R0 = R5;
2:  R1 += 1;
    JUMP 4f;
3:  R1 += 3;
4:  NOP;
)";
  std::vector<uint64_t> reference;
  for (Engine e : {Engine::Reference, Engine::Fast}) {
    Machine m(e, true);
    m.load(src);
    ASSERT_EQ(m.cpu.run(1000), StopReason::Exited);
    EXPECT_EQ(m.cpu.s.r(1), 1u + 4 * 3);
    if (e == Engine::Reference) {
      reference = snapshot(m.cpu);
    } else {
      EXPECT_EQ(snapshot(m.cpu), reference);
    }
  }
}

// Another bus master (DMA, a debugger) rewrites the body of a running loop
// between two runs and reports it: the rest of the loop runs the new code.
TEST(Blocks, ExternalWriteBetweenRunsReplacesTheLoopBody) {
  const std::string src = R"(
    P4.L = 1f; P4.H = 1f;
    R1 = 0;
    P2 = 1000;
    LSETUP (1f, 1f) LC0 = P2;
1:  R1 += 1;
)";
  const uint16_t patch = encode16("R1 += 3");
  for (Engine e : {Engine::Reference, Engine::Fast}) {
    Machine m(e);
    m.load(src);
    ASSERT_EQ(m.cpu.run(300), StopReason::InsnLimit);
    const uint32_t done = 1000 - m.cpu.s.lc[0];
    ASSERT_GT(done, 100u);
    const uint32_t body = m.cpu.s.p(4);
    std::memcpy(m.mem.host_write_ptr(body), &patch, 2);
    m.mem.note_external_write(body, 2);
    ASSERT_EQ(m.cpu.run(10000), StopReason::Exited);
    EXPECT_EQ(m.cpu.s.r(1), done + 3 * (1000 - done));
  }
}

// Straight-line code, a hardware loop, a call and a branch loop.
const char* const kMixed = R"(
    R7 = SYSCFG; BITSET (R7, 1); SYSCFG = R7;   // CYCLES counts
    R0 = 0; R1 = 1; R2 = 2; P0 = 6;
    P1.L = 0x0800; P1.H = 0xff80;
    LSETUP (1f, 2f) LC0 = P0;
1:  R0 += 3;
    [P1++] = R0;
    R1 = R1 + R0;
2:  R2 = [P1 + -4];
    CALL 5f;
    P2 = 9;
3:  R1 += 1;
    P2 += -1;
    CC = P2 == 0;
    IF !CC JUMP 3b;
    R4 = CYCLES;
    R5 = CYCLES2;
    JUMP 6f;
5:  R3 = R1 + R2;
    R3 <<= 2;
    RTS;
6:  R6 = R3;
)";

// Every bundle limit and every cycle limit (timing on and off) ends the run
// at the same bundle on both engines, with the same state and statistics.
TEST(Blocks, BundleAndCycleLimitsInsideBlocksStopWhereOneBundleAtATimeStops) {
  const std::vector<uint8_t> code = Machine::program(kMixed, kSdramCode);
  for (bool timing : {false, true}) {
    Machine full(Engine::Reference, timing);
    full.load(code);
    ASSERT_EQ(full.cpu.run(10000), StopReason::Exited);
    const uint64_t bundles = full.cpu.stats().bundles, cycles = full.cpu.stats().cycles;
    ASSERT_GT(bundles, 60u);
    for (uint64_t n = 1; n <= bundles + 1; ++n) {
      SCOPED_TRACE("timing " + std::to_string(timing) + ", bundles " + std::to_string(n));
      Machine r(Engine::Reference, timing), f(Engine::Fast, timing);
      r.load(code);
      f.load(code);
      ASSERT_EQ(f.cpu.run(n), r.cpu.run(n));
      ASSERT_EQ(snapshot(f.cpu), snapshot(r.cpu));
    }
    for (uint64_t limit = 1; limit <= cycles + 1; ++limit) {
      SCOPED_TRACE("timing " + std::to_string(timing) + ", cycles " + std::to_string(limit));
      Machine r(Engine::Reference, timing), f(Engine::Fast, timing);
      r.load(code);
      f.load(code);
      // Two quanta, as a platform runs the core.
      ASSERT_EQ(f.cpu.run_until(limit), r.cpu.run_until(limit));
      ASSERT_EQ(snapshot(f.cpu), snapshot(r.cpu));
      ASSERT_EQ(f.cpu.run_until(limit + 7), r.cpu.run_until(limit + 7));
      ASSERT_EQ(snapshot(f.cpu), snapshot(r.cpu));
    }
  }
}

// Nested hardware loops, with separate bottoms and with one bottom shared
// (both counters count down there), run from blocks as one bundle at a
// time runs them.
TEST(Blocks, NestedLoopsWithSeparateAndSharedBottoms) {
  const std::string src = R"(
    R0 = 0; R1 = 0; R2 = 0;
    P0 = 5; P1 = 3;
    LSETUP (1f, 4f) LC1 = P0;
1:  R1 += 1;
    LSETUP (2f, 3f) LC0 = P1;
2:  R0 += 1;
3:  R0 += 2;
4:  R1 += 3;
    P0 = 4; P1 = 6;
    LSETUP (5f, 6f) LC1 = P0;
5:  R2 += 1;
    LSETUP (6f, 6f) LC0 = P1;
6:  R2 += 5;
)";
  for (bool timing : {false, true}) {
    SCOPED_TRACE("timing " + std::to_string(timing));
    const std::vector<uint8_t> code = Machine::program(src, kSdramCode);
    Machine r(Engine::Reference, timing), f(Engine::Fast, timing);
    r.load(code);
    f.load(code);
    ASSERT_EQ(r.cpu.run(10000), StopReason::Exited);
    ASSERT_EQ(f.cpu.run(10000), StopReason::Exited);
    EXPECT_EQ(f.cpu.s.r(0), 5u * 3 * 3);
    EXPECT_EQ(f.cpu.s.r(1), 5u * 4);
    EXPECT_EQ(snapshot(f.cpu), snapshot(r.cpu));
  }
}

// The core timer (every clock, auto-reload) interrupts straight-line code
// and a hardware loop: the interrupts are taken at the same bundles.
TEST(Blocks, CoreTimerExpiresAtTheSameBundleAsOneBundleAtATime) {
  const std::string src = orgsim::test::supervisor_boot(R"(
    R0.L = tmr; R0.H = tmr;
    [P5 + 24] = R0;                  // EVT6
)") + R"(
evx: HLT;
tmr:
    R7 += 1;
    R6 = R4;
    RTI;
main:
    R7 = 0;
    [--SP] = RETI;
    P3.L = 0x3000; P3.H = 0xffe0;
    R0 = 1; [P3] = R0;               // TCNTL: power
    R0 = 13; [P3 + 4] = R0;          // TPERIOD (and TCOUNT)
    R0 = 0; [P3 + 8] = R0;           // TSCALE: every clock
    R0 = 7; [P3] = R0;               // enable, auto-reload
    R4 = 0;
    R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1;
    R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1;
    R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1; R4 += 1;
    P0 = 100;
    LSETUP (1f, 2f) LC0 = P0;
1:  R4 += 1;
    NOP;
2:  R4 += 1;
    R0 = 0; [P3] = R0;
    R1 = R7;
)";
  for (bool timing : {false, true}) {
    SCOPED_TRACE("timing " + std::to_string(timing));
    Machine r(Engine::Reference, timing, Environment::Operating);
    Machine f(Engine::Fast, timing, Environment::Operating);
    const std::vector<uint8_t> code = Machine::program(src, kL1Code);
    r.load(code, kL1Code);
    f.load(code, kL1Code);
    ASSERT_EQ(r.cpu.run(100000), StopReason::Exited);
    ASSERT_EQ(f.cpu.run(100000), StopReason::Exited);
    EXPECT_GE(r.cpu.s.r(1), 15u);  // about 350 clocks, 14 a period
    EXPECT_EQ(snapshot(f.cpu), snapshot(r.cpu));
  }
}

}  // namespace
}  // namespace orgsim::isa
