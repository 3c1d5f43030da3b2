#include "orgsim/models/common/clocks.h"

#include <cmath>

namespace orgsim::models {

uint32_t Clocks::cclk_per_sclk() const {
  const double r = cclk_hz_ / sclk_hz_;
  return r < 1 ? 1u : uint32_t(std::lround(r));
}

void Clocks::set(double clkin_hz, double cclk_hz, double sclk_hz) {
  clkin_hz_ = clkin_hz;
  cclk_hz_ = cclk_hz;
  sclk_hz_ = sclk_hz;
  cclk_period_ = sc_core::sc_time(std::round(1e12 / cclk_hz), sc_core::SC_PS);
  sclk_period_ = sc_core::sc_time(std::round(1e12 / sclk_hz), sc_core::SC_PS);
  for (auto& f : listeners_) f();
}

uint64_t Clocks::cclk_cycles(const sc_core::sc_time& t) const {
  return t.value() / cclk_period_.value();
}

uint64_t Clocks::sclk_cycles(const sc_core::sc_time& t) const {
  return t.value() / sclk_period_.value();
}

}  // namespace orgsim::models
