// orgsim bench vision: the vision kernels timed on the simulated BF537
// (firmware/apps/vision_bench), next to the thesis' hardware figures. The
// firmware runs on one platform module in this program's code
// (platform_run.cc), as `orgsim run --firmware` would run it.
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace orgsim::cli {
namespace {

// --- bench vision -----------------------------------------------------------

constexpr const char* kBenchUsage =
    "usage: orgsim bench vision [options]\n"
    "\n"
    "Runs firmware/apps/vision_bench (vision_bench.elf, bare metal) on one\n"
    "platform module, in-process, with the cycle model on (as `orgsim run\n"
    "--firmware ELF --environment operating --set module.core.caches=all`:\n"
    "both L1 caches over all external memory, SDRAM timed by the EBIU model)\n"
    "and prints, per kernel, frame size and placement of the frames, the\n"
    "simulated cycles of one frame, the time and frame rate at the chosen core\n"
    "clock, and the thesis' figure measured on the hardware where there is one\n"
    "(figures.md section 3). Each count is the second of two runs of the kernel:\n"
    "code in the instruction cache, frame data not in the data cache.\n"
    "\n"
    "options:\n"
    "  --bfin-dir DIR      the cross build (default: this build's bfin/)\n"
    "  --kernels a,b,...   kernels to measure (default: all; see --list)\n"
    "  --sizes WxH,...     frame sizes (default: 160x120,320x240,640x480)\n"
    "  --placement LIST    sdram, l1 or both (default: sdram,l1). l1: the input\n"
    "                      frames in L1 data SRAM, other buffers there while they\n"
    "                      fit; kernels whose frames do not fit are listed as\n"
    "                      skipped\n"
    "  --mhz MHZ           core clock for ms and FPS (default: 500, the SRV-1's)\n"
    "  --hs-iterations N   Horn-Schunck iterations (default: 10)\n"
    "  --json FILE         also write the results as JSON\n"
    "  --list              list the kernels and exit\n"
    "\n"
    "The core runs at the platform's boot clock (500 MHz); --mhz only converts\n"
    "cycles to ms and FPS.\n"
    "\n"
    "Exit status: 0; 1 when the firmware failed, printed no measurement or a\n"
    "kernel returned an error (status != 0: the row is still printed); 125 bad\n"
    "command line; 126 firmware not found.\n";

// The thesis' per-frame times measured on the BF537 at 500 MHz
// (../shared/reference/figures.md section 3, from thesis Ch. 4). A yardstick
// printed next to the simulated numbers; nothing in the simulator or the
// firmware depends on it. size "" = the thesis does not state the resolution.
struct ThesisFigure {
  const char* kernel;
  const char* size;
  double ms;  // 0: no time given
  const char* text;
};
constexpr ThesisFigure kThesisFigures[] = {
    {"seg_avoid", "160x120", 406.0, "406 ms (2.46 FPS), 4.3.2"},
    {"flow_avoid", "160x120", 285.0, "285 ms (3.5 FPS), 4.3.2"},
    {"path_finder", "320x240", 22.0, "22 ms (45 FPS), 4.3.2/9.1"},
    {"find_led", "", 6.0, "6 ms (size not stated), 4.4.1"},
    {"find_dock", "320x240", 0.0, "\"real time\", 4.5"},
};

const ThesisFigure* thesis_figure(const std::string& kernel, const std::string& size) {
  for (const ThesisFigure& f : kThesisFigures) {
    if (kernel == f.kernel && (!*f.size || size == f.size)) return &f;
  }
  return nullptr;
}

struct BenchRow {
  std::string kernel, size, placement, out;
  uint64_t cycles = 0, l1_bytes = 0, ext_bytes = 0;
  int rc = 0;
};

struct BenchSkip {
  std::string kernel, size;
  uint64_t needs = 0;
};

// A comma-separated list of [a-z0-9_x] items, passed on to the firmware.
bool valid_list(const std::string& s) {
  if (s.empty() || s.front() == ',' || s.back() == ',') return false;
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == ',')) return false;
  }
  return true;
}

std::string json_escape(const std::string& s) {
  std::string r;
  for (const char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r;
}

}  // namespace

int cmd_bench_vision(int argc, char** argv) {
  std::string bfin_dir = ORGSIM_DEFAULT_BFIN_DIR, kernels = "all",
              sizes = "160x120,320x240,640x480", placement = "sdram,l1", json;
  double mhz = 500.0;
  long hs_iterations = 10;
  bool list = false;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](std::string* v) {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "orgsim bench vision: %s needs a value\n", a.c_str());
        return false;
      }
      *v = argv[++k];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kBenchUsage, stdout);
      return 0;
    } else if (a == "--list") {
      list = true;
    } else if (a == "--bfin-dir") {
      if (!value(&bfin_dir)) return 125;
    } else if (a == "--kernels") {
      if (!value(&kernels)) return 125;
    } else if (a == "--sizes") {
      if (!value(&sizes)) return 125;
    } else if (a == "--placement") {
      if (!value(&placement)) return 125;
    } else if (a == "--json") {
      if (!value(&json)) return 125;
    } else if (a == "--mhz") {
      if (!value(&v)) return 125;
      char* end = nullptr;
      mhz = std::strtod(v.c_str(), &end);
      if (!end || *end || !(mhz > 0 && mhz <= 10000)) {
        std::fprintf(stderr, "orgsim bench vision: bad --mhz '%s'\n", v.c_str());
        return 125;
      }
    } else if (a == "--hs-iterations") {
      if (!value(&v)) return 125;
      char* end = nullptr;
      hs_iterations = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || hs_iterations < 0 || hs_iterations > 100000) {
        std::fprintf(stderr, "orgsim bench vision: bad --hs-iterations '%s'\n", v.c_str());
        return 125;
      }
    } else {
      std::fprintf(stderr, "orgsim bench vision: unknown option %s\n\n%s", a.c_str(), kBenchUsage);
      return 125;
    }
  }
  for (const std::string* l : {&kernels, &sizes, &placement}) {
    if (!valid_list(*l)) {
      std::fprintf(stderr, "orgsim bench vision: bad list '%s'\n", l->c_str());
      return 125;
    }
  }
  const std::string elf = bfin_dir + "/firmware/vision_bench.elf";
  if (access(elf.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "orgsim bench vision: %s not found (build the bfin target first)\n",
                 elf.c_str());
    return 126;
  }
  PlatformRunSpec spec{elf, {}, {{"module.core.caches", "all"}, {"module.core.timing", "on"}}};
  if (list) {
    spec.args.emplace_back("list");
  } else {
    spec.args.push_back("kernels=" + kernels);
    spec.args.push_back("sizes=" + sizes);
    spec.args.push_back("placements=" + placement);
    spec.args.push_back("hs_iterations=" + std::to_string(hs_iterations));
  }
  PlatformResult run;
  const int status = platform_run(spec, &run);
  const std::string& output = run.console;

  std::vector<BenchRow> rows;
  std::vector<BenchSkip> skips;
  std::vector<std::string> errors;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "vb-kernel") {
      std::string name, inputs, what;
      ls >> name >> inputs;
      std::getline(ls, what);
      std::printf("%-18s %-10s %s\n", name.c_str(), inputs.c_str(),
                  what.empty() ? "" : what.c_str() + 1);
    } else if (tag == "vb") {
      BenchRow r;
      std::string k1, k2, k3, k4, k5;
      ls >> r.kernel >> r.size >> r.placement >> k1 >> r.cycles >> k2 >> r.rc >> k3 >> r.l1_bytes >>
          k4 >> r.ext_bytes >> k5 >> r.out;
      if (!ls || k1 != "cycles" || k2 != "rc" || k3 != "l1" || k4 != "ext" || k5 != "out") {
        errors.push_back("unreadable line: " + line);
        continue;
      }
      rows.push_back(r);
    } else if (tag == "vb-skip") {
      BenchSkip sk;
      std::string pl, needs;
      ls >> sk.kernel >> sk.size >> pl >> needs >> sk.needs;
      skips.push_back(sk);
    } else if (tag == "vb-error") {
      errors.push_back(line);
    }
  }
  for (const std::string& e : errors) std::fprintf(stderr, "orgsim bench vision: %s\n", e.c_str());
  if (status != 0) {
    std::fputs(run.errors.c_str(), stderr);
    std::fprintf(stderr, "orgsim bench vision: vision_bench.elf exited with status %d\n", status);
    return 1;
  }
  if (list) return 0;
  if (rows.empty()) {
    std::fprintf(stderr, "orgsim bench vision: no measurements\n");
    return 1;
  }

  std::printf(
      "orgsim bench vision: simulated BF537 module (platform, cycle model on), %g MHz;\n"
      "one frame per row, code in the I-cache, frame data not in the D-cache\n\n",
      mhz);
  std::printf("%-18s %-8s %-6s %14s %10s %9s  %s\n", "kernel", "size", "frame", "cycles", "ms",
              "FPS", "thesis (hardware)");
  for (const BenchRow& r : rows) {
    const double ms = double(r.cycles) / (mhz * 1e3);
    const double fps = r.cycles ? mhz * 1e6 / double(r.cycles) : 0.0;
    const ThesisFigure* f = thesis_figure(r.kernel, r.size);
    std::printf("%-18s %-8s %-6s %14s %10.3f %9.1f  %s%s\n", r.kernel.c_str(), r.size.c_str(),
                r.placement.c_str(), with_commas(r.cycles).c_str(), ms, fps, f ? f->text : "-",
                r.rc ? "  (kernel status != 0)" : "");
  }
  if (!skips.empty()) {
    std::printf(
        "\nnot measured in L1 (the input frames do not fit in L1 data SRAM: 32 KB in\n"
        "bank B + 16 KB in bank A with the data cache on):");
    std::string last;
    for (const BenchSkip& s : skips) {
      if (s.size != last) std::printf("\n  %s:", s.size.c_str());
      last = s.size;
      std::printf(" %s", s.kernel.c_str());
    }
    std::printf("\n");
  }
  std::printf(
      "\nthesis (hardware): SRV-1 robot, BF537 at 500 MHz under uClinux (figures.md\n"
      "section 3); library goal >= 40 FPS per kernel (thesis 1.1). The parameters\n"
      "of the thesis' runs are not all known: compare orders of magnitude.\n");

  if (!json.empty()) {
    std::FILE* f = std::fopen(json.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "orgsim bench vision: cannot write %s\n", json.c_str());
      return 1;
    }
    std::fprintf(f, "{\n  \"tool\": \"orgsim bench vision\",\n  \"mhz\": %g,\n", mhz);
    std::fprintf(f, "  \"hs_iterations\": %ld,\n  \"results\": [", hs_iterations);
    for (size_t k = 0; k < rows.size(); ++k) {
      const BenchRow& r = rows[k];
      const ThesisFigure* t = thesis_figure(r.kernel, r.size);
      std::fprintf(f,
                   "%s\n    {\"kernel\": \"%s\", \"size\": \"%s\", \"placement\": \"%s\", "
                   "\"cycles\": %" PRIu64
                   ", \"ms\": %.6f, \"fps\": %.3f, \"rc\": %d, "
                   "\"l1_bytes\": %" PRIu64 ", \"ext_bytes\": %" PRIu64
                   ", \"out\": \"%s\", "
                   "\"thesis\": ",
                   k ? "," : "", json_escape(r.kernel).c_str(), json_escape(r.size).c_str(),
                   json_escape(r.placement).c_str(), r.cycles, double(r.cycles) / (mhz * 1e3),
                   r.cycles ? mhz * 1e6 / double(r.cycles) : 0.0, r.rc, r.l1_bytes, r.ext_bytes,
                   json_escape(r.out).c_str());
      if (t) {
        std::fprintf(f, "{\"ms\": %g, \"text\": \"%s\"}}", t->ms, json_escape(t->text).c_str());
      } else {
        std::fprintf(f, "null}");
      }
    }
    std::fprintf(f, "\n  ],\n  \"skipped_l1\": [");
    for (size_t k = 0; k < skips.size(); ++k) {
      std::fprintf(f, "%s\n    {\"kernel\": \"%s\", \"size\": \"%s\", \"l1_needs\": %" PRIu64 "}",
                   k ? "," : "", json_escape(skips[k].kernel).c_str(),
                   json_escape(skips[k].size).c_str(), skips[k].needs);
    }
    std::fprintf(f, "\n  ]\n}\n");
    std::fclose(f);
  }
  int failed = 0;
  for (const BenchRow& r : rows) {
    if (r.rc == 0) continue;
    std::fprintf(stderr, "orgsim bench vision: %s %s %s returned status %d\n", r.kernel.c_str(),
                 r.size.c_str(), r.placement.c_str(), r.rc);
    ++failed;
  }
  return failed ? 1 : 0;
}

int cmd_bench(int argc, char** argv) {
  if (argc < 1 || !std::strcmp(argv[0], "--help") || !std::strcmp(argv[0], "-h") ||
      !std::strcmp(argv[0], "help")) {
    std::fputs(kBenchUsage, argc < 1 ? stderr : stdout);
    return argc < 1 ? 125 : 0;
  }
  if (!std::strcmp(argv[0], "vision")) return cmd_bench_vision(argc - 1, argv + 1);
  std::fprintf(stderr, "orgsim bench: unknown benchmark '%s' (vision)\n", argv[0]);
  return 125;
}

}  // namespace orgsim::cli
