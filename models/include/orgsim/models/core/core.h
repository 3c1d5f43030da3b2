// The Blackfin core as a TLM-2.0 initiator: the isa/ Cpu with temporal
// decoupling (tlm_utils::tlm_quantumkeeper). RAM reaches the ISS as DMI host
// pointers (L1, SDRAM, flash, boot ROM); system MMR accesses become
// b_transport calls whose returned delay the cycle model charges; SDRAM and
// async-memory latencies come from the EBIU's timing model, the one that
// also times DMA. System interrupts arrive from the SIC as levels; IDLE
// waits on an event (an interrupt, a wake-up or the core timer) and counts
// the idle cycles, never stepping through them.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "orgsim/isa/cpu.h"
#include "orgsim/isa/memory.h"
#include "orgsim/models/common/clocks.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::models {

class Sic;

// "exited", "fault", "cycle limit", ...: how a program stopped, for reports.
const char* stop_reason_name(isa::StopReason r);

// Busy and idle core cycles, for processor usage.
struct CoreUsage {
  uint64_t busy_cycles = 0;
  uint64_t idle_cycles = 0;
};

class Core : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Core);
  tlm_utils::simple_initiator_socket<Core> socket;  // to the system bus

  Core(sc_core::sc_module_name name, Clocks& clocks);
  ~Core() override;

  isa::Cpu& cpu() { return *cpu_; }
  isa::Memory& memory() { return memory_; }
  const Clocks& clocks() const { return clocks_; }

  // --- wiring (before simulation) --------------------------------------
  void connect_sic(Sic* sic);
  // Latency of an access that leaves the core (SDRAM, async memory), in
  // core cycles, for an access issued at the given simulated time.
  using ExternalLatency = std::function<uint32_t(uint32_t addr, unsigned bytes, bool write,
                                                 bool line_fill, const sc_core::sc_time& at)>;
  void set_external_latency(ExternalLatency f) { external_latency_ = std::move(f); }
  // A memory region the core reaches through DMI (fetched when the
  // simulation starts and again after an invalidation).
  void add_dmi_region(uint32_t base, uint32_t size, bool writable, const std::string& what);
  // Called when the core enters IDLE (the PLL relocks then).
  std::function<void()> on_idle;
  // Called once when the program has ended (exit, fault), on the core's
  // thread at the simulated time of the end.
  std::function<void()> on_finish;
  // Observer of the core's activity (the organism's trace): an IDLE wait
  // from `start` to `end` of simulated time; busy spans lie between them.
  std::function<void(const sc_core::sc_time& start, const sc_core::sc_time& end)> on_idle_span;

  // --- state after the run ---------------------------------------------
  bool finished() const { return finished_; }
  isa::StopReason stop_reason() const { return stop_reason_; }
  int exit_code() const { return exit_code_; }
  // Busy and idle cycles so far; an IDLE wait in progress counts up to the
  // kernel's current time, so a profiling window ending inside a long IDLE
  // gets its share of it.
  CoreUsage usage() const;
  // Simulated time of this core, including the part of the quantum it has
  // run ahead of the kernel.
  sc_core::sc_time local_time() const;
  // Ends the program from outside (the simulation-control block's exit).
  void finish(isa::StopReason why, int code);
  // Stops the run loop at the next bundle boundary and holds the core until
  // release() (a debugger); simulated time stops with it.
  void hold();
  void release();
  bool held() const { return held_; }
  // Power (the organism's power faults): off stops the core at its next
  // bundle boundary and it counts neither busy nor idle cycles; on starts
  // the program anew from the state the caller has loaded (reset, ELF), even
  // after it had ended.
  void power_off();
  void power_on();
  bool powered() const { return powered_; }
  // Ask for the core's attention at the next bundle boundary (a change the
  // run loop must see soon, e.g. a debugger's request).
  void poke();
  // The memory behind a DMI region moved (the flash half a GPIO selects):
  // the core re-fetches its DMI pointers at the next bundle boundary.
  void invalidate_dmi() { invalidate_direct_mem_ptr(0, ~sc_dt::uint64(0)); }
  // A non-maskable interrupt (the watchdog's NMI event): IVG 2 is raised at
  // the next bundle boundary, waking the core from IDLE.
  void raise_nmi();
  // A debugger (the GDB server) attached to this core. Its callbacks run on
  // the core's thread; while stopped() blocks, simulated time stands still
  // for the whole simulation.
  class Debugger {
   public:
    virtual ~Debugger() = default;
    // The core stopped (a hold, a breakpoint, a step): returns when the
    // debugger lets it run again.
    virtual void stopped(isa::StopReason why) = 0;
    // Breakpoints, watchpoints or a single step are armed: the core then
    // runs bundle by bundle and asks check_after_bundle() after each.
    virtual bool stepping() const = 0;
    virtual bool check_after_bundle() = 0;
    // Asked every few hundred quanta while running: true stops the core
    // (the debugger's interrupt request).
    virtual bool interrupt_requested() = 0;
    // The program ended.
    virtual void program_ended(isa::StopReason why, int code) = 0;
  };
  void set_debugger(Debugger* d) { debugger_ = d; }
  sc_core::sc_event& finished_event() { return finished_event_; }
  uint64_t mmr_errors() const { return mmr_errors_; }
  // Text of the bundle at pc and a register dump, for fault reports.
  std::string describe_pc(uint32_t pc);
  std::string register_dump();

 private:
  void run_thread();
  void run_program();
  // Runs until the cycle limit or a stop, bundle by bundle under a debugger.
  isa::StopReason run_chunk(uint64_t cycle_limit);
  void map_dmi();
  void apply_interrupts();
  void wait_in_idle();
  void irq_changed();
  void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);
  // Accesses to the async memory banks outside the DMI regions (expansion
  // devices): through the socket, timed by its delay; Unmapped when no
  // device answers (as without the hook).
  static isa::AccessResult bus_device(void* context, uint32_t addr, void* data, unsigned size,
                                      bool write, uint32_t* cycles);
  static isa::AccessResult system_mmr(void* context, uint32_t addr, void* data, unsigned size,
                                      bool write, uint32_t* cycles);
  // One access through the socket at the core's local time; *cycles gets the
  // core cycles the target's delay added. The payload keeps the response.
  void transport(tlm::tlm_generic_payload& tx, uint32_t addr, void* data, unsigned size, bool write,
                 uint32_t* cycles);
  static uint32_t external_latency_hook(void* context, uint32_t addr, unsigned bytes, bool write,
                                        bool line_fill, uint64_t now);
  // Core cycles to local time within the chunk being run.
  sc_core::sc_time chunk_time(uint64_t cycles_since_start) const;

  Clocks& clocks_;
  Property<sc_core::sc_time> quantum_;
  Property<bool> timing_;
  Property<std::string> caches_;
  isa::Memory memory_;
  std::unique_ptr<isa::Cpu> cpu_;
  tlm_utils::tlm_quantumkeeper qk_;
  Sic* sic_ = nullptr;
  ExternalLatency external_latency_;
  struct DmiRegion {
    uint32_t base, size;
    bool writable;
    std::string what;
    bool mapped = false;
  };
  std::vector<DmiRegion> regions_;
  bool dmi_dirty_ = true;

  bool in_run_ = false;
  uint64_t chunk_cycles0_ = 0;  // stats().cycles at the start of the chunk
  uint64_t chunk_timing0_ = 0;  // the cycle model's clock at the start of the chunk
  sc_core::sc_time chunk_local0_;
  sc_core::sc_event wake_event_;
  sc_core::sc_event release_event_;
  sc_core::sc_event finished_event_;
  bool woken_ = false;
  bool held_ = false;
  bool hold_requested_ = false;
  Debugger* debugger_ = nullptr;
  uint32_t chunks_since_poll_ = 0;
  bool finished_ = false;
  isa::StopReason stop_reason_ = isa::StopReason::None;
  int exit_code_ = 0;
  CoreUsage usage_;
  uint64_t idle_remainder_ps_ = 0;
  bool idle_waiting_ = false;
  sc_core::sc_time idle_start_;
  uint64_t idle_period_ps_ = 1;
  uint64_t mmr_errors_ = 0;
  bool nmi_pending_ = false;
  bool powered_ = true;
  sc_core::sc_event power_event_;
};

}  // namespace orgsim::models
