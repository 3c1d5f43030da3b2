#include "orgsim/testbench/config.h"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "orgsim/isa/elf.h"
#include "orgsim/models/common/properties.h"

namespace orgsim::testbench {

using models::nearest;

std::string SourcePos::text() const {
  if (!override_key.empty()) return "--set " + override_key;
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {
std::string join_lines(const std::vector<std::string>& lines) {
  std::string r;
  for (const std::string& l : lines) r += (r.empty() ? "" : "\n") + l;
  return r;
}
}  // namespace

ConfigError::ConfigError(std::vector<std::string> messages)
    : std::runtime_error(join_lines(messages)), messages_(std::move(messages)) {}

std::string mac_text(const MacAddress& mac) {
  char b[20];
  std::snprintf(b, sizeof b, "%02x:%02x:%02x:%02x:%02x:%02x", mac[0], mac[1], mac[2], mac[3],
                mac[4], mac[5]);
  return b;
}

std::string Endpoint::text() const {
  return on_switch ? "switch." + std::to_string(port) : std::to_string(module_id);
}

std::string FaultConfig::text() const {
  switch (kind) {
    case Kind::PowerOff: return "power_off " + std::to_string(module_id);
    case Kind::PowerOn: return "power_on " + std::to_string(module_id);
    case Kind::LinkDown: return "link_down " + link;
    case Kind::LinkUp: return "link_up " + link;
  }
  return "?";
}

const ModuleConfig* OrganismConfig::module(unsigned id) const {
  for (const ModuleConfig& m : modules) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

namespace {

// The value under a key, or an undefined node (yaml-cpp's operator[] on a
// const node gives an invalid node that throws when looked at).
YAML::Node get(const YAML::Node& map, const char* key) {
  if (map.IsMap()) {
    for (const auto& kv : map) {
      if (kv.first.Scalar() == key) return kv.second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

const char* const kTopKeys[] = {"organism", "modules", "links", "switch", "faults", "outputs"};

// Walks the YAML tree, collecting every problem with its position.
class Reader {
 public:
  Reader(std::string file, std::map<std::string, std::string> overridden)
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  std::vector<std::string> errors;

  SourcePos pos(const YAML::Node& n, const std::string& path) const {
    SourcePos p;
    p.file = file_;
    auto o = overridden_.find(path);
    if (o != overridden_.end()) {
      p.override_key = o->second;
      return p;
    }
    if (n.IsDefined() && !n.Mark().is_null()) {
      p.line = n.Mark().line + 1;
      p.column = n.Mark().column + 1;
    }
    return p;
  }
  void error(const YAML::Node& n, const std::string& path, const std::string& message) {
    errors.push_back(pos(n, path).text() + ": " + path + ": " + message);
  }

  // Every key of the mapping must be one of `allowed`.
  bool keys(const YAML::Node& map, const std::string& path,
            const std::vector<std::string>& allowed) {
    if (!map.IsMap()) {
      error(map, path, "expected a mapping of keys (" + list(allowed) + ")");
      return false;
    }
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string near = nearest(key, allowed);
      errors.push_back(pos(kv.first, path + "." + key).text() + ": unknown key '" + key + "' in " +
                       path +
                       (near.empty() ? " (valid keys: " + list(allowed) + ")"
                                     : " (did you mean '" + near + "'?)"));
    }
    return true;
  }

  bool scalar(const YAML::Node& n, const std::string& path, std::string* out) {
    if (!n.IsScalar()) {
      error(n, path, "expected a single value");
      return false;
    }
    *out = n.Scalar();
    return true;
  }

  template <typename T, typename Parse>
  bool value(const YAML::Node& parent, const char* key, const std::string& path, T* out,
             Parse parse, const char* what) {
    const YAML::Node n = get(parent, key);
    if (!n.IsDefined()) return false;
    const std::string p = path + "." + key;
    std::string text;
    if (!scalar(n, p, &text)) return false;
    try {
      *out = parse(text);
      return true;
    } catch (const std::exception& e) {
      error(n, p, std::string("expected ") + what + ", not '" + text + "'");
      return false;
    }
  }
  bool string(const YAML::Node& parent, const char* key, const std::string& path,
              std::string* out) {
    return value(
        parent, key, path, out, [](const std::string& s) { return s; }, "a string");
  }
  bool uint(const YAML::Node& parent, const char* key, const std::string& path, uint64_t* out) {
    return value(parent, key, path, out, models::parse_uint, "a non-negative integer");
  }
  bool boolean(const YAML::Node& parent, const char* key, const std::string& path, bool* out) {
    return value(parent, key, path, out, models::parse_bool, "true or false");
  }
  bool time(const YAML::Node& parent, const char* key, const std::string& path,
            sc_core::sc_time* out) {
    return value(parent, key, path, out, models::parse_time, "a time (e.g. 5s, 100ms, 10ns)");
  }
  bool frequency(const YAML::Node& parent, const char* key, const std::string& path, double* out) {
    return value(parent, key, path, out, models::parse_frequency,
                 "a frequency (e.g. 500MHz, 25 MHz)");
  }
  bool size(const YAML::Node& parent, const char* key, const std::string& path, uint64_t* out) {
    return value(parent, key, path, out, models::parse_size, "a size (e.g. 32MB)");
  }
  bool probability(const YAML::Node& parent, const char* key, const std::string& path,
                   double* out) {
    if (!value(parent, key, path, out, models::parse_double, "a probability from 0 to 1"))
      return false;
    if (*out < 0 || *out > 1 || std::isnan(*out)) {
      error(get(parent, key), path + "." + key, "a probability must lie in [0, 1]");
      return false;
    }
    return true;
  }

  static std::string list(const std::vector<std::string>& v) {
    std::string r;
    for (const std::string& s : v) r += (r.empty() ? "" : ", ") + s;
    return r;
  }

 private:
  std::string file_;
  std::map<std::string, std::string> overridden_;
};

bool parse_mac(const std::string& text, MacAddress* mac) {
  unsigned b[6];
  char tail;
  if (std::sscanf(text.c_str(), "%2x:%2x:%2x:%2x:%2x:%2x%c", &b[0], &b[1], &b[2], &b[3], &b[4],
                  &b[5], &tail) != 6) {
    return false;
  }
  for (int k = 0; k < 6; ++k) (*mac)[k] = uint8_t(b[k]);
  return true;
}

bool valid_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  // Module instances are m<id>: a link called so would share their keys.
  return !(s[0] == 'm' && s.size() > 1 && std::all_of(s.begin() + 1, s.end(), [](char c) {
             return std::isdigit(static_cast<unsigned char>(c));
           }));
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string dir_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Finds the element of a sequence that a path component names: the one
// whose id or name equals it.
YAML::Node select(YAML::Node seq, const std::string& component, std::string* problem) {
  std::vector<std::string> names;
  for (size_t k = 0; k < seq.size(); ++k) {
    YAML::Node e = seq[k];
    if (!e.IsMap()) continue;
    for (const char* key : {"id", "name"}) {
      if (get(e, key).IsScalar()) {
        if (get(e, key).Scalar() == component) return e;
        names.push_back(get(e, key).Scalar());
      }
    }
  }
  const std::string near = nearest(component, names);
  *problem = "no element with id or name '" + component + "'" +
             (near.empty() ? "" : " (did you mean '" + near + "'?)");
  return YAML::Node(YAML::NodeType::Undefined);
}

void apply_override(YAML::Node root, const std::string& key, const std::string& value,
                    std::vector<std::string>* errors) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  if (parts.size() < 2) {
    errors->push_back("--set " + key + ": name a key inside the section, e.g. " + key +
                      ".KEY=VALUE");
    return;
  }
  YAML::Node node = root;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next;
    if (node.IsSequence()) {
      std::string problem;
      next = select(node, parts[k], &problem);
      if (!next.IsDefined()) {
        errors->push_back("--set " + key + ": " + problem);
        return;
      }
    } else {
      if (!node[parts[k]].IsDefined()) node[parts[k]] = YAML::Node(YAML::NodeType::Map);
      next = node[parts[k]];
    }
    node.reset(next);  // operator= would overwrite the node's content
  }
  if (!node.IsMap()) {
    errors->push_back("--set " + key + ": '" + parts[parts.size() - 2] + "' is not a mapping");
    return;
  }
  node[parts.back()] = value;
}

void read_organism(Reader& r, const YAML::Node& n, OrganismConfig* c) {
  if (!n.IsDefined()) return;
  if (!r.keys(n, "organism", {"name", "seed", "until", "sync_quantum"})) return;
  r.string(n, "name", "organism", &c->name);
  r.uint(n, "seed", "organism", &c->seed);
  if (r.time(n, "until", "organism", &c->until) && c->until <= sc_core::SC_ZERO_TIME) {
    r.error(get(n, "until"), "organism.until", "the run must last a positive time");
  }
  if (get(n, "sync_quantum").IsScalar() && get(n, "sync_quantum").Scalar() == "auto") {
    c->sync_quantum = sc_core::SC_ZERO_TIME;
  } else if (r.time(n, "sync_quantum", "organism", &c->sync_quantum) &&
             c->sync_quantum <= sc_core::SC_ZERO_TIME) {
    r.error(get(n, "sync_quantum"), "organism.sync_quantum",
            "the quantum must be positive (or auto)");
  }
}

// CCLK = CLKIN x MSEL / CSEL and SCLK = CLKIN x MSEL / SSEL (Hardware
// Reference, "Dynamic Power Management"), VCO at most 600 MHz, SCLK at most
// 133 MHz and not above CCLK (ADSP-BF537 data sheet, operating conditions).
bool pll_settings(ModuleConfig* m, std::string* why) {
  for (unsigned csel : {1u, 2u, 4u, 8u}) {
    const double msel_f = m->cclk_hz * csel / m->clkin_hz;
    const unsigned msel = unsigned(std::lround(msel_f));
    if (std::fabs(msel_f - msel) > 1e-9 * msel_f || msel < 1 || msel > 64) continue;
    const double vco = m->clkin_hz * msel;
    if (vco > 600e6 + 1) continue;
    const double ssel_f = vco / m->sclk_hz;
    const unsigned ssel = unsigned(std::lround(ssel_f));
    if (std::fabs(ssel_f - ssel) > 1e-9 * ssel_f || ssel < 1 || ssel > 15) {
      *why = "SCLK must be the VCO (" + std::to_string(int(vco / 1e6)) + " MHz) divided by 1..15";
      return false;
    }
    if (m->sclk_hz > 133.34e6 || m->sclk_hz > m->cclk_hz) {
      *why = "SCLK must be at most 133 MHz and at most CCLK";
      return false;
    }
    m->msel = msel;
    m->csel = csel;
    m->ssel = ssel;
    return true;
  }
  *why =
      "CCLK must be CLKIN x MSEL / CSEL with MSEL 1..64, CSEL 1, 2, 4 or 8 and a VCO of at "
      "most 600 MHz";
  return false;
}

void read_module(Reader& r, const YAML::Node& n, size_t index, const ParseOptions& options,
                 const std::string& config_dir, OrganismConfig* c) {
  std::string path = "modules[" + std::to_string(index) + "]";
  if (n.IsMap() && get(n, "id").IsScalar()) path = "modules." + get(n, "id").Scalar();
  if (!r.keys(n, path,
              {"id", "role", "firmware", "args", "clkin", "cclk", "sclk", "sdram", "caches", "mac",
               "camera", "properties", "rank"})) {
    return;
  }
  ModuleConfig m;
  m.pos = r.pos(n, path);
  uint64_t id = 0;
  if (!get(n, "id").IsDefined()) {
    r.error(n, path, "a module needs an id (a positive integer)");
  } else if (r.uint(n, "id", path, &id)) {
    if (id == 0 || id > 255) r.error(get(n, "id"), path + ".id", "the id must be 1 to 255");
  }
  m.id = unsigned(id);
  m.name = "m" + std::to_string(m.id);
  if (!r.string(n, "role", path, &m.role)) m.role = "node";
  std::string firmware;
  if (!get(n, "firmware").IsDefined()) {
    r.error(n, path, "a module needs a firmware (an ELF file built for bfin-elf)");
  } else if (r.string(n, "firmware", path, &firmware)) {
    std::vector<std::string> tried;
    if (!firmware.empty() && firmware[0] == '/') {
      tried.push_back(firmware);
    } else {
      tried.push_back(config_dir + "/" + firmware);
      for (const std::string& d : options.firmware_dirs) tried.push_back(d + "/" + firmware);
    }
    for (const std::string& t : tried) {
      if (file_exists(t)) {
        m.firmware = t;
        break;
      }
    }
    if (m.firmware.empty()) {
      std::string where;
      for (const std::string& t : tried) where += (where.empty() ? "" : ", ") + t;
      r.error(get(n, "firmware"), path + ".firmware",
              "firmware '" + firmware + "' not found (looked at " + where + ")");
    } else {
      isa::ElfImage image;
      std::string why;
      if (!isa::read_elf_file(m.firmware, &image, &why)) {
        r.error(get(n, "firmware"), path + ".firmware", why);
      }
    }
  }
  r.string(n, "args", path, &m.args);
  r.frequency(n, "clkin", path, &m.clkin_hz);
  r.frequency(n, "cclk", path, &m.cclk_hz);
  r.frequency(n, "sclk", path, &m.sclk_hz);
  std::string why;
  if (m.clkin_hz <= 0 || !pll_settings(&m, &why)) {
    const YAML::Node at = get(n, "cclk").IsDefined()   ? get(n, "cclk")
                          : get(n, "sclk").IsDefined() ? get(n, "sclk")
                                                       : n;
    char what[160];
    std::snprintf(what, sizeof what,
                  "no PLL setting gives CCLK %g MHz and SCLK %g MHz from CLKIN %g MHz: ",
                  m.cclk_hz / 1e6, m.sclk_hz / 1e6, m.clkin_hz / 1e6);
    r.error(at, path + (get(n, "cclk").IsDefined() ? ".cclk" : ".sclk"), what + why);
  }
  if (r.size(n, "sdram", path, &m.sdram_bytes)) {
    if (m.sdram_bytes < (1u << 20) || m.sdram_bytes > (512u << 20) ||
        (m.sdram_bytes & (m.sdram_bytes - 1))) {
      r.error(get(n, "sdram"), path + ".sdram", "SDRAM must be a power of two from 1 MB to 512 MB");
    }
  }
  if (r.string(n, "caches", path, &m.caches) && m.caches != "mmr" && m.caches != "all" &&
      m.caches != "off") {
    r.error(get(n, "caches"), path + ".caches", "expected mmr, all or off, not '" + m.caches + "'");
  }
  std::string mac;
  if (r.string(n, "mac", path, &mac)) {
    if (!parse_mac(mac, &m.mac)) {
      r.error(get(n, "mac"), path + ".mac", "expected a MAC address like 3a:15:02:56:44:41");
    } else if (m.mac[0] & 1) {
      r.error(get(n, "mac"), path + ".mac", "a station address must be unicast (first byte even)");
    }
  } else if (!get(n, "mac").IsDefined()) {
    m.mac = {0x02, 0x00, 0x00, 0x00, 0x00, uint8_t(m.id)};  // locally administered
  }
  const YAML::Node cam = get(n, "camera");
  if (cam.IsDefined()) {
    if (cam.IsScalar()) {
      m.camera_sensor = cam.Scalar();
    } else if (r.keys(cam, path + ".camera", {"sensor", "source"})) {
      m.camera_sensor = "ov7670";
      r.string(cam, "sensor", path + ".camera", &m.camera_sensor);
      r.string(cam, "source", path + ".camera", &m.camera_source);
    }
    static const std::vector<std::string> sensors{"none", "ov7670", "ov9655", "ov7725"};
    if (std::find(sensors.begin(), sensors.end(), m.camera_sensor) == sensors.end()) {
      const std::string near = nearest(m.camera_sensor, sensors);
      r.error(cam, path + ".camera",
              "unknown sensor '" + m.camera_sensor + "' (one of none, ov7670, ov9655, ov7725" +
                  (near.empty() ? "" : "; did you mean '" + near + "'?") + ")");
    }
  }
  uint64_t rank = 0;
  if (r.uint(n, "rank", path, &rank)) {
    if (rank > 4095) r.error(get(n, "rank"), path + ".rank", "a rank is 0 to 4095");
    m.rank = int(rank);
  }
  const YAML::Node props = get(n, "properties");
  if (props.IsDefined()) {
    if (!props.IsMap()) {
      r.error(props, path + ".properties", "expected a mapping of model property = value");
    } else {
      for (const auto& kv : props) {
        std::string v;
        if (r.scalar(kv.second, path + ".properties." + kv.first.Scalar(), &v)) {
          m.properties[kv.first.Scalar()] = v;
        }
      }
    }
  }
  c->modules.push_back(std::move(m));
}

bool parse_endpoint(const std::string& text, Endpoint* e) {
  if (text.rfind("switch.", 0) == 0 || text.rfind("switch:", 0) == 0) {
    try {
      size_t used = 0;
      const unsigned long port = std::stoul(text.substr(7), &used);
      if (used != text.size() - 7) return false;
      e->on_switch = true;
      e->port = unsigned(port);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }
  try {
    size_t used = 0;
    const unsigned long id = std::stoul(text, &used);
    if (used != text.size()) return false;
    e->on_switch = false;
    e->module_id = unsigned(id);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void read_link(Reader& r, const YAML::Node& n, size_t index, OrganismConfig* c) {
  std::string path = "links[" + std::to_string(index) + "]";
  if (n.IsMap() && get(n, "name").IsScalar()) path = "links." + get(n, "name").Scalar();
  if (!r.keys(n, path, {"name", "between", "rate", "duplex", "propagation", "drop", "corrupt"}))
    return;
  LinkConfig l;
  l.pos = r.pos(n, path);
  if (!r.string(n, "name", path, &l.name)) l.name = "link" + std::to_string(index + 1);
  if (!valid_name(l.name)) {
    r.error(get(n, "name"), path + ".name",
            "a link name is letters, digits and '_', starting with a letter (it names the "
            "link's model and its properties)");
  }
  const YAML::Node between = get(n, "between");
  if (!between.IsDefined()) {
    r.error(n, path, "a link needs 'between: [END, END]' (a module id or switch.PORT)");
  } else if (!between.IsSequence() || between.size() != 2) {
    r.error(between, path + ".between", "expected two ends, e.g. [1, switch.0] or [1, 2]");
  } else {
    Endpoint* ends[2] = {&l.a, &l.b};
    for (size_t k = 0; k < 2; ++k) {
      std::string t;
      if (r.scalar(between[k], path + ".between", &t) && !parse_endpoint(t, ends[k])) {
        r.error(between[k], path + ".between",
                "'" + t + "' is neither a module id nor switch.PORT");
      }
    }
  }
  std::string rate;
  if (r.string(n, "rate", path, &rate)) {
    std::string digits = rate;
    for (const char* unit : {"Mbit/s", "Mbps", "Mb/s", "M"}) {
      const size_t u = digits.find(unit);
      if (u != std::string::npos) digits = digits.substr(0, u);
    }
    while (!digits.empty() && digits.back() == ' ') digits.pop_back();
    if (digits == "10") {
      l.rate_mbps = 10;
    } else if (digits == "100") {
      l.rate_mbps = 100;
    } else {
      r.error(get(n, "rate"), path + ".rate",
              "the BF537 EMAC runs at 10 or 100 Mbit/s, not '" + rate + "'");
    }
  }
  std::string duplex;
  if (r.string(n, "duplex", path, &duplex)) {
    if (duplex == "full") {
      l.full_duplex = true;
    } else if (duplex == "half") {
      l.full_duplex = false;
    } else {
      r.error(get(n, "duplex"), path + ".duplex", "expected full or half, not '" + duplex + "'");
    }
  }
  r.time(n, "propagation", path, &l.propagation);
  r.probability(n, "drop", path, &l.drop_probability);
  r.probability(n, "corrupt", path, &l.corrupt_probability);
  c->links.push_back(std::move(l));
}

void read_switch(Reader& r, const YAML::Node& n, OrganismConfig* c) {
  if (!n.IsDefined()) return;
  if (!r.keys(n, "switch",
              {"name", "ports", "forwarding_latency", "queue_frames", "ageing_time", "rank"}))
    return;
  SwitchConfig& s = c->switch_config;
  s.present = true;
  s.pos = r.pos(n, "switch");
  r.string(n, "name", "switch", &s.name);
  if (!valid_name(s.name)) {
    r.error(get(n, "name"), "switch.name",
            "a switch name is letters, digits and '_', starting with a letter");
  }
  uint64_t ports = s.ports;
  if (r.uint(n, "ports", "switch", &ports) && (ports < 2 || ports > 64)) {
    r.error(get(n, "ports"), "switch.ports", "a switch has 2 to 64 ports");
  }
  s.ports = unsigned(ports);
  uint64_t rank = 0;
  if (r.uint(n, "rank", "switch", &rank)) {
    if (rank > 4095) r.error(get(n, "rank"), "switch.rank", "a rank is 0 to 4095");
    s.rank = int(rank);
  }
  // Timing and sizes are the switch model's own properties.
  for (const char* key : {"forwarding_latency", "queue_frames", "ageing_time"}) {
    std::string v;
    if (r.string(n, key, "switch", &v)) s.properties[key] = v;
  }
}

void read_fault(Reader& r, const YAML::Node& n, size_t index, OrganismConfig* c) {
  const std::string path = "faults[" + std::to_string(index) + "]";
  if (!r.keys(n, path, {"at", "power_off", "power_on", "link_down", "link_up"})) return;
  FaultConfig f;
  f.pos = r.pos(n, path);
  if (!get(n, "at").IsDefined()) r.error(n, path, "a fault needs a time ('at: 3s')");
  r.time(n, "at", path, &f.at);
  int kinds = 0;
  uint64_t id = 0;
  if (r.uint(n, "power_off", path, &id)) {
    f.kind = FaultConfig::Kind::PowerOff;
    f.module_id = unsigned(id);
    ++kinds;
  }
  if (r.uint(n, "power_on", path, &id)) {
    f.kind = FaultConfig::Kind::PowerOn;
    f.module_id = unsigned(id);
    ++kinds;
  }
  if (r.string(n, "link_down", path, &f.link)) {
    f.kind = FaultConfig::Kind::LinkDown;
    ++kinds;
  }
  if (r.string(n, "link_up", path, &f.link)) {
    f.kind = FaultConfig::Kind::LinkUp;
    ++kinds;
  }
  if (kinds != 1) {
    r.error(n, path, "a fault is exactly one of power_off, power_on, link_down, link_up");
    return;
  }
  c->faults.push_back(f);
}

void read_outputs(Reader& r, const YAML::Node& n, OrganismConfig* c) {
  if (!n.IsDefined()) return;
  if (!r.keys(n, "outputs", {"trace", "pcap", "usage", "console", "busy_spans", "window"})) return;
  OutputConfig& o = c->outputs;
  r.boolean(n, "trace", "outputs", &o.trace);
  r.boolean(n, "pcap", "outputs", &o.pcap);
  r.boolean(n, "usage", "outputs", &o.usage);
  r.boolean(n, "console", "outputs", &o.console);
  r.boolean(n, "busy_spans", "outputs", &o.busy_spans);
  if (r.time(n, "window", "outputs", &o.window) && o.window <= sc_core::SC_ZERO_TIME) {
    r.error(get(n, "window"), "outputs.window", "the profiling window must be positive");
  }
}

// Cross-checks: ids, MACs, link ends, switch ports, fault targets.
void validate(Reader& r, const YAML::Node& root, OrganismConfig* c) {
  std::map<unsigned, const ModuleConfig*> ids;
  std::map<MacAddress, const ModuleConfig*> macs;
  for (const ModuleConfig& m : c->modules) {
    if (m.id == 0) continue;
    if (auto [it, fresh] = ids.emplace(m.id, &m); !fresh) {
      r.errors.push_back(m.pos.text() + ": modules." + std::to_string(m.id) + ": module id " +
                         std::to_string(m.id) + " is used twice (first at " +
                         it->second->pos.text() + ")");
    }
    if (auto [it, fresh] = macs.emplace(m.mac, &m); !fresh) {
      r.errors.push_back(m.pos.text() + ": modules." + std::to_string(m.id) + ".mac: MAC " +
                         mac_text(m.mac) + " is already module " + std::to_string(it->second->id) +
                         "'s");
    }
  }
  std::set<std::string> link_names;
  std::map<unsigned, std::string> module_link;
  std::map<unsigned, std::string> port_link;
  for (const LinkConfig& l : c->links) {
    const std::string path = "links." + l.name;
    if (!link_names.insert(l.name).second) {
      r.errors.push_back(l.pos.text() + ": " + path + ": link name '" + l.name + "' is used twice");
    }
    for (const Endpoint* e : {&l.a, &l.b}) {
      if (e->on_switch) {
        if (!c->switch_config.present) {
          r.errors.push_back(l.pos.text() + ": " + path + ".between: end '" + e->text() +
                             "' names a switch, but the configuration has no 'switch' section");
        } else if (e->port >= c->switch_config.ports) {
          r.errors.push_back(l.pos.text() + ": " + path + ".between: the switch has ports 0 to " +
                             std::to_string(c->switch_config.ports - 1) + ", not " +
                             std::to_string(e->port));
        } else if (auto [it, fresh] = port_link.emplace(e->port, l.name); !fresh) {
          r.errors.push_back(l.pos.text() + ": " + path + ".between: switch port " +
                             std::to_string(e->port) + " is already used by link " + it->second);
        }
      } else if (!ids.count(e->module_id)) {
        std::vector<std::string> known;
        for (const auto& [id, m] : ids) known.push_back(std::to_string(id));
        r.errors.push_back(l.pos.text() + ": " + path + ".between: there is no module " +
                           std::to_string(e->module_id) + " (modules: " + Reader::list(known) +
                           ")");
      } else if (auto [it, fresh] = module_link.emplace(e->module_id, l.name); !fresh) {
        r.errors.push_back(l.pos.text() + ": " + path + ".between: module " +
                           std::to_string(e->module_id) +
                           " has one Ethernet port, already used by link " + it->second);
      }
    }
    if (!l.a.on_switch && !l.b.on_switch && l.a.module_id == l.b.module_id) {
      r.errors.push_back(l.pos.text() + ": " + path + ": a link needs two different ends");
    }
  }
  for (const FaultConfig& f : c->faults) {
    const bool power =
        f.kind == FaultConfig::Kind::PowerOff || f.kind == FaultConfig::Kind::PowerOn;
    if (power && !ids.count(f.module_id)) {
      r.errors.push_back(f.pos.text() + ": faults: " + f.text() + ": there is no module " +
                         std::to_string(f.module_id));
    }
    if (!power && !link_names.count(f.link)) {
      const std::string near =
          nearest(f.link, std::vector<std::string>(link_names.begin(), link_names.end()));
      r.errors.push_back(f.pos.text() + ": faults: " + f.text() + ": there is no link '" + f.link +
                         "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    if (f.at >= c->until) {
      r.errors.push_back(f.pos.text() + ": faults: " + f.text() + " at " + f.at.to_string() +
                         " lies after the end of the run (" + c->until.to_string() + ")");
    }
  }
  if (c->modules.empty() && get(root, "modules").IsDefined()) {
    r.error(get(root, "modules"), "modules", "an organism needs at least one module");
  }
}

}  // namespace

OrganismConfig parse_config(const std::string& text, const std::string& file,
                            const ParseOptions& options) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError({file + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": " + e.msg});
  }
  if (!root.IsMap()) {
    throw ConfigError({file + ":1:1: expected a mapping with the sections organism, modules, "
                              "links, switch, faults, outputs"});
  }
  OrganismConfig c;
  c.file = file;
  std::vector<std::string> errors;
  std::map<std::string, std::string> overridden;
  const std::vector<std::string> top(std::begin(kTopKeys), std::end(kTopKeys));
  for (const auto& [key, value] : options.overrides) {
    const std::string section = key.substr(0, key.find('.'));
    if (std::find(top.begin(), top.end(), section) == top.end()) {
      c.model_properties[key] = value;  // a model property: checked when the models exist
      continue;
    }
    apply_override(root, key, value, &errors);
    // The path the reader will use for this key: sequences by id/name.
    overridden[key] = key;
  }
  if (!errors.empty()) throw ConfigError(errors);

  Reader r(file, overridden);
  r.keys(root, "the configuration", top);
  read_organism(r, get(root, "organism"), &c);
  if (c.name.empty()) {
    const size_t slash = file.rfind('/');
    std::string stem = slash == std::string::npos ? file : file.substr(slash + 1);
    const size_t dot = stem.rfind('.');
    if (dot != std::string::npos) stem = stem.substr(0, dot);
    c.name = stem;
  }
  const YAML::Node modules = get(root, "modules");
  if (!modules.IsDefined()) {
    r.errors.push_back(file + ":1:1: the configuration has no 'modules' section");
  } else if (!modules.IsSequence()) {
    r.error(modules, "modules", "expected a list of modules ('- id: 1 ...')");
  } else {
    for (size_t k = 0; k < modules.size(); ++k) {
      read_module(r, modules[k], k, options, dir_of(file), &c);
    }
  }
  const YAML::Node links = get(root, "links");
  if (links.IsDefined()) {
    if (!links.IsSequence()) {
      r.error(links, "links", "expected a list of links");
    } else {
      for (size_t k = 0; k < links.size(); ++k) read_link(r, links[k], k, &c);
    }
  }
  read_switch(r, get(root, "switch"), &c);
  const YAML::Node faults = get(root, "faults");
  if (faults.IsDefined()) {
    if (!faults.IsSequence()) {
      r.error(faults, "faults", "expected a list of faults");
    } else {
      for (size_t k = 0; k < faults.size(); ++k) read_fault(r, faults[k], k, &c);
    }
  }
  read_outputs(r, get(root, "outputs"), &c);
  validate(r, root, &c);
  if (!r.errors.empty()) throw ConfigError(r.errors);
  std::stable_sort(c.faults.begin(), c.faults.end(),
                   [](const FaultConfig& a, const FaultConfig& b) { return a.at < b.at; });
  return c;
}

OrganismConfig load_config(const std::string& file, const ParseOptions& options) {
  std::ifstream in(file);
  if (!in) throw ConfigError({file + ": cannot read the configuration file"});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_config(ss.str(), file, options);
}

}  // namespace orgsim::testbench
