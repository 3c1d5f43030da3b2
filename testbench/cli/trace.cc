// orgsim trace record|check: per-stage baselines of the SURF ladder
// (firmware/apps/surf_ladder) and of the vision benchmark
// (firmware/apps/vision_bench), traces/README.md.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cmath>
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

// --- trace record / check ---------------------------------------------------

constexpr const char* kTraceUsage =
    "usage: orgsim trace record --step N [--out FILE] [--bfin-dir DIR]\n"
    "       orgsim trace record --bench vision [--kernels LIST] [--sizes LIST]\n"
    "                           [--placement LIST] [--hs-iterations N]\n"
    "                           [--out FILE] [--bfin-dir DIR]\n"
    "       orgsim trace check BASELINE [--tolerance PCT] [--strict] [--bfin-dir DIR]\n"
    "                          [--save FILE] [--against TRACE]\n"
    "\n"
    "Per-stage baselines of the SURF recogniser on the simulated BF537, one per\n"
    "step of the optimisation ladder, and of the vision benchmark, one stage\n"
    "per kernel, frame size and placement (traces/README.md).\n"
    "\n"
    "record runs firmware/surf_ladder/surf_ladder_stepN.elf (--step) or\n"
    "firmware/vision_bench.elf (--bench vision; lists as for `orgsim bench\n"
    "vision`, default: all kernels, 160x120, sdram,l1) on one platform module\n"
    "(in-process, as `orgsim run --firmware ELF --environment operating --set\n"
    "module.core.caches=all`) twice, side by side: with the cycle model (cycles\n"
    "per stage, the core's totals of the run) and without it (CYCLES then\n"
    "counts one per bundle: bundles per stage). Writes the trace to FILE\n"
    "(default: standard output). The `expect` lines of an existing FILE (the\n"
    "expected recognition results) are kept, and the recording must meet them.\n"
    "\n"
    "check records the baseline's program again with the same settings (or\n"
    "reads --against TRACE instead) and prints, per stage, the baseline count,\n"
    "the new count and their ratio, for cycles and for bundles (and the run's\n"
    "instructions), then every output digest that changed and every `expect`\n"
    "line of the baseline the new run does not meet.\n"
    "\n"
    "options:\n"
    "  --bfin-dir DIR    the cross build (default: this build's bfin/)\n"
    "  --tolerance PCT   a stage more than PCT percent slower (cycles, bundles\n"
    "                    or the run's instructions) is a regression; more than\n"
    "                    PCT percent faster is reported as faster (default: 2)\n"
    "  --strict          check: a stage faster beyond the tolerance fails too\n"
    "                    (the baseline should be re-recorded)\n"
    "  --save FILE       check: also write the new trace to FILE\n"
    "  --against TRACE   check: compare with TRACE instead of rerunning\n"
    "\n"
    "Exit status: 0; 1 record: the program failed, printed no statistic it\n"
    "should, a kernel returned an error or an expectation was not met; check:\n"
    "a stage slower beyond the tolerance (or, with --strict, faster), a stage\n"
    "missing or new, an output digest or a setting changed, an expectation not\n"
    "met, or the program failed; 125 bad command line; 126 program or baseline\n"
    "not found.\n";

constexpr const char* kVisionBenchProgram = "firmware/vision_bench.elf";
// The settings of a vision-bench trace that are passed on to the firmware.
constexpr const char* kVisionBenchArgs[] = {"kernels", "sizes", "placements", "hs_iterations"};

// The runs (platform_run.cc): what `orgsim run` would do with these options;
// 500 MHz from the loader's boot preset.
constexpr const char* kTracePlatform =
    "orgsim run --firmware --environment operating --set module.core.caches=all (in-process)";

// Ladder steps 7 and up offload to the FPGA accelerator on the expansion
// bus (docs/rtl.md): their runs enable it, and the simulator setting says so.
constexpr const char* kTraceAccelProperty = "module.accel.enabled";
bool trace_program_uses_accel(const std::string& program) {
  const std::string prefix = "firmware/surf_ladder/surf_ladder_step";
  if (program.compare(0, prefix.size(), prefix) != 0) return false;
  return std::atoi(program.c_str() + prefix.size()) >= 7;
}

struct TraceStage {
  std::string key;  // "train", "frame0.detect", "frame0.total", "run"
  uint64_t cycles = 0, bundles = 0, insns = 0;
};

struct Trace {
  // expects: the expected results (traces/README.md, "expect"), part of a
  // baseline, not of a measurement: kept when a baseline is re-recorded.
  std::vector<std::pair<std::string, std::string>> settings, digests, info, expects;
  std::vector<TraceStage> stages;
  std::string error;
};

using Pairs = std::vector<std::pair<std::string, std::string>>;

const std::string* trace_find(const std::vector<std::pair<std::string, std::string>>& v,
                              const std::string& key) {
  for (const auto& kv : v) {
    if (kv.first == key) return &kv.second;
  }
  return nullptr;
}

TraceStage* trace_stage(Trace* t, const std::string& key) {
  for (TraceStage& s : t->stages) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

// Reads vision_bench's lines (firmware/apps/vision_bench/vision_bench.c):
// "vb KERNEL WxH PLACEMENT cycles N rc RC l1 BYTES ext BYTES out DIGEST" is a
// stage KERNEL.WxH.PLACEMENT and its digest, "vb-skip KERNEL WxH PLACEMENT
// needs N" a digest ("skipped needs N"), "vb-error ..." an error. A kernel
// that returns an error (rc != 0) is an error too: a baseline of a failing
// kernel is no baseline.
void trace_parse_vision_bench(const std::string& out, Trace* t) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "vb") {
      std::string kernel, size, placement, k1, k2, k3, k4, k5, digest;
      TraceStage s;
      long rc = 0;
      uint64_t l1 = 0, ext = 0;
      ls >> kernel >> size >> placement >> k1 >> s.cycles >> k2 >> rc >> k3 >> l1 >> k4 >> ext >>
          k5 >> digest;
      if (!ls || k1 != "cycles" || k2 != "rc" || k3 != "l1" || k4 != "ext" || k5 != "out") {
        if (t->error.empty()) t->error = "unreadable line from the program: " + line;
        continue;
      }
      s.key = kernel + "." + size + "." + placement;
      if (rc != 0 && t->error.empty()) {
        t->error = "kernel " + s.key + " returned status " + std::to_string(rc);
      }
      t->stages.push_back(s);
      t->digests.emplace_back(s.key, "out " + digest + " rc " + std::to_string(rc) + " l1 " +
                                         std::to_string(l1) + " ext " + std::to_string(ext));
    } else if (tag == "vb-skip") {
      std::string kernel, size, placement, needs;
      uint64_t bytes = 0;
      ls >> kernel >> size >> placement >> needs >> bytes;
      t->digests.emplace_back(kernel + "." + size + "." + placement,
                              "skipped needs " + std::to_string(bytes));
    } else if (tag == "vb-error") {
      if (t->error.empty()) t->error = "the program reports an error: " + line;
    }
  }
  if (t->error.empty() && t->stages.empty()) t->error = "the program printed no measurement";
}

// Reads surf_ladder's "sl ..." lines (firmware/apps/surf_ladder/surf_ladder.c).
void trace_parse_guest(const std::string& out, Trace* t) {
  bool ended = false;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag, what;
    if (!(ls >> tag) || tag != "sl" || !(ls >> what)) continue;
    std::string rest;
    std::getline(ls, rest);
    if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
    std::istringstream rs(rest);
    if (what == "setting") {
      std::string key, value;
      rs >> key;
      std::getline(rs, value);
      if (!value.empty() && value[0] == ' ') value.erase(0, 1);
      t->settings.emplace_back(key, value);
    } else if (what == "train") {
      std::string k;
      TraceStage s{"train"};
      rs >> k >> s.cycles;
      std::string digest;
      std::getline(rs, digest);
      if (!digest.empty() && digest[0] == ' ') digest.erase(0, 1);
      t->stages.push_back(s);
      t->digests.emplace_back("train", digest);
    } else if (what == "frame") {
      std::string f, kind;
      rs >> f >> kind;
      const std::string frame = "frame" + f;
      if (kind == "stage") {
        std::string name, k;
        TraceStage s;
        rs >> name >> k >> s.cycles;
        s.key = frame + "." + name;
        t->stages.push_back(s);
      } else if (kind == "total") {
        std::string k;
        TraceStage s{frame + ".total"};
        rs >> k >> s.cycles;
        t->stages.push_back(s);
      } else if (kind == "digest") {
        std::string digest;
        std::getline(rs, digest);
        if (!digest.empty() && digest[0] == ' ') digest.erase(0, 1);
        t->digests.emplace_back(frame, digest);
      }
    } else if (what == "stack") {
      std::string k, v;
      rs >> k >> v;
      t->info.emplace_back("stack_bytes", v);
    } else if (what == "error") {
      t->error = "the program reports an error: " + rest;
    } else if (what == "end") {
      ended = true;
    }
  }
  if (t->error.empty() && !ended) t->error = "the program's output ends early";
}

uint32_t trace_fnv1a(uint32_t h, const char* p, size_t n) {
  for (size_t k = 0; k < n; ++k) h = (h ^ uint8_t(p[k])) * 16777619u;
  return h;
}

// The identity of a program: FNV-1a over what the simulator loads (address,
// size and bytes of every PT_LOAD segment of the little-endian ELF32), so
// that symbols and paths, which differ between build directories, do not
// count. *bytes = the segments' memory size. false if not such an ELF.
bool trace_program_id(const std::string& image, uint32_t* id, uint64_t* bytes) {
  auto u16 = [&](size_t at) {
    return uint32_t(uint8_t(image[at])) | uint32_t(uint8_t(image[at + 1])) << 8;
  };
  auto u32 = [&](size_t at) { return u16(at) | u16(at + 2) << 16; };
  if (image.size() < 52 || std::memcmp(image.data(), "\177ELF", 4) != 0 || image[4] != 1 ||
      image[5] != 1) {
    return false;
  }
  const uint32_t phoff = u32(28), phentsize = u16(42), phnum = u16(44);
  uint32_t h = 2166136261u;
  *bytes = 0;
  for (uint32_t k = 0; k < phnum; ++k) {
    const size_t ph = size_t(phoff) + size_t(k) * phentsize;
    if (ph + 32 > image.size()) return false;
    if (u32(ph) != 1) continue;  // PT_LOAD
    const uint32_t offset = u32(ph + 4), vaddr = u32(ph + 8), filesz = u32(ph + 16),
                   memsz = u32(ph + 20);
    if (size_t(offset) + filesz > image.size()) return false;
    const uint32_t head[3] = {vaddr, filesz, memsz};
    h = trace_fnv1a(h, reinterpret_cast<const char*>(head), sizeof head);
    h = trace_fnv1a(h, image.data() + offset, filesz);
    *bytes += memsz;
  }
  *id = h;
  return true;
}

// Records the trace of bfin_dir/program; `bench` are the vision benchmark's
// settings (kVisionBenchArgs) when program is kVisionBenchProgram.
bool trace_record(const std::string& bfin_dir, const std::string& program, const Pairs& bench,
                  Trace* t) {
  const bool vision = program == kVisionBenchProgram;
  const std::string elf = bfin_dir + "/" + program;
  std::string image;
  if (!read_whole_file(elf, &image)) {
    t->error = elf + " not found (build the bfin target first)";
    return false;
  }
  uint32_t id = 0;
  uint64_t load_bytes = 0;
  if (!trace_program_id(image, &id, &load_bytes)) {
    t->error = elf + " is not a little-endian ELF32 program";
    return false;
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", id);
  // Both programs run on one platform module (the ladder's data-flow steps
  // use the DMA controller), in-process in two forked children side by side:
  // with the cycle model and without it.
  PlatformRunSpec spec{elf, {}, {{"module.core.caches", "all"}, {"module.core.timing", "on"}}};
  if (vision) {
    for (const char* key : kVisionBenchArgs) {
      const std::string* v = trace_find(bench, key);
      if (!v) {
        t->error = std::string("no ") + key + " setting for the vision benchmark";
        return false;
      }
      spec.args.push_back(std::string(key) + "=" + *v);
    }
  }
  if (trace_program_uses_accel(program)) spec.properties.emplace_back(kTraceAccelProperty, "true");
  PlatformChild a, b;
  if (!platform_start(spec, &a)) {
    t->error = "cannot start the platform run";
    return false;
  }
  spec.properties[1].second = "off";
  if (!platform_start(spec, &b)) {
    PlatformResult ignored;
    platform_wait(&a, &ignored);
    t->error = "cannot start the platform run";
    return false;
  }
  PlatformResult ra, rb;
  const int status_a = platform_wait(&a, &ra), status_b = platform_wait(&b, &rb);
  if (status_a != 0 || status_b != 0) {
    // The program's own report (the runtime prints faults on its console)
    // and the platform's.
    const PlatformResult& failed = status_a ? ra : rb;
    const size_t keep = 2000;
    const std::string tail = failed.console.size() > keep
                                 ? failed.console.substr(failed.console.size() - keep)
                                 : failed.console;
    t->error = "the platform run exited with status " +
               std::to_string(status_a ? status_a : status_b) + ":\n" + tail + failed.errors;
    return false;
  }
  if (!ra.have_totals) {
    t->error = "the platform run reported no totals";
    return false;
  }
  const std::string& out_a = ra.console;
  const std::string& out_b = rb.console;
  TraceStage run{"run"};
  run.cycles = ra.cycles;
  run.bundles = ra.bundles;
  run.insns = ra.instructions;
  Trace off;
  if (vision) {
    trace_parse_vision_bench(out_a, t);
    trace_parse_vision_bench(out_b, &off);
  } else {
    trace_parse_guest(out_a, t);
    trace_parse_guest(out_b, &off);
  }
  if (!t->error.empty() || !off.error.empty()) {
    if (t->error.empty()) t->error = off.error;
    return false;
  }
  if (off.digests != t->digests || off.stages.size() != t->stages.size()) {
    t->error = "the outputs with and without the cycle model differ";
    return false;
  }
  for (size_t k = 0; k < t->stages.size(); ++k) {
    if (off.stages[k].key != t->stages[k].key) {
      t->error = "the stages with and without the cycle model differ";
      return false;
    }
    t->stages[k].bundles = off.stages[k].cycles;
  }
  t->stages.push_back(run);
  std::vector<std::pair<std::string, std::string>> settings{
      {"program", program},
      {"program_fnv1a", hex},
      {"program_bytes", std::to_string(load_bytes)},
      {"simulator", trace_program_uses_accel(program)
                        ? std::string(kTracePlatform) + " --set " + kTraceAccelProperty +
                              "=true, --timing on and off"
                        : std::string(kTracePlatform) + ", --timing on and off"},
      {"cpu_mhz", "500"}};
  if (vision) {
    settings.emplace_back("bench", "vision");
    for (const char* key : kVisionBenchArgs) settings.emplace_back(key, *trace_find(bench, key));
  }
  settings.insert(settings.end(), t->settings.begin(), t->settings.end());
  t->settings = settings;
  return true;
}

std::string trace_text(const Trace& t) {
  const std::string* bench = trace_find(t.settings, "bench");
  std::string s =
      bench && *bench == "vision"
          ? "# orgsim trace: vision kernels on the simulated BF537 (orgsim bench vision),\n"
            "# per kernel, frame size and placement (format: traces/README.md).\n"
            "# stage KERNEL.SIZE.PLACEMENT cycles N bundles N ms T: one frame's CYCLES\n"
            "# count with the cycle model, its count without it (one per bundle), and\n"
            "# cycles as ms at cpu_mhz. run: the platform core's totals of the run.\n"
          : "# orgsim trace: SURF recogniser on the simulated BF537, per frame and stage\n"
            "# (format: traces/README.md). stage KEY cycles N bundles N ms T: the stage's\n"
            "# CYCLES count with the cycle model, its count without it (one per bundle),\n"
            "# and cycles as ms at cpu_mhz. run: the platform core's totals of the run.\n";
  s += "orgsim-trace 1\n";
  for (const auto& kv : t.settings) s += "setting " + kv.first + " " + kv.second + "\n";
  const std::string* mhz_text = trace_find(t.settings, "cpu_mhz");
  const double mhz = mhz_text ? std::strtod(mhz_text->c_str(), nullptr) : 500.0;
  char buf[256];
  for (const TraceStage& st : t.stages) {
    if (st.key == "run") {
      std::snprintf(buf, sizeof buf,
                    "run cycles %" PRIu64 " bundles %" PRIu64 " insns %" PRIu64 " ms %.3f\n",
                    st.cycles, st.bundles, st.insns, double(st.cycles) / (mhz * 1e3));
    } else {
      std::snprintf(buf, sizeof buf, "stage %s cycles %" PRIu64 " bundles %" PRIu64 " ms %.3f\n",
                    st.key.c_str(), st.cycles, st.bundles, double(st.cycles) / (mhz * 1e3));
    }
    s += buf;
  }
  for (const auto& kv : t.digests) s += "digest " + kv.first + " " + kv.second + "\n";
  for (const auto& kv : t.info) s += "info " + kv.first + " " + kv.second + "\n";
  for (const auto& kv : t.expects) s += "expect " + kv.first + " " + kv.second + "\n";
  return s;
}

// The value of `field` in a digest ("keypoints 193 ... id 1 ... corners a b
// c ..."): the `count` numbers after it; false if absent or not numbers.
bool digest_field(const std::string& digest, const std::string& field, size_t count,
                  std::vector<double>* values) {
  std::istringstream in(digest);
  for (std::string w; in >> w;) {
    if (w != field) continue;
    values->clear();
    for (size_t k = 0; k < count; ++k) {
      double v;
      if (!(in >> v)) return false;
      values->push_back(v);
    }
    return true;
  }
  return false;
}

// Checks one `expect KEY SPEC` line against trace t; "" when met, else why not.
// SPEC: `id N` (the digest KEY's recognised object must be N), optionally
// followed by `corners X0 Y0 X1 Y1 X2 Y2 X3 Y3 within R` (each of the digest's
// projected corners, Q16 pixels, within R pixels of the expected one).
std::string trace_check_expect(const Trace& t, const std::string& key, const std::string& spec) {
  std::istringstream in(spec);
  std::string w;
  long want_id = -1;
  std::vector<double> want_corners;
  double within = -1;
  while (in >> w) {
    if (w == "id") {
      if (!(in >> want_id)) return "unreadable expectation";
    } else if (w == "corners") {
      for (int k = 0; k < 8; ++k) {
        double v;
        if (!(in >> v)) return "unreadable expectation";
        want_corners.push_back(v);
      }
    } else if (w == "within") {
      if (!(in >> within) || within < 0) return "unreadable expectation";
    } else {
      return "unknown expectation '" + w + "'";
    }
  }
  if (want_id < 0 || (!want_corners.empty() && within < 0)) return "unreadable expectation";
  const std::string* digest = trace_find(t.digests, key);
  if (!digest) return "no digest " + key;
  std::vector<double> id, corners;
  if (!digest_field(*digest, "id", 1, &id)) return "digest " + key + " has no id";
  if (long(id[0]) != want_id) {
    return "recognised object " + std::to_string(long(id[0])) + ", expected " +
           std::to_string(want_id);
  }
  if (want_corners.empty()) return "";
  if (!digest_field(*digest, "corners", 8, &corners)) return "digest " + key + " has no corners";
  std::string why;
  for (int k = 0; k < 4; ++k) {
    const double dx = corners[2 * k] / 65536.0 - want_corners[2 * k],
                 dy = corners[2 * k + 1] / 65536.0 - want_corners[2 * k + 1];
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d > within) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%scorner %d at %.2f %.2f, %.2f px from %g %g (within %g)",
                    why.empty() ? "" : "; ", k, corners[2 * k] / 65536.0,
                    corners[2 * k + 1] / 65536.0, d, want_corners[2 * k], want_corners[2 * k + 1],
                    within);
      why += buf;
    }
  }
  return why;
}

// Every expectation of `expects` that t does not meet, one line each.
std::vector<std::string> trace_unmet(const Trace& t, const Pairs& expects) {
  std::vector<std::string> out;
  for (const auto& kv : expects) {
    const std::string why = trace_check_expect(t, kv.first, kv.second);
    if (!why.empty()) out.push_back(kv.first + " (" + kv.second + "): " + why);
  }
  return out;
}

bool trace_load(const std::string& path, Trace* t) {
  std::string text;
  if (!read_whole_file(path, &text)) {
    t->error = "cannot read " + path;
    return false;
  }
  std::istringstream in(text);
  bool header = false;
  int lineno = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tag, key, rest;
    ls >> tag;
    if (tag == "orgsim-trace") {
      int version = 0;
      ls >> version;
      if (version != 1) {
        t->error = path + ": unsupported trace version";
        return false;
      }
      header = true;
      continue;
    }
    ls >> key;
    std::getline(ls, rest);
    if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
    if (tag == "setting") {
      t->settings.emplace_back(key, rest);
    } else if (tag == "digest") {
      t->digests.emplace_back(key, rest);
    } else if (tag == "info") {
      t->info.emplace_back(key, rest);
    } else if (tag == "expect") {
      t->expects.emplace_back(key, rest);
    } else if (tag == "stage" || tag == "run") {
      TraceStage st;
      st.key = tag == "run" ? "run" : key;
      std::istringstream rs(tag == "run" ? key + " " + rest : rest);
      std::string name;
      uint64_t v = 0;
      bool ok = true;
      int have = 0;  // bit 0 cycles, 1 bundles, 2 insns: every count must be there
      while (rs >> name) {
        if (name == "ms") {
          double ms;
          ok = ok && bool(rs >> ms);
          continue;
        }
        ok = ok && bool(rs >> v);
        if (name == "cycles") {
          st.cycles = v;
          have |= 1;
        } else if (name == "bundles") {
          st.bundles = v;
          have |= 2;
        } else if (name == "insns") {
          st.insns = v;
          have |= 4;
        } else {
          ok = false;
        }
      }
      if (have != (tag == "run" ? 7 : 3)) ok = false;
      if (!ok) {
        t->error = path + ":" + std::to_string(lineno) + ": unreadable line";
        return false;
      }
      t->stages.push_back(st);
    } else {
      t->error = path + ":" + std::to_string(lineno) + ": unknown record '" + tag + "'";
      return false;
    }
  }
  if (!header) {
    t->error = path + ": not an orgsim trace (no 'orgsim-trace 1' line)";
    return false;
  }
  return true;
}

bool trace_write(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return true;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  return std::fclose(f) == 0 && ok;
}

// A comma-separated list of [a-z0-9_x] items (as `orgsim bench vision`).
bool trace_valid_list(const std::string& s) {
  if (s.empty() || s.front() == ',' || s.back() == ',') return false;
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == ',')) return false;
  }
  return true;
}

int cmd_trace_record(int argc, char** argv) {
  std::string bfin_dir = ORGSIM_DEFAULT_BFIN_DIR, out, bench_name;
  Pairs bench{{"kernels", "all"},
              {"sizes", "160x120"},
              {"placements", "sdram,l1"},
              {"hs_iterations", "10"}};
  auto set_bench = [&](const char* key, const std::string& v) {
    for (auto& kv : bench) {
      if (kv.first == key) kv.second = v;
    }
  };
  long step = 0;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) {
      std::fprintf(stderr, "orgsim trace record: %s needs a value\n", a.c_str());
      return 125;
    }
    const std::string v = argv[++k];
    if (a == "--step") {
      char* end = nullptr;
      step = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || step < 1 || step > 9) {
        std::fprintf(stderr, "orgsim trace record: bad --step '%s'\n", v.c_str());
        return 125;
      }
    } else if (a == "--bench") {
      if (v != "vision") {
        std::fprintf(stderr, "orgsim trace record: unknown benchmark '%s' (vision)\n", v.c_str());
        return 125;
      }
      bench_name = v;
    } else if (a == "--kernels" || a == "--sizes" || a == "--placement") {
      if (!trace_valid_list(v)) {
        std::fprintf(stderr, "orgsim trace record: bad list '%s'\n", v.c_str());
        return 125;
      }
      set_bench(a == "--kernels" ? "kernels" : a == "--sizes" ? "sizes" : "placements", v);
    } else if (a == "--hs-iterations") {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || n < 0 || n > 100000) {
        std::fprintf(stderr, "orgsim trace record: bad --hs-iterations '%s'\n", v.c_str());
        return 125;
      }
      set_bench("hs_iterations", std::to_string(n));
    } else if (a == "--out") {
      out = v;
    } else if (a == "--bfin-dir") {
      bfin_dir = v;
    } else {
      std::fprintf(stderr, "orgsim trace record: unknown option %s\n\n%s", a.c_str(), kTraceUsage);
      return 125;
    }
  }
  if (!step == bench_name.empty()) {
    std::fprintf(stderr, "orgsim trace record: one of --step N and --bench vision is required\n");
    return 125;
  }
  const std::string program =
      step ? "firmware/surf_ladder/surf_ladder_step" + std::to_string(step) + ".elf"
           : kVisionBenchProgram;
  if (access((bfin_dir + "/" + program).c_str(), R_OK) != 0) {
    std::fprintf(stderr, "orgsim trace record: %s/%s not found (build the bfin target first)\n",
                 bfin_dir.c_str(), program.c_str());
    return 126;
  }
  // The expected results of the baseline being replaced are kept.
  Trace old;
  if (!out.empty() && out != "-" && access(out.c_str(), F_OK) == 0 && !trace_load(out, &old)) {
    std::fprintf(stderr, "orgsim trace record: %s exists and is not a trace: %s\n", out.c_str(),
                 old.error.c_str());
    return 1;
  }
  Trace t;
  if (!trace_record(bfin_dir, program, bench, &t)) {
    std::fprintf(stderr, "orgsim trace record: %s\n", t.error.c_str());
    return 1;
  }
  t.expects = old.expects;
  const std::vector<std::string> unmet = trace_unmet(t, t.expects);
  if (!unmet.empty()) {
    for (const std::string& u : unmet) std::fprintf(stderr, "orgsim trace record: %s\n", u.c_str());
    std::fprintf(stderr,
                 "orgsim trace record: the recording does not meet the expectations of %s; "
                 "not written (edit its expect lines if the change is intended)\n",
                 out.c_str());
    return 1;
  }
  if (!trace_write(out, trace_text(t))) {
    std::fprintf(stderr, "orgsim trace record: cannot write %s\n", out.c_str());
    return 1;
  }
  return 0;
}

// "before after ratio" columns of one count; *verdict gets worse news only.
std::string trace_column(uint64_t before, uint64_t after, double tol, int* verdict) {
  char buf[96];
  const double ratio = before ? double(after) / double(before) : (after ? 1e9 : 1.0);
  std::snprintf(buf, sizeof buf, "%15s %15s %7.3f", with_commas(before).c_str(),
                with_commas(after).c_str(), ratio);
  const int v = ratio > 1.0 + tol ? 2 : ratio < 1.0 - tol ? 1 : 0;
  if (v > *verdict) *verdict = v;
  return buf;
}

int cmd_trace_check(int argc, char** argv) {
  std::string bfin_dir = ORGSIM_DEFAULT_BFIN_DIR, baseline_path, save, against;
  double tolerance = 2.0;
  bool strict = false;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (a.rfind("--", 0) != 0) {
      if (!baseline_path.empty()) {
        std::fprintf(stderr, "orgsim trace check: one baseline only\n");
        return 125;
      }
      baseline_path = a;
      continue;
    }
    if (a == "--strict") {
      strict = true;
      continue;
    }
    if (k + 1 >= argc) {
      std::fprintf(stderr, "orgsim trace check: %s needs a value\n", a.c_str());
      return 125;
    }
    const std::string v = argv[++k];
    if (a == "--tolerance") {
      char* end = nullptr;
      tolerance = std::strtod(v.c_str(), &end);
      if (!end || *end || !(tolerance >= 0 && tolerance < 1000)) {
        std::fprintf(stderr, "orgsim trace check: bad --tolerance '%s'\n", v.c_str());
        return 125;
      }
    } else if (a == "--bfin-dir") {
      bfin_dir = v;
    } else if (a == "--save") {
      save = v;
    } else if (a == "--against") {
      against = v;
    } else {
      std::fprintf(stderr, "orgsim trace check: unknown option %s\n\n%s", a.c_str(), kTraceUsage);
      return 125;
    }
  }
  if (baseline_path.empty()) {
    std::fprintf(stderr, "orgsim trace check: no baseline given\n\n%s", kTraceUsage);
    return 125;
  }
  Trace base, now;
  if (!trace_load(baseline_path, &base)) {
    std::fprintf(stderr, "orgsim trace check: %s\n", base.error.c_str());
    return 126;
  }
  const std::string* program = trace_find(base.settings, "program");
  if (!program) {
    std::fprintf(stderr, "orgsim trace check: %s names no program\n", baseline_path.c_str());
    return 126;
  }
  if (!against.empty()) {
    if (!trace_load(against, &now)) {
      std::fprintf(stderr, "orgsim trace check: %s\n", now.error.c_str());
      return 126;
    }
  } else {
    if (access((bfin_dir + "/" + *program).c_str(), R_OK) != 0) {
      std::fprintf(stderr, "orgsim trace check: %s/%s not found (build the bfin target first)\n",
                   bfin_dir.c_str(), program->c_str());
      return 126;
    }
    if (!trace_record(bfin_dir, *program, base.settings, &now)) {
      std::fprintf(stderr, "orgsim trace check: %s\n", now.error.c_str());
      return 1;
    }
  }
  // What is saved is the new measurement with the baseline's expectations
  // (they are not measured), so that an unchanged run saves the baseline.
  Trace saved = now;
  saved.expects = base.expects;
  if (!save.empty() && !trace_write(save, trace_text(saved))) {
    std::fprintf(stderr, "orgsim trace check: cannot write %s\n", save.c_str());
    return 1;
  }

  const double tol = tolerance / 100.0;
  int regressions = 0, faster = 0, changed = 0, missing = 0, appeared = 0;
  std::printf("orgsim trace check %s (tolerance %g %%%s)\n\n", baseline_path.c_str(), tolerance,
              strict ? ", strict" : "");
  int w = 20;  // the stage column
  for (const TraceStage& st : base.stages) w = std::max(w, int(st.key.size()));
  for (const TraceStage& st : now.stages) w = std::max(w, int(st.key.size()));
  std::printf("%-*s %15s %15s %7s %15s %15s %7s  %s\n", w, "stage", "cycles before", "after",
              "ratio", "bundles before", "after", "ratio", "verdict");
  static const char* const kVerdict[3] = {"ok", "faster", "SLOWER"};
  for (const TraceStage& b : base.stages) {
    TraceStage* n = trace_stage(&now, b.key);
    if (!n) {
      std::printf("%-*s MISSING in the new trace\n", w, b.key.c_str());
      ++missing;
      continue;
    }
    int verdict = 0;
    const std::string c = trace_column(b.cycles, n->cycles, tol, &verdict);
    const std::string u = trace_column(b.bundles, n->bundles, tol, &verdict);
    std::printf("%-*s %s %s  %s\n", w, b.key.c_str(), c.c_str(), u.c_str(), kVerdict[verdict]);
    if (verdict == 2) ++regressions;
    if (verdict == 1) ++faster;
    if (b.key == "run") {  // the run's instruction count: the work done, cycle model aside
      int iv = 0;
      const std::string i = trace_column(b.insns, n->insns, tol, &iv);
      std::printf("%-*s %s %31s  %s\n", w, "run instructions", i.c_str(), "", kVerdict[iv]);
      if (iv == 2) ++regressions;
      if (iv == 1) ++faster;
    }
  }
  for (const TraceStage& n : now.stages) {
    if (!trace_stage(&base, n.key)) {
      std::printf("%-*s NEW stage (not in the baseline)\n", w, n.key.c_str());
      ++appeared;
    }
  }
  std::printf("\n");
  for (const auto& kv : base.digests) {
    const std::string* v = trace_find(now.digests, kv.first);
    if (!v || *v != kv.second) {
      std::printf("output changed: %s\n  before: %s\n  after:  %s\n", kv.first.c_str(),
                  kv.second.c_str(), v ? v->c_str() : "(missing)");
      ++changed;
    }
  }
  for (const auto& kv : now.digests) {
    if (!trace_find(base.digests, kv.first)) {
      std::printf("output changed: %s is new: %s\n", kv.first.c_str(), kv.second.c_str());
      ++changed;
    }
  }
  // The program's identity may change (that is what a check is for); every
  // other setting must agree, or the comparison is not like for like.
  for (const auto& kv : base.settings) {
    const std::string* v = trace_find(now.settings, kv.first);
    const bool build = kv.first == "program_fnv1a" || kv.first == "program_bytes";
    if (!v || *v != kv.second) {
      std::printf("%s %s: %s -> %s\n",
                  build ? "build differs:" : "setting changed:", kv.first.c_str(),
                  kv.second.c_str(), v ? v->c_str() : "(missing)");
      if (!build) ++changed;
    }
  }
  for (const auto& kv : now.settings) {
    if (!trace_find(base.settings, kv.first)) {
      std::printf("setting changed: %s is new: %s\n", kv.first.c_str(), kv.second.c_str());
      ++changed;
    }
  }
  for (const auto& kv : base.info) {
    const std::string* v = trace_find(now.info, kv.first);
    if (!v || *v != kv.second) {
      std::printf("note: %s %s -> %s\n", kv.first.c_str(), kv.second.c_str(),
                  v ? v->c_str() : "(missing)");
    }
  }
  // The expected results, independent of what was recorded before.
  const std::vector<std::string> unmet = trace_unmet(now, base.expects);
  for (const std::string& u : unmet) std::printf("expectation not met: %s\n", u.c_str());
  if (!base.expects.empty() && unmet.empty()) {
    std::printf("expectations met: %zu\n", base.expects.size());
  }
  const bool fail =
      regressions || missing || appeared || changed || !unmet.empty() || (strict && faster);
  std::printf(
      "\n%d stage(s) slower, %d faster beyond %g %%; %d missing, %d new; %d output/setting "
      "change(s); %zu expectation(s) not met: %s\n",
      regressions, faster, tolerance, missing, appeared, changed, unmet.size(),
      !fail ? "ok"
      : regressions || missing || appeared || changed || !unmet.empty()
          ? "REGRESSION"
          : "FASTER than the baseline (--strict: re-record it)");
  return fail ? 1 : 0;
}

}  // namespace

int cmd_trace(int argc, char** argv) {
  if (argc < 1 || !std::strcmp(argv[0], "--help") || !std::strcmp(argv[0], "-h") ||
      !std::strcmp(argv[0], "help")) {
    std::fputs(kTraceUsage, argc < 1 ? stderr : stdout);
    return argc < 1 ? 125 : 0;
  }
  if (!std::strcmp(argv[0], "record")) return cmd_trace_record(argc - 1, argv + 1);
  if (!std::strcmp(argv[0], "check")) return cmd_trace_check(argc - 1, argv + 1);
  std::fprintf(stderr, "orgsim trace: unknown subcommand '%s' (record, check)\n", argv[0]);
  return 125;
}

}  // namespace orgsim::cli
