// orgsim trace record|check: per-stage baselines of the SURF ladder
// (firmware/apps/surf_ladder, traces/README.md).
#include <sys/wait.h>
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

// --- trace record / check ---------------------------------------------------

constexpr const char* kTraceUsage =
    "usage: orgsim trace record --step N [--out FILE] [--bfin-dir DIR]\n"
    "       orgsim trace check BASELINE [--tolerance PCT] [--bfin-dir DIR]\n"
    "                          [--save FILE] [--against TRACE]\n"
    "\n"
    "Per-frame, per-stage baselines of the SURF recogniser on the simulated\n"
    "BF537, one per step of the optimisation ladder (traces/README.md).\n"
    "\n"
    "record runs firmware/surf_ladder/surf_ladder_stepN.elf on orgsim-run\n"
    "(--environment operating --caches all) twice, side by side: with the cycle\n"
    "model (cycles per stage, the run's totals) and without it (CYCLES then\n"
    "counts one per bundle: bundles per stage). Writes the trace to FILE\n"
    "(default: standard output).\n"
    "\n"
    "check records the baseline's program again with the same settings (or\n"
    "reads --against TRACE instead) and prints, per stage, the baseline count,\n"
    "the new count and their ratio, for cycles and for bundles, then every\n"
    "output digest that changed.\n"
    "\n"
    "options:\n"
    "  --bfin-dir DIR    the cross build (default: this build's bfin/)\n"
    "  --tolerance PCT   a stage more than PCT percent slower (cycles or\n"
    "                    bundles) is a regression; more than PCT percent faster\n"
    "                    is reported as faster (default: 2)\n"
    "  --save FILE       check: also write the new trace to FILE\n"
    "  --against TRACE   check: compare with TRACE instead of rerunning\n"
    "\n"
    "Exit status: 0; 1 record: the program failed; check: a stage slower beyond\n"
    "the tolerance, an output digest or a setting changed, a stage missing, or\n"
    "the program failed; 125 bad command line; 126 program or baseline not\n"
    "found.\n";

constexpr const char* kTraceSimulator = "orgsim-run --environment operating --caches all";

struct TraceStage {
  std::string key;  // "train", "frame0.detect", "frame0.total", "run"
  uint64_t cycles = 0, bundles = 0, insns = 0;
};

struct Trace {
  std::vector<std::pair<std::string, std::string>> settings, digests, info;
  std::vector<TraceStage> stages;
  std::string error;
};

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

// A child with stdout and stderr in temporary files.
struct TraceChild {
  pid_t pid = -1;
  std::string out_path, err_path;
};

bool trace_spawn(const std::vector<std::string>& args, TraceChild* c) {
  const char* tmp = std::getenv("TMPDIR");
  std::string base = std::string(tmp && *tmp ? tmp : "/tmp") + "/orgsim-trace-XXXXXX";
  std::vector<char> o(base.begin(), base.end()), e(base.begin(), base.end());
  o.push_back(0);
  e.push_back(0);
  const int fo = mkstemp(o.data()), fe = fo < 0 ? -1 : mkstemp(e.data());
  if (fo < 0 || fe < 0) {
    std::perror("orgsim trace: mkstemp");
    return false;
  }
  c->out_path = o.data();
  c->err_path = e.data();
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  c->pid = fork();
  if (c->pid < 0) {
    std::perror("orgsim trace: fork");
    return false;
  }
  if (c->pid == 0) {
    dup2(fo, 1);
    dup2(fe, 2);
    close(fo);
    close(fe);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "orgsim: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(fo);
  close(fe);
  return true;
}

bool trace_read_file(const std::string& path, std::string* text) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text->append(buf, n);
  std::fclose(f);
  return true;
}

int trace_wait(TraceChild* c, std::string* out, std::string* err) {
  int status = 0;
  const pid_t r = c->pid > 0 ? waitpid(c->pid, &status, 0) : -1;
  trace_read_file(c->out_path, out);
  trace_read_file(c->err_path, err);
  unlink(c->out_path.c_str());
  unlink(c->err_path.c_str());
  if (r < 0) return 125;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

// The value after `name` in orgsim-run's --stats ("  cycles           123").
uint64_t trace_stats_value(const std::string& err, const char* name) {
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string key;
    uint64_t v = 0;
    if (ls >> key && key == name && ls >> v) return v;
  }
  return 0;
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

// Records the trace of bfin_dir/program.
bool trace_record(const std::string& bfin_dir, const std::string& program, Trace* t) {
  const std::string elf = bfin_dir + "/" + program;
  std::string image;
  if (!trace_read_file(elf, &image)) {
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
  const std::vector<std::string> base{
      orgsim_run_path(), "--environment", "operating", "--caches", "all",
      "--cpu-mhz",       "500",           "--stats"};
  std::vector<std::string> timed = base, counted = base;
  timed.insert(timed.end(), {"--timing", "on", elf});
  counted.insert(counted.end(), {"--timing", "off", elf});
  TraceChild a, b;
  if (!trace_spawn(timed, &a) || !trace_spawn(counted, &b)) {
    t->error = "cannot start orgsim-run";
    return false;
  }
  std::string out_a, err_a, out_b, err_b;
  const int status_a = trace_wait(&a, &out_a, &err_a), status_b = trace_wait(&b, &out_b, &err_b);
  if (status_a != 0 || status_b != 0) {
    t->error = "orgsim-run exited with status " + std::to_string(status_a ? status_a : status_b) +
               ":\n" + (status_a ? err_a : err_b);
    return false;
  }
  Trace off;
  trace_parse_guest(out_a, t);
  trace_parse_guest(out_b, &off);
  if (!t->error.empty() || !off.error.empty()) {
    if (t->error.empty()) t->error = off.error;
    return false;
  }
  if (off.digests != t->digests || off.stages.size() != t->stages.size()) {
    t->error = "the outputs with and without the cycle model differ";
    return false;
  }
  for (size_t k = 0; k < t->stages.size(); ++k) t->stages[k].bundles = off.stages[k].cycles;
  TraceStage run{"run"};
  run.cycles = trace_stats_value(err_a, "cycles");
  run.bundles = trace_stats_value(err_a, "bundles");
  run.insns = trace_stats_value(err_a, "instructions");
  t->stages.push_back(run);
  std::vector<std::pair<std::string, std::string>> settings{
      {"program", program},
      {"program_fnv1a", hex},
      {"program_bytes", std::to_string(load_bytes)},
      {"simulator", std::string(kTraceSimulator) + " --cpu-mhz 500 --stats, --timing on and off"},
      {"cpu_mhz", "500"}};
  settings.insert(settings.end(), t->settings.begin(), t->settings.end());
  t->settings = settings;
  return true;
}

std::string trace_text(const Trace& t) {
  std::string s =
      "# orgsim trace: SURF recogniser on the simulated BF537, per frame and stage\n"
      "# (format: traces/README.md). stage KEY cycles N bundles N ms T: the stage's\n"
      "# CYCLES count with the cycle model, its count without it (one per bundle),\n"
      "# and cycles as ms at cpu_mhz. run: orgsim-run --stats totals of the run.\n"
      "orgsim-trace 1\n";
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
  return s;
}

bool trace_load(const std::string& path, Trace* t) {
  std::string text;
  if (!trace_read_file(path, &text)) {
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
    } else if (tag == "stage" || tag == "run") {
      TraceStage st;
      st.key = tag == "run" ? "run" : key;
      std::istringstream rs(tag == "run" ? key + " " + rest : rest);
      std::string name;
      uint64_t v = 0;
      bool ok = true;
      while (rs >> name) {
        if (name == "ms") {
          double ms;
          ok = ok && bool(rs >> ms);
          continue;
        }
        ok = ok && bool(rs >> v);
        if (name == "cycles") {
          st.cycles = v;
        } else if (name == "bundles") {
          st.bundles = v;
        } else if (name == "insns") {
          st.insns = v;
        } else {
          ok = false;
        }
      }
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

int cmd_trace_record(int argc, char** argv) {
  std::string bfin_dir = ORGSIM_DEFAULT_BFIN_DIR, out;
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
    } else if (a == "--out") {
      out = v;
    } else if (a == "--bfin-dir") {
      bfin_dir = v;
    } else {
      std::fprintf(stderr, "orgsim trace record: unknown option %s\n\n%s", a.c_str(), kTraceUsage);
      return 125;
    }
  }
  if (!step) {
    std::fprintf(stderr, "orgsim trace record: --step N is required\n");
    return 125;
  }
  const std::string program =
      "firmware/surf_ladder/surf_ladder_step" + std::to_string(step) + ".elf";
  if (access((bfin_dir + "/" + program).c_str(), R_OK) != 0) {
    std::fprintf(stderr, "orgsim trace record: %s/%s not found (build the bfin target first)\n",
                 bfin_dir.c_str(), program.c_str());
    return 126;
  }
  Trace t;
  if (!trace_record(bfin_dir, program, &t)) {
    std::fprintf(stderr, "orgsim trace record: %s\n", t.error.c_str());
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
    if (!trace_record(bfin_dir, *program, &now)) {
      std::fprintf(stderr, "orgsim trace check: %s\n", now.error.c_str());
      return 1;
    }
  }
  if (!save.empty() && !trace_write(save, trace_text(now))) {
    std::fprintf(stderr, "orgsim trace check: cannot write %s\n", save.c_str());
    return 1;
  }

  const double tol = tolerance / 100.0;
  int regressions = 0, faster = 0, changed = 0;
  std::printf("orgsim trace check %s (tolerance %g %%)\n\n", baseline_path.c_str(), tolerance);
  std::printf("%-20s %15s %15s %7s %15s %15s %7s  %s\n", "stage", "cycles before", "after", "ratio",
              "bundles before", "after", "ratio", "verdict");
  for (const TraceStage& b : base.stages) {
    TraceStage* n = trace_stage(&now, b.key);
    if (!n) {
      std::printf("%-20s missing in the new trace\n", b.key.c_str());
      ++regressions;
      continue;
    }
    static const char* const kVerdict[3] = {"ok", "faster", "SLOWER"};
    int verdict = 0;
    const std::string c = trace_column(b.cycles, n->cycles, tol, &verdict);
    const std::string u = trace_column(b.bundles, n->bundles, tol, &verdict);
    std::printf("%-20s %s %s  %s\n", b.key.c_str(), c.c_str(), u.c_str(), kVerdict[verdict]);
    if (verdict == 2) ++regressions;
    if (verdict == 1) ++faster;
  }
  for (const TraceStage& n : now.stages) {
    if (!trace_stage(&base, n.key)) {
      std::printf("%-20s new stage (not in the baseline)\n", n.key.c_str());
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
  for (const auto& kv : base.info) {
    const std::string* v = trace_find(now.info, kv.first);
    if (!v || *v != kv.second) {
      std::printf("note: %s %s -> %s\n", kv.first.c_str(), kv.second.c_str(),
                  v ? v->c_str() : "(missing)");
    }
  }
  std::printf("\n%d stage(s) slower, %d faster beyond %g %%; %d output/setting change(s): %s\n",
              regressions, faster, tolerance, changed,
              regressions || changed ? "REGRESSION" : "ok");
  return regressions || changed ? 1 : 0;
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
