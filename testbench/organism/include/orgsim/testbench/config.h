// An organism configuration: modules, links, a switch, faults and outputs,
// read from YAML (docs/config.md). Parsing checks everything before any
// model is built: every error names file:line:column and the key, and an
// unknown key gets the nearest valid one as a suggestion.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <systemc>
#include <vector>

namespace orgsim::testbench {

// Where a value came from: a position in the file, or a --set override.
struct SourcePos {
  std::string file;  // empty: from the command line
  int line = 0;      // 1-based
  int column = 0;    // 1-based
  std::string override_key;
  std::string text() const;
};

// All the problems found in one configuration, each already formatted as
// "file:line:column: message".
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

using MacAddress = std::array<uint8_t, 6>;
std::string mac_text(const MacAddress& mac);

struct ModuleConfig {
  unsigned id = 0;
  std::string name;  // the SystemC instance name, "m<id>"
  std::string role;
  std::string firmware;  // resolved path
  std::string args;      // appended to the firmware's command line
  double clkin_hz = 25e6;
  double cclk_hz = 500e6;
  double sclk_hz = 100e6;
  unsigned msel = 20, csel = 1, ssel = 5;  // the PLL set-up that gives cclk/sclk
  uint64_t sdram_bytes = 32u << 20;
  std::string caches = "mmr";
  MacAddress mac{};
  std::string camera_sensor = "none";
  std::string camera_source;  // empty: the platform's default source
  // Any model property of this module, relative to it ("core.quantum").
  std::map<std::string, std::string> properties;
  int rank = -1;  // the MPI rank pinned for it, or -1: the partitioner's choice
  SourcePos pos;
};

// One end of a link: a module's EMAC or a switch port.
struct Endpoint {
  bool on_switch = false;
  unsigned module_id = 0;  // when !on_switch
  unsigned port = 0;       // when on_switch
  std::string text() const;
};

struct LinkConfig {
  std::string name;
  Endpoint a, b;
  unsigned rate_mbps = 100;
  bool full_duplex = true;
  sc_core::sc_time propagation = sc_core::sc_time(10, sc_core::SC_NS);
  double drop_probability = 0;
  double corrupt_probability = 0;
  SourcePos pos;
};

struct SwitchConfig {
  bool present = false;
  std::string name = "switch";
  unsigned ports = 8;
  std::map<std::string, std::string> properties;  // relative to the switch
  int rank = -1;                                  // the MPI rank pinned for it, or -1 (rank 0)
  SourcePos pos;
};

struct FaultConfig {
  enum class Kind { PowerOff, PowerOn, LinkDown, LinkUp };
  Kind kind = Kind::PowerOff;
  sc_core::sc_time at;
  unsigned module_id = 0;  // power faults
  std::string link;        // link faults
  SourcePos pos;
  std::string text() const;
};

struct OutputConfig {
  bool trace = true, pcap = true, usage = true, console = true;
  bool busy_spans = true;  // per-core busy/idle spans in trace.json
  sc_core::sc_time window = sc_core::sc_time(100, sc_core::SC_MS);
};

struct OrganismConfig {
  std::string file;
  std::string name;
  uint64_t seed = 1;
  sc_core::sc_time until = sc_core::sc_time(5, sc_core::SC_SEC);
  // Organism synchronisation window; zero: the lookahead (smallest link
  // latency).
  sc_core::sc_time sync_quantum = sc_core::SC_ZERO_TIME;
  std::vector<ModuleConfig> modules;
  std::vector<LinkConfig> links;
  SwitchConfig switch_config;
  std::vector<FaultConfig> faults;
  OutputConfig outputs;
  // --set keys that were model properties, not configuration keys.
  std::map<std::string, std::string> model_properties;

  const ModuleConfig* module(unsigned id) const;
};

struct ParseOptions {
  // --set KEY=VALUE in order; keys under a top-level section of the file
  // change the configuration, others are model properties.
  std::vector<std::pair<std::string, std::string>> overrides;
  // Where firmware names that are not found beside the configuration are
  // looked up (the build's bfin-elf firmware folder).
  std::vector<std::string> firmware_dirs;
};

// Throws ConfigError with every problem found.
OrganismConfig load_config(const std::string& file, const ParseOptions& options);
// The same from text (tests); `file` names it in messages.
OrganismConfig parse_config(const std::string& text, const std::string& file,
                            const ParseOptions& options);

}  // namespace orgsim::testbench
