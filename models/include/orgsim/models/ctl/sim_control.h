// orgsim's simulation-control block (not a BF537 peripheral): trace markers
// and a clean end of run for firmware, each at the cost of one MMR store.
// Addresses in orgsim/bf537.h (ORGSIM_CTL_*); docs/platform.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "orgsim/models/common/peripheral.h"

namespace orgsim::models {

struct Marker {
  sc_core::sc_time time;
  std::string name;
  uint32_t value;
};

class SimControl : public Peripheral {
 public:
  SimControl(sc_core::sc_module_name name, Clocks& clocks);

  // Reads a NUL-terminated string of guest memory (at most 127 bytes).
  std::function<std::string(uint32_t addr)> read_string;
  // The firmware asked to end the run with this code.
  std::function<void(int code)> on_exit;
  // Every marker as it is emitted (the organism's trace writer listens).
  std::function<void(const Marker&)> on_marker;
  const std::vector<Marker>& markers() const { return markers_; }

 private:
  std::vector<Marker> markers_;
  uint32_t value_ = 0;
};

}  // namespace orgsim::models
