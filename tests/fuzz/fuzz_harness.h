// Shared pieces of the libFuzzer targets: a BF537 memory map that is built
// once and wiped between runs (a fresh 128 MiB map per input would cost more
// than the run itself), harmless event handlers for the operating
// environment, and a syscall hook that keeps guest programs away from the
// fuzzer's own standard streams.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "orgsim/isa/cpu.h"
#include "orgsim/isa/memory.h"
#include "orgsim/isa/syscalls.h"

namespace orgsim::fuzz {

// The BF537 map orgsim-run builds (isa/run/orgsim_run.cc, after the GNU
// simulator's machs.c): SDRAM at 0 and scratch SRAM in both environments,
// the L1 SRAMs only in the operating one.
constexpr uint32_t kSdramSize = 128 * 1024 * 1024;
constexpr uint32_t kScratch = 0xFFB00000, kScratchSize = 0x1000;
constexpr uint32_t kL1DataA = 0xFF800000, kL1DataB = 0xFF900000, kL1DataSize = 0x8000;
constexpr uint32_t kL1Code = 0xFFA00000, kL1CodeSize = 0x14000;

class Bf537Map {
 public:
  Bf537Map();
  ~Bf537Map();
  Bf537Map(const Bf537Map&) = delete;
  Bf537Map& operator=(const Bf537Map&) = delete;

  // Zeroes every region, maps the ones `env` has, leaves the EMUEXCPT at 0
  // that orgsim-run leaves there, and detaches any core from the slow path.
  isa::Memory& prepare(isa::Environment env);
  isa::Memory& memory() { return mem_; }
  // Call after the Cpu using memory() is gone: the slow path points at it.
  void detach() { mem_.set_slow_path(nullptr, nullptr); }

 private:
  struct Region {
    uint32_t base, size;
    uint32_t offset;  // in host_
    bool operating_only;
  };
  isa::Memory mem_;
  Region regions_[5];
  void wipe();
  static constexpr size_t kMaxResidentPages = 64;
  uint8_t* host_ = nullptr;
  size_t host_size_ = 0;
  std::vector<unsigned char> resident_;
  bool l1_mapped_ = false;
};

// The process-wide map (libFuzzer runs inputs one at a time).
Bf537Map& bf537_map();

// Writes harmless handlers into L1 instruction memory at `stub_base` (needs
// 32 bytes) and points every EVT entry at them: the exception handler skips
// the faulting halfword (RETX += 2) so random code keeps moving, the others
// just return.
void install_event_stubs(isa::Cpu& cpu, uint32_t stub_base);

// Registers with a spread of values, and pointers into memory that exists in
// `env` (data in SDRAM or L1, stack at the top of SDRAM or scratch).
void set_sane_registers(isa::Cpu& cpu, isa::Environment env);

// Stub storage for the system MMR blocks the GNU simulator maps on the BF537.
struct SystemMmrStubs {
  uint8_t bytes[4][0x60] = {};
  static isa::AccessResult access(void* context, uint32_t addr, void* data, unsigned size,
                                  bool write, uint32_t* cycles);
};

// libgloss system calls through the real HostSyscalls (no sandbox: no file
// system access), except that calls on descriptors 0-2 are answered here so
// that a guest cannot read the fuzzer's stdin, write to its output or move
// its file offsets.
class FuzzSyscalls {
 public:
  FuzzSyscalls();
  void attach(isa::Cpu& cpu);

 private:
  static bool hook(void* context, isa::Cpu& cpu);
  isa::HostSyscalls host_;
};

// Console output (OUTC, DBG...) is dropped.
void null_console(void*, const char*, size_t);

// Runs at most `bundles` bundles; a C++ exception escaping Cpu::run or an
// impossible stop reason aborts (a finding).
isa::StopReason run_bounded(isa::Cpu& cpu, uint64_t bundles);

}  // namespace orgsim::fuzz
