// The clocks of one BF537: CLKIN from the board, CCLK and SCLK from the PLL.
// Timed peripherals read their periods here when they schedule, and register
// a listener to rescale work in flight when firmware reprograms the PLL.
#pragma once

#include <cstdint>
#include <functional>
#include <systemc>
#include <vector>

namespace orgsim::models {

class Clocks {
 public:
  double clkin_hz() const { return clkin_hz_; }
  double cclk_hz() const { return cclk_hz_; }
  double sclk_hz() const { return sclk_hz_; }
  // Periods rounded to whole picoseconds (the kernel's resolution).
  const sc_core::sc_time& cclk_period() const { return cclk_period_; }
  const sc_core::sc_time& sclk_period() const { return sclk_period_; }
  uint32_t cclk_per_sclk() const;

  void set(double clkin_hz, double cclk_hz, double sclk_hz);
  // Called after every change (the PLL's relock, or a divider write).
  void on_change(std::function<void()> listener) { listeners_.push_back(std::move(listener)); }

  // Whole periods in a time span (rounded down) and back.
  uint64_t cclk_cycles(const sc_core::sc_time& t) const;
  uint64_t sclk_cycles(const sc_core::sc_time& t) const;
  sc_core::sc_time cclks(uint64_t n) const { return cclk_period_ * double(n); }
  sc_core::sc_time sclks(uint64_t n) const { return sclk_period_ * double(n); }

 private:
  double clkin_hz_ = 25e6, cclk_hz_ = 250e6, sclk_hz_ = 50e6;
  sc_core::sc_time cclk_period_{4000, sc_core::SC_PS}, sclk_period_{20000, sc_core::SC_PS};
  std::vector<std::function<void()>> listeners_;
};

}  // namespace orgsim::models
