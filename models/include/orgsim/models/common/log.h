// Diagnostics of the models: one line per event, prefixed with the
// simulated time and the model's hierarchical name, to stderr and to the
// run's log file when one is set. Counted, so that a run can say how many
// warnings it produced.
#pragma once

#include <cstdio>
#include <string>
#include <systemc>

namespace orgsim::models {

enum class LogLevel : uint8_t { Debug, Info, Warning, Error };

void log(LogLevel level, const sc_core::sc_object* who, const std::string& text);
inline void log_warning(const sc_core::sc_object* who, const std::string& text) {
  log(LogLevel::Warning, who, text);
}
inline void log_info(const sc_core::sc_object* who, const std::string& text) {
  log(LogLevel::Info, who, text);
}
// Where lines go besides stderr (nullptr: stderr only); the minimum level
// printed on stderr (default Warning).
void set_log_file(std::FILE* f);
void set_log_level(LogLevel min_stderr_level);
uint64_t log_count(LogLevel level);
std::string hex32(uint32_t v);

}  // namespace orgsim::models
