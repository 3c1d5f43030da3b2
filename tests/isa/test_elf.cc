// ELF loader: a hand-built image (so every byte is known), then every kind
// of damage a file can have, each rejected with its message.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "orgsim/isa/elf.h"
#include "orgsim/isa/memory.h"

namespace orgsim::isa {
namespace {

void put16(std::vector<uint8_t>& b, size_t off, uint16_t v) {
  b[off] = uint8_t(v);
  b[off + 1] = uint8_t(v >> 8);
}
void put32(std::vector<uint8_t>& b, size_t off, uint32_t v) {
  for (int k = 0; k < 4; ++k) b[off + k] = uint8_t(v >> (8 * k));
}

// Layout: ELF header (52) | 2 program headers at 52 (64) | .text data at 116
// (8 bytes) | .data at 124 (4 bytes) | symtab at 128 (3 x 16) | strtab at
// 176 (16) | section headers at 192 (3 x 40).
constexpr size_t kPhoff = 52, kText = 116, kData = 124, kSym = 128, kStr = 176, kShoff = 192;

std::vector<uint8_t> make_elf() {
  std::vector<uint8_t> b(kShoff + 3 * 40, 0);
  std::memcpy(b.data(),
              "\x7f"
              "ELF",
              4);
  b[4] = 1;           // 32-bit
  b[5] = 1;           // little-endian
  b[6] = 1;           // version
  put16(b, 16, 2);    // ET_EXEC
  put16(b, 18, 106);  // EM_BLACKFIN
  put32(b, 20, 1);
  put32(b, 24, 0x1004);  // entry
  put32(b, 28, kPhoff);
  put32(b, 32, kShoff);
  put16(b, 40, 52);
  put16(b, 42, 32);
  put16(b, 44, 2);
  put16(b, 46, 40);
  put16(b, 48, 3);
  // PT_LOAD text: 8 bytes at 0x1000.
  put32(b, kPhoff + 0, 1);
  put32(b, kPhoff + 4, kText);
  put32(b, kPhoff + 8, 0x1000);
  put32(b, kPhoff + 12, 0x1000);
  put32(b, kPhoff + 16, 8);
  put32(b, kPhoff + 20, 8);
  put32(b, kPhoff + 24, 5);
  // PT_LOAD data: 4 bytes of data then 12 of bss at 0x2000.
  put32(b, kPhoff + 32, 1);
  put32(b, kPhoff + 36, kData);
  put32(b, kPhoff + 40, 0x2000);
  put32(b, kPhoff + 44, 0x2000);
  put32(b, kPhoff + 48, 4);
  put32(b, kPhoff + 52, 16);
  put32(b, kPhoff + 56, 6);
  for (int k = 0; k < 8; ++k) b[kText + k] = uint8_t(0x10 + k);
  put32(b, kData, 0xDEADBEEF);
  // Symbols: null, _start (func, 0x1004), _buf (object, 0x2000, size 16).
  const char strtab[] = "\0_start\0_buf\0\0\0";
  std::memcpy(&b[kStr], strtab, 16);
  put32(b, kSym + 16, 1);
  put32(b, kSym + 20, 0x1004);
  b[kSym + 28] = 0x12;  // global func
  put16(b, kSym + 30, 1);
  put32(b, kSym + 32, 8);
  put32(b, kSym + 36, 0x2000);
  put32(b, kSym + 40, 16);
  b[kSym + 44] = 0x11;  // global object
  put16(b, kSym + 46, 1);
  // Section 1: SHT_SYMTAB linking to section 2 (SHT_STRTAB).
  put32(b, kShoff + 40 + 4, 2);
  put32(b, kShoff + 40 + 16, kSym);
  put32(b, kShoff + 40 + 20, 48);
  put32(b, kShoff + 40 + 24, 2);
  put32(b, kShoff + 40 + 36, 16);
  put32(b, kShoff + 80 + 4, 3);
  put32(b, kShoff + 80 + 16, kStr);
  put32(b, kShoff + 80 + 20, 16);
  return b;
}

std::string parse_error(std::vector<uint8_t> bytes) {
  ElfImage image;
  std::string error;
  EXPECT_FALSE(parse_elf(std::move(bytes), &image, &error));
  return error;
}

TEST(Elf, ParsesHeaderSegmentsAndSymbols) {
  ElfImage image;
  std::string error;
  ASSERT_TRUE(parse_elf(make_elf(), &image, &error)) << error;
  EXPECT_EQ(image.entry, 0x1004u);
  ASSERT_EQ(image.segments.size(), 2u);
  EXPECT_EQ(image.segments[0].paddr, 0x1000u);
  EXPECT_EQ(image.segments[0].filesz, 8u);
  EXPECT_EQ(image.segments[1].paddr, 0x2000u);
  EXPECT_EQ(image.segments[1].filesz, 4u);
  EXPECT_EQ(image.segments[1].memsz, 16u);
  ASSERT_EQ(image.symbols.size(), 2u);
  EXPECT_EQ(image.symbols[0].name, "_start");
  EXPECT_EQ(image.symbols[1].name, "_buf");
  uint32_t value = 0;
  EXPECT_TRUE(image.lookup("_buf", &value));
  EXPECT_EQ(value, 0x2000u);
  EXPECT_FALSE(image.lookup("_nope", &value));
  EXPECT_EQ(describe_address(image, 0x1004), "_start");
  EXPECT_EQ(describe_address(image, 0x1006), "_start+0x2");
  EXPECT_EQ(describe_address(image, 0x200C), "_buf+0xc");
  EXPECT_EQ(describe_address(image, 0x2010), "");  // past the sized object
  EXPECT_EQ(describe_address(image, 0x0FFF), "");
}

TEST(Elf, LoadCopiesSegmentsAndZeroesBss) {
  ElfImage image;
  std::string error;
  ASSERT_TRUE(parse_elf(make_elf(), &image, &error));
  Memory mem;
  uint8_t* ram = mem.map_ram(0, 0x4000);
  std::memset(ram, 0xAA, 0x4000);
  ASSERT_TRUE(load_elf(image, mem, &error)) << error;
  for (int k = 0; k < 8; ++k) EXPECT_EQ(ram[0x1000 + k], 0x10 + k);
  EXPECT_EQ(ram[0x0FFF], 0xAA);
  EXPECT_EQ(ram[0x1008], 0xAA);
  uint32_t word;
  std::memcpy(&word, ram + 0x2000, 4);
  EXPECT_EQ(word, 0xDEADBEEFu);
  for (int k = 4; k < 16; ++k) EXPECT_EQ(ram[0x2000 + k], 0) << k;
  EXPECT_EQ(ram[0x2010], 0xAA);
}

TEST(Elf, LoadIntoUnmappedMemoryFails) {
  ElfImage image;
  std::string error;
  ASSERT_TRUE(parse_elf(make_elf(), &image, &error));
  Memory mem;
  mem.map_ram(0, 0x2000);  // the data segment at 0x2000 has no memory
  EXPECT_FALSE(load_elf(image, mem, &error));
  EXPECT_EQ(error, "segment at 0x2000 (size 0x10) is not in mapped memory");
}

TEST(Elf, RejectsWrongKindsOfFile) {
  EXPECT_EQ(parse_error({}), "file too short for an ELF header");
  std::vector<uint8_t> b = make_elf();
  b.resize(51);
  EXPECT_EQ(parse_error(b), "file too short for an ELF header");
  b = make_elf();
  b[1] = 'X';
  EXPECT_EQ(parse_error(b), "not an ELF file");
  b = make_elf();
  b[4] = 2;
  EXPECT_EQ(parse_error(b), "not a 32-bit ELF file");
  b = make_elf();
  b[5] = 2;
  EXPECT_EQ(parse_error(b), "not a little-endian ELF file");
  b = make_elf();
  put16(b, 18, 40);
  EXPECT_EQ(parse_error(b), "not a Blackfin ELF file (e_machine 40)");
  b = make_elf();
  put16(b, 16, 1);
  EXPECT_EQ(parse_error(b), "not an executable (e_type 1)");
}

TEST(Elf, RejectsBrokenProgramHeaders) {
  std::vector<uint8_t> b = make_elf();
  put32(b, 28, 0xFFFFFFF0);
  EXPECT_EQ(parse_error(b), "program header table at 0xfffffff0 is outside the file");
  b = make_elf();
  put16(b, 44, 0);
  EXPECT_EQ(parse_error(b), "no program headers");
  b = make_elf();
  put16(b, 42, 16);
  EXPECT_EQ(parse_error(b), "program header entry size too small");
  b = make_elf();
  put16(b, 44, 2000);  // table runs off the end
  EXPECT_EQ(parse_error(b), "program header table at 0x34 is outside the file");
  b = make_elf();
  put32(b, kPhoff + 4, uint32_t(b.size()) - 4);  // text data past the end
  EXPECT_EQ(parse_error(b), "segment 0: data outside the file");
  b = make_elf();
  put32(b, kPhoff + 32 + 16, 32);  // filesz > memsz
  EXPECT_EQ(parse_error(b), "segment 1: file size larger than memory size");
  b = make_elf();
  put32(b, kPhoff + 32 + 12, 0xFFFFFFF8);  // 16 bytes from there wrap
  EXPECT_EQ(parse_error(b), "segment 1: wraps past the end of the address space");
  b = make_elf();
  put32(b, kPhoff, 6);
  put32(b, kPhoff + 32, 6);  // no PT_LOAD left
  EXPECT_EQ(parse_error(b), "no loadable segments");
}

TEST(Elf, RejectsBrokenSymbolTables) {
  std::vector<uint8_t> b = make_elf();
  put32(b, 32, 0x7FFFFFFF);
  EXPECT_EQ(parse_error(b), "section header table at 0x7fffffff is outside the file");
  b = make_elf();
  put32(b, kShoff + 40 + 36, 12);
  EXPECT_EQ(parse_error(b), "symbol table entry size is not 16");
  b = make_elf();
  put32(b, kShoff + 40 + 20, 4800);
  EXPECT_EQ(parse_error(b), "symbol table is outside the file");
  b = make_elf();
  put32(b, kShoff + 40 + 24, 9);
  EXPECT_EQ(parse_error(b), "symbol table's string table index out of range");
  b = make_elf();
  put32(b, kSym + 16, 400);  // name offset past the string table
  EXPECT_EQ(parse_error(b), "symbol name outside the string table");
  b = make_elf();
  put32(b, kShoff + 80 + 20, 12);  // string table cut in the middle of "_buf"
  put32(b, kSym + 32, 8);
  std::memcpy(&b[kStr + 8], "_bufxxxx", 8);
  EXPECT_EQ(parse_error(b), "unterminated symbol name");
  b = make_elf();
  put32(b, kShoff + 80 + 16, 0xFFFFFF00);
  EXPECT_EQ(parse_error(b), "string table is outside the file");
}

TEST(Elf, StrippedFileHasNoSymbols) {
  std::vector<uint8_t> b = make_elf();
  put32(b, 32, 0);
  put16(b, 48, 0);
  ElfImage image;
  std::string error;
  ASSERT_TRUE(parse_elf(b, &image, &error)) << error;
  EXPECT_TRUE(image.symbols.empty());
  EXPECT_EQ(describe_address(image, 0x1004), "");
}

TEST(Elf, EveryTruncationIsRejectedCleanly) {
  const std::vector<uint8_t> full = make_elf();
  for (size_t n = 0; n < full.size(); ++n) {
    std::vector<uint8_t> b(full.begin(), full.begin() + long(n));
    ElfImage image;
    std::string error;
    EXPECT_FALSE(parse_elf(b, &image, &error)) << n;
    EXPECT_FALSE(error.empty()) << n;
  }
}

TEST(Elf, MissingFileIsReported) {
  ElfImage image;
  std::string error;
  EXPECT_FALSE(read_elf_file("/nonexistent/prog.elf", &image, &error));
  EXPECT_EQ(error, "cannot open /nonexistent/prog.elf");
}

}  // namespace
}  // namespace orgsim::isa
