#include "asm_harness.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

namespace orgsim::test {

std::string bfin_tool(const std::string& name) {
  return std::string(ORGSIM_TOOLCHAIN_DIR) + "/bin/bfin-elf-" + name;
}

std::vector<uint8_t> assemble(const std::string& source, uint32_t base) {
  char dir[] = "/tmp/orgsim-asm-XXXXXX";
  if (!mkdtemp(dir)) throw std::runtime_error("mkdtemp failed");
  const std::string d = dir;
  {
    std::ofstream out(d + "/t.s");
    out << "\t.text\n\t.global _start\n_start:\n" << source << "\n";
  }
  char addr[32];
  std::snprintf(addr, sizeof addr, "0x%x", base);
  const std::string cmd = bfin_tool("as") + " -o " + d + "/t.o " + d + "/t.s 2>" + d +
                          "/err && " + bfin_tool("ld") + " -Ttext=" + addr + " -o " + d +
                          "/t.elf " + d + "/t.o 2>>" + d + "/err && " + bfin_tool("objcopy") +
                          " -O binary -j .text " + d + "/t.elf " + d + "/t.bin 2>>" + d + "/err";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream err(d + "/err");
    std::string msg((std::istreambuf_iterator<char>(err)), {});
    throw std::runtime_error("assembly failed: " + msg);
  }
  std::ifstream bin(d + "/t.bin", std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(bin)), {});
  std::system(("rm -rf " + d).c_str());
  return bytes;
}

AsmMachine::AsmMachine() {
  mem.map_ram(0, kSdramSize);
  mem.map_ram(0xFF800000, 0x8000);  // L1 data A
  mem.map_ram(0xFF900000, 0x8000);  // L1 data B
  mem.map_ram(0xFFA00000, 0x10000);  // L1 instruction
  mem.map_ram(0xFFB00000, 0x1000);  // scratchpad
  cpu.hooks().context = this;
  cpu.hooks().console = [](void* ctx, const char* text, size_t len) {
    static_cast<AsmMachine*>(ctx)->console.append(text, len);
  };
}

isa::StopReason AsmMachine::run(const std::string& source, uint64_t max_bundles) {
  const std::vector<uint8_t> code = assemble(source + "\n\tdbghalt;\n", kCodeBase);
  mem.write_block(kCodeBase, code.data(), uint32_t(code.size()));
  cpu.reset(kCodeBase);
  cpu.state().sp() = 0xFFB00FFC;
  return cpu.run(max_bundles);
}

}  // namespace orgsim::test
