// Shared by the orgsim subcommands: where orgsim-run is, running a child
// process, number formatting.
#pragma once

#include <cstdint>
#include <string>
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
// 1234567 -> "1,234,567".
std::string with_commas(uint64_t v);

// Subcommands, each given the arguments after its name.
int cmd_bench(int argc, char** argv);         // bench_vision.cc
int cmd_bench_vision(int argc, char** argv);  // bench_vision.cc
int cmd_trace(int argc, char** argv);         // trace.cc
int cmd_run_module(int argc, char** argv);    // run_module.cc: orgsim run --firmware
int cmd_ldr(int argc, char** argv);           // ldr.cc: orgsim ldr ELF -o IMAGE.ldr
int cmd_run_organism(int argc, char** argv);  // run_organism.cc: orgsim run CONFIG.yaml
int cmd_plot(int argc, char** argv);          // plot.cc: orgsim plot DIR

}  // namespace orgsim::cli
