// ELF32 loader for Blackfin executables (EM_BLACKFIN, little-endian).
// Parsing is separate from loading so tools can inspect an image (entry,
// segments, symbols) without a memory map. Every offset and size read from
// the file is bounds-checked; a malformed file yields an error message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace orgsim::isa {

class Memory;

constexpr uint16_t kEmBlackfin = 106;

struct ElfSegment {
  uint32_t offset = 0;  // in the file
  uint32_t vaddr = 0;
  uint32_t paddr = 0;  // load address (LMA); what the loader uses
  uint32_t filesz = 0;
  uint32_t memsz = 0;
  uint32_t flags = 0;  // PF_X = 1, PF_W = 2, PF_R = 4
};

struct ElfSymbol {
  std::string name;
  uint32_t value = 0;
  uint32_t size = 0;
  uint8_t type = 0;  // STT_*
  uint8_t bind = 0;  // STB_*
};

struct ElfImage {
  uint32_t entry = 0;
  uint32_t flags = 0;                // e_flags
  std::vector<ElfSegment> segments;  // PT_LOAD only, in file order
  std::vector<ElfSymbol> symbols;    // functions and objects, sorted by value
  std::vector<uint8_t> bytes;        // the whole file

  // The function or object symbol containing addr (or the nearest one below
  // it), or nullptr.
  const ElfSymbol* symbol_at(uint32_t addr) const;
  // Value of the named symbol; false when absent.
  bool lookup(const std::string& name, uint32_t* value) const;
};

// Parses an in-memory ELF file. On failure returns false and sets *error.
bool parse_elf(std::vector<uint8_t> bytes, ElfImage* image, std::string* error);
bool read_elf_file(const std::string& path, ElfImage* image, std::string* error);

// Copies every PT_LOAD segment to its load address and zeroes the rest of
// its memory size (.bss). Fails when a segment touches unmapped memory.
bool load_elf(const ElfImage& image, Memory& memory, std::string* error);

// "name+0x12" for an address inside a known symbol, else "".
std::string describe_address(const ElfImage& image, uint32_t addr);

}  // namespace orgsim::isa
