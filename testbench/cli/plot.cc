// `orgsim plot DIR`: PNG plots of an organism run (processor usage and free
// memory per module over time, frames per second from the firmware's frame
// markers), drawn by testbench/plot/orgsim_plot.py with Debian's python3 and
// matplotlib (installed by tools/bootstrap).
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"

namespace orgsim::cli {

int cmd_plot(int argc, char** argv) {
  if (argc < 1 || std::string(argv[0]) == "--help" || std::string(argv[0]) == "-h") {
    std::fputs(
        "usage: orgsim plot DIR [--frame-marker NAME]\n"
        "Reads DIR/usage.csv and DIR/trace.json of `orgsim run CONFIG.yaml --out DIR` and\n"
        "writes DIR/usage.png (processor usage per module, as the thesis' Fig. 8.9),\n"
        "DIR/memory.png (free heap per module, Figs. 8.10 and 8.21) and DIR/fps.png\n"
        "(frames per second from the markers named NAME, default frame_done; Fig. 8.11).\n",
        argc < 1 ? stderr : stdout);
    return argc < 1 ? 2 : 0;
  }
  const std::string script = self_dir() + "/orgsim_plot.py";
  if (access(script.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "orgsim plot: %s is missing (rebuild orgsim)\n", script.c_str());
    return 2;
  }
  // Debian's interpreter: the python3 first on PATH may lack matplotlib.
  std::vector<std::string> args{"/usr/bin/python3", script};
  for (int k = 0; k < argc; ++k) args.emplace_back(argv[k]);
  return run_child(args);
}

}  // namespace orgsim::cli
