// The organism: BF537 modules, Ethernet links and a switch built from an
// OrganismConfig, with the faults it schedules and the outputs it writes
// (docs/organism.md). In a distributed run (docs/scale.md) every MPI rank
// builds one Organism with the modules the partition gives it; the ends of
// links on other ranks are proxy ports, and frames cross between ranks at
// the same window boundaries at which they cross between modules in one
// process.
//
// Synchronisation: every frame is handed to its receiving port at the end
// of the synchronisation window (`sync_quantum`, below the lookahead = the
// smallest link latency) in which it was sent. A frame's last bit reaches
// the far end no sooner than the lookahead after it started and receivers
// act on a frame at its last bit, so the hand-over is never late and the
// results depend neither on the window nor on the number of ranks. Frames
// handed over together go in (arrival end, receiving port name, origin port
// name, origin's sequence number) order, never host order.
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

// Which rank simulates which module (and the switch).
struct Partition {
  int rank = 0, ranks = 1;
  std::map<unsigned, int> module_rank;
  int switch_rank = 0;
  bool distributed() const { return ranks > 1; }
  bool local(unsigned module_id) const { return module_rank.at(module_id) == rank; }
  bool switch_local() const { return switch_rank == rank; }
  std::string describe(const OrganismConfig& c) const;  // "rank 0: 1, 3, switch sw; rank 1: 2, 4"
};
// Pinned ranks from the configuration, the rest by a cost estimate
// (docs/scale.md "Partitioning"). Throws ConfigError for a pinned rank
// outside 0..ranks-1 or a half-duplex link between ranks.
Partition make_partition(const OrganismConfig& config, int ranks);

// Frames between ranks at window boundaries, and the ranks' stop flags.
class Exchange {
 public:
  virtual ~Exchange() = default;
  struct Frame {
    int rank = 0;      // destination (sending) / source (received)
    std::string port;  // the receiving port's name
    models::EthFrame frame;
  };
  // Sends `out` to their ranks, returns the frames other ranks sent here;
  // *flags becomes the OR of every rank's flags.
  virtual std::vector<Frame> exchange(const std::vector<Frame>& out, uint32_t* flags) = 0;
  // Waits for every rank (end of the run).
  virtual void barrier() = 0;
};

class Organism {
 public:
  // Builds the models of this rank; model property problems throw
  // ConfigError. Outputs go to out_dir (created by the caller). With a
  // partition of rank -1 nothing is simulated here: the object only merges
  // the part files of a distributed run (merge_parts).
  Organism(const OrganismConfig& config, const std::string& out_dir,
           const Partition& partition = {}, Exchange* exchange = nullptr);
  ~Organism();

  const OrganismConfig& config() const { return config_; }
  const Partition& partition() const { return partition_; }
  const sc_core::sc_time& lookahead() const { return lookahead_; }
  const sc_core::sc_time& sync_quantum() const { return sync_quantum_; }

  struct Module {
    const ModuleConfig* config = nullptr;
    bool local = false;
    std::unique_ptr<models::Bf537Module> model;  // local modules only
    std::unique_ptr<models::Profiler> profiler;
    isa::ElfImage image;
    int link = -1;                // index into links(), or -1
    sc_core::sc_time busy_since;  // start of the busy span in progress
    sc_core::sc_time off_since;
    bool powered = true;
    std::string end = "running";  // how the program ended
    int exit_status = 0;
    bool fault = false;  // ended by a fault: the run stops
    std::string fault_report;
    uint64_t power_cycles = 0;
    size_t usage_written = 0;  // distributed: profile rows in the part file
  };
  std::vector<Module>& modules() { return modules_; }
  Module* module(unsigned id);
  std::vector<std::unique_ptr<models::EthernetLink>>& links() { return links_; }
  models::EthernetSwitch* ethernet_switch() { return switch_.get(); }

  // Runs to config().until, or until every module's program has ended, a
  // module faults, nothing can happen any more or *interrupted becomes
  // non-zero — each looked at every 1 ms of simulated time, on every rank
  // alike. Progress on stderr when `progress`.
  void run(volatile std::sig_atomic_t* interrupted, bool progress);
  // How the run ended ("time limit", "interrupted", ...), the same on every rank.
  const std::string& ending() const { return ending_; }
  // Writes the outputs (one process) or this rank's part files (distributed)
  // and returns the run's exit status.
  int finish(double wall_seconds);
  // Rank 0 of a distributed run, after every rank's finish(): the outputs
  // from the part files of `ranks` ranks, as one process would have written
  // them. `complete_before`: only what was complete then (a run a rank did
  // not finish). Returns the exit status; problems go to *error.
  int merge_parts(int ranks, double wall_seconds, const sc_core::sc_time& complete_before,
                  const std::string& how, std::string* error);
  bool any_fault() const;
  bool all_ended() const;
  struct AppliedFault {
    sc_core::sc_time at;
    std::string what;
  };
  const std::vector<AppliedFault>& applied_faults() const { return applied_; }
  // summary.txt's text, after finish() or merge_parts().
  const std::string& summary_text() const { return last_summary_; }

 private:
  void build_modules();
  void build_ethernet();
  void wire_observers(Module& m);
  void fault_thread();
  void apply(const FaultConfig& f);
  void set_end_carrier(const Endpoint& e, bool carrier);
  // Frames sent in the window now ending to their ports (other ranks' through
  // the exchange, which also combines the ranks' stop flags).
  void hand_over(uint32_t* flags);
  void on_tap(size_t link_index, const models::LinkTap& tap);
  void progress_line(double wall);
  int pid_of_port(const std::string& port_name, int* tid) const;
  std::string port_name(const Endpoint& e) const;
  // No trace event still to come starts before this time.
  sc_core::sc_time trace_watermark() const;
  void flush_outputs(bool all);
  void close_spans();
  std::string part(const std::string& what) const;  // DIR/<what>.rank<r>.part
  // summary.json/.txt from the per-module and per-link pieces.
  struct Pieces;
  Pieces local_pieces() const;
  int write_summary(const Pieces& p, double wall, const std::string& how,
                    const sc_core::sc_time& end);

  OrganismConfig config_;
  std::string out_dir_;
  Partition partition_;
  Exchange* exchange_ = nullptr;
  std::vector<Module> modules_;
  std::vector<std::unique_ptr<models::EthernetLink>> links_;
  std::unique_ptr<models::EthernetSwitch> switch_;
  // Stand-ins for ports another rank simulates, by name, and their rank.
  std::map<std::string, std::unique_ptr<models::EthernetPort>> proxies_;
  std::map<std::string, int> proxy_rank_;
  std::map<std::string, models::EthernetPort*> local_ports_;
  sc_core::sc_time lookahead_, sync_quantum_, max_propagation_;

  struct Handover {
    models::EthernetPort* to;
    models::EthFrame frame;
  };
  std::vector<Handover> pending_;
  uint64_t handed_over_ = 0;
  std::string ending_ = "time limit";

  std::vector<AppliedFault> applied_;
  TraceWriter trace_;
  std::unique_ptr<models::PcapngWriter> pcap_;
  std::FILE* pcap_part_ = nullptr;  // distributed: this rank's captured frames
  uint64_t not_captured_ = 0;
  // Per link and direction: frames that arrived (captured) and their bytes.
  std::vector<std::array<std::pair<uint64_t, uint64_t>, 2>> arrived_;
  std::map<std::string, std::pair<int, int>> port_track_;  // port name -> pid, tid
  std::string last_summary_;
  int64_t pcap_frames_written_ = -1;  // merge_parts: what the merged capture holds
  // The organism's own process (faults at their times).
  class Processes;
  std::unique_ptr<Processes> processes_;
};

}  // namespace orgsim::testbench
