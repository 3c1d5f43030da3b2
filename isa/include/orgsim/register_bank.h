// Memory-mapped registers as data: every peripheral model (models/) and the
// core MMRs of the ISS (isa/src/core_mmrs.cc) declare their registers (name,
// offset, width, reset value, access) in a table and hang behaviour on
// read/write callbacks, in the manner of VCML's reg<T>, instead of a
// hand-written address switch. Plain C++ (no SystemC), so that isa/ and
// models/ share it. The bank also implements the bus rules of the BF537 MMRs:
// an access of the wrong width or to an offset with no register is a bus
// error (the core then takes a hardware-error interrupt, HWERRCAUSE "system
// MMR error", or, for a core MMR, an illegal-access exception).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace orgsim {

enum class Access : uint8_t {
  ReadWrite,
  ReadOnly,   // writes are ignored (the Hardware Reference: no effect)
  WriteOnly,  // reads return 0
  W1C,        // writing 1 clears a bit (status registers); reads as stored
  // Readable; a write is a bus error (core MMRs the GNU simulator rejects
  // writes to, e.g. DTEST_DATA2).
  ReadOnlyWriteError,
};

struct RegisterSpec {
  const char* name;
  uint32_t offset;  // from the block's base
  uint8_t width;    // bytes: 2 or 4 (the width the bus requires)
  uint32_t reset;
  Access access = Access::ReadWrite;
  uint32_t writable = 0xFFFFFFFF;  // bits a write can change (others keep their value)
};

class Register {
 public:
  // storage: where the value lives when the owner keeps it in its own
  // fields (the core's MMU and event registers, which its hot paths read
  // directly; the owner initialises them, reset() sets them); nullptr: in
  // the register.
  explicit Register(const RegisterSpec& spec, uint32_t* storage = nullptr)
      : spec_(spec), value_(spec.reset), storage_(storage) {}

  const char* name() const { return spec_.name; }
  uint32_t offset() const { return spec_.offset; }
  unsigned width() const { return spec_.width; }
  uint32_t reset_value() const { return spec_.reset; }
  Access access() const { return spec_.access; }

  // The stored value, without side effects (models, debuggers, tests).
  uint32_t get() const { return storage_ ? *storage_ : value_; }
  void set(uint32_t v) { stored() = v & mask(); }
  void set_bits(uint32_t bits) { set(get() | bits); }
  void clear_bits(uint32_t bits) { set(get() & ~bits); }
  void reset() { stored() = spec_.reset; }
  uint32_t mask() const { return spec_.width == 4 ? 0xFFFFFFFFu : 0xFFFFu; }

  // A bus read: on_read (if any) supplies the value, else the stored one.
  std::function<uint32_t()> on_read;
  // A bus write, after the access rule has produced the new stored value;
  // `old` is the value before, `written` the raw data on the bus.
  std::function<void(uint32_t old, uint32_t written)> on_write;
  // Replaces the access rule: the callback decides what is stored.
  std::function<void(uint32_t written)> on_raw_write;

  uint32_t bus_read() const;
  // false: the access rule refuses the write (ReadOnlyWriteError).
  bool bus_write(uint32_t data);

 private:
  uint32_t& stored() { return storage_ ? *storage_ : value_; }
  RegisterSpec spec_;
  uint32_t value_;
  uint32_t* storage_;
};

// Why a bus access failed (for the log line and the response status).
enum class BusError : uint8_t { None, NoRegister, WrongWidth, ReadOnly };

class RegisterBank {
 public:
  explicit RegisterBank(std::string owner) : owner_(std::move(owner)) {}
  // Registers keep their addresses (a deque): models hold references.
  void add(const std::vector<RegisterSpec>& table);
  Register& add(const RegisterSpec& spec, uint32_t* storage = nullptr);

  Register& operator[](uint32_t offset);  // throws std::out_of_range: a model bug
  Register* find(uint32_t offset);
  Register* find(const std::string& name);
  const std::deque<Register>& registers() const { return regs_; }
  const std::string& owner() const { return owner_; }

  // One bus access of `size` bytes at `offset` (data little-endian).
  BusError access(uint32_t offset, void* data, unsigned size, bool write);
  void reset();

 private:
  std::string owner_;
  std::deque<Register> regs_;
  // (offset, register) sorted by offset: find() is a binary search.
  std::vector<std::pair<uint32_t, Register*>> by_offset_;
};

const char* bus_error_name(BusError e);

}  // namespace orgsim
