// Shared by the orgsim subcommands: where orgsim-run is, running a child
// process, number formatting.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace orgsim::cli {

// The directory of this executable.
std::string self_dir();
// $ORGSIM_RUN if set, else orgsim-run beside this binary (install) or in the
// build tree, else from PATH.
std::string orgsim_run_path();
// Runs args and returns its exit status (128 + signal when killed, 125 when
// it cannot be started). With `out`, the child's stdout is collected there;
// stderr passes through either way.
int run_child(const std::vector<std::string>& args, std::string* out = nullptr);
// A bare-metal ELF run on one module of the platform (platform_run.cc), in
// a forked child of this process: models::Bf537Module in the operating
// environment, `properties` set first (e.g. module.core.caches=all,
// module.core.timing=off), `args` as the command line in scratchpad SRAM.
struct PlatformRunSpec {
  std::string elf;
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> properties;
};
struct PlatformChild {
  int pid = -1;
  int totals_fd = -1;
  std::string out_path, err_path;
};
struct PlatformResult {
  int status = 0;       // as `orgsim run` exits: the program's exit code, or a fault's
  std::string console;  // OUTC and UART0 output
  std::string errors;   // what the child printed on stderr
  bool have_totals = false;
  uint64_t cycles = 0, bundles = 0, instructions = 0;  // the core's totals at the end
};
bool platform_start(const PlatformRunSpec& spec, PlatformChild* child);
// Waits for the child; returns its exit status (also in result->status).
int platform_wait(PlatformChild* child, PlatformResult* result);
// platform_start then platform_wait: one run; 125 when it cannot be started.
int platform_run(const PlatformRunSpec& spec, PlatformResult* result);

// A new empty file $TMPDIR/STEM-XXXXXX (or /tmp), open as *fd.
bool make_temp_file(const std::string& stem, std::string* path, int* fd);
// Appends the file's bytes to *text; false when it cannot be opened.
bool read_whole_file(const std::string& path, std::string* text);

// 1234567 -> "1,234,567".
std::string with_commas(uint64_t v);

// One argument of a subcommand's options: "--name VALUE" or "--name=VALUE".
struct Option {
  std::string name;   // "--until"
  std::string value;  // set by value() or inline
  bool inline_value = false;
};
Option split_option(const std::string& arg);
// The option's value: the inline one, or the next argument (advancing *k);
// false, with "CMD: --name needs a value", when there is none.
bool option_value(const char* cmd, Option& option, int argc, char** argv, int* k);

// Subcommands, each given the arguments after its name.
int cmd_bench(int argc, char** argv);         // bench_vision.cc
int cmd_bench_vision(int argc, char** argv);  // bench_vision.cc
int cmd_trace(int argc, char** argv);         // trace.cc
int cmd_run_module(int argc, char** argv);    // run_module.cc: orgsim run --firmware
int cmd_ldr(int argc, char** argv);           // ldr.cc: orgsim ldr ELF -o IMAGE.ldr
int cmd_run_organism(int argc, char** argv);  // run_organism.cc: orgsim run CONFIG.yaml
int cmd_plot(int argc, char** argv);          // plot.cc: orgsim plot DIR

}  // namespace orgsim::cli
