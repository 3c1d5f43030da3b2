#include "orgsim/testbench/organism.h"

#include <tlm_utils/tlm_quantumkeeper.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <tuple>

#include "orgsim/bf537.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::testbench {

using models::PropertyStore;
using sc_core::sc_time;

namespace {

constexpr int kSwitchPid = 1000;
constexpr int kCoreTid = 1, kMarkerTid = 2, kEthernetTid = 3;
// Stop flags every rank contributes at each window (OR-combined).
constexpr uint32_t kFlagFault = 1, kFlagInterrupted = 2, kFlagRunning = 4, kFlagActivity = 8;

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// ANLPAR abilities of the far end of a link: what the link carries.
uint64_t partner_ability(const LinkConfig& l) {
  constexpr uint64_t k100Full = 0x0100, k100Half = 0x0080, k10Full = 0x0040, k10Half = 0x0020,
                     kSelector = 0x0001;
  uint64_t modes = kSelector;
  if (l.rate_mbps == 100) modes |= l.full_duplex ? (k100Full | k100Half) : k100Half;
  modes |= l.full_duplex ? (k10Full | k10Half) : k10Half;
  return modes;
}

std::string json_escape(const std::string& s) { return TraceWriter::escape(s); }

std::string time_text(const sc_time& t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9f", t.to_seconds());
  return b;
}

// Length-prefixed strings and numbers in the part files.
void put_string(std::FILE* f, const std::string& s) {
  std::fprintf(f, "%zu\n", s.size());
  std::fwrite(s.data(), 1, s.size(), f);
  std::fputc('\n', f);
}
bool get_string(std::FILE* f, std::string* s) {
  size_t n = 0;
  if (std::fscanf(f, "%zu", &n) != 1 || std::fgetc(f) != '\n') return false;
  s->resize(n);
  if (n && std::fread(&(*s)[0], 1, n, f) != n) return false;
  return std::fgetc(f) == '\n';
}

}  // namespace

// --- partition ----------------------------------------------------------

std::string Partition::describe(const OrganismConfig& c) const {
  std::string r;
  for (int k = 0; k < ranks; ++k) {
    std::string ids;
    for (const ModuleConfig& m : c.modules) {
      if (module_rank.at(m.id) == k) ids += (ids.empty() ? "" : ", ") + std::to_string(m.id);
    }
    if (c.switch_config.present && switch_rank == k) {
      ids += (ids.empty() ? "" : ", ") + std::string("switch ") + c.switch_config.name;
    }
    r += (r.empty() ? "" : "; ") + std::string("rank ") + std::to_string(k) + ": " +
         (ids.empty() ? "nothing" : ids);
  }
  return r;
}

Partition make_partition(const OrganismConfig& c, int ranks) {
  Partition p;
  p.ranks = ranks;
  std::vector<std::string> errors;
  // The cost estimate: a module with a camera, or one a camera sends to
  // (send_to= in its arguments), is busy; the others mostly sleep in IDLE.
  std::set<unsigned> receivers;
  for (const ModuleConfig& m : c.modules) {
    for (const std::string& w : split_words(m.args)) {
      if (w.rfind("send_to=", 0) == 0) receivers.insert(unsigned(std::atoi(w.c_str() + 8)));
    }
  }
  std::vector<double> load(size_t(ranks), 0.0);
  for (const ModuleConfig& m : c.modules) {
    if (m.rank >= ranks) {
      errors.push_back(m.pos.text() + ": modules." + std::to_string(m.id) + ".rank: rank " +
                       std::to_string(m.rank) + " of a run on " + std::to_string(ranks) +
                       " ranks (0.." + std::to_string(ranks - 1) + ")");
    }
  }
  auto cost = [&](const ModuleConfig& m) {
    return (m.camera_sensor != "none" || receivers.count(m.id)) ? 8.0 : 1.0;
  };
  for (const ModuleConfig& m : c.modules) {
    if (m.rank >= 0 && m.rank < ranks) {
      p.module_rank[m.id] = m.rank;
      load[size_t(m.rank)] += cost(m);
    }
  }
  // The rest, costliest first, each to the least loaded rank (lowest rank
  // on a tie): longest-processing-time scheduling.
  std::vector<const ModuleConfig*> rest;
  for (const ModuleConfig& m : c.modules) {
    if (m.rank < 0) rest.push_back(&m);
  }
  std::stable_sort(rest.begin(), rest.end(), [&](const ModuleConfig* a, const ModuleConfig* b) {
    return cost(*a) > cost(*b);
  });
  for (const ModuleConfig* m : rest) {
    const size_t r = size_t(std::min_element(load.begin(), load.end()) - load.begin());
    p.module_rank[m->id] = int(r);
    load[r] += cost(*m);
  }
  for (const ModuleConfig& m : c.modules) {
    if (!p.module_rank.count(m.id)) p.module_rank[m.id] = 0;
  }
  if (c.switch_config.rank >= ranks) {
    errors.push_back(c.switch_config.pos.text() + ": switch.rank: rank " +
                     std::to_string(c.switch_config.rank) + " of a run on " +
                     std::to_string(ranks) + " ranks");
  }
  p.switch_rank =
      c.switch_config.rank >= 0 && c.switch_config.rank < ranks ? c.switch_config.rank : 0;
  auto rank_of = [&](const Endpoint& e) {
    return e.on_switch ? p.switch_rank : p.module_rank.at(e.module_id);
  };
  for (const LinkConfig& l : c.links) {
    if (!l.full_duplex && rank_of(l.a) != rank_of(l.b)) {
      errors.push_back(l.pos.text() + ": links." + l.name +
                       ": a half-duplex link shares one medium between its ends, so both must "
                       "be on one rank (pin them with 'rank:')");
    }
  }
  if (!errors.empty()) throw ConfigError(errors);
  return p;
}

// --- the organism -------------------------------------------------------

class Organism::Processes : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Processes);
  Processes(sc_core::sc_module_name name, Organism& organism)
      : sc_module(name), organism_(organism) {
    SC_THREAD(faults);
  }

 private:
  void faults() { organism_.fault_thread(); }
  Organism& organism_;
};

struct Organism::Pieces {
  struct ModulePiece {
    unsigned id = 0;
    std::string json, txt, fault_report;
    bool fault = false;
    int exit_status = 0;
    uint64_t instructions = 0;
  };
  struct DirectionPiece {
    size_t link = 0;
    unsigned direction = 0;
    std::string json;
    uint64_t frames = 0, bytes = 0, dropped = 0, corrupted = 0, lost = 0, captured = 0;
  };
  std::vector<ModulePiece> modules;
  std::vector<DirectionPiece> directions;
  std::string switch_json;
  uint64_t not_captured = 0, handed_over = 0;

  void write(std::FILE* f) const {
    std::fprintf(f, "%zu %zu %" PRIu64 " %" PRIu64 "\n", modules.size(), directions.size(),
                 not_captured, handed_over);
    for (const ModulePiece& m : modules) {
      std::fprintf(f, "%u %d %d %" PRIu64 "\n", m.id, int(m.fault), m.exit_status, m.instructions);
      put_string(f, m.json);
      put_string(f, m.txt);
      put_string(f, m.fault_report);
    }
    for (const DirectionPiece& d : directions) {
      std::fprintf(
          f, "%zu %u %" PRIu64 " %" PRIu64 " %" PRIu64 " %" PRIu64 " %" PRIu64 " %" PRIu64 "\n",
          d.link, d.direction, d.frames, d.bytes, d.dropped, d.corrupted, d.lost, d.captured);
      put_string(f, d.json);
    }
    put_string(f, switch_json);
  }
  bool read(std::FILE* f) {
    size_t nm = 0, nd = 0;
    uint64_t nc = 0, ho = 0;
    if (std::fscanf(f, "%zu %zu %" SCNu64 " %" SCNu64 "\n", &nm, &nd, &nc, &ho) != 4) return false;
    not_captured += nc;
    handed_over += ho;
    for (size_t k = 0; k < nm; ++k) {
      ModulePiece m;
      int fault = 0;
      if (std::fscanf(f, "%u %d %d %" SCNu64, &m.id, &fault, &m.exit_status, &m.instructions) != 4)
        return false;
      std::fgetc(f);
      m.fault = fault != 0;
      if (!get_string(f, &m.json) || !get_string(f, &m.txt) || !get_string(f, &m.fault_report))
        return false;
      modules.push_back(std::move(m));
    }
    for (size_t k = 0; k < nd; ++k) {
      DirectionPiece d;
      if (std::fscanf(f,
                      "%zu %u %" SCNu64 " %" SCNu64 " %" SCNu64 " %" SCNu64 " %" SCNu64 " %" SCNu64,
                      &d.link, &d.direction, &d.frames, &d.bytes, &d.dropped, &d.corrupted, &d.lost,
                      &d.captured) != 8)
        return false;
      std::fgetc(f);
      if (!get_string(f, &d.json)) return false;
      directions.push_back(std::move(d));
    }
    std::string sw;
    if (!get_string(f, &sw)) return false;
    if (!sw.empty()) switch_json = sw;
    return true;
  }
};

Organism::Organism(const OrganismConfig& config, const std::string& out_dir,
                   const Partition& partition, Exchange* exchange)
    : config_(config), out_dir_(out_dir), partition_(partition), exchange_(exchange) {
  if (partition_.module_rank.empty()) {
    for (const ModuleConfig& m : config_.modules) partition_.module_rank[m.id] = 0;
  }
  PropertyStore& props = PropertyStore::global();
  for (const auto& [key, value] : config_.model_properties) props.set(key, value);
  build_modules();
  build_ethernet();
  std::vector<std::string> errors;
  // Properties of models another rank builds are that rank's to check.
  std::set<std::string> remote;
  for (const Module& m : modules_) {
    if (!m.local) remote.insert(m.config->name);
  }
  if (config_.switch_config.present && !partition_.switch_local()) {
    remote.insert(config_.switch_config.name);
  }
  for (const std::string& e : props.unused_errors()) {
    const size_t q = e.find('\'');
    const std::string key =
        q == std::string::npos ? "" : e.substr(q + 1, e.find('\'', q + 1) - q - 1);
    if (remote.count(key.substr(0, key.find('.')))) continue;
    errors.push_back("--set: " + e);
  }
  const sc_time quantum = tlm::tlm_global_quantum::instance().get();
  if (!links_.empty() && quantum > lookahead_) {
    errors.push_back("the cores' quantum (" + quantum.to_string() +
                     ") exceeds the organism's lookahead (" + lookahead_.to_string() +
                     ", the smallest link latency): modules would run further apart than a "
                     "frame takes; lower m<id>.core.quantum");
  }
  if (config_.sync_quantum > sc_core::SC_ZERO_TIME) {
    sync_quantum_ = config_.sync_quantum;
    if (!links_.empty() && sync_quantum_ >= lookahead_) {
      errors.push_back("organism.sync_quantum (" + sync_quantum_.to_string() +
                       ") is not below the lookahead (" + lookahead_.to_string() +
                       ", the smallest link latency)");
    }
  } else if (links_.empty()) {
    sync_quantum_ = sc_time(1, sc_core::SC_MS);
  } else {
    // Strictly below the lookahead, so that no frame ends at its hand-over.
    sync_quantum_ = lookahead_ - sc_time(1, sc_core::SC_NS);
  }
  if (!errors.empty()) throw ConfigError(errors);

  const bool merge_only = partition_.rank < 0;
  if (config_.outputs.trace && !merge_only) {
    const bool ok = partition_.distributed() ? trace_.open_part(part("trace"))
                                             : trace_.open(out_dir_ + "/trace.json");
    if (!ok) throw std::runtime_error("cannot write the trace in " + out_dir_);
    if (!partition_.distributed()) {
      for (const Module& m : modules_) {
        const int pid = int(m.config->id);
        trace_.process_name(pid,
                            "module " + std::to_string(pid) + " (" + m.config->role + ", " +
                                mac_text(m.config->mac) + ")",
                            pid);
        trace_.thread_name(pid, kCoreTid, "core");
        trace_.thread_name(pid, kMarkerTid, "markers");
        trace_.thread_name(pid, kEthernetTid, "ethernet");
      }
      if (config_.switch_config.present) {
        trace_.process_name(kSwitchPid, "switch " + config_.switch_config.name, kSwitchPid);
        for (unsigned p = 0; p < config_.switch_config.ports; ++p) {
          trace_.thread_name(kSwitchPid, int(p) + 1, "port " + std::to_string(p));
        }
      }
    }
  }
  if (config_.outputs.pcap && !links_.empty() && !merge_only) {
    if (partition_.distributed()) {
      pcap_part_ = std::fopen(part("pcap").c_str(), "wb");
      if (!pcap_part_) throw std::runtime_error("cannot write " + part("pcap"));
    } else {
      pcap_ = std::make_unique<models::PcapngWriter>(out_dir_ + "/ethernet.pcap");
      for (auto& link : links_) pcap_->attach(*link);
    }
  }
  for (const ModuleConfig& m : config_.modules) {
    port_track_[m.name + ".emac.port"] = {int(m.id), kEthernetTid};
  }
  if (config_.switch_config.present) {
    for (unsigned p = 0; p < config_.switch_config.ports; ++p) {
      port_track_[config_.switch_config.name + ".port" + std::to_string(p)] = {kSwitchPid,
                                                                               int(p) + 1};
    }
  }
  if (!merge_only) processes_ = std::make_unique<Processes>("organism", *this);
}

Organism::~Organism() {
  if (pcap_part_) std::fclose(pcap_part_);
}

std::string Organism::part(const std::string& what) const {
  return out_dir_ + "/" + what + ".rank" + std::to_string(partition_.rank) + ".part";
}

Organism::Module* Organism::module(unsigned id) {
  for (Module& m : modules_) {
    if (m.config->id == id) return &m;
  }
  return nullptr;
}

std::string Organism::port_name(const Endpoint& e) const {
  if (e.on_switch) return config_.switch_config.name + ".port" + std::to_string(e.port);
  return "m" + std::to_string(e.module_id) + ".emac.port";
}

void Organism::build_modules() {
  PropertyStore& props = PropertyStore::global();
  modules_.resize(config_.modules.size());
  for (size_t k = 0; k < config_.modules.size(); ++k) {
    const ModuleConfig& mc = config_.modules[k];
    Module& m = modules_[k];
    m.config = &mc;
    m.local = partition_.rank >= 0 && partition_.local(mc.id);
    for (size_t l = 0; l < config_.links.size(); ++l) {
      const LinkConfig& lc = config_.links[l];
      for (const Endpoint* e : {&lc.a, &lc.b}) {
        if (!e->on_switch && e->module_id == mc.id) m.link = int(l);
      }
    }
    if (!m.local) continue;
    const std::string& n = mc.name;
    props.set(n + ".camera.sensor", mc.camera_sensor);
    if (!mc.camera_source.empty()) props.set(n + ".camera.source", mc.camera_source);
    props.set(n + ".ebiu.sdram_size", std::to_string(mc.sdram_bytes));
    props.set(n + ".pll.clkin", std::to_string(mc.clkin_hz));
    props.set(n + ".core.caches", mc.caches);
    props.set(n + ".uart0.backend",
              config_.outputs.console ? "file:" + out_dir_ + "/console-" + n + ".txt" : "none");
    if (m.link >= 0) {
      props.set(n + ".emac.phy.partner_ability",
                std::to_string(partner_ability(config_.links[size_t(m.link)])));
    }
    props.set("profile_" + n + ".window", config_.outputs.window.to_string());
    for (const auto& [key, value] : mc.properties) props.set(n + "." + key, value);

    std::string error;
    if (!isa::read_elf_file(mc.firmware, &m.image, &error)) {
      throw ConfigError(
          {mc.pos.text() + ": modules." + std::to_string(mc.id) + ".firmware: " + error});
    }
    uint32_t version = 0;
    if (!m.image.lookup("_orgsim_runtime_version", &version)) {
      throw ConfigError({mc.pos.text() + ": modules." + std::to_string(mc.id) +
                         ".firmware: " + mc.firmware +
                         " is not built on firmware/runtime (no _orgsim_runtime_version): an "
                         "organism module runs bare-metal firmware"});
    }
    try {
      m.model = std::make_unique<models::Bf537Module>(n.c_str());
      m.profiler = std::make_unique<models::Profiler>(("profile_" + n).c_str(), *m.model);
    } catch (const std::exception& e) {
      throw ConfigError({mc.pos.text() + ": modules." + std::to_string(mc.id) + ": " + e.what()});
    }
    std::vector<std::string> argv{mc.firmware, "id=" + std::to_string(mc.id), "role=" + mc.role,
                                  "mac=" + mac_text(mc.mac)};
    // The clocks as a boot loader would leave them: firmware/runtime programs
    // the PLL from this key (docs/config.md "Clocks").
    argv.push_back("pll=" + std::to_string(mc.msel) + ":" + std::to_string(mc.csel) + ":" +
                   std::to_string(mc.ssel));
    for (const std::string& w : split_words(mc.args)) argv.push_back(w);
    m.model->load_elf(m.image, false, argv);
    m.model->pll.preset(uint16_t(mc.msel << PLL_CTL_MSEL_SHIFT),
                        uint16_t((__builtin_ctz(mc.csel) << PLL_DIV_CSEL_SHIFT) | mc.ssel));
    if (m.link < 0) m.model->emac.phy.set_cable(false);  // no cable in its socket
    wire_observers(m);
    m.profiler->start();
  }
}

void Organism::wire_observers(Module& m) {
  models::Bf537Module& model = *m.model;
  const int pid = int(m.config->id);
  model.core.on_finish = [this, &m] {
    models::Core& core = m.model->core;
    isa::Cpu& cpu = core.cpu();
    const isa::StopReason r = core.stop_reason();
    m.end = models::stop_reason_name(r);
    if (config_.outputs.trace && config_.outputs.busy_spans) {
      trace_.span(int(m.config->id), kCoreTid, "busy", m.busy_since, sc_core::sc_time_stamp());
    }
    trace_.instant(int(m.config->id), kCoreTid, "program " + m.end, sc_core::sc_time_stamp(),
                   "{\"status\":" + std::to_string(core.exit_code()) + "}");
    if (r == isa::StopReason::Exited) {
      m.exit_status = core.exit_code() & 0xFF;
      return;
    }
    // A fault: the run stops at the next 1 ms boundary (on every rank).
    m.fault = true;
    const uint32_t pc = r == isa::StopReason::Fault ? cpu.fault_pc() : cpu.pc();
    m.exit_status = r == isa::StopReason::Fault    ? isa::fault_exit_code(cpu.fault_excause())
                    : r == isa::StopReason::Killed ? core.exit_code()
                                                   : isa::kExitTrap;
    const std::string where = isa::describe_address(m.image, pc);
    char head[256];
    std::snprintf(head, sizeof head, "module %u (%s): %s at PC 0x%08x%s%s%s, %.9f s simulated\n",
                  m.config->id, m.config->firmware.c_str(),
                  (r == isa::StopReason::Fault || r == isa::StopReason::Killed)
                      ? cpu.stop_message().c_str()
                      : models::stop_reason_name(r),
                  pc, where.empty() ? "" : " <", where.c_str(), where.empty() ? "" : ">",
                  sc_core::sc_time_stamp().to_seconds());
    m.fault_report =
        std::string(head) + "  insn: " + core.describe_pc(pc) + "\n" + core.register_dump();
  };
  if (config_.outputs.trace) {
    if (config_.outputs.busy_spans) {
      model.core.on_idle_span = [this, &m, pid](const sc_time& start, const sc_time& end) {
        if (start > m.busy_since) trace_.span(pid, kCoreTid, "busy", m.busy_since, start);
        trace_.span(pid, kCoreTid, "idle", start, end);
        m.busy_since = end;
      };
    }
    model.simctl.on_marker = [this, pid](const models::Marker& marker) {
      trace_.instant(pid, kMarkerTid, marker.name, marker.time,
                     "{\"value\":" + std::to_string(marker.value) + "}");
    };
  }
}

void Organism::build_ethernet() {
  PropertyStore& props = PropertyStore::global();
  const SwitchConfig& sc = config_.switch_config;
  const bool merge_only = partition_.rank < 0;
  if (sc.present && partition_.switch_local() && !merge_only) {
    for (const auto& [key, value] : sc.properties) props.set(sc.name + "." + key, value);
    try {
      switch_ = std::make_unique<models::EthernetSwitch>(sc.name.c_str(), sc.ports);
    } catch (const std::exception& e) {
      throw ConfigError({sc.pos.text() + ": switch: " + e.what()});
    }
  }
  for (Module& m : modules_) {
    if (m.local) local_ports_[m.model->emac.port.name()] = &m.model->emac.port;
  }
  if (switch_) {
    for (unsigned p = 0; p < switch_->port_count(); ++p) {
      local_ports_[switch_->port(p).name()] = &switch_->port(p);
    }
  }
  auto port_of = [this](const Endpoint& e) -> models::EthernetPort& {
    const std::string name = port_name(e);
    auto it = local_ports_.find(name);
    if (it != local_ports_.end()) return *it->second;
    // Another rank simulates this end: a stand-in of the same name, so the
    // frames' origins and every ordering key are as in one process.
    auto& proxy = proxies_[name];
    if (!proxy) proxy = std::make_unique<models::EthernetPort>(name);
    proxy_rank_[name] =
        e.on_switch ? partition_.switch_rank : partition_.module_rank.at(e.module_id);
    return *proxy;
  };
  lookahead_ = sc_core::SC_ZERO_TIME;
  for (size_t k = 0; k < config_.links.size(); ++k) {
    const LinkConfig& lc = config_.links[k];
    props.set(lc.name + ".rate", std::to_string(lc.rate_mbps));
    props.set(lc.name + ".duplex", lc.full_duplex ? "full" : "half");
    props.set(lc.name + ".propagation", lc.propagation.to_string());
    char p[40];
    std::snprintf(p, sizeof p, "%.17g", lc.drop_probability);
    props.set(lc.name + ".drop_probability", p);
    std::snprintf(p, sizeof p, "%.17g", lc.corrupt_probability);
    props.set(lc.name + ".corrupt_probability", p);
    props.set(lc.name + ".seed", std::to_string(config_.seed));
    try {
      links_.push_back(
          std::make_unique<models::EthernetLink>(lc.name.c_str(), port_of(lc.a), port_of(lc.b)));
    } catch (const std::exception& e) {
      throw ConfigError({lc.pos.text() + ": links." + lc.name + ": " + e.what()});
    }
    models::EthernetLink& link = *links_.back();
    link.deliver = [this](models::EthernetPort& to, const models::EthFrame& frame) {
      pending_.push_back({&to, frame});
    };
    link.on_carrier = [this, &lc](bool carrier) {
      set_end_carrier(lc.a, carrier);
      set_end_carrier(lc.b, carrier);
    };
    link.add_tap([this, k](const models::LinkTap& tap) { on_tap(k, tap); });
    arrived_.push_back({});
    const sc_time latency = link.min_latency();
    if (link.propagation() > max_propagation_) max_propagation_ = link.propagation();
    if (k == 0 || latency < lookahead_) lookahead_ = latency;
  }
}

void Organism::set_end_carrier(const Endpoint& e, bool carrier) {
  if (e.on_switch) {
    if (switch_) switch_->set_carrier(e.port, carrier);
    return;
  }
  Module* m = module(e.module_id);
  if (m && m->local && m->model->powered()) m->model->emac.phy.set_cable(carrier);
}

void Organism::fault_thread() {
  for (const FaultConfig& f : config_.faults) {
    if (f.at > sc_core::sc_time_stamp()) sc_core::wait(f.at - sc_core::sc_time_stamp());
    apply(f);
  }
}

// Every rank applies every fault: each to what it simulates (a module, the
// carrier at a local end of its link, its copy of a link).
void Organism::apply(const FaultConfig& f) {
  const sc_time now = sc_core::sc_time_stamp();
  applied_.push_back({now, f.text()});
  using Kind = FaultConfig::Kind;
  if (f.kind == Kind::LinkDown || f.kind == Kind::LinkUp) {
    for (size_t k = 0; k < links_.size(); ++k) {
      if (config_.links[k].name == f.link) links_[k]->set_up(f.kind == Kind::LinkUp);
    }
    return;
  }
  Module& m = *module(f.module_id);
  const int pid = int(m.config->id);
  const LinkConfig* link = m.link >= 0 ? &config_.links[size_t(m.link)] : nullptr;
  const Endpoint* far = nullptr;
  if (link) far = (link->a.on_switch || link->a.module_id != m.config->id) ? &link->a : &link->b;
  if (f.kind == Kind::PowerOff) {
    if (!m.powered) return;
    m.powered = false;
    m.off_since = now;
    if (m.local) {
      if (config_.outputs.trace && config_.outputs.busy_spans && !m.model->core.finished()) {
        trace_.span(pid, kCoreTid, "busy", m.busy_since, now);
      }
      trace_.instant(pid, kCoreTid, "power off", now);
      m.model->power_off();
    }
    if (far) set_end_carrier(*far, false);
    return;
  }
  if (m.powered) return;
  m.powered = true;
  ++m.power_cycles;
  const bool carrier = link && links_[size_t(m.link)]->up();
  if (m.local) {
    trace_.span(pid, kCoreTid, "off", m.off_since, now);
    m.end = "running";
    m.fault = false;
    m.model->power_on();
    const ModuleConfig& mc = *m.config;
    m.model->pll.preset(uint16_t(mc.msel << PLL_CTL_MSEL_SHIFT),
                        uint16_t((__builtin_ctz(mc.csel) << PLL_DIV_CSEL_SHIFT) | mc.ssel));
    m.busy_since = now;
    m.model->emac.phy.set_cable(carrier);
  }
  if (far && carrier) set_end_carrier(*far, true);
}

int Organism::pid_of_port(const std::string& port_name, int* tid) const {
  auto it = port_track_.find(port_name);
  if (it == port_track_.end()) {
    *tid = 0;
    return -1;
  }
  *tid = it->second.second;
  return it->second.first;
}

void Organism::on_tap(size_t link_index, const models::LinkTap& tap) {
  const models::EthFrame& f = tap.frame;
  if (tap.arrived()) {
    auto& a = arrived_[link_index][unsigned(tap.direction)];
    ++a.first;
    a.second += f.bytes.size();
  } else {
    ++not_captured_;
  }
  if (pcap_part_ && tap.arrived()) {
    const uint64_t ps = f.end().value();
    const uint32_t iface = uint32_t(link_index), len = uint32_t(f.bytes.size());
    const uint8_t dir = uint8_t(tap.direction), crc = tap.fate == models::FrameFate::Corrupted;
    const uint16_t olen = uint16_t(f.origin.size());
    std::fwrite(&ps, sizeof ps, 1, pcap_part_);
    std::fwrite(&iface, sizeof iface, 1, pcap_part_);
    std::fwrite(&dir, 1, 1, pcap_part_);
    std::fwrite(&crc, 1, 1, pcap_part_);
    std::fwrite(&olen, sizeof olen, 1, pcap_part_);
    std::fwrite(f.origin.data(), 1, olen, pcap_part_);
    std::fwrite(&f.seq, sizeof f.seq, 1, pcap_part_);
    std::fwrite(&len, sizeof len, 1, pcap_part_);
    std::fwrite(f.bytes.data(), 1, len, pcap_part_);
  }
  if (!config_.outputs.trace) return;
  const sc_time prop = links_[link_index]->propagation();
  const sc_time tx_start = f.start > prop ? f.start - prop : sc_core::SC_ZERO_TIME;
  const sc_time tx_end = f.end() > prop ? f.end() - prop : sc_core::SC_ZERO_TIME;
  int tx_tid = 0, rx_tid = 0;
  const int tx_pid = pid_of_port(tap.from.name(), &tx_tid);
  const int rx_pid = pid_of_port(tap.to.name(), &rx_tid);
  const unsigned type = f.bytes.size() >= 14 ? unsigned(f.bytes[12]) << 8 | f.bytes[13] : 0;
  char name[48];
  std::snprintf(name, sizeof name, "0x%04x %zu B", type, f.bytes.size());
  char mac[2][20] = {"", ""};
  for (int k = 0; k < 2 && f.bytes.size() >= 12; ++k) {
    const uint8_t* b = &f.bytes[size_t(k) * 6];
    std::snprintf(mac[k], sizeof mac[k], "%02x:%02x:%02x:%02x:%02x:%02x", b[0], b[1], b[2], b[3],
                  b[4], b[5]);
  }
  const std::string args =
      std::string("{\"link\":\"") + json_escape(config_.links[link_index].name) + "\",\"fate\":\"" +
      models::to_string(tap.fate) + "\",\"bytes\":" + std::to_string(f.bytes.size()) +
      ",\"dst\":\"" + mac[0] + "\",\"src\":\"" + mac[1] + "\",\"origin\":\"" +
      json_escape(f.origin) + "\",\"seq\":" + std::to_string(f.seq) + "}";
  if (tx_pid >= 0) trace_.span(tx_pid, tx_tid, std::string("tx ") + name, tx_start, tx_end, args);
  if (!tap.arrived() || rx_pid < 0) {
    if (rx_pid >= 0) trace_.instant(rx_pid, rx_tid, std::string("lost ") + name, f.end(), args);
    return;
  }
  trace_.span(rx_pid, rx_tid, std::string("rx ") + name, f.start, f.end(), args);
  if (tx_pid >= 0) {
    // The flow's id names the hop (link, direction) and the frame (origin,
    // seq), so it is the same whatever order taps are reported in; 52 bits
    // stay exact in JavaScript's numbers.
    const uint64_t id =
        (models::ethernet::fnv1a64(config_.links[link_index].name + "/" +
                                   models::to_string(tap.direction) + "/" + f.origin) ^
         models::ethernet::splitmix64(f.seq)) &
        ((uint64_t(1) << 52) - 1);
    trace_.flow_start(tx_pid, tx_tid, id, tx_start);
    trace_.flow_end(rx_pid, rx_tid, id, f.start);
  }
}

sc_time Organism::trace_watermark() const {
  // A frame's events start at its first bit at the sender, reported when its
  // last bit arrives: at most a 1518-byte frame at 10 Mbit/s plus the
  // propagation earlier than now.
  sc_time w = sc_core::sc_time_stamp();
  const sc_time longest = models::ethernet::serialization(models::Emac::kMaxFrame, 10) +
                          sc_time(1, sc_core::SC_US) + max_propagation_;
  w = w > longest ? w - longest : sc_core::SC_ZERO_TIME;
  // A core's next span starts where its open one began.
  // An unpowered one's "off" span starts where the power went.
  for (const Module& m : modules_) {
    if (!m.local) continue;
    if (m.model->powered() && !m.model->core.finished() && m.busy_since < w) w = m.busy_since;
    if (!m.model->powered() && m.off_since < w) w = m.off_since;
  }
  return w;
}

bool Organism::any_fault() const {
  for (const Module& m : modules_) {
    if (m.local && m.fault) return true;
  }
  return false;
}

bool Organism::all_ended() const {
  for (const Module& m : modules_) {
    if (m.local && !m.model->core.finished() && m.model->powered()) return false;
  }
  return applied_.size() == config_.faults.size();
}

void Organism::hand_over(uint32_t* flags) {
  std::vector<Exchange::Frame> out;
  std::vector<Handover> here;
  for (Handover& h : pending_) {
    auto proxy = proxy_rank_.find(h.to->name());
    if (proxy != proxy_rank_.end()) {
      out.push_back({proxy->second, h.to->name(), std::move(h.frame)});
    } else {
      here.push_back(std::move(h));
    }
  }
  pending_.clear();
  if (exchange_) {
    for (Exchange::Frame& g : exchange_->exchange(out, flags)) {
      auto it = local_ports_.find(g.port);
      if (it == local_ports_.end()) {
        throw std::logic_error("organism: a frame for " + g.port + " from rank " +
                               std::to_string(g.rank) + ", which this rank does not simulate");
      }
      here.push_back({it->second, std::move(g.frame)});
    }
  }
  std::sort(here.begin(), here.end(), [](const Handover& a, const Handover& b) {
    return std::make_tuple(a.frame.end(), a.to->name(), a.frame.origin, a.frame.seq) <
           std::make_tuple(b.frame.end(), b.to->name(), b.frame.origin, b.frame.seq);
  });
  for (const Handover& h : here) {
    if (h.frame.end() <= sc_core::sc_time_stamp()) {
      // Cannot happen while sync_quantum < lookahead; a model that breaks
      // the bound must not pass silently.
      throw std::logic_error("organism: a frame from " + h.frame.origin + " to " + h.to->name() +
                             " ends at " + h.frame.end().to_string() +
                             ", not after its hand-over at " +
                             sc_core::sc_time_stamp().to_string() + " (lookahead violated)");
    }
    ++handed_over_;
    h.to->receive(h.frame);
  }
}

void Organism::progress_line(double wall) {
  uint64_t insns = 0;
  for (Module& m : modules_) {
    if (m.local) insns += m.model->core.cpu().stats().instructions;
  }
  const double sim = sc_core::sc_time_stamp().to_seconds();
  const double rate = wall > 0 ? sim / wall : 0;
  const double left = config_.until.to_seconds() - sim;
  std::fprintf(stderr,
               "\r[orgsim] %s: %.3f / %.3f s simulated, %.4f sim-s/s, %.1f MIPS%s, ETA %.0f s   ",
               config_.name.c_str(), sim, config_.until.to_seconds(), rate,
               wall > 0 ? double(insns) / wall / 1e6 : 0.0,
               partition_.distributed() ? " (rank 0)" : "", rate > 0 ? left / rate : 0.0);
}

void Organism::flush_outputs(bool all) {
  const sc_time now = sc_core::sc_time_stamp();
  if (pcap_) {
    if (all) {
      pcap_->flush();
    } else {
      pcap_->flush(now);
    }
  }
  if (pcap_part_) std::fflush(pcap_part_);
  trace_.release(all ? sc_core::sc_max_time() : trace_watermark());
  trace_.flush();
  if (partition_.distributed() && config_.outputs.usage) {
    // The profile as it grows, so that a lost rank's neighbours keep theirs.
    for (Module& m : modules_) {
      if (!m.local || m.profiler->samples().size() == m.usage_written) continue;
      const std::string path = part("usage-m" + std::to_string(m.config->id));
      if (std::FILE* f = std::fopen(path.c_str(), m.usage_written ? "a" : "w")) {
        m.profiler->write_csv(f, std::to_string(m.config->id), m.usage_written);
        std::fclose(f);
        m.usage_written = m.profiler->samples().size();
      }
    }
  }
  if (partition_.distributed()) {
    // How far this rank's parts are complete: a merge after a rank died
    // takes every part up to the smallest of these.
    const sc_time complete = all ? now : std::min(now, trace_watermark());
    const std::string path = part("progress");
    if (std::FILE* f = std::fopen((path + ".new").c_str(), "w")) {
      std::fprintf(f, "%llu\n", static_cast<unsigned long long>(complete.value()));
      std::fclose(f);
      std::rename((path + ".new").c_str(), path.c_str());
    }
  }
}

void Organism::run(volatile std::sig_atomic_t* interrupted, bool progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto last = wall0;
  const uint64_t window = sync_quantum_.value();
  const uint64_t slice = sc_time(1, sc_core::SC_MS).value();
  const uint64_t until = config_.until.value();
  for (;;) {
    const uint64_t now = sc_core::sc_time_stamp().value();
    if (now >= until) break;
    const uint64_t next_window = (now / window + 1) * window;
    const uint64_t next_slice = (now / slice + 1) * slice;
    const uint64_t next = std::min({next_window, next_slice, until});
    sc_core::sc_start(sc_time::from_value(next - now));
    uint32_t flags = 0;
    if (any_fault()) flags |= kFlagFault;
    if (interrupted && *interrupted) flags |= kFlagInterrupted;
    if (!all_ended()) flags |= kFlagRunning;
    if (sc_core::sc_pending_activity()) flags |= kFlagActivity;
    hand_over(&flags);  // distributed: the flags travel with the frames
    if (next != next_slice && next != until) continue;
    flush_outputs(false);
    if (progress && partition_.rank == 0) {
      const auto t = std::chrono::steady_clock::now();
      if (t - last >= std::chrono::seconds(1)) {
        last = t;
        progress_line(std::chrono::duration<double>(t - wall0).count());
      }
    }
    if (flags & kFlagFault) {
      ending_ = "module fault";
      break;
    }
    if (flags & kFlagInterrupted) {
      ending_ = "interrupted";
      break;
    }
    if (!(flags & kFlagRunning)) {
      ending_ = "all programs ended";
      break;
    }
    if (!(flags & kFlagActivity)) {
      ending_ = "idle forever";
      break;
    }
  }
  if (progress && partition_.rank == 0) std::fprintf(stderr, "\r%*s\r", 100, "");
}

void Organism::close_spans() {
  const sc_time end = sc_core::sc_time_stamp();
  for (Module& m : modules_) {
    if (!m.local) continue;
    m.profiler->flush();
    if (config_.outputs.trace && config_.outputs.busy_spans && m.model->powered() &&
        !m.model->core.finished() && end > m.busy_since) {
      trace_.span(int(m.config->id), kCoreTid, m.model->core.cpu().is_idle() ? "idle" : "busy",
                  m.busy_since, end);
    }
    if (!m.model->powered()) trace_.span(int(m.config->id), kCoreTid, "off", m.off_since, end);
  }
}

Organism::Pieces Organism::local_pieces() const {
  Pieces p;
  p.not_captured = not_captured_;
  p.handed_over = handed_over_;
  char buf[256];
  for (const Module& m : modules_) {
    if (!m.local) continue;
    const models::Core& core = m.model->core;
    const models::CoreUsage u = core.usage();
    const uint64_t total = u.busy_cycles + u.idle_cycles;
    const double usage = total ? 100.0 * double(u.busy_cycles) / double(total) : 0.0;
    uint32_t high = 0;
    for (const auto& s : m.profiler->samples()) high = std::max(high, s.heap_high_water);
    const models::Emac::Stats& es = m.model->emac.stats();
    std::ostringstream js;
    std::snprintf(buf, sizeof buf, "%.3f", usage);
    js << "    {\"id\": " << m.config->id << ", \"role\": \"" << json_escape(m.config->role)
       << "\", \"mac\": \"" << mac_text(m.config->mac) << "\", \"firmware\": \""
       << json_escape(m.config->firmware) << "\", \"end\": \"" << m.end
       << "\", \"exit_status\": " << m.exit_status
       << ", \"powered\": " << (m.model->powered() ? "true" : "false")
       << ", \"power_cycles\": " << m.power_cycles
       << ", \"instructions\": " << m.model->core.cpu().stats().instructions
       << ", \"cycles\": " << m.model->core.cpu().stats().cycles
       << ", \"busy_cycles\": " << u.busy_cycles << ", \"idle_cycles\": " << u.idle_cycles
       << ", \"processor_usage_percent\": " << buf
       << ", \"cclk_hz\": " << uint64_t(m.model->clocks.cclk_hz())
       << ", \"sclk_hz\": " << uint64_t(m.model->clocks.sclk_hz())
       << ", \"heap_high_water\": " << high << ", \"markers\": " << m.model->simctl.markers().size()
       << ",\n     \"emac\": {\"tx_frames\": " << es.tx_frames << ", \"tx_lost\": " << es.tx_lost
       << ", \"rx_frames\": " << es.rx_frames << ", \"rx_filtered\": " << es.rx_filtered
       << ", \"rx_errors\": " << es.rx_errors << ", \"rx_overruns\": " << es.rx_overruns
       << ", \"rx_no_link\": " << es.rx_no_link << ", \"rx_disabled\": " << es.rx_disabled << "}}";
    Pieces::ModulePiece mp;
    mp.id = m.config->id;
    mp.json = js.str();
    std::snprintf(buf, sizeof buf, "  %6u  %-10s  %s  %7.2f  %13" PRIu64 "  %9u  %s\n",
                  m.config->id, m.config->role.c_str(), mac_text(m.config->mac).c_str(), usage,
                  m.model->core.cpu().stats().instructions, high, m.end.c_str());
    mp.txt = buf;
    mp.fault = m.fault;
    mp.exit_status = m.exit_status;
    mp.fault_report = m.fault_report;
    mp.instructions = m.model->core.cpu().stats().instructions;
    p.modules.push_back(std::move(mp));
  }
  for (size_t k = 0; k < links_.size(); ++k) {
    for (auto d : {models::LinkDirection::AtoB, models::LinkDirection::BtoA}) {
      // A direction's counts live with the rank of its sending end.
      if (proxy_rank_.count(links_[k]->from(d).name())) continue;
      const auto& s = links_[k]->stats(d);
      Pieces::DirectionPiece dp;
      dp.link = k;
      dp.direction = unsigned(d);
      std::ostringstream js;
      js << "{\"frames\": " << s.frames << ", \"bytes\": " << s.bytes
         << ", \"delivered\": " << s.delivered << ", \"dropped\": " << s.dropped
         << ", \"corrupted\": " << s.corrupted << ", \"lost_while_down\": " << s.lost_while_down
         << ", \"captured_frames\": " << arrived_[k][unsigned(d)].first
         << ", \"captured_bytes\": " << arrived_[k][unsigned(d)].second << "}";
      dp.json = js.str();
      dp.frames = s.frames;
      dp.bytes = s.bytes;
      dp.dropped = s.dropped;
      dp.corrupted = s.corrupted;
      dp.lost = s.lost_while_down;
      dp.captured = arrived_[k][unsigned(d)].first;
      p.directions.push_back(std::move(dp));
    }
  }
  if (switch_) {
    std::ostringstream js;
    js << "  \"switch\": {\"name\": \"" << json_escape(config_.switch_config.name)
       << "\", \"ports\": [\n";
    for (unsigned q = 0; q < switch_->port_count(); ++q) {
      const auto& s = switch_->stats(q);
      js << "    {\"port\": " << q << ", \"rx_frames\": " << s.rx_frames
         << ", \"rx_fcs_errors\": " << s.rx_fcs_errors << ", \"tx_frames\": " << s.tx_frames
         << ", \"queue_drops\": " << s.queue_drops << ", \"max_queue\": " << s.max_queue << "}"
         << (q + 1 < switch_->port_count() ? "," : "") << "\n";
    }
    js << "  ]},\n";
    p.switch_json = js.str();
  }
  return p;
}

int Organism::write_summary(const Pieces& p, double wall, const std::string& how,
                            const sc_time& end) {
  std::map<unsigned, const Pieces::ModulePiece*> by_id;
  for (const auto& m : p.modules) by_id[m.id] = &m;
  std::map<std::pair<size_t, unsigned>, const Pieces::DirectionPiece*> by_dir;
  for (const auto& d : p.directions) by_dir[{d.link, d.direction}] = &d;

  int status = 0;
  uint64_t insns = 0, captured = 0;
  for (const ModuleConfig& mc : config_.modules) {
    auto it = by_id.find(mc.id);
    if (it == by_id.end()) continue;
    insns += it->second->instructions;
    if (it->second->fault && status == 0) status = it->second->exit_status;
  }
  for (const auto& d : p.directions) captured += d.captured;
  // A merge after a lost rank: what the capture holds, not the missing counts.
  if (pcap_frames_written_ >= 0) captured = uint64_t(pcap_frames_written_);
  if (status == 0 && how == "interrupted") status = 130;
  if (how.rfind("lost ", 0) == 0) status = 3;  // the launcher's kExitRankLost
  const double mips = wall > 0 ? double(insns) / wall / 1e6 : 0;

  std::ostringstream js;
  char buf[256];
  js << "{\n  \"configuration\": \"" << json_escape(config_.file) << "\",\n  \"name\": \""
     << json_escape(config_.name) << "\",\n  \"seed\": " << config_.seed << ",\n  \"end\": \""
     << json_escape(how) << "\",\n  \"exit_status\": " << status
     << ",\n  \"simulated_seconds\": " << time_text(end) << ",\n";
  std::snprintf(buf, sizeof buf, "  \"wall_seconds\": %.3f,\n  \"guest_mips\": %.3f,\n", wall,
                mips);
  js << buf << "  \"instructions\": " << insns
     << ",\n  \"lookahead_seconds\": " << time_text(lookahead_) << ",\n";
  js << "  \"sync_quantum_seconds\": " << time_text(sync_quantum_) << ",\n";
  js << "  \"frames_handed_over\": " << p.handed_over << ",\n  \"modules\": [\n";
  for (size_t k = 0; k < config_.modules.size(); ++k) {
    const ModuleConfig& mc = config_.modules[k];
    auto it = by_id.find(mc.id);
    if (it != by_id.end()) {
      js << it->second->json;
    } else {
      js << "    {\"id\": " << mc.id << ", \"end\": \"stopped with rank "
         << (partition_.module_rank.count(mc.id) ? partition_.module_rank.at(mc.id) : 0) << "\"}";
    }
    js << (k + 1 < config_.modules.size() ? "," : "") << "\n";
  }
  js << "  ],\n  \"links\": [\n";
  for (size_t k = 0; k < config_.links.size(); ++k) {
    const LinkConfig& lc = config_.links[k];
    js << "    {\"name\": \"" << json_escape(lc.name) << "\", \"a\": \"" << lc.a.text()
       << "\", \"b\": \"" << lc.b.text() << "\", \"rate_mbps\": " << lc.rate_mbps
       << ", \"duplex\": \"" << (lc.full_duplex ? "full" : "half") << "\"";
    for (unsigned d = 0; d < 2; ++d) {
      auto it = by_dir.find({k, d});
      js << ", \"" << (d == 0 ? "a_to_b" : "b_to_a")
         << "\": " << (it != by_dir.end() ? it->second->json : std::string("null"));
    }
    js << "}" << (k + 1 < config_.links.size() ? "," : "") << "\n";
  }
  js << "  ],\n" << p.switch_json;
  if (config_.outputs.pcap && !config_.links.empty()) {
    js << "  \"pcap\": {\"frames\": " << captured << ", \"not_captured\": " << p.not_captured
       << "},\n";
  }
  js << "  \"faults\": [";
  for (size_t k = 0; k < applied_.size(); ++k) {
    js << (k ? ", " : "") << "{\"at_seconds\": " << time_text(applied_[k].at) << ", \"fault\": \""
       << applied_[k].what << "\"}";
  }
  js << "]\n}\n";
  if (std::FILE* f = std::fopen((out_dir_ + "/summary.json").c_str(), "w")) {
    std::fputs(js.str().c_str(), f);
    std::fclose(f);
  }

  std::ostringstream tx;
  std::snprintf(buf, sizeof buf,
                "organism %s (%s), seed %" PRIu64
                ": %s after %.6f s simulated in %.2f s wall, "
                "%.1f guest MIPS\n",
                config_.name.c_str(), config_.file.c_str(), config_.seed, how.c_str(),
                end.to_seconds(), wall, mips);
  tx << buf;
  if (partition_.distributed()) tx << "  " << partition_.describe(config_) << "\n";
  tx << "  module  role        MAC                 usage %   instructions  heap high  end\n";
  for (const ModuleConfig& mc : config_.modules) {
    auto it = by_id.find(mc.id);
    if (it != by_id.end()) tx << it->second->txt;
  }
  if (!config_.links.empty()) {
    tx << "  link        ends              frames (a->b / b->a)  bytes              dropped  "
          "corrupted  lost\n";
    for (size_t k = 0; k < config_.links.size(); ++k) {
      const LinkConfig& lc = config_.links[k];
      Pieces::DirectionPiece none;
      const auto* ab = by_dir.count({k, 0}) ? by_dir.at({k, 0}) : &none;
      const auto* ba = by_dir.count({k, 1}) ? by_dir.at({k, 1}) : &none;
      std::snprintf(buf, sizeof buf,
                    "  %-10s  %-7s %-9s %8" PRIu64 " / %-8" PRIu64 "  %8" PRIu64 " / %-8" PRIu64
                    "  %7" PRIu64 "  %9" PRIu64 "  %4" PRIu64 "\n",
                    lc.name.c_str(), lc.a.text().c_str(), lc.b.text().c_str(), ab->frames,
                    ba->frames, ab->bytes, ba->bytes, ab->dropped + ba->dropped,
                    ab->corrupted + ba->corrupted, ab->lost + ba->lost);
      tx << buf;
    }
  }
  for (const AppliedFault& a : applied_) {
    std::snprintf(buf, sizeof buf, "  fault at %.6f s: %s\n", a.at.to_seconds(), a.what.c_str());
    tx << buf;
  }
  for (const ModuleConfig& mc : config_.modules) {
    auto it = by_id.find(mc.id);
    if (it != by_id.end() && it->second->fault) tx << it->second->fault_report;
  }
  if (std::FILE* f = std::fopen((out_dir_ + "/summary.txt").c_str(), "w")) {
    std::fputs(tx.str().c_str(), f);
    std::fclose(f);
  }
  last_summary_ = tx.str();
  return status;
}

int Organism::finish(double wall) {
  close_spans();
  flush_outputs(true);
  trace_.close();
  if (pcap_part_) {
    std::fclose(pcap_part_);
    pcap_part_ = nullptr;
  }
  std::fflush(nullptr);
  const Pieces pieces = local_pieces();
  if (!partition_.distributed()) {
    if (config_.outputs.usage) {
      if (std::FILE* f = std::fopen((out_dir_ + "/usage.csv").c_str(), "w")) {
        models::Profiler::write_csv_header(f);
        for (const Module& m : modules_) m.profiler->write_csv(f, std::to_string(m.config->id));
        std::fclose(f);
      }
    }
    return write_summary(pieces, wall, ending_, sc_core::sc_time_stamp());
  }
  if (std::FILE* f = std::fopen(part("summary").c_str(), "w")) {
    pieces.write(f);
    std::fclose(f);
  }
  return 0;
}

int Organism::merge_parts(int ranks, double wall, const sc_time& complete_before,
                          const std::string& how, std::string* error) {
  std::vector<std::string> consumed;
  auto part_of = [this](const std::string& what, int rank) {
    return out_dir_ + "/" + what + ".rank" + std::to_string(rank) + ".part";
  };
  if (config_.outputs.trace) {
    TraceWriter final_trace;
    if (!final_trace.open(out_dir_ + "/trace.json")) {
      *error = "cannot write " + out_dir_ + "/trace.json";
      return isa::kExitUsage;
    }
    for (const ModuleConfig& m : config_.modules) {
      const int pid = int(m.id);
      final_trace.process_name(
          pid, "module " + std::to_string(pid) + " (" + m.role + ", " + mac_text(m.mac) + ")", pid);
      final_trace.thread_name(pid, kCoreTid, "core");
      final_trace.thread_name(pid, kMarkerTid, "markers");
      final_trace.thread_name(pid, kEthernetTid, "ethernet");
    }
    if (config_.switch_config.present) {
      final_trace.process_name(kSwitchPid, "switch " + config_.switch_config.name, kSwitchPid);
      for (unsigned p = 0; p < config_.switch_config.ports; ++p) {
        final_trace.thread_name(kSwitchPid, int(p) + 1, "port " + std::to_string(p));
      }
    }
    for (int r = 0; r < ranks; ++r) {
      if (final_trace.merge_part(part_of("trace", r), complete_before, error)) {
        consumed.push_back(part_of("trace", r));
      }
    }
    final_trace.close();
  }
  if (config_.outputs.pcap && !links_.empty()) {
    models::PcapngWriter final_pcap(out_dir_ + "/ethernet.pcap");
    for (auto& link : links_) final_pcap.attach(*link);
    for (int r = 0; r < ranks; ++r) {
      std::FILE* f = std::fopen(part_of("pcap", r).c_str(), "rb");
      if (!f) continue;
      for (;;) {
        uint64_t ps = 0, seq = 0;
        uint32_t iface = 0, len = 0;
        uint8_t dir = 0, crc = 0;
        uint16_t olen = 0;
        if (std::fread(&ps, sizeof ps, 1, f) != 1 || std::fread(&iface, sizeof iface, 1, f) != 1 ||
            std::fread(&dir, 1, 1, f) != 1 || std::fread(&crc, 1, 1, f) != 1 ||
            std::fread(&olen, sizeof olen, 1, f) != 1)
          break;
        std::string origin(olen, '\0');
        if ((olen && std::fread(&origin[0], 1, olen, f) != olen) ||
            std::fread(&seq, sizeof seq, 1, f) != 1 || std::fread(&len, sizeof len, 1, f) != 1)
          break;
        std::vector<uint8_t> bytes(len);
        if (len && std::fread(bytes.data(), 1, len, f) != len) break;  // cut short: a dead rank
        const sc_time t = sc_time::from_value(ps);
        if (t < complete_before && iface < links_.size()) {
          final_pcap.record_arrived(iface, t, models::LinkDirection(dir & 1), origin, seq, crc != 0,
                                    bytes);
        }
      }
      std::fclose(f);
      consumed.push_back(part_of("pcap", r));
    }
    final_pcap.flush();
    pcap_frames_written_ = int64_t(final_pcap.frames_written());
  }
  if (config_.outputs.usage) {
    if (std::FILE* out = std::fopen((out_dir_ + "/usage.csv").c_str(), "w")) {
      models::Profiler::write_csv_header(out);
      for (const ModuleConfig& m : config_.modules) {
        const int r = partition_.module_rank.count(m.id) ? partition_.module_rank.at(m.id) : 0;
        const std::string path = part_of("usage-m" + std::to_string(m.id), r);
        std::FILE* in = std::fopen(path.c_str(), "r");
        if (!in) continue;
        char line[512];
        while (std::fgets(line, sizeof line, in)) {
          double t = 0;
          const char* comma = std::strchr(line, ',');
          if (complete_before < sc_core::sc_max_time() && comma &&
              std::sscanf(comma + 1, "%lf", &t) == 1 &&
              sc_time(t, sc_core::SC_SEC) > complete_before + sc_time(1, sc_core::SC_NS)) {
            continue;  // after what every rank completed
          }
          std::fputs(line, out);
        }
        std::fclose(in);
        consumed.push_back(path);
      }
      std::fclose(out);
    }
  }
  Pieces all;
  for (int r = 0; r < ranks; ++r) {
    std::FILE* f = std::fopen(part_of("summary", r).c_str(), "r");
    if (!f) continue;
    if (!all.read(f)) *error = "rank " + std::to_string(r) + "'s summary is incomplete";
    std::fclose(f);
    consumed.push_back(part_of("summary", r));
  }
  const sc_time end =
      complete_before < sc_core::sc_max_time() ? complete_before : sc_core::sc_time_stamp();
  if (applied_.empty()) {  // a merge without the run: the faults due by then
    for (const FaultConfig& f : config_.faults) {
      if (f.at < end) applied_.push_back({f.at, f.text()});
    }
  }
  const int status = write_summary(all, wall, how, end);
  for (int r = 0; r < ranks; ++r) consumed.push_back(part_of("progress", r));
  for (const std::string& p : consumed) std::remove(p.c_str());
  return status;
}

}  // namespace orgsim::testbench
