#include "orgsim/models/common/properties.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace orgsim::models {
namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Splits "12.5 MHz" into 12.5 and "mhz".
double number_and_unit(const std::string& text, std::string* unit, const char* expected) {
  const std::string t = trim(text);
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "' is not " + expected);
  }
  if (!std::isfinite(v) || v < 0) throw std::invalid_argument("'" + text + "' is not " + expected);
  *unit = lower(trim(t.substr(used)));
  return v;
}

}  // namespace

uint64_t parse_uint(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty() || t[0] == '-')
    throw std::invalid_argument("'" + text + "' is not an unsigned number");
  size_t used = 0;
  uint64_t v = 0;
  try {
    v = std::stoull(t, &used, 0);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "' is not an unsigned number");
  }
  if (used != t.size()) throw std::invalid_argument("'" + text + "' is not an unsigned number");
  return v;
}

double parse_double(const std::string& text) {
  const std::string t = trim(text);
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "' is not a number");
  }
  if (used != t.size() || !std::isfinite(v))
    throw std::invalid_argument("'" + text + "' is not a number");
  return v;
}

bool parse_bool(const std::string& text) {
  const std::string t = lower(trim(text));
  if (t == "true" || t == "on" || t == "yes" || t == "1") return true;
  if (t == "false" || t == "off" || t == "no" || t == "0") return false;
  throw std::invalid_argument("'" + text + "' is not a boolean (true/false, on/off)");
}

sc_core::sc_time parse_time(const std::string& text) {
  std::string unit;
  const double v = number_and_unit(text, &unit, "a time (e.g. 10ns, 1us, 2.5ms, 3s)");
  double seconds = v;
  if (unit == "ps") {
    seconds = v * 1e-12;
  } else if (unit == "ns") {
    seconds = v * 1e-9;
  } else if (unit == "us") {
    seconds = v * 1e-6;
  } else if (unit == "ms") {
    seconds = v * 1e-3;
  } else if (unit != "s" && !unit.empty()) {
    throw std::invalid_argument("'" + text + "': unknown time unit '" + unit +
                                "' (ps, ns, us, ms, s)");
  }
  // Whole picoseconds, the kernel's default resolution.
  return sc_core::sc_time(std::round(seconds * 1e12), sc_core::SC_PS);
}

double parse_frequency(const std::string& text) {
  std::string unit;
  const double v = number_and_unit(text, &unit, "a frequency (e.g. 25MHz, 32.768kHz)");
  if (unit == "hz" || unit.empty()) return v;
  if (unit == "khz") return v * 1e3;
  if (unit == "mhz") return v * 1e6;
  if (unit == "ghz") return v * 1e9;
  throw std::invalid_argument("'" + text + "': unknown frequency unit '" + unit +
                              "' (Hz, kHz, MHz, GHz)");
}

uint64_t parse_size(const std::string& text) {
  std::string unit;
  const double v = number_and_unit(text, &unit, "a size (e.g. 32MB, 4KiB, 65536)");
  double scale = 1;
  if (unit == "k" || unit == "kb" || unit == "kib") {
    scale = 1024.0;
  } else if (unit == "m" || unit == "mb" || unit == "mib") {
    scale = 1024.0 * 1024.0;
  } else if (unit == "g" || unit == "gb" || unit == "gib") {
    scale = 1024.0 * 1024.0 * 1024.0;
  } else if (!unit.empty() && unit != "b") {
    throw std::invalid_argument("'" + text + "': unknown size unit '" + unit + "' (B, KB, MB, GB)");
  }
  const double bytes = v * scale;
  if (bytes != std::floor(bytes))
    throw std::invalid_argument("'" + text + "' is not a whole number of bytes");
  return uint64_t(bytes);
}

PropertyStore& PropertyStore::global() {
  static PropertyStore store;
  return store;
}

bool PropertyStore::lookup(const std::string& key, std::string* value) {
  auto it = overrides_.find(key);
  if (it == overrides_.end()) return false;
  it->second.used = true;
  *value = it->second.value;
  return true;
}

std::vector<std::string> PropertyStore::unused_errors() const {
  std::vector<std::string> keys;
  for (const PropertyInfo& p : declared_) keys.push_back(p.key);
  std::vector<std::string> errors;
  for (const auto& [key, o] : overrides_) {
    if (o.used) continue;
    std::string msg = "unknown property '" + key + "'";
    const std::string near = nearest(key, keys);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    errors.push_back(msg);
  }
  return errors;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(3, key.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace orgsim::models
