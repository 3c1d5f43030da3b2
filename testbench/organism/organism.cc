#include "orgsim/testbench/organism.h"

#include <tlm_utils/tlm_quantumkeeper.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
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

const char* stop_name(isa::StopReason r) {
  switch (r) {
    case isa::StopReason::None: return "running";
    case isa::StopReason::Exited: return "exited";
    case isa::StopReason::InsnLimit: return "instruction limit";
    case isa::StopReason::Fault: return "fault";
    case isa::StopReason::Breakpoint: return "breakpoint";
    case isa::StopReason::Idle: return "idle";
    case isa::StopReason::HostRequest: return "host request";
    case isa::StopReason::Killed: return "killed";
    case isa::StopReason::CycleLimit: return "cycle limit";
  }
  return "?";
}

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

}  // namespace

class Organism::Processes : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Processes);
  Processes(sc_core::sc_module_name name, Organism& organism)
      : sc_module(name), organism_(organism) {
    SC_THREAD(handover);
    SC_THREAD(faults);
  }

 private:
  void handover() { organism_.handover_thread(); }
  void faults() { organism_.fault_thread(); }
  Organism& organism_;
};

Organism::Organism(const OrganismConfig& config, const std::string& out_dir)
    : config_(config), out_dir_(out_dir) {
  PropertyStore& props = PropertyStore::global();
  for (const auto& [key, value] : config_.model_properties) props.set(key, value);
  build_modules();
  build_ethernet();
  std::vector<std::string> errors;
  for (const std::string& e : props.unused_errors()) errors.push_back("--set: " + e);
  const sc_time quantum = tlm::tlm_global_quantum::instance().get();
  if (!links_.empty() && quantum > lookahead_) {
    errors.push_back("the cores' quantum (" + quantum.to_string() +
                     ") exceeds the organism's lookahead (" + lookahead_.to_string() +
                     ", the smallest link latency): modules would run further apart than a "
                     "frame takes; lower m<id>.core.quantum");
  }
  if (config_.sync_quantum > sc_core::SC_ZERO_TIME) {
    sync_quantum_ = config_.sync_quantum;
    if (!links_.empty() && sync_quantum_ > lookahead_) {
      errors.push_back("organism.sync_quantum (" + sync_quantum_.to_string() +
                       ") exceeds the lookahead (" + lookahead_.to_string() +
                       ", the smallest link latency)");
    }
  } else {
    sync_quantum_ = links_.empty() ? config_.until : lookahead_;
  }
  if (!errors.empty()) throw ConfigError(errors);

  if (config_.outputs.trace) {
    if (!trace_.open(out_dir_ + "/trace.json")) {
      throw std::runtime_error("cannot write " + out_dir_ + "/trace.json");
    }
    for (Module& m : modules_) {
      const int pid = int(m.config->id);
      trace_.process_name(pid,
                          "module " + std::to_string(pid) + " (" + m.config->role + ", " +
                              mac_text(m.config->mac) + ")",
                          pid);
      trace_.thread_name(pid, kCoreTid, "core");
      trace_.thread_name(pid, kMarkerTid, "markers");
      trace_.thread_name(pid, kEthernetTid, "ethernet");
    }
    if (switch_) {
      trace_.process_name(kSwitchPid, "switch " + config_.switch_config.name, kSwitchPid);
      for (unsigned p = 0; p < switch_->port_count(); ++p) {
        trace_.thread_name(kSwitchPid, int(p) + 1, "port " + std::to_string(p));
      }
    }
  }
  if (config_.outputs.pcap && !links_.empty()) {
    pcap_ = std::make_unique<models::PcapngWriter>(out_dir_ + "/ethernet.pcap");
    for (auto& link : links_) pcap_->attach(*link);
  }
  for (Module& m : modules_) {
    port_track_[m.model->emac.port.name()] = {int(m.config->id), kEthernetTid};
  }
  if (switch_) {
    for (unsigned p = 0; p < switch_->port_count(); ++p) {
      port_track_[switch_->port(p).name()] = {kSwitchPid, int(p) + 1};
    }
  }
  processes_ = std::make_unique<Processes>("organism", *this);
}

Organism::~Organism() = default;

Organism::Module* Organism::module(unsigned id) {
  for (Module& m : modules_) {
    if (m.config->id == id) return &m;
  }
  return nullptr;
}

void Organism::build_modules() {
  PropertyStore& props = PropertyStore::global();
  modules_.resize(config_.modules.size());
  for (size_t k = 0; k < config_.modules.size(); ++k) {
    const ModuleConfig& mc = config_.modules[k];
    Module& m = modules_[k];
    m.config = &mc;
    for (size_t l = 0; l < config_.links.size(); ++l) {
      const LinkConfig& lc = config_.links[l];
      for (const Endpoint* e : {&lc.a, &lc.b}) {
        if (!e->on_switch && e->module_id == mc.id) m.link = int(l);
      }
    }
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
    m.end = stop_name(r);
    if (config_.outputs.trace && config_.outputs.busy_spans) {
      trace_.span(int(m.config->id), kCoreTid, "busy", m.busy_since, sc_core::sc_time_stamp());
    }
    trace_.instant(int(m.config->id), kCoreTid, "program " + m.end, sc_core::sc_time_stamp(),
                   "{\"status\":" + std::to_string(core.exit_code()) + "}");
    switch (r) {
      case isa::StopReason::Exited: m.exit_status = core.exit_code() & 0xFF; break;
      case isa::StopReason::Fault:
      case isa::StopReason::Killed:
      default: {
        m.fault = true;
        const uint32_t pc = r == isa::StopReason::Fault ? cpu.fault_pc() : cpu.pc();
        m.exit_status = r == isa::StopReason::Fault    ? isa::fault_exit_code(cpu.fault_excause())
                        : r == isa::StopReason::Killed ? core.exit_code()
                                                       : isa::kExitTrap;
        const std::string where = isa::describe_address(m.image, pc);
        char head[160];
        std::snprintf(head, sizeof head,
                      "module %u (%s): %s at PC 0x%08x%s%s%s, %.9f s simulated\n", m.config->id,
                      m.config->firmware.c_str(),
                      (r == isa::StopReason::Fault || r == isa::StopReason::Killed)
                          ? cpu.stop_message().c_str()
                          : stop_name(r),
                      pc, where.empty() ? "" : " <", where.c_str(), where.empty() ? "" : ">",
                      sc_core::sc_time_stamp().to_seconds());
        m.fault_report =
            std::string(head) + "  insn: " + core.describe_pc(pc) + "\n" + core.register_dump();
        sc_core::sc_stop();
        return;
      }
    }
    if (all_ended()) sc_core::sc_stop();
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
  if (sc.present) {
    for (const auto& [key, value] : sc.properties) props.set(sc.name + "." + key, value);
    try {
      switch_ = std::make_unique<models::EthernetSwitch>(sc.name.c_str(), sc.ports);
    } catch (const std::exception& e) {
      throw ConfigError({sc.pos.text() + ": switch: " + e.what()});
    }
  }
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
    auto port_of = [this](const Endpoint& e) -> models::EthernetPort& {
      if (e.on_switch) return switch_->port(e.port);
      return module(e.module_id)->model->emac.port;
    };
    try {
      links_.push_back(
          std::make_unique<models::EthernetLink>(lc.name.c_str(), port_of(lc.a), port_of(lc.b)));
    } catch (const std::exception& e) {
      throw ConfigError({lc.pos.text() + ": links." + lc.name + ": " + e.what()});
    }
    models::EthernetLink& link = *links_.back();
    link.deliver = [this](models::EthernetPort& to, const models::EthFrame& frame) {
      pending_.push_back({&to, frame});
      pending_event_.notify(sc_core::SC_ZERO_TIME);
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
    switch_->set_carrier(e.port, carrier);
    return;
  }
  Module* m = module(e.module_id);
  if (m && m->model->powered()) m->model->emac.phy.set_cable(carrier);
}

void Organism::handover_thread() {
  const uint64_t window = sync_quantum_.value();
  for (;;) {
    if (pending_.empty()) sc_core::wait(pending_event_);
    const uint64_t now = sc_core::sc_time_stamp().value();
    const sc_time boundary = sc_time::from_value((now / window + 1) * window);
    sc_core::wait(boundary - sc_core::sc_time_stamp());
    std::vector<Handover> batch;
    batch.swap(pending_);
    std::sort(batch.begin(), batch.end(), [](const Handover& a, const Handover& b) {
      return std::make_tuple(a.frame.end(), a.to->name(), a.frame.origin, a.frame.seq) <
             std::make_tuple(b.frame.end(), b.to->name(), b.frame.origin, b.frame.seq);
    });
    for (const Handover& h : batch) {
      if (h.frame.end() < sc_core::sc_time_stamp()) {
        // Cannot happen while sync_quantum <= lookahead; a model that
        // breaks the bound must not pass silently.
        throw std::logic_error("organism: a frame from " + h.frame.origin + " to " + h.to->name() +
                               " ends at " + h.frame.end().to_string() +
                               ", before its hand-over at " + sc_core::sc_time_stamp().to_string() +
                               " (lookahead violated)");
      }
      ++handed_over_;
      h.to->receive(h.frame);
    }
  }
}

void Organism::fault_thread() {
  for (const FaultConfig& f : config_.faults) {
    if (f.at > sc_core::sc_time_stamp()) sc_core::wait(f.at - sc_core::sc_time_stamp());
    apply(f);
  }
}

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
  const Endpoint self{false, m.config->id, 0};
  const LinkConfig* link = m.link >= 0 ? &config_.links[size_t(m.link)] : nullptr;
  const Endpoint* far = nullptr;
  if (link) far = (link->a.on_switch || link->a.module_id != m.config->id) ? &link->a : &link->b;
  if (f.kind == Kind::PowerOff) {
    if (!m.model->powered()) return;
    if (config_.outputs.trace && config_.outputs.busy_spans && !m.model->core.finished()) {
      trace_.span(pid, kCoreTid, "busy", m.busy_since, now);
    }
    trace_.instant(pid, kCoreTid, "power off", now);
    m.model->power_off();
    m.off_since = now;
    if (far) set_end_carrier(*far, false);
    (void)self;
    return;
  }
  if (m.model->powered()) return;
  trace_.span(pid, kCoreTid, "off", m.off_since, now);
  ++m.power_cycles;
  m.end = "running";
  m.model->power_on();
  const ModuleConfig& mc = *m.config;
  m.model->pll.preset(uint16_t(mc.msel << PLL_CTL_MSEL_SHIFT),
                      uint16_t((__builtin_ctz(mc.csel) << PLL_DIV_CSEL_SHIFT) | mc.ssel));
  m.busy_since = now;
  const bool carrier = link && links_[size_t(m.link)]->up();
  m.model->emac.phy.set_cable(carrier);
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
  }
  if (!config_.outputs.trace) return;
  EthernetEvent e;
  e.end = f.end();
  e.link = link_index;
  e.direction = tap.direction;
  e.origin = f.origin;
  e.seq = f.seq;
  e.fate = tap.fate;
  e.start = f.start;
  e.header.assign(f.bytes.begin(), f.bytes.begin() + std::min<size_t>(14, f.bytes.size()));
  e.bytes = f.bytes.size();
  e.from = tap.from.name();
  e.to = tap.to.name();
  write_ethernet_event(e);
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
  for (const Module& m : modules_) {
    if (m.model->powered() && !m.model->core.finished() && m.busy_since < w) w = m.busy_since;
  }
  return w;
}

void Organism::write_ethernet_event(const EthernetEvent& e) {
  const sc_time prop = links_[e.link]->propagation();
  const sc_time tx_start = e.start > prop ? e.start - prop : sc_core::SC_ZERO_TIME;
  const sc_time tx_end = e.end > prop ? e.end - prop : sc_core::SC_ZERO_TIME;
  int tx_tid = 0, rx_tid = 0;
  const int tx_pid = pid_of_port(e.from, &tx_tid);
  const int rx_pid = pid_of_port(e.to, &rx_tid);
  const unsigned type = e.header.size() >= 14 ? unsigned(e.header[12]) << 8 | e.header[13] : 0;
  char name[48];
  std::snprintf(name, sizeof name, "0x%04x %zu B", type, e.bytes);
  char mac[2][20] = {"", ""};
  for (int k = 0; k < 2 && e.header.size() >= 12; ++k) {
    const uint8_t* b = &e.header[size_t(k) * 6];
    std::snprintf(mac[k], sizeof mac[k], "%02x:%02x:%02x:%02x:%02x:%02x", b[0], b[1], b[2], b[3],
                  b[4], b[5]);
  }
  const std::string args = std::string("{\"link\":\"") + json_escape(config_.links[e.link].name) +
                           "\",\"fate\":\"" + models::to_string(e.fate) +
                           "\",\"bytes\":" + std::to_string(e.bytes) + ",\"dst\":\"" + mac[0] +
                           "\",\"src\":\"" + mac[1] + "\",\"origin\":\"" + json_escape(e.origin) +
                           "\",\"seq\":" + std::to_string(e.seq) + "}";
  if (tx_pid >= 0) trace_.span(tx_pid, tx_tid, std::string("tx ") + name, tx_start, tx_end, args);
  const bool arrived =
      e.fate == models::FrameFate::Delivered || e.fate == models::FrameFate::Corrupted;
  if (!arrived || rx_pid < 0) {
    if (rx_pid >= 0) trace_.instant(rx_pid, rx_tid, std::string("lost ") + name, e.end, args);
    return;
  }
  trace_.span(rx_pid, rx_tid, std::string("rx ") + name, e.start, e.end, args);
  if (tx_pid >= 0) {
    // The flow's id names the hop (link, direction) and the frame (origin,
    // seq), so it is the same whatever order taps are reported in; 52 bits
    // stay exact in JavaScript's numbers.
    const uint64_t id =
        (models::ethernet::fnv1a64(config_.links[e.link].name + "/" +
                                   models::to_string(e.direction) + "/" + e.origin) ^
         models::ethernet::splitmix64(e.seq)) &
        ((uint64_t(1) << 52) - 1);
    trace_.flow_start(tx_pid, tx_tid, id, tx_start);
    trace_.flow_end(rx_pid, rx_tid, id, e.start);
  }
}

bool Organism::any_fault() const {
  for (const Module& m : modules_) {
    if (m.fault) return true;
  }
  return false;
}

bool Organism::all_ended() const {
  for (const Module& m : modules_) {
    if (!m.model->core.finished() && m.model->powered()) return false;
  }
  return !config_.faults.empty() ? applied_.size() == config_.faults.size() : true;
}

void Organism::progress_line(double wall) {
  uint64_t insns = 0;
  for (Module& m : modules_) insns += m.model->core.cpu().stats().instructions;
  const double sim = sc_core::sc_time_stamp().to_seconds();
  const double rate = wall > 0 ? sim / wall : 0;
  const double left = config_.until.to_seconds() - sim;
  std::fprintf(stderr,
               "\r[orgsim] %s: %.3f / %.3f s simulated, %.4f sim-s/s, %.1f MIPS, ETA %.0f s   ",
               config_.name.c_str(), sim, config_.until.to_seconds(), rate,
               wall > 0 ? double(insns) / wall / 1e6 : 0.0, rate > 0 ? left / rate : 0.0);
}

void Organism::run(volatile std::sig_atomic_t* interrupted, bool progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto last = wall0;
  // Slices of simulated time: SIGINT, the end conditions and the outputs'
  // flushing are looked at between them.
  const sc_time slice(1, sc_core::SC_MS);
  while (sc_core::sc_time_stamp() < config_.until && !(interrupted && *interrupted)) {
    sc_time step = config_.until - sc_core::sc_time_stamp();
    if (step > slice) step = slice;
    sc_core::sc_start(step);
    if (pcap_) pcap_->flush(sc_core::sc_time_stamp());
    trace_.release(trace_watermark());
    trace_.flush();
    if (any_fault() || all_ended()) break;
    if (sc_core::sc_get_status() == sc_core::SC_STOPPED) break;
    if (!sc_core::sc_pending_activity()) break;
    if (progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last >= std::chrono::seconds(1)) {
        last = now;
        progress_line(std::chrono::duration<double>(now - wall0).count());
      }
    }
  }
  if (progress) std::fprintf(stderr, "\r%*s\r", 100, "");
}

int Organism::finish(const std::string& how, double wall) {
  const sc_time end = sc_core::sc_time_stamp();
  for (Module& m : modules_) {
    m.profiler->flush();
    if (config_.outputs.trace && config_.outputs.busy_spans && m.model->powered() &&
        !m.model->core.finished() && end > m.busy_since) {
      trace_.span(int(m.config->id), kCoreTid, m.model->core.cpu().is_idle() ? "idle" : "busy",
                  m.busy_since, end);
    }
    if (!m.model->powered()) trace_.span(int(m.config->id), kCoreTid, "off", m.off_since, end);
  }
  trace_.close();
  if (pcap_) pcap_->flush();
  std::fflush(nullptr);

  int status = 0;
  for (const Module& m : modules_) {
    if (m.fault && status == 0) status = m.exit_status;
  }
  if (status == 0 && how == "interrupted") status = 130;

  if (config_.outputs.usage) {
    if (std::FILE* f = std::fopen((out_dir_ + "/usage.csv").c_str(), "w")) {
      models::Profiler::write_csv_header(f);
      for (const Module& m : modules_) m.profiler->write_csv(f, std::to_string(m.config->id));
      std::fclose(f);
    }
  }

  uint64_t insns = 0;
  for (Module& m : modules_) insns += m.model->core.cpu().stats().instructions;
  const double mips = wall > 0 ? double(insns) / wall / 1e6 : 0;
  auto usage_of = [](const Module& m) {
    const models::CoreUsage u = m.model->core.usage();
    const uint64_t total = u.busy_cycles + u.idle_cycles;
    return total ? 100.0 * double(u.busy_cycles) / double(total) : 0.0;
  };

  std::ostringstream js;
  js << "{\n  \"configuration\": \"" << json_escape(config_.file) << "\",\n  \"name\": \""
     << json_escape(config_.name) << "\",\n  \"seed\": " << config_.seed << ",\n  \"end\": \""
     << how << "\",\n  \"exit_status\": " << status
     << ",\n  \"simulated_seconds\": " << time_text(end) << ",\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "  \"wall_seconds\": %.3f,\n  \"guest_mips\": %.3f,\n", wall,
                mips);
  js << buf << "  \"instructions\": " << insns
     << ",\n  \"lookahead_seconds\": " << time_text(lookahead_).c_str() << ",\n";
  js << "  \"sync_quantum_seconds\": " << time_text(sync_quantum_) << ",\n";
  js << "  \"frames_handed_over\": " << handed_over_ << ",\n  \"modules\": [\n";
  for (size_t k = 0; k < modules_.size(); ++k) {
    Module& m = modules_[k];
    models::Core& core = m.model->core;
    const models::CoreUsage u = core.usage();
    const auto& samples = m.profiler->samples();
    uint32_t high = 0;
    for (const auto& s : samples) high = std::max(high, s.heap_high_water);
    const models::Emac::Stats& es = m.model->emac.stats();
    std::snprintf(buf, sizeof buf, "%.3f", usage_of(m));
    js << "    {\"id\": " << m.config->id << ", \"role\": \"" << json_escape(m.config->role)
       << "\", \"mac\": \"" << mac_text(m.config->mac) << "\", \"firmware\": \""
       << json_escape(m.config->firmware) << "\", \"end\": \"" << m.end
       << "\", \"exit_status\": " << m.exit_status
       << ", \"powered\": " << (m.model->powered() ? "true" : "false")
       << ", \"power_cycles\": " << m.power_cycles
       << ", \"instructions\": " << core.cpu().stats().instructions
       << ", \"cycles\": " << core.cpu().stats().cycles << ", \"busy_cycles\": " << u.busy_cycles
       << ", \"idle_cycles\": " << u.idle_cycles << ", \"processor_usage_percent\": " << buf
       << ", \"cclk_hz\": " << uint64_t(m.model->clocks.cclk_hz())
       << ", \"sclk_hz\": " << uint64_t(m.model->clocks.sclk_hz())
       << ", \"heap_high_water\": " << high << ", \"markers\": " << m.model->simctl.markers().size()
       << ",\n     \"emac\": {\"tx_frames\": " << es.tx_frames << ", \"tx_lost\": " << es.tx_lost
       << ", \"rx_frames\": " << es.rx_frames << ", \"rx_filtered\": " << es.rx_filtered
       << ", \"rx_errors\": " << es.rx_errors << ", \"rx_overruns\": " << es.rx_overruns
       << ", \"rx_no_link\": " << es.rx_no_link << ", \"rx_disabled\": " << es.rx_disabled << "}}"
       << (k + 1 < modules_.size() ? "," : "") << "\n";
  }
  js << "  ],\n  \"links\": [\n";
  for (size_t k = 0; k < links_.size(); ++k) {
    const LinkConfig& lc = config_.links[k];
    js << "    {\"name\": \"" << json_escape(lc.name) << "\", \"a\": \"" << lc.a.text()
       << "\", \"b\": \"" << lc.b.text() << "\", \"rate_mbps\": " << lc.rate_mbps
       << ", \"duplex\": \"" << (lc.full_duplex ? "full" : "half") << "\"";
    for (auto d : {models::LinkDirection::AtoB, models::LinkDirection::BtoA}) {
      const auto& s = links_[k]->stats(d);
      js << ", \"" << (d == models::LinkDirection::AtoB ? "a_to_b" : "b_to_a")
         << "\": {\"frames\": " << s.frames << ", \"bytes\": " << s.bytes
         << ", \"delivered\": " << s.delivered << ", \"dropped\": " << s.dropped
         << ", \"corrupted\": " << s.corrupted << ", \"lost_while_down\": " << s.lost_while_down
         << ", \"captured_frames\": " << arrived_[k][unsigned(d)].first
         << ", \"captured_bytes\": " << arrived_[k][unsigned(d)].second << "}";
    }
    js << "}" << (k + 1 < links_.size() ? "," : "") << "\n";
  }
  js << "  ],\n";
  if (switch_) {
    js << "  \"switch\": {\"name\": \"" << json_escape(config_.switch_config.name)
       << "\", \"ports\": [\n";
    for (unsigned p = 0; p < switch_->port_count(); ++p) {
      const auto& s = switch_->stats(p);
      js << "    {\"port\": " << p << ", \"rx_frames\": " << s.rx_frames
         << ", \"rx_fcs_errors\": " << s.rx_fcs_errors << ", \"tx_frames\": " << s.tx_frames
         << ", \"queue_drops\": " << s.queue_drops << ", \"max_queue\": " << s.max_queue << "}"
         << (p + 1 < switch_->port_count() ? "," : "") << "\n";
    }
    js << "  ]},\n";
  }
  if (pcap_) {
    js << "  \"pcap\": {\"frames\": " << pcap_->frames_written()
       << ", \"not_captured\": " << pcap_->frames_not_captured() << "},\n";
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
  tx << "  module  role        MAC                 usage %   instructions  heap high  end\n";
  for (Module& m : modules_) {
    const auto& samples = m.profiler->samples();
    uint32_t high = 0;
    for (const auto& s : samples) high = std::max(high, s.heap_high_water);
    std::snprintf(buf, sizeof buf, "  %6u  %-10s  %s  %7.2f  %13" PRIu64 "  %9u  %s\n",
                  m.config->id, m.config->role.c_str(), mac_text(m.config->mac).c_str(),
                  usage_of(m), m.model->core.cpu().stats().instructions, high, m.end.c_str());
    tx << buf;
  }
  if (!links_.empty()) {
    tx << "  link        ends              frames (a->b / b->a)  bytes              dropped  "
          "corrupted  lost\n";
    for (size_t k = 0; k < links_.size(); ++k) {
      const auto& ab = links_[k]->stats(models::LinkDirection::AtoB);
      const auto& ba = links_[k]->stats(models::LinkDirection::BtoA);
      const LinkConfig& lc = config_.links[k];
      std::snprintf(buf, sizeof buf,
                    "  %-10s  %-7s %-9s %8" PRIu64 " / %-8" PRIu64 "  %8" PRIu64 " / %-8" PRIu64
                    "  %7" PRIu64 "  %9" PRIu64 "  %4" PRIu64 "\n",
                    lc.name.c_str(), lc.a.text().c_str(), lc.b.text().c_str(), ab.frames, ba.frames,
                    ab.bytes, ba.bytes, ab.dropped + ba.dropped, ab.corrupted + ba.corrupted,
                    ab.lost_while_down + ba.lost_while_down);
      tx << buf;
    }
  }
  for (const AppliedFault& a : applied_) {
    std::snprintf(buf, sizeof buf, "  fault at %.6f s: %s\n", a.at.to_seconds(), a.what.c_str());
    tx << buf;
  }
  for (const Module& m : modules_) {
    if (m.fault) tx << m.fault_report;
  }
  if (std::FILE* f = std::fopen((out_dir_ + "/summary.txt").c_str(), "w")) {
    std::fputs(tx.str().c_str(), f);
    std::fclose(f);
  }
  last_summary_ = tx.str();
  return status;
}

}  // namespace orgsim::testbench
