#include "orgsim/models/rtl/rtl_accel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "orgsim/isa/ext_memory.h"
#include "orgsim/models/common/log.h"

// Verilator's headers look for an unqualified sc_time_stamp in a SystemC build.
using sc_core::sc_time_stamp;
#include "Vhessian_accel.h"
#include "verilated.h"

namespace orgsim::models {

namespace {
// The block completes every access within its ARDY time-out (1024 clocks,
// hessian_accel.sv); a little more bounds the wait here.
constexpr unsigned kMaxWaitClocks = 1024 + 64;
// AMBCTL half-word bits: ARDY enable, ARDY polarity (1: ready when high).
constexpr uint16_t kRdyEn = 0x0001, kRdyPol = 0x0002;

sc_core::sc_time ps(uint64_t v) { return sc_core::sc_time(double(v), sc_core::SC_PS); }
}  // namespace

RtlAccel::RtlAccel(sc_core::sc_module_name name, Clocks& clocks, Ebiu& ebiu, unsigned bank,
                   double clock_hz, bool skip_quiet)
    : sc_module(name), clocks_(clocks), ebiu_(ebiu), bank_(bank), skip_quiet_(skip_quiet) {
  if (!(clock_hz >= 1e6 && clock_hz <= 500e6)) throw std::invalid_argument("from 1 MHz to 500 MHz");
  period_ = ps(uint64_t(std::llround(1e12 / clock_hz)));
  context_ = std::make_unique<VerilatedContext>();
  context_->randReset(0);  // every flip-flop starts at 0: deterministic
  top_ = std::make_unique<Vhessian_accel>(context_.get(), "hessian_accel");
  top_->clk = 0;
  top_->bus_cs = 0;
  top_->rst = 1;
  top_->eval();
  for (int k = 0; k < 2; ++k) {
    top_->clk = 1;
    top_->eval();
    top_->clk = 0;
    top_->eval();
  }
  top_->rst = 0;
  top_->eval();
  ebiu.attach_async_device(bank, this);
  SC_THREAD(background);
  SC_METHOD(apply_irq);
  sensitive << irq_ev_;
  dont_initialize();
}

RtlAccel::~RtlAccel() {
  if (top_) top_->final();
}

void RtlAccel::clock() {
  top_->clk = 1;
  top_->eval();
  top_->clk = 0;
  top_->eval();
  ++cycle_;
  ++evaluated_;
  if (stale_ardy_ && !top_->bus_ardy) stale_ardy_ = false;
  const bool irq = top_->irq;
  if (irq != irq_level_) {
    irq_level_ = irq;
    irq_changes_.emplace_back(now(), irq);
    const sc_core::sc_time t = sc_core::sc_time_stamp();
    irq_ev_.notify(now() > t ? now() - t : sc_core::SC_ZERO_TIME);
  }
}

void RtlAccel::advance_to(const sc_core::sc_time& t) {
  const uint64_t p = period_.value();
  const uint64_t target = t.value() / p;  // the last clock edge at or before t
  while (cycle_ < target) {
    if (skip_quiet_ && top_->quiet) {
      skipped_ += target - cycle_;
      cycle_ = target;
      break;
    }
    clock();
  }
}

void RtlAccel::apply_irq() {
  const sc_core::sc_time t = sc_core::sc_time_stamp();
  while (!irq_changes_.empty() && irq_changes_.front().first <= t) {
    if (on_irq) on_irq(irq_changes_.front().second);
    irq_changes_.pop_front();
  }
  if (!irq_changes_.empty()) irq_ev_.notify(irq_changes_.front().first - t);
}

void RtlAccel::background() {
  // While the block has work of its own, follow SystemC time in steps of
  // 64 clocks; while it is quiet, sleep until an access.
  const sc_core::sc_time step = period_ * 64.0;
  for (;;) {
    if (top_->quiet) {
      wait(kick_);
      continue;
    }
    const sc_core::sc_time t = sc_core::sc_time_stamp();
    wait(now() > t ? std::max(step, now() - t) : step, kick_);
    advance_to(sc_core::sc_time_stamp());
  }
}

sc_core::sc_time RtlAccel::beat(uint32_t offset, uint16_t* data, bool write, sc_core::sc_time t) {
  const uint16_t half = ebiu_.ambctl_bank(bank_);
  const isa::AsyncBankConfig b = isa::decode_ambctl_bank(half);
  const sc_core::sc_time sclk = clocks_.sclk_period();
  t = std::max({t, bus_free_, now()});
  advance_to(t);
  // Address, direction and data from the start of the access; the strobe
  // (ARE/AWE with AMS) after the setup cycles.
  top_->bus_we = write;
  top_->bus_addr = (offset >> 1) & 15;
  top_->bus_wdata = write ? *data : 0;
  top_->eval();
  const sc_core::sc_time strobe = t + sclk * double(b.setup);
  advance_to(strobe);
  top_->bus_cs = 1;
  top_->eval();
  const sc_core::sc_time programmed =
      strobe + sclk * double(write ? b.write_access : b.read_access);
  sc_core::sc_time end = programmed;
  const bool ardy = (half & kRdyEn) && (half & kRdyPol);
  if (ardy) {
    // The EBIU samples ARDY on SCLK edges from the end of the programmed
    // access time; the access ends one SCLK after it is sampled ready.
    advance_to(programmed);
    if (stale_ardy_) {
      // The last access's ARDY has not fallen yet: the EBIU takes it for
      // this one's (as a board with this timing would).
      ++timing_violations_;
      if (!warned_stale_) {
        warned_stale_ = true;
        log_warning(this,
                    "ARDY of the previous access still high when this one sampled it: "
                    "bank " +
                        std::to_string(bank_) +
                        "'s hold + setup + access time is shorter than the accelerator's "
                        "strobe synchroniser (3 FPGA clocks); lengthen EBIU_AMBCTL" +
                        std::to_string(bank_ / 2) + " (data and ARDY are stale)");
      }
    }
    for (unsigned n = 0; !top_->bus_ardy && n < kMaxWaitClocks; ++n) clock();
    const uint64_t s = sclk.value();
    const sc_core::sc_time ready = ps((now().value() + s - 1) / s * s + s);
    end = std::max(programmed, ready);
    advance_to(end);
  } else {
    if ((half & kRdyEn) && !warned_polarity_) {
      warned_polarity_ = true;
      log_warning(this, "EBIU_AMBCTL bank " + std::to_string(bank_) +
                            ": ARDY enabled active low, but the accelerator drives ARDY high "
                            "when ready (set B" +
                            std::to_string(bank_) +
                            "RDYPOL): accesses end at their programmed time");
    }
    advance_to(programmed);
    if (!top_->bus_ardy && !warned_timing_) {
      warned_timing_ = true;
      log_warning(this,
                  "an access to the accelerator ended before it answered (enable ARDY "
                  "for its bank, or lengthen the access time): read data are stale");
    }
  }
  if (!write) *data = top_->bus_rdata;
  // The strobe falls at the access's end; the block sees it through its
  // synchroniser and drops ARDY while the bus goes on (hold, the next
  // access's setup and access time: the driver's timing leaves ARDY low
  // again before the next access samples it; docs/rtl.md).
  top_->bus_cs = 0;
  top_->eval();
  stale_ardy_ = top_->bus_ardy;
  const sc_core::sc_time done = end + sclk * double(b.hold);
  bus_free_ = done;
  return done;
}

sc_core::sc_time RtlAccel::async_access(uint32_t offset, uint8_t* data, unsigned len, bool write,
                                        const sc_core::sc_time& at) {
  if (len == 0) return sc_core::SC_ZERO_TIME;
  const isa::AsyncBankConfig b = isa::decode_ambctl_bank(ebiu_.ambctl_bank(bank_));
  const sc_core::sc_time per =
      clocks_.sclk_period() * double(b.setup + (write ? b.write_access : b.read_access) + b.hold);
  // 16-bit bus beats, low address first; a byte access uses its lane.
  sc_core::sc_time t = at;
  unsigned beats = 0;
  for (unsigned k = 0; k < len; k += 2) {
    const uint32_t a = offset + k;
    const bool byte = len - k == 1;
    const unsigned lane = a & 1;
    uint16_t w = 0;
    if (write) {
      if (byte) {
        w = uint16_t(data[k] << (8 * lane));
      } else {
        std::memcpy(&w, data + k, 2);
      }
    }
    t = beat(a & ~1u, &w, write, t);
    if (!write) {
      if (byte) {
        data[k] = uint8_t(w >> (8 * lane));
      } else {
        std::memcpy(data + k, &w, 2);
      }
    }
    ++beats;
  }
  beats_ += beats;
  if (!top_->quiet) kick_.notify(sc_core::SC_ZERO_TIME);
  const sc_core::sc_time took = t - at, base = per * double(beats);
  const sc_core::sc_time extra = took > base ? took - base : sc_core::SC_ZERO_TIME;
  ardy_hold_ += extra;
  return extra;
}

}  // namespace orgsim::models
