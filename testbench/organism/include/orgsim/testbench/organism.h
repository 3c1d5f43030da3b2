// The organism: BF537 modules, Ethernet links and a switch built from an
// OrganismConfig in one SystemC kernel, with the faults it schedules and the
// outputs it writes (docs/organism.md).
//
// Synchronisation: every frame crosses between modules through the
// organism's hand-over, at the end of the synchronisation window in which it
// was sent (windows of `sync_quantum`, at most the lookahead = the smallest
// link latency). A frame's last bit reaches the far end no sooner than the
// lookahead after it started, so a hand-over at the window's end is never
// late and the results do not depend on the window (tested with three).
// Frames handed over together go in (arrival end, receiving port name,
// origin port name, origin's sequence number) order, never host order.
#pragma once

#include <array>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/isa/elf.h"
#include "orgsim/models/ethernet/ethernet_link.h"
#include "orgsim/models/ethernet/ethernet_switch.h"
#include "orgsim/models/ethernet/pcapng.h"
#include "orgsim/models/module/bf537_module.h"
#include "orgsim/models/profile/profiler.h"
#include "orgsim/testbench/config.h"
#include "orgsim/testbench/trace_writer.h"

namespace orgsim::testbench {

struct LinkCounts {
  uint64_t frames = 0, bytes = 0, delivered = 0, dropped = 0, corrupted = 0, lost_while_down = 0;
};

// Not itself a SystemC module, so that the modules are top-level objects
// named m<id> and their properties m<id>.core.quantum and so on.
class Organism {
 public:
  // Builds the models; model property problems throw ConfigError. Outputs go
  // to out_dir (created by the caller).
  Organism(const OrganismConfig& config, const std::string& out_dir);
  ~Organism();

  const OrganismConfig& config() const { return config_; }
  const sc_core::sc_time& lookahead() const { return lookahead_; }
  const sc_core::sc_time& sync_quantum() const { return sync_quantum_; }

  struct Module {
    const ModuleConfig* config = nullptr;
    std::unique_ptr<models::Bf537Module> model;
    std::unique_ptr<models::Profiler> profiler;
    isa::ElfImage image;
    int link = -1;                // index into links(), or -1
    sc_core::sc_time busy_since;  // start of the busy span in progress
    sc_core::sc_time off_since;
    std::string end = "running";  // how the program ended
    int exit_status = 0;
    bool fault = false;  // ended by a fault: the run stops
    std::string fault_report;
    uint64_t power_cycles = 0;
  };
  std::vector<Module>& modules() { return modules_; }
  Module* module(unsigned id);
  std::vector<std::unique_ptr<models::EthernetLink>>& links() { return links_; }
  models::EthernetSwitch* ethernet_switch() { return switch_.get(); }

  // Runs to config().until, or until every module's program has ended, a
  // module faults, or *interrupted becomes non-zero (checked between slices
  // of simulated time). Progress on stderr when `progress`.
  void run(volatile std::sig_atomic_t* interrupted, bool progress);
  // Writes usage.csv, summary.json, summary.txt and closes trace.json and
  // ethernet.pcap. Returns the run's exit status.
  int finish(const std::string& how_it_ended, double wall_seconds);
  bool any_fault() const;
  bool all_ended() const;
  struct AppliedFault {
    sc_core::sc_time at;
    std::string what;
  };
  const std::vector<AppliedFault>& applied_faults() const { return applied_; }
  uint64_t frames_handed_over() const { return handed_over_; }
  // summary.txt's text, after finish().
  const std::string& summary_text() const { return last_summary_; }

 private:
  void build_modules();
  void build_ethernet();
  void wire_observers(Module& m);
  void handover_thread();
  void fault_thread();
  void apply(const FaultConfig& f);
  void set_module_carrier(Module& m, bool carrier);
  void set_end_carrier(const Endpoint& e, bool carrier);
  void on_tap(size_t link_index, const models::LinkTap& tap);
  // No trace event still to come starts before this time.
  sc_core::sc_time trace_watermark() const;
  sc_core::sc_time max_propagation_;
  void progress_line(double wall);
  int pid_of_port(const std::string& port_name, int* tid) const;

  OrganismConfig config_;
  std::string out_dir_;
  std::vector<Module> modules_;
  std::vector<std::unique_ptr<models::EthernetLink>> links_;
  std::unique_ptr<models::EthernetSwitch> switch_;
  sc_core::sc_time lookahead_, sync_quantum_;

  struct Handover {
    models::EthernetPort* to;
    models::EthFrame frame;
  };
  std::vector<Handover> pending_;
  sc_core::sc_event pending_event_;
  uint64_t handed_over_ = 0;

  std::vector<AppliedFault> applied_;
  TraceWriter trace_;
  std::unique_ptr<models::PcapngWriter> pcap_;
  std::vector<uint32_t> pcap_interface_;  // per link
  struct EthernetEvent {
    sc_core::sc_time end;
    size_t link;
    models::LinkDirection direction;
    std::string origin;
    uint64_t seq;
    models::FrameFate fate;
    sc_core::sc_time start;       // at the receiving end
    std::vector<uint8_t> header;  // the first 14 bytes
    size_t bytes;
    std::string from, to;  // port names
  };
  void write_ethernet_event(const EthernetEvent& e);
  // Per link and direction: frames that arrived (captured) and their bytes.
  std::vector<std::array<std::pair<uint64_t, uint64_t>, 2>> arrived_;
  std::map<std::string, std::pair<int, int>> port_track_;  // port name -> pid, tid
  std::string last_summary_;
  // The organism's own processes (hand-over, faults).
  class Processes;
  std::unique_ptr<Processes> processes_;
};

}  // namespace orgsim::testbench
