#include "fuzz_harness.h"

#include <sys/mman.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

namespace orgsim::fuzz {

using namespace orgsim::isa;

Bf537Map::Bf537Map()
    : regions_{{0, kSdramSize, 0, false},
               {kScratch, kScratchSize, kSdramSize, false},
               {kL1DataA, kL1DataSize, kSdramSize + kScratchSize, true},
               {kL1DataB, kL1DataSize, kSdramSize + kScratchSize + kL1DataSize, true},
               {kL1Code, kL1CodeSize, kSdramSize + kScratchSize + 2 * kL1DataSize, true}} {
  // One host mapping for every region, so that wiping it is one madvise.
  host_size_ = kSdramSize + kScratchSize + 2 * kL1DataSize + kL1CodeSize;
  void* p = mmap(nullptr, host_size_, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) {
    std::perror("fuzz: mmap");
    std::abort();
  }
  host_ = static_cast<uint8_t*>(p);
  // The page table is set once: remapping 128 MiB per input would cost
  // more than the run. prepare() only toggles the small L1 regions.
  for (const Region& r : regions_) {
    if (!r.operating_only) mem_.map_direct(r.base, r.size, host_ + r.offset);
  }
}

Bf537Map::~Bf537Map() { munmap(host_, host_size_); }

Memory& Bf537Map::prepare(Environment env) {
  detach();
  wipe();
  const bool op = env == Environment::Operating;
  if (op != l1_mapped_) {
    for (const Region& r : regions_) {
      if (!r.operating_only) continue;
      if (op) {
        mem_.map_direct(r.base, r.size, host_ + r.offset);
      } else {
        mem_.unmap(r.base, r.size);
      }
    }
    l1_mapped_ = op;
  }
  const uint16_t emuexcpt = 0x0025;
  std::memcpy(host_, &emuexcpt, 2);
  return mem_;
}

namespace {

// Without the memcmp interceptor and without ASan checks on every load: this
// runs over every resident page of a mapping ASan never poisons, and was a
// tenth of the fuzzer's time.
__attribute__((no_sanitize("address"))) bool page_is_zero(const uint8_t* page) {
  const uint64_t* w = reinterpret_cast<const uint64_t*>(page);
  uint64_t acc = 0;
  for (size_t k = 0; k < Memory::kPageSize / 8; ++k) acc |= w[k];
  return acc == 0;
}

}  // namespace

void Bf537Map::wipe() {
  // Zeroes the pages that are resident (the only ones a run can have
  // written) and keeps them: a madvise(MADV_DONTNEED) per input, and the
  // page faults after it, cost more than the run. When more than a few
  // pages have piled up they are all dropped.
  const size_t pages = host_size_ / Memory::kPageSize;
  resident_.resize(pages);
  if (mincore(host_, host_size_, resident_.data()) != 0) {
    std::perror("fuzz: mincore");
    std::abort();
  }
  size_t count = 0;
  for (size_t n = 0; n < pages; ++n) {
    if (!(resident_[n] & 1)) continue;
    ++count;
    uint8_t* page = host_ + n * Memory::kPageSize;
    if (!page_is_zero(page)) std::memset(page, 0, Memory::kPageSize);
  }
  if (count > kMaxResidentPages) madvise(host_, host_size_, MADV_DONTNEED);
}

Bf537Map& bf537_map() {
  static Bf537Map map;
  return map;
}

void install_event_stubs(Cpu& cpu, uint32_t stub_base) {
  static const uint16_t kStubs[] = {
      0x31c4, 0x6410, 0x3e20, 0x0012,  // +0:  R0 = RETX; R0 += 2; RETX = R0; RTX;
      0x0011,                          // +8:  RTI;
      0x0013,                          // +10: RTN;
      0x0014,                          // +12: RTE;
  };
  cpu.mem.write_block(stub_base, kStubs, sizeof kStubs);
  for (unsigned ivg = 0; ivg < 16; ++ivg) cpu.evt[ivg] = stub_base + 8;
  cpu.evt[IVG_EMU] = stub_base + 12;
  cpu.evt[IVG_NMI] = stub_base + 10;
  cpu.evt[IVG_EVX] = stub_base;
}

void set_sane_registers(Cpu& cpu, Environment env) {
  CpuState& s = cpu.s;
  static const uint32_t kData[8] = {0,          1,          0xFFFFFFFF, 0x7FFFFFFF,
                                    0x80000000, 0x12345678, 0x00008000, 0x00003000};
  for (unsigned n = 0; n < 8; ++n) s.r(n) = kData[n];
  const bool op = env == Environment::Operating;
  const uint32_t ptrs[6] = {0x1000,
                            0x2000,
                            op ? kL1DataA + 0x100 : 0x10000u,
                            op ? kL1DataB + 0x200 : 0x20000u,
                            0x7FFF00,
                            op ? kScratch + 0x800 : 0x400000u};
  for (unsigned n = 0; n < 6; ++n) s.p(n) = ptrs[n];
  const uint32_t ibase = op ? kL1DataB + 0x1000 : 0x4000u;
  static const uint32_t kModify[4] = {4, 0xFFFFFFFC, 8, 0x100};
  static const uint32_t kLength[4] = {0, 0x40, 0, 0x100};
  for (unsigned n = 0; n < 4; ++n) {
    s.i[n] = ibase + 0x400 * n;
    s.b[n] = s.i[n];
    s.m[n] = kModify[n];
    s.l[n] = kLength[n];
  }
  // The stack at the top of SDRAM, in every mode, as orgsim-run sets it.
  s.sp() = kSdramSize;
  s.fp() = kSdramSize;
  s.usp = kSdramSize;
  cpu.ksp = kSdramSize;
}

AccessResult SystemMmrStubs::access(void* context, uint32_t addr, void* data, unsigned size,
                                    bool write, uint32_t*) {
  static const uint32_t kBase[4] = {0xFFC00680, 0xFFC00800, 0xFFC00900, 0xFFC03200};
  static const uint32_t kSize[4] = {0x0C, 0x60, 0x60, 0x10};
  auto* self = static_cast<SystemMmrStubs*>(context);
  for (unsigned n = 0; n < 4; ++n) {
    if (addr >= kBase[n] && addr - kBase[n] + size <= kSize[n]) {
      uint8_t* p = self->bytes[n] + (addr - kBase[n]);
      if (write) {
        std::memcpy(p, data, size);
      } else {
        std::memcpy(data, p, size);
      }
      return AccessResult::Ok;
    }
  }
  return AccessResult::Unmapped;
}

FuzzSyscalls::FuzzSyscalls() : host_({"fuzz", "arg1"}, "") {}

void FuzzSyscalls::attach(Cpu& cpu) {
  cpu.hooks().syscall = &FuzzSyscalls::hook;
  cpu.hooks().syscall_context = this;
}

bool FuzzSyscalls::hook(void* context, Cpu& cpu) {
  auto* self = static_cast<FuzzSyscalls*>(context);
  const uint32_t nr = cpu.preg(0);
  uint32_t a[3] = {};
  for (unsigned k = 0; k < 3; ++k) {
    uint8_t raw[4];
    if (cpu.mem.read_block(cpu.dreg(0) + 4 * k, raw, 4)) std::memcpy(&a[k], raw, 4);
  }
  const bool stdio = a[0] <= 2;
  if (stdio && (nr == GLOSS_read || nr == GLOSS_write || nr == GLOSS_lseek)) {
    uint32_t result = 0, err = 0;
    if (nr == GLOSS_write) {
      result = a[2];  // swallowed
    } else if (nr == GLOSS_lseek) {
      result = 0xFFFFFFFF;
      err = to_newlib_errno(29 /* ESPIPE */);
    }
    cpu.set_dreg(0, result);
    cpu.set_dreg(1, 0);
    cpu.set_dreg(2, err);
    return true;
  }
  return self->host_.handle(cpu);
}

void null_console(void*, const char*, size_t) {}

StopReason run_bounded(Cpu& cpu, uint64_t bundles) {
  StopReason why;
  try {
    why = cpu.run(bundles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: C++ exception escaped Cpu::run at PC 0x%08x: %s\n", cpu.s.pc,
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: unknown exception escaped Cpu::run at PC 0x%08x\n", cpu.s.pc);
    std::abort();
  }
  switch (why) {
    case StopReason::Exited:
    case StopReason::InsnLimit:
    case StopReason::Fault:
    case StopReason::Breakpoint:
    case StopReason::Idle:
    case StopReason::Killed: break;
    default:
      // None, or HostRequest that nobody requested.
      std::fprintf(stderr, "fuzz: Cpu::run returned stop reason %d\n", int(why));
      std::abort();
  }
  return why;
}

}  // namespace orgsim::fuzz
