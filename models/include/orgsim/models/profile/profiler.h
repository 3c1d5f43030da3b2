// Profiling that does not change the firmware's behaviour: per window of
// simulated time, the core's busy and idle cycles (processor usage as the
// thesis' Fig. 8.9 plots it) and the state of newlib's heap read from guest
// memory by the host, as newlib's own mallinfo() would compute it (arena,
// in use, free, largest free chunk), with the high-water mark of the use.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/isa/elf.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::models {

class Bf537Module;

struct HeapState {
  bool known = false;  // the ELF links newlib's malloc
  uint32_t arena = 0;  // bytes obtained from sbrk
  uint32_t in_use = 0;
  uint32_t free = 0;  // free chunks and the top chunk
  uint32_t largest_free = 0;
  uint32_t free_chunks = 0;
  bool consistent = true;  // false: the walk met a corrupt list and stopped
};

// Reads newlib's malloc state (mallocr.c: __malloc_av_ bins, the top chunk,
// __malloc_current_mallinfo.arena) through a debug-read function.
class HeapProbe {
 public:
  using Reader = std::function<bool(uint32_t addr, void* out, uint32_t len)>;
  HeapProbe() = default;
  HeapProbe(const isa::ElfImage& image, Reader read);
  bool available() const { return av_ != 0; }
  HeapState read() const;

 private:
  uint32_t word(uint32_t addr, bool* ok) const;
  Reader read_;
  uint32_t av_ = 0, mallinfo_ = 0;
};

struct UsageSample {
  sc_core::sc_time end;     // end of the window
  sc_core::sc_time length;  // the window's length (the last may be shorter)
  uint64_t busy_cycles = 0, idle_cycles = 0;
  double usage_percent = 0;
  HeapState heap;
  uint32_t heap_high_water = 0;
};

class Profiler : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Profiler);
  Profiler(sc_core::sc_module_name name, Bf537Module& module);

  // Starts sampling (after the ELF is loaded: the heap probe needs it).
  void start();
  // Closes the last, partial window at the current time.
  void flush();
  const std::vector<UsageSample>& samples() const { return samples_; }
  const sc_core::sc_time& window() const { return window_.get(); }
  // usage.csv: one row per window.
  // The rows of samples from index `from` on (a run writing as it goes).
  void write_csv(std::FILE* out, const std::string& module_id, size_t from = 0) const;
  static void write_csv_header(std::FILE* out);
  // An allocation failure the firmware reported (time, size).
  struct AllocFailure {
    sc_core::sc_time time;
    uint32_t size;
  };
  std::vector<AllocFailure>& alloc_failures() { return failures_; }

 private:
  void sample();
  void take(const sc_core::sc_time& now);

  Bf537Module& module_;
  Property<sc_core::sc_time> window_;
  HeapProbe heap_;
  std::vector<UsageSample> samples_;
  std::vector<AllocFailure> failures_;
  sc_core::sc_time last_;
  uint64_t last_busy_ = 0, last_idle_ = 0;
  uint32_t high_water_ = 0;
  bool started_ = false;
  sc_core::sc_event tick_;
};

}  // namespace orgsim::models
