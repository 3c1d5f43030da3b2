// `orgsim ldr FILE.elf -o IMAGE.ldr`: an LDR boot stream for the BF537
// boot ROM (models/bootrom/ldr.h; ADI's ldr utility is not in Debian), and
// `orgsim ldr --show IMAGE.ldr` to list a stream's blocks.
#include "orgsim/models/bootrom/ldr.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli.h"
#include "orgsim/isa/elf.h"
#include "orgsim/isa/report.h"

namespace orgsim::cli {
namespace {

constexpr const char* kLdrUsage =
    "usage: orgsim ldr FILE.elf -o IMAGE.ldr [--init INIT.elf] [--flash-width 8|16]\n"
    "       orgsim ldr --show IMAGE.ldr\n"
    "\n"
    "Writes an LDR boot stream (BF537 format: 10-byte block headers) for\n"
    "`orgsim run --boot`: one block per loadable segment, a zero-fill block for\n"
    "each .bss part, the init program's blocks first (its entry block flagged\n"
    "INIT, called by the boot ROM before the rest loads), a jump at 0xFFA00000\n"
    "when the entry is elsewhere, FINAL on the last block. The leading ignore\n"
    "block announces the parallel-flash width (default 16).\n";

bool read_file(const std::string& path, std::vector<uint8_t>* out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  uint8_t buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out->insert(out->end(), buf, buf + n);
  std::fclose(f);
  return true;
}

int show(const std::string& path) {
  std::vector<uint8_t> s;
  if (!read_file(path, &s)) {
    std::fprintf(stderr, "orgsim ldr: cannot read %s\n", path.c_str());
    return isa::kExitLoad;
  }
  size_t off = 0;
  for (unsigned n = 1; off + models::ldr::kHeaderBytes <= s.size(); ++n) {
    const models::ldr::BlockHeader h = models::ldr::parse_header(s.data() + off);
    std::printf("block %3u at 0x%08zx: address 0x%08x count %10u flags 0x%04x (%s)\n", n, off,
                h.address, h.count, h.flags, models::ldr::flag_names(h.flags).c_str());
    off += models::ldr::kHeaderBytes;
    if (!(h.flags & models::ldr::kZeroFill)) off += h.count;
    if (h.flags & models::ldr::kFinal) break;
  }
  if (off > s.size()) {
    std::fprintf(stderr, "orgsim ldr: %s: the last block runs past the end of the file\n",
                 path.c_str());
    return isa::kExitLoad;
  }
  return 0;
}

}  // namespace

int cmd_ldr(int argc, char** argv) {
  std::string elf_path, out_path, init_path;
  unsigned width = 16;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> const char* {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "orgsim ldr: %s needs a value\n", a.c_str());
        std::exit(isa::kExitUsage);
      }
      return argv[++k];
    };
    if (a == "-o" || a == "--output") {
      out_path = value();
    } else if (a == "--init") {
      init_path = value();
    } else if (a == "--flash-width") {
      const std::string v = value();
      if (v != "8" && v != "16") {
        std::fprintf(stderr, "orgsim ldr: --flash-width takes 8 or 16\n");
        return isa::kExitUsage;
      }
      width = unsigned(std::stoul(v));
    } else if (a == "--show") {
      return show(value());
    } else if (a == "--help" || a == "-h") {
      std::fputs(kLdrUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "orgsim ldr: unknown option %s\n%s", a.c_str(), kLdrUsage);
      return isa::kExitUsage;
    } else if (elf_path.empty()) {
      elf_path = a;
    } else {
      std::fprintf(stderr, "orgsim ldr: one ELF only (%s)\n", a.c_str());
      return isa::kExitUsage;
    }
  }
  if (elf_path.empty() || out_path.empty()) {
    std::fputs(kLdrUsage, stderr);
    return isa::kExitUsage;
  }
  isa::ElfImage app, init;
  std::string error;
  if (!isa::read_elf_file(elf_path, &app, &error)) {
    std::fprintf(stderr, "orgsim ldr: %s\n", error.c_str());
    return isa::kExitLoad;
  }
  models::ldr::WriterOptions options;
  options.flash_width = width;
  if (!init_path.empty()) {
    if (!isa::read_elf_file(init_path, &init, &error)) {
      std::fprintf(stderr, "orgsim ldr: %s\n", error.c_str());
      return isa::kExitLoad;
    }
    options.init = &init;
  }
  std::vector<uint8_t> stream;
  try {
    stream = models::ldr::make_stream(app, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orgsim ldr: %s: %s\n", elf_path.c_str(), e.what());
    return isa::kExitLoad;
  }
  std::FILE* f = std::fopen(out_path.c_str(), "wb");
  if (!f || std::fwrite(stream.data(), 1, stream.size(), f) != stream.size()) {
    std::fprintf(stderr, "orgsim ldr: cannot write %s\n", out_path.c_str());
    if (f) std::fclose(f);
    return isa::kExitUsage;
  }
  std::fclose(f);
  return 0;
}

}  // namespace orgsim::cli
