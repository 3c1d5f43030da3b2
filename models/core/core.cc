#include "orgsim/models/core/core.h"

#include <cstring>

#include "orgsim/bf537.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/common/log.h"
#include "orgsim/models/sic/sic.h"

namespace orgsim::models {

using isa::StopReason;

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "running";
    case StopReason::Exited: return "exited";
    case StopReason::InsnLimit: return "instruction limit";
    case StopReason::Fault: return "fault";
    case StopReason::Breakpoint: return "breakpoint";
    case StopReason::Idle: return "idle";
    case StopReason::HostRequest: return "host request";
    case StopReason::Killed: return "killed";
    case StopReason::CycleLimit: return "cycle limit";
  }
  return "?";
}

Core::Core(sc_core::sc_module_name name, Clocks& clocks)
    : sc_module(name),
      socket("socket"),
      clocks_(clocks),
      quantum_(this, "quantum", sc_core::sc_time(1, sc_core::SC_US),
               "temporal-decoupling quantum (docs/platform.md)"),
      timing_(this, "timing", true, "run the cycle model (off: one cycle per bundle)"),
      caches_(this, "caches", std::string("mmr"),
              "L1 cache behaviour: mmr (IMEM/DMEM_CONTROL and CPLBs), all, off") {
  cpu_ = std::make_unique<isa::Cpu>(memory_);
  if (quantum_.get() <= sc_core::SC_ZERO_TIME) {
    throw std::invalid_argument(quantum_.key() + ": the quantum must be positive");
  }
  tlm_utils::tlm_quantumkeeper::set_global_quantum(quantum_.get());
  qk_.reset();
  isa::Cpu& cpu = *cpu_;
  cpu.set_environment(isa::Environment::Operating);
  cpu.set_idle_warp(false);
  cpu.enable_timing(timing_.get());
  if (caches_.get() == "mmr") {
    cpu.timing().set_cache_mode(isa::CacheMode::FromMmrs);
  } else if (caches_.get() == "all") {
    cpu.timing().set_cache_mode(isa::CacheMode::AllCached);
  } else if (caches_.get() == "off") {
    cpu.timing().set_cache_mode(isa::CacheMode::Off);
  } else {
    throw std::invalid_argument(caches_.key() + ": '" + caches_.get() +
                                "' is not one of mmr, all, off");
  }
  cpu.hooks().context = this;
  cpu.hooks().system_mmr = &Core::system_mmr;
  cpu.hooks().bus_device = &Core::bus_device;
  isa::ExternalTiming ext;
  ext.context = this;
  ext.latency = &Core::external_latency_hook;
  cpu.timing().set_external(ext);
  socket.register_invalidate_direct_mem_ptr(this, &Core::invalidate_direct_mem_ptr);
  SC_THREAD(run_thread);
}

Core::~Core() = default;

void Core::connect_sic(Sic* sic) {
  sic_ = sic;
  sic_->on_change = [this] { irq_changed(); };
}

void Core::add_dmi_region(uint32_t base, uint32_t size, bool writable, const std::string& what) {
  regions_.push_back({base, size, writable, what});
  dmi_dirty_ = true;
}

void Core::map_dmi() {
  for (DmiRegion& r : regions_) {
    if (r.mapped) memory_.unmap(r.base, r.size);
    r.mapped = false;
    tlm::tlm_generic_payload tx;
    tx.set_address(r.base);
    tx.set_command(r.writable ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    tlm::tlm_dmi dmi;
    if (!socket->get_direct_mem_ptr(tx, dmi)) {
      throw std::runtime_error(std::string(name()) + ": no direct memory access to " + r.what);
    }
    if (dmi.get_start_address() > r.base || dmi.get_end_address() < uint64_t(r.base) + r.size - 1) {
      throw std::runtime_error(std::string(name()) + ": DMI for " + r.what +
                               " does not cover the region");
    }
    uint8_t* host = dmi.get_dmi_ptr() + (r.base - dmi.get_start_address());
    memory_.map_direct(r.base, r.size, host, r.writable && dmi.is_write_allowed());
    r.mapped = true;
  }
  memory_.invalidate_code();
  dmi_dirty_ = false;
}

void Core::invalidate_direct_mem_ptr(sc_dt::uint64, sc_dt::uint64) {
  dmi_dirty_ = true;
  poke();
}

sc_core::sc_time Core::chunk_time(uint64_t cycles_since_start) const {
  return chunk_local0_ + clocks_.cclks(cycles_since_start);
}

sc_core::sc_time Core::local_time() const {
  if (in_run_) return sc_core::sc_time_stamp() + chunk_time(cpu_->stats().cycles - chunk_cycles0_);
  return qk_.get_current_time();
}

void Core::transport(tlm::tlm_generic_payload& tx, uint32_t addr, void* data, unsigned size,
                     bool write, uint32_t* cycles) {
  tx.set_address(addr);
  tx.set_data_ptr(static_cast<unsigned char*>(data));
  tx.set_data_length(size);
  tx.set_streaming_width(size);
  tx.set_byte_enable_ptr(nullptr);
  tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  const sc_core::sc_time before =
      in_run_ ? chunk_time(cpu_->stats().cycles - chunk_cycles0_) : qk_.get_local_time();
  sc_core::sc_time delay = before;
  socket->b_transport(tx, delay);
  const sc_core::sc_time spent = delay > before ? delay - before : sc_core::SC_ZERO_TIME;
  const uint64_t period = clocks_.cclk_period().value();
  *cycles = uint32_t((spent.value() + period - 1) / period);
}

isa::AccessResult Core::system_mmr(void* context, uint32_t addr, void* data, unsigned size,
                                   bool write, uint32_t* cycles) {
  Core& self = *static_cast<Core*>(context);
  tlm::tlm_generic_payload tx;
  self.transport(tx, addr, data, size, write, cycles);
  if (tx.is_response_error()) {
    // A system MMR error: the access completes (reads give 0) and the core
    // takes a hardware error interrupt (Hardware Reference, "Hardware
    // Errors": system MMR error).
    ++self.mmr_errors_;
    if (!write) std::memset(data, 0, size);
    const uint32_t pc = self.cpu_->pc();
    const char* why = tx.get_response_status() == tlm::TLM_BURST_ERROR_RESPONSE
                          ? "wrong access width"
                          : "no register at this address";
    log_warning(&self, std::string("system MMR error: ") + (write ? "write" : "read") + " of " +
                           std::to_string(size) + " bytes at " + hex32(addr) + " (" + why +
                           ") by PC " + hex32(pc) + ": " + self.describe_pc(pc));
    self.cpu_->signal_hardware_error(isa::Cpu::kHwErrSystemMmr);
  }
  return isa::AccessResult::Ok;
}

isa::AccessResult Core::bus_device(void* context, uint32_t addr, void* data, unsigned size,
                                   bool write, uint32_t* cycles) {
  Core& self = *static_cast<Core*>(context);
  // Async banks only: elsewhere nothing is mapped.
  constexpr uint32_t kAsyncEnd = BF537_ASYNC_BASE + 4 * BF537_ASYNC_BANK_SIZE;
  if (addr < BF537_ASYNC_BASE || addr >= kAsyncEnd || size > kAsyncEnd - addr)
    return isa::AccessResult::Unmapped;
  tlm::tlm_generic_payload tx;
  self.transport(tx, addr, data, size, write, cycles);
  if (tx.is_response_error()) {
    *cycles = 0;  // nothing answered: no bus time to charge
    return isa::AccessResult::Unmapped;
  }
  return isa::AccessResult::Ok;
}

uint32_t Core::external_latency_hook(void* context, uint32_t addr, unsigned bytes, bool write,
                                     bool line_fill, uint64_t now) {
  Core& self = *static_cast<Core*>(context);
  if (!self.external_latency_) return 0;
  const uint64_t since = now >= self.chunk_timing0_ ? now - self.chunk_timing0_ : 0;
  const sc_core::sc_time at = sc_core::sc_time_stamp() + self.chunk_time(since);
  return self.external_latency_(addr, bytes, write, line_fill, at);
}

CoreUsage Core::usage() const {
  CoreUsage u = usage_;
  if (idle_waiting_) {
    const uint64_t ps = (sc_core::sc_time_stamp() - idle_start_).value() + idle_remainder_ps_;
    u.idle_cycles += ps / idle_period_ps_;
  }
  return u;
}

void Core::irq_changed() {
  woken_ = woken_ || (sic_ && sic_->wakeup());
  wake_event_.notify(sc_core::SC_ZERO_TIME);
  // An MMR write inside the running chunk (an unmask, a status clear) must
  // reach the core at the next bundle, not at the end of the quantum.
  if (in_run_) cpu_->request_stop();
}

void Core::poke() {
  if (in_run_) cpu_->request_stop();
  wake_event_.notify(sc_core::SC_ZERO_TIME);
}

void Core::raise_nmi() {
  nmi_pending_ = true;
  woken_ = true;
  poke();
}

void Core::apply_interrupts() {
  if (nmi_pending_) {
    nmi_pending_ = false;
    cpu_->raise_interrupt(2);  // IVG 2: NMI
  }
  if (!sic_) return;
  const uint32_t levels = sic_->ivg_levels();
  isa::Cpu& cpu = *cpu_;
  for (unsigned ivg = 7; ivg < 16; ++ivg) {
    const uint32_t bit = 1u << ivg;
    if ((levels & bit) && !(cpu.ilat & bit) && !(cpu.ipend & bit)) cpu.raise_interrupt(ivg);
  }
}

void Core::wait_in_idle() {
  // Kernel time catches up with the core first: what IDLE starts (the PLL's
  // relock) starts at the core's time.
  qk_.sync();
  if (on_idle) on_idle();
  isa::Cpu& cpu = *cpu_;
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  idle_waiting_ = true;
  idle_start_ = start;
  const uint64_t timer_left = cpu.core_timer_cycles_left();
  // The idle time is counted at the clock the core slept at: a PLL relock
  // that ends the wait changes CCLK only from then on.
  const uint64_t period = clocks_.cclk_period().value();
  idle_period_ps_ = period;
  auto can_wake = [&] {
    if (woken_ || hold_requested_) return true;
    if (!sic_) return false;
    const uint32_t levels = sic_->ivg_levels();
    for (unsigned ivg = 7; ivg < 16; ++ivg) {
      if ((levels & (1u << ivg)) && cpu.would_take(ivg)) return true;
    }
    return sic_->wakeup();
  };
  if (!can_wake()) {
    if (timer_left != UINT64_MAX) {
      wait(sc_core::sc_time::from_value(timer_left * period), wake_event_);
    } else {
      wait(wake_event_);
    }
  }
  const sc_core::sc_time elapsed = sc_core::sc_time_stamp() - start;
  const uint64_t total_ps = elapsed.value() + idle_remainder_ps_;
  uint64_t cycles = total_ps / period;
  if (timer_left != UINT64_MAX && cycles > timer_left && !woken_) cycles = timer_left;
  idle_remainder_ps_ = total_ps - cycles * period;
  if (idle_remainder_ps_ >= period) idle_remainder_ps_ = 0;
  cpu.advance_idle(cycles);
  usage_.idle_cycles += cycles;
  idle_waiting_ = false;
  if (on_idle_span) on_idle_span(start, sc_core::sc_time_stamp());
  apply_interrupts();
  if (cpu.is_idle() && (woken_ || (sic_ && sic_->wakeup()))) cpu.wake();
  woken_ = false;
}

void Core::finish(StopReason why, int code) {
  if (finished_) return;
  finished_ = true;
  stop_reason_ = why;
  exit_code_ = code;
  poke();  // the run loop ends, syncs its local time and notifies finished_event_
}

void Core::power_off() {
  powered_ = false;
  poke();
}

void Core::power_on() {
  powered_ = true;
  finished_ = false;
  stop_reason_ = StopReason::None;
  exit_code_ = 0;
  woken_ = false;
  nmi_pending_ = false;
  dmi_dirty_ = true;
  power_event_.notify(sc_core::SC_ZERO_TIME);
}

void Core::hold() {
  hold_requested_ = true;
  poke();
}

void Core::release() {
  hold_requested_ = false;
  held_ = false;
  release_event_.notify(sc_core::SC_ZERO_TIME);
}

std::string Core::describe_pc(uint32_t pc) {
  unsigned length = 2;
  return isa::bundle_text(memory_, pc, &length);
}

std::string Core::register_dump() { return isa::register_dump(*cpu_); }

StopReason Core::run_chunk(uint64_t cycle_limit) {
  isa::Cpu& cpu = *cpu_;
  if (debugger_ && ++chunks_since_poll_ >= 256) {
    chunks_since_poll_ = 0;
    if (debugger_->interrupt_requested()) hold_requested_ = true;
  }
  if (!debugger_ || !debugger_->stepping()) return cpu.run_until(cycle_limit);
  while (cpu.stats().cycles < cycle_limit && !hold_requested_ && !finished_) {
    const StopReason r = cpu.step();
    if (r != StopReason::None) return r;
    if (debugger_->check_after_bundle()) return StopReason::Breakpoint;
  }
  return StopReason::CycleLimit;
}

void Core::run_thread() {
  for (;;) {
    run_program();
    // Ended: only a power cycle starts it again.
    while (!(powered_ && !finished_)) wait(power_event_);
  }
}

void Core::run_program() {
  isa::Cpu& cpu = *cpu_;
  const sc_core::sc_time quantum = quantum_.get();
  while (!finished_) {
    if (!powered_) {
      qk_.sync();
      while (!powered_) wait(power_event_);
      continue;
    }
    if (dmi_dirty_) map_dmi();
    if (hold_requested_) {
      qk_.sync();
      held_ = true;
      if (debugger_) {
        hold_requested_ = false;
        held_ = false;
        debugger_->stopped(StopReason::HostRequest);
      } else {
        while (held_) wait(release_event_);
      }
      continue;
    }
    apply_interrupts();
    if (cpu.is_idle()) {
      wait_in_idle();
      continue;
    }
    // Run to the next quantum boundary (kernel time is a multiple of the
    // quantum there, so every core syncs at the same points).
    const sc_core::sc_time now = qk_.get_current_time();
    const sc_core::sc_time next = quantum * double(uint64_t(now / quantum) + 1);
    const uint64_t period = clocks_.cclk_period().value();
    uint64_t budget = (next - now).value() / period;
    if (budget == 0) budget = 1;
    chunk_cycles0_ = cpu.stats().cycles;
    chunk_timing0_ = cpu.timing().now();
    chunk_local0_ = qk_.get_local_time();
    in_run_ = true;
    const StopReason r = run_chunk(chunk_cycles0_ + budget);
    in_run_ = false;
    const uint64_t ran = cpu.stats().cycles - chunk_cycles0_;
    usage_.busy_cycles += ran;
    qk_.inc(clocks_.cclks(ran));
    if (qk_.need_sync()) qk_.sync();
    switch (r) {
      case StopReason::CycleLimit:
      case StopReason::Idle: break;
      case StopReason::HostRequest: break;  // a poke: the loop looks at what changed
      case StopReason::Breakpoint:
        if (debugger_) {
          qk_.sync();
          debugger_->stopped(r);
          break;
        }
        finish(r, 133);
        break;
      case StopReason::Exited: finish(r, cpu.exit_code()); break;
      case StopReason::Killed: finish(r, 128 + (cpu.exit_code() & 0x7F)); break;
      default: finish(r, cpu.exit_code()); break;
    }
  }
  qk_.sync();
  if (debugger_) debugger_->program_ended(stop_reason_, exit_code_);
  if (on_finish) on_finish();
  finished_event_.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace orgsim::models
