// The ISS's view of the address space: a page table of direct host pointers
// for RAM (the SystemC wrapper hands in DMI pointers here) and a slow path,
// called through a plain function pointer, for MMRs and everything unmapped.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

namespace orgsim::isa {

enum class AccessResult : uint8_t { Ok, Unmapped, Error };

// Slow-path handler: returns Ok when it served the access. `data` holds the
// value (little-endian, `size` bytes). `cycles` may be raised by the handler
// to report the latency of the access in core cycles (timing layer).
using SlowAccessFn = AccessResult (*)(void* context, uint32_t addr, void* data, unsigned size,
                                      bool write, uint32_t* cycles);

class Memory {
 public:
  static constexpr unsigned kPageBits = 12;
  static constexpr uint32_t kPageSize = 1u << kPageBits;
  static constexpr uint32_t kPageCount = 1u << (32 - kPageBits);

  Memory();

  // Maps [base, base+size) to host memory; both must be page aligned.
  void map_direct(uint32_t base, uint32_t size, uint8_t* host, bool writable = true);
  void unmap(uint32_t base, uint32_t size);
  // Allocates and owns zeroed host memory for the range.
  uint8_t* map_ram(uint32_t base, uint32_t size, bool writable = true);
  void set_slow_path(SlowAccessFn fn, void* context) {
    slow_fn_ = fn;
    slow_context_ = context;
  }

  // Host pointer for addr if it is direct-mapped, else nullptr.
  uint8_t* host_read_ptr(uint32_t addr) const {
    uint8_t* page = read_pages_[addr >> kPageBits];
    return page ? page + (addr & (kPageSize - 1)) : nullptr;
  }
  uint8_t* host_write_ptr(uint32_t addr) const {
    uint8_t* page = write_pages_[addr >> kPageBits];
    return page ? page + (addr & (kPageSize - 1)) : nullptr;
  }

  // Accesses of 1, 2 or 4 bytes that do not cross a page (the core only issues
  // aligned accesses). Return false when nothing serves the address.
  template <typename T>
  bool read(uint32_t addr, T& value, uint32_t* cycles = nullptr) {
    if (uint8_t* p = host_read_ptr(addr)) {
      std::memcpy(&value, p, sizeof(T));
      return true;
    }
    return slow(addr, &value, sizeof(T), false, cycles);
  }
  template <typename T>
  bool write(uint32_t addr, T value, uint32_t* cycles = nullptr) {
    if (uint8_t* p = host_write_ptr(addr)) {
      std::memcpy(p, &value, sizeof(T));
      if (code_pages_[addr >> kPageBits]) note_code_write(addr, sizeof(T));
      return true;
    }
    return slow(addr, &value, sizeof(T), true, cycles);
  }

  // Byte-wise debug access for loaders, GDB and syscalls; crosses pages and
  // goes through the slow path for non-direct addresses.
  bool read_block(uint32_t addr, void* out, uint32_t len);
  bool write_block(uint32_t addr, const void* in, uint32_t len);

  // Code that has been predecoded: each page keeps the byte range decoded
  // from it, and a write into that range bumps the page's generation (and
  // code_writes()), so a decoded bundle is reused only while the generation
  // it was decoded at is current. Data next to code on a page does not
  // disturb it. Changes of the map (and IFLUSH) bump code_generation(),
  // which drops every decoded bundle.
  void mark_code(uint32_t addr, unsigned len);
  uint32_t page_generation(uint32_t addr) const { return page_gen_[addr >> kPageBits]; }
  uint64_t code_writes() const { return code_writes_; }
  uint64_t code_generation() const { return code_generation_; }
  void invalidate_code() {
    ++code_generation_;
    ++code_writes_;
    notify_code_write();
  }
  // A flag set on every write into decoded code (the core's basic block in
  // flight must end after the bundle that made it).
  void set_code_write_flag(bool* flag) { code_write_flag_ = flag; }
  bool* code_write_flag() const { return code_write_flag_; }
  // Other bus masters (DMA, a debugger) that write RAM through their own host
  // pointers must report it, or stale decoded code could run.
  void note_external_write(uint32_t addr, uint32_t len);

 private:
  bool slow(uint32_t addr, void* data, unsigned size, bool write, uint32_t* cycles);
  void note_code_write(uint32_t addr, unsigned size) {
    const CodeRange r = code_range_[addr >> kPageBits];
    const uint32_t off = addr & (kPageSize - 1);
    if (off < r.hi && off + size > r.lo) {
      ++page_gen_[addr >> kPageBits];
      ++code_writes_;
      notify_code_write();
    }
  }
  void notify_code_write() {
    if (code_write_flag_) *code_write_flag_ = true;
  }

  // The page tables are 21 MB of zeros: calloc lets the OS supply zero pages
  // on first touch instead of clearing it all at start-up.
  struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
  };
  template <typename T>
  using Table = std::unique_ptr<T[], FreeDeleter>;
  Table<uint8_t*> read_pages_;
  Table<uint8_t*> write_pages_;
  Table<uint8_t> code_pages_;
  Table<uint32_t> page_gen_;
  struct CodeRange {
    uint16_t lo, hi;  // offsets in the page; hi == 0: nothing decoded
  };
  Table<CodeRange> code_range_;
  uint64_t code_writes_ = 0;
  std::vector<Table<uint8_t>> owned_;
  SlowAccessFn slow_fn_ = nullptr;
  void* slow_context_ = nullptr;
  uint64_t code_generation_ = 0;
  bool* code_write_flag_ = nullptr;
};

}  // namespace orgsim::isa
