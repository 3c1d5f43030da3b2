#include "orgsim/models/common/log.h"

#include <cinttypes>

namespace orgsim::models {
namespace {
std::FILE* g_file = nullptr;
LogLevel g_min = LogLevel::Warning;
uint64_t g_count[4] = {};
const char* const kNames[4] = {"debug", "info", "warning", "error"};
}  // namespace

void log(LogLevel level, const sc_core::sc_object* who, const std::string& text) {
  ++g_count[unsigned(level)];
  const double us = sc_core::sc_time_stamp().to_seconds() * 1e6;
  char head[96];
  std::snprintf(head, sizeof head, "[%14.3f us] %s: ", us, kNames[unsigned(level)]);
  const char* name = who ? who->name() : "orgsim";
  if (level >= g_min) {
    std::fprintf(stderr, "%s%s: %s\n", head, name, text.c_str());
  }
  if (g_file) std::fprintf(g_file, "%s%s: %s\n", head, name, text.c_str());
}

void set_log_file(std::FILE* f) { g_file = f; }
void set_log_level(LogLevel min_stderr_level) { g_min = min_stderr_level; }
uint64_t log_count(LogLevel level) { return g_count[unsigned(level)]; }

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08" PRIx32, v);
  return b;
}

}  // namespace orgsim::models
