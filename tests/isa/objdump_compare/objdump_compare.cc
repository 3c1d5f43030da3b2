// objdump_compare: checks orgsim's disassembler against bfin-elf-objdump.
//
// For every instruction line objdump prints ("addr:\tbytes \tTEXT") the same
// bytes are disassembled with orgsim::isa::disassemble() and the texts (and
// lengths) compared. objdump's " <symbol+off>" annotations are dropped and
// the "0x0x" it prints for addresses when there are no symbols is read as "0x".
//
//   objdump_compare [options] FILE...   .s/.S files are assembled first
//                                        (.S preprocessed), others are objects
//   --suite [DIR]    every .s/.S of the GNU sim Blackfin test suite in DIR
//                    (default: the toolchain's copy, else the source tree)
//   --binary FILE    a raw blob of instruction words (objdump -b binary)
//   --random N       N random instructions of all encoding groups, as a blob
//   --seed S         random seed (default 1)
//   --show N         print at most N mismatches (default 20)
//   --keep DIR       keep the generated files in DIR
//   --files-from F   also the files named in F, one a line (e.g. the ELF files
//                    of the differential corpus, tests/diff/run_diff.py --elf-list)
//   --normalise-space  texts that differ only in runs of blanks count as equal
//                    (they are still counted, as "whitespace only")
//
// Every line objdump prints in a "Disassembly of section" part must be an
// instruction line, a "<function>:" header, a "..." (skipped zeros),
// an "Address .. is out of bounds." (counted as skipped) or blank; any other
// line counts as unrecognised. Mismatches are reported with file,
// address, function+offset and both texts.
// Exit status: 0 when every line matched, 1 on mismatches, unrecognised
// lines or a .s/.S file that did not assemble, 2 on setup errors.
#include <glob.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "orgsim/isa/decode.h"
#include "orgsim/isa/disasm.h"

namespace {

std::string g_toolchain = ORGSIM_TOOLCHAIN_DIR;
std::string g_workdir;
unsigned g_show = 20;
bool g_normalise_space = false;

std::string tool(const std::string& name) { return g_toolchain + "/bin/bfin-elf-" + name; }
bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}
bool run(const std::string& cmd) { return std::system(cmd.c_str()) == 0; }

std::string read_command(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

std::string collapse_spaces(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == ' ' || c == '\t') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out.push_back(' ');
    space = false;
    out.push_back(c);
  }
  return out;
}

bool is_hex(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); }

// objdump's text with symbol annotations removed and "0x0x" read as "0x".
std::string normalise_objdump(const std::string& text) {
  std::string s;
  for (size_t k = 0; k < text.size(); ++k) {
    if (text.compare(k, 4, "0x0x") == 0) {
      s += "0x";
      k += 3;
      continue;
    }
    if (text[k] == ' ' && k + 1 < text.size() && text[k + 1] == '<' && k > 0 &&
        is_hex(text[k - 1])) {
      const size_t end = text.find('>', k);
      if (end != std::string::npos && text.find(' ', k + 1) > end) {
        k = end;
        continue;
      }
    }
    s.push_back(text[k]);
  }
  return s;
}

struct Line {
  uint32_t addr;
  std::vector<uint8_t> bytes;
  bool has_text;
  std::string text;
  int function;  // index into the file's function names, -1 before the first
};

struct Function {
  std::string name;
  uint32_t addr;
};

struct Totals {
  unsigned long lines = 0, mismatches = 0, whitespace_only = 0, length_mismatches = 0, skipped = 0;
  unsigned long files = 0, sections = 0, functions = 0, unrecognised = 0;
  unsigned long reported() const { return mismatches + length_mismatches + unrecognised; }
};

// "0000abcd <name>:" as objdump -d heads each symbol's code.
bool parse_function(const std::string& line, Function& out) {
  size_t k = 0;
  while (k < line.size() && is_hex(line[k])) ++k;
  if (k == 0 || k + 3 > line.size() || line.compare(k, 2, " <") != 0 ||
      line.compare(line.size() - 2, 2, ">:") != 0)
    return false;
  out.addr = uint32_t(std::stoul(line.substr(0, k), nullptr, 16));
  out.name = line.substr(k + 2, line.size() - k - 4);
  return true;
}

// Parses "  addr:\tb0 b1 .. \tTEXT" lines; returns false for other lines.
bool parse_line(const std::string& line, Line& out) {
  size_t k = 0;
  while (k < line.size() && line[k] == ' ') ++k;
  const size_t start = k;
  while (k < line.size() && is_hex(line[k])) ++k;
  if (k == start || k + 1 >= line.size() || line[k] != ':' || line[k + 1] != '\t') return false;
  out.addr = uint32_t(std::stoul(line.substr(start, k - start), nullptr, 16));
  k += 2;
  out.bytes.clear();
  while (k + 1 < line.size() && is_hex(line[k]) && is_hex(line[k + 1])) {
    out.bytes.push_back(uint8_t(std::stoul(line.substr(k, 2), nullptr, 16)));
    k += 2;
    if (k < line.size() && line[k] == ' ') ++k;
  }
  if (out.bytes.empty()) return false;
  while (k < line.size() && line[k] == ' ') ++k;
  out.has_text = k < line.size() && line[k] == '\t';
  out.text = out.has_text ? line.substr(k + 1) : "";
  return true;
}

void compare_section(const std::vector<Line>& lines, const std::vector<Function>& functions,
                     orgsim::isa::DisasmState& state, const std::string& where, Totals& t) {
  std::map<uint32_t, uint8_t> bytes;
  for (const Line& l : lines)
    for (size_t b = 0; b < l.bytes.size(); ++b) bytes[l.addr + uint32_t(b)] = l.bytes[b];
  for (size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (!l.has_text) continue;
    if (l.text.find("out of bounds") != std::string::npos) {
      ++t.skipped;
      continue;
    }
    unsigned objdump_len = unsigned(l.bytes.size());
    for (size_t j = i + 1; j < lines.size() && !lines[j].has_text; ++j)
      objdump_len += unsigned(lines[j].bytes.size());
    uint16_t words[5];
    unsigned count = 0;
    while (count < 5 && bytes.count(l.addr + 2 * count) && bytes.count(l.addr + 2 * count + 1)) {
      words[count] = uint16_t(bytes[l.addr + 2 * count] | bytes[l.addr + 2 * count + 1] << 8);
      ++count;
    }
    unsigned len = 0;
    const std::string ours = orgsim::isa::disassemble(words, count, l.addr, state, &len);
    const std::string theirs = normalise_objdump(l.text);
    ++t.lines;
    bool text_ok = ours == theirs;
    const bool len_ok = len == objdump_len;
    if (!text_ok && collapse_spaces(ours) == collapse_spaces(theirs)) {
      ++t.whitespace_only;
      text_ok = g_normalise_space;
    }
    if (text_ok && len_ok) continue;
    if (!text_ok) {
      ++t.mismatches;
    } else {
      ++t.length_mismatches;
    }
    if (t.reported() <= g_show) {
      char hex[64] = "";
      for (unsigned w = 0; w < count && w < 4; ++w)
        std::snprintf(hex + 5 * w, sizeof hex - 5 * w, "%04x ", words[w]);
      std::string fn;
      if (l.function >= 0) {
        const Function& f = functions[size_t(l.function)];
        char off[32];
        std::snprintf(off, sizeof off, "+0x%x", l.addr - f.addr);
        fn = " <" + f.name + off + ">";
      }
      std::printf("%s:%x%s [%s] len %u/%u\n  objdump: %s\n  orgsim:  %s\n", where.c_str(), l.addr,
                  fn.c_str(), hex, objdump_len, len, theirs.c_str(), ours.c_str());
    }
  }
}

// Runs objdump `args` on `file` and compares every section it disassembles.
void compare_objdump(const std::string& args, const std::string& file, Totals& t) {
  const std::string out = read_command(tool("objdump") + " " + args + " '" + file + "' 2>&1");
  orgsim::isa::DisasmState state;  // objdump keeps its state for the whole run
  std::vector<Line> section;
  std::vector<Function> functions;
  std::istringstream in(out);
  std::string line;
  Line l;
  Function f;
  bool in_section = false;
  ++t.files;
  while (std::getline(in, line)) {
    if (line.rfind("Disassembly of section", 0) == 0) {
      compare_section(section, functions, state, file, t);
      section.clear();
      in_section = true;
      ++t.sections;
    } else if (parse_line(line, l)) {
      l.function = int(functions.size()) - 1;
      section.push_back(l);
    } else if (!in_section) {
      continue;
    } else if (parse_function(line, f)) {
      functions.push_back(f);
      ++t.functions;
    } else if (line.find("is out of bounds.") != std::string::npos) {
      ++t.skipped;  // objdump reading past a section's end: no bytes to compare
    } else if (line.find_first_not_of(" \t") != std::string::npos &&
               line.find_first_not_of(" \t.") != std::string::npos) {
      if (++t.unrecognised, t.reported() <= g_show)
        std::printf("%s: unrecognised objdump line: %s\n", file.c_str(), line.c_str());
    }
  }
  compare_section(section, functions, state, file, t);
  if (!in_section) {
    ++t.unrecognised;
    std::printf("%s: objdump disassembled nothing: %s\n", file.c_str(),
                out.substr(0, out.find('\n')).c_str());
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string dir_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}
std::string base_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<std::string> glob_paths(const std::string& pattern);

std::vector<std::string> libgloss_include_dirs() {
  std::vector<std::string> dirs;
  for (const std::string& pattern :
       {g_toolchain + "/share/orgsim/libgloss/bfin/include",
        std::string(ORGSIM_CACHE) + "/build-bfin-elf-*/tree/newlib-*/libgloss/bfin/include"})
    for (const std::string& d : glob_paths(pattern)) dirs.push_back(d);
  return dirs;
}

// Assembles a .s/.S file into the work dir; returns the object path or "".
std::string assemble(const std::string& src) {
  const std::string dir = dir_of(src), name = base_of(src);
  const std::string obj = g_workdir + "/" + name + ".o", err = g_workdir + "/" + name + ".err";
  std::string input = src;
  if (ends_with(src, ".S")) {
    input = g_workdir + "/" + name + ".s";
    // With the host cpp, blackfin.h comes from libgloss (installed or source).
    std::string cpp = exists(tool("gcc")) ? tool("gcc") + " -E" : "cpp";
    for (const std::string& inc : libgloss_include_dirs()) cpp += " -idirafter '" + inc + "'";
    if (!run(cpp + " -x assembler-with-cpp -P -I'" + dir + "' '" + src + "' -o '" + input +
             "' 2>'" + err + "'"))
      return "";
  }
  if (!run(tool("as") + " -I'" + dir + "' -o '" + obj + "' '" + input + "' 2>>'" + err + "'"))
    return "";
  return obj;
}

std::vector<std::string> glob_paths(const std::string& pattern) {
  std::vector<std::string> out;
  glob_t g;
  if (glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (size_t k = 0; k < g.gl_pathc; ++k) out.push_back(g.gl_pathv[k]);
  globfree(&g);
  return out;
}

std::string default_suite_dir() {
  const std::string installed = g_toolchain + "/share/orgsim/gdb-testsuite/bfin";
  if (exists(installed)) return installed;
  for (const std::string& d :
       glob_paths(std::string(ORGSIM_CACHE) + "/build-bfin-elf-*/tree/gdb-*/sim/testsuite/bfin"))
    return d;
  return "";
}

// A blob of `count` instructions: for each, a random encoding group with its
// free bits random (32-bit DSP groups often as a parallel bundle), or plain
// random words.
std::string make_random_blob(unsigned count, unsigned seed) {
  std::mt19937 rng(seed);
  unsigned n = 0;
  const orgsim::isa::Encoding* enc = orgsim::isa::encoding_table(&n);
  std::vector<uint16_t> words;
  const auto rand16 = [&] { return uint16_t(rng()); };
  const auto from = [&](const orgsim::isa::Encoding& e, bool first) {
    const uint16_t mask = first ? e.mask0 : e.mask1, match = first ? e.match0 : e.match1;
    return uint16_t((rand16() & ~mask) | match);
  };
  for (unsigned k = 0; k < count; ++k) {
    const unsigned pick = rng() % (n + 2);
    if (pick >= n) {  // raw words, and the objdump-only shift encodings
      words.push_back(pick == n ? rand16() : uint16_t(0xC600 | (rand16() & 0x08FF)));
      if (pick != n) words.push_back(rand16() & 0xFE3F);
      continue;
    }
    const orgsim::isa::Encoding& e = enc[pick];
    uint16_t iw0 = from(e, true);
    if (!e.is32) {
      words.push_back(iw0);
      continue;
    }
    const bool dsp = (iw0 & 0xF000) == 0xC000;
    if (dsp) iw0 = uint16_t((iw0 & ~0x0800) | (rng() % 2 ? 0x0800 : 0));
    if (dsp && rng() % 8 == 0) {  // MNOP
      words.push_back(uint16_t(0xC003 | (iw0 & 0x0800)));
      words.push_back(0x1800);
    } else {
      words.push_back(iw0);
      words.push_back(from(e, false));
    }
    if (dsp && (iw0 & 0x0800)) {
      for (int slot = 0; slot < 2; ++slot) {
        // Mostly 16-bit groups that may sit in a bundle.
        static const uint16_t kSlot[][2] = {{0xF000, 0x9000}, {0xFC00, 0x9C00}, {0xFF60, 0x9E60},
                                            {0xFFF0, 0x9F60}, {0xE000, 0xA000}, {0xFC00, 0xB800},
                                            {0xF000, 0x8000}, {0xFFFF, 0x0000}, {0x0000, 0x0000}};
        const auto& s = kSlot[rng() % 9];
        words.push_back(uint16_t((rand16() & ~s[0]) | s[1]));
      }
    }
  }
  const std::string path = g_workdir + "/random.bin";
  std::ofstream out(path, std::ios::binary);
  for (uint16_t w : words) {
    out.put(char(w & 0xFF));
    out.put(char(w >> 8));
  }
  return path;
}

void print_totals(const char* what, const Totals& t) {
  std::printf(
      "%s: %lu files, %lu sections, %lu functions; %lu lines compared, %lu text mismatches,"
      " %lu whitespace-only differences (%s), %lu length mismatches, %lu unrecognised lines,"
      " %lu skipped\n",
      what, t.files, t.sections, t.functions, t.lines, t.mismatches, t.whitespace_only,
      g_normalise_space ? "accepted" : "counted as mismatches", t.length_mismatches, t.unrecognised,
      t.skipped);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files, blobs;
  std::string keep;
  bool suite = false;
  std::string suite_dir;
  unsigned random_count = 0, seed = 1;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool has_value = k + 1 < argc && argv[k + 1][0] != '-';
    if (a == "--suite") {
      suite = true;
      if (has_value) suite_dir = argv[++k];
    } else if (a == "--binary" && has_value) {
      blobs.push_back(argv[++k]);
    } else if (a == "--random" && has_value) {
      random_count = unsigned(std::stoul(argv[++k]));
    } else if (a == "--seed" && has_value) {
      seed = unsigned(std::stoul(argv[++k]));
    } else if (a == "--show" && has_value) {
      g_show = unsigned(std::stoul(argv[++k]));
    } else if (a == "--keep" && has_value) {
      keep = argv[++k];
    } else if (a == "--toolchain" && has_value) {
      g_toolchain = argv[++k];
    } else if (a == "--normalise-space") {
      g_normalise_space = true;
    } else if (a == "--files-from" && has_value) {
      std::ifstream list(argv[++k]);
      if (!list) {
        std::fprintf(stderr, "objdump_compare: cannot read %s\n", argv[k]);
        return 2;
      }
      for (std::string f; std::getline(list, f);)
        if (!f.empty()) files.push_back(f);
    } else if (!a.empty() && a[0] != '-') {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "objdump_compare: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (!exists(tool("objdump")) || !exists(tool("as"))) {
    std::fprintf(stderr, "objdump_compare: no bfin-elf binutils in %s\n", g_toolchain.c_str());
    return 2;
  }
  if (!keep.empty()) {
    g_workdir = keep;
    run("mkdir -p '" + keep + "'");
  } else {
    char dir[] = "/tmp/objdump-compare-XXXXXX";
    if (!mkdtemp(dir)) return 2;
    g_workdir = dir;
  }
  if (suite) {
    if (suite_dir.empty()) suite_dir = default_suite_dir();
    if (suite_dir.empty() || !exists(suite_dir)) {
      std::fprintf(stderr, "objdump_compare: test suite not found\n");
      return 2;
    }
    for (const char* ext : {"/*.s", "/*.S"})
      for (const std::string& f : glob_paths(suite_dir + ext)) files.push_back(f);
  }

  Totals total;
  unsigned assembled = 0, failed = 0;
  for (const std::string& f : files) {
    std::string obj = f;
    if (ends_with(f, ".s") || ends_with(f, ".S")) {
      obj = assemble(f);
      if (obj.empty()) {
        // A file that does not assemble is not compared: a failure, not a skip.
        std::printf("did not assemble: %s\n", f.c_str());
        ++failed;
        continue;
      }
      ++assembled;
    }
    compare_objdump("-d -z", obj, total);
  }
  if (!files.empty()) {
    std::printf("assembled %u files, %u did not assemble\n", assembled, failed);
    print_totals("files", total);
  }
  Totals random_totals;
  if (random_count) blobs.push_back(make_random_blob(random_count, seed));
  for (const std::string& blob : blobs)
    compare_objdump("-D -z -b binary -m bfin --adjust-vma=0xffa00000", blob, random_totals);
  if (!blobs.empty()) print_totals("binary", random_totals);
  if (keep.empty()) run("rm -rf '" + g_workdir + "'");
  if (suite && assembled == 0) return 2;
  const auto bad = [](const Totals& t) { return t.reported() > 0; };
  return bad(total) || bad(random_totals) || failed ? 1 : 0;
}
