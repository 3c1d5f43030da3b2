// Named model properties (sizes, clocks, latencies, file names), in the
// manner of VCML's property<T> and SystemC CCI: a model declares each one
// with a default; the value can be overridden by key — the model instance's
// hierarchical name plus the property name, e.g. "module0.uart0.baud" —
// from the command line (--set KEY=VALUE) or a configuration file before the
// model is built. Keys nobody declared are reported as errors with the
// nearest declared key, so a typo never passes silently.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <systemc>
#include <vector>

namespace orgsim::models {

// Value parsing shared with configuration files. Each throws
// std::invalid_argument with a message naming the expected form.
uint64_t parse_uint(const std::string& text);
double parse_double(const std::string& text);
bool parse_bool(const std::string& text);
// "10ns", "1.5 us", "2ms", "3s", "250ps"; a bare number is in seconds.
sc_core::sc_time parse_time(const std::string& text);
// "25MHz", "32.768 kHz", "100000000" (Hz); returns Hz.
double parse_frequency(const std::string& text);
// "32MB", "4 KiB", "65536"; returns bytes.
uint64_t parse_size(const std::string& text);

struct PropertyInfo {
  std::string key;
  std::string value;  // as text, after any override
  std::string description;
};

// The overrides of one simulation and the list of declared properties.
class PropertyStore {
 public:
  static PropertyStore& global();

  void set(const std::string& key, const std::string& value) { overrides_[key] = {value, false}; }
  void clear() {
    overrides_.clear();
    declared_.clear();
  }
  // The override for key, if any; marks it used.
  bool lookup(const std::string& key, std::string* value);
  void declare(const PropertyInfo& info) { declared_.push_back(info); }
  const std::vector<PropertyInfo>& declared() const { return declared_; }
  // Overrides no model read: "unknown property 'x' (did you mean 'y'?)".
  std::vector<std::string> unused_errors() const;

 private:
  struct Override {
    std::string value;
    bool used;
  };
  std::map<std::string, Override> overrides_;
  std::vector<PropertyInfo> declared_;
};

// Edit distance, for the suggestions.
size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to `key`, or "" when none is close.
std::string nearest(const std::string& key, const std::vector<std::string>& candidates);

template <typename T>
struct PropertyTraits;
template <>
struct PropertyTraits<uint64_t> {
  static uint64_t parse(const std::string& s) { return parse_uint(s); }
  static std::string text(uint64_t v) { return std::to_string(v); }
};
template <>
struct PropertyTraits<double> {
  static double parse(const std::string& s) { return parse_double(s); }
  static std::string text(double v) { return std::to_string(v); }
};
template <>
struct PropertyTraits<bool> {
  static bool parse(const std::string& s) { return parse_bool(s); }
  static std::string text(bool v) { return v ? "true" : "false"; }
};
template <>
struct PropertyTraits<std::string> {
  static std::string parse(const std::string& s) { return s; }
  static std::string text(const std::string& v) { return v; }
};
template <>
struct PropertyTraits<sc_core::sc_time> {
  static sc_core::sc_time parse(const std::string& s) { return parse_time(s); }
  static std::string text(const sc_core::sc_time& v) { return v.to_string(); }
};

// A frequency in Hz, parsed with units.
struct Frequency {
  double hz = 0;
};
template <>
struct PropertyTraits<Frequency> {
  static Frequency parse(const std::string& s) { return {parse_frequency(s)}; }
  static std::string text(Frequency v) { return std::to_string(v.hz) + " Hz"; }
};
// A size in bytes, parsed with units.
struct Size {
  uint64_t bytes = 0;
};
template <>
struct PropertyTraits<Size> {
  static Size parse(const std::string& s) { return {parse_size(s)}; }
  static std::string text(Size v) { return std::to_string(v.bytes); }
};

template <typename T>
class Property {
 public:
  // owner: the model; its hierarchical name prefixes the key.
  Property(const sc_core::sc_object* owner, const char* name, T fallback,
           const char* description = "")
      : key_(std::string(owner ? owner->name() : "") + (owner ? "." : "") + name),
        value_(std::move(fallback)) {
    std::string text;
    if (PropertyStore::global().lookup(key_, &text)) {
      try {
        value_ = PropertyTraits<T>::parse(text);
      } catch (const std::exception& e) {
        throw std::invalid_argument("property " + key_ + ": " + e.what());
      }
    }
    PropertyStore::global().declare({key_, PropertyTraits<T>::text(value_), description});
  }
  const T& get() const { return value_; }
  operator const T&() const { return value_; }
  const std::string& key() const { return key_; }

 private:
  std::string key_;
  T value_;
};

}  // namespace orgsim::models
