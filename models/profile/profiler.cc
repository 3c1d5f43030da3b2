#include "orgsim/models/profile/profiler.h"

#include <cinttypes>

#include "orgsim/models/module/bf537_module.h"

namespace orgsim::models {

namespace {
constexpr uint32_t kBins = 128;     // NAV in mallocr.c
constexpr uint32_t kSizeBytes = 4;  // SIZE_SZ on a 32-bit target
constexpr uint32_t kMaxChunks = 1u << 20;
}  // namespace

HeapProbe::HeapProbe(const isa::ElfImage& image, Reader read) : read_(std::move(read)) {
  // C names carry a leading underscore on bfin-elf.
  uint32_t v = 0;
  if (image.lookup("___malloc_av_", &v)) av_ = v;
  if (image.lookup("___malloc_current_mallinfo", &v)) mallinfo_ = v;
  if (!mallinfo_) av_ = 0;
}

uint32_t HeapProbe::word(uint32_t addr, bool* ok) const {
  uint32_t v = 0;
  if (!read_(addr, &v, 4)) *ok = false;
  return v;
}

HeapState HeapProbe::read() const {
  HeapState h;
  if (!available()) return h;
  bool ok = true;
  h.known = true;
  h.arena = word(mallinfo_, &ok);  // struct mallinfo: arena first
  // bin_at(i) = &av_[2i + 2] - 2 * SIZE_SZ; its fd and bk follow prev_size
  // and size. top = av_[2].
  const uint32_t top = word(av_ + 2 * kSizeBytes, &ok);
  const uint32_t top_size = word(top + kSizeBytes, &ok) & ~3u;
  uint64_t avail = top_size;
  h.largest_free = top_size;
  uint32_t chunks = 0;
  for (uint32_t i = 1; i < kBins && ok; ++i) {
    const uint32_t bin = av_ + (2 * i + 2) * kSizeBytes - 2 * kSizeBytes;
    uint32_t p = word(bin + 3 * kSizeBytes, &ok);  // last(bin) = bin->bk
    while (ok && p != bin) {
      if (++chunks > kMaxChunks || p == 0) {
        h.consistent = false;
        break;
      }
      const uint32_t size = word(p + kSizeBytes, &ok) & ~3u;
      avail += size;
      if (size > h.largest_free) h.largest_free = size;
      p = word(p + 3 * kSizeBytes, &ok);
    }
    if (!h.consistent) break;
  }
  if (!ok) h.consistent = false;
  h.free_chunks = chunks;
  h.free = uint32_t(avail);
  h.in_use = h.arena >= avail ? uint32_t(h.arena - avail) : 0;
  return h;
}

Profiler::Profiler(sc_core::sc_module_name name, Bf537Module& module)
    : sc_module(name),
      module_(module),
      window_(this, "window", sc_core::sc_time(100, sc_core::SC_MS),
              "processor-usage and heap sampling window (Fig. 8.9 of the thesis: 100 ms)") {
  if (window_.get() <= sc_core::SC_ZERO_TIME) {
    throw std::invalid_argument(window_.key() + ": the window must be positive");
  }
  SC_METHOD(sample);
  sensitive << tick_;
  dont_initialize();
}

void Profiler::start() {
  if (const isa::ElfImage* elf = module_.elf()) {
    heap_ = HeapProbe(
        *elf, [this](uint32_t a, void* o, uint32_t n) { return module_.debug_read(a, o, n); });
  }
  started_ = true;
  last_ = sc_core::sc_time_stamp();
  tick_.notify(window_.get());
}

void Profiler::take(const sc_core::sc_time& now) {
  const CoreUsage u = module_.core.usage();
  UsageSample s;
  s.end = now;
  s.length = now - last_;
  s.busy_cycles = u.busy_cycles - last_busy_;
  s.idle_cycles = u.idle_cycles - last_idle_;
  const uint64_t total = s.busy_cycles + s.idle_cycles;
  s.usage_percent = total ? 100.0 * double(s.busy_cycles) / double(total) : 0.0;
  s.heap = heap_.read();
  if (s.heap.in_use > high_water_) high_water_ = s.heap.in_use;
  s.heap_high_water = high_water_;
  samples_.push_back(s);
  last_ = now;
  last_busy_ = u.busy_cycles;
  last_idle_ = u.idle_cycles;
}

void Profiler::sample() {
  take(sc_core::sc_time_stamp());
  // The profiler alone must not keep a simulation alive: when nothing else
  // is scheduled, nothing can happen any more (a core idle for ever), and
  // the kernel is left to run out of events.
  if (!module_.core.finished() && sc_core::sc_pending_activity()) tick_.notify(window_.get());
}

void Profiler::flush() {
  if (!started_) return;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const CoreUsage u = module_.core.usage();
  if (now > last_ || u.busy_cycles != last_busy_ || u.idle_cycles != last_idle_) take(now);
}

void Profiler::write_csv_header(std::FILE* out) {
  std::fprintf(out,
               "module,time_s,window_s,busy_cycles,idle_cycles,usage_percent,heap_arena,"
               "heap_in_use,heap_free,heap_largest_free,heap_high_water\n");
}

void Profiler::write_csv(std::FILE* out, const std::string& module_id, size_t from) const {
  for (size_t k = from; k < samples_.size(); ++k) {
    const UsageSample& s = samples_[k];
    std::fprintf(out, "%s,%.9f,%.9f,%" PRIu64 ",%" PRIu64 ",%.3f,", module_id.c_str(),
                 s.end.to_seconds(), s.length.to_seconds(), s.busy_cycles, s.idle_cycles,
                 s.usage_percent);
    if (s.heap.known) {
      std::fprintf(out, "%u,%u,%u,%u,%u\n", s.heap.arena, s.heap.in_use, s.heap.free,
                   s.heap.largest_free, s.heap_high_water);
    } else {
      std::fprintf(out, ",,,,\n");
    }
  }
}

}  // namespace orgsim::models
