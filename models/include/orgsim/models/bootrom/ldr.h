// The BF53x/BF537 LDR boot stream: a sequence of blocks, each a 10-byte
// header (32-bit target address, 32-bit byte count, 16-bit flags, all
// little-endian) followed by count bytes of payload unless the block is a
// zero fill. Flag bits per the ADSP-BF537 Hardware Reference's booting
// chapter as ADI's ldr-utils (lfd_bf537.c) encode them; docs/platform.md
// "Boot ROM and LDR streams".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/isa/elf.h"

namespace orgsim::models::ldr {

constexpr uint16_t kZeroFill = 0x0001;    // no payload: count zero bytes at address
constexpr uint16_t kResVect = 0x0002;     // start at 0xFFA00000 (else 0xFFA08000)
constexpr uint16_t kInit = 0x0008;        // called (CALL, returns with RTS) after loading
constexpr uint16_t kIgnore = 0x0010;      // payload skipped
constexpr uint16_t kPFlagMask = 0x01E0;   // PF pin the slave-boot host handshakes on
constexpr uint16_t kPPortMask = 0x0600;   // its port (F, G, H)
constexpr uint16_t kCompressed = 0x2000;  // compressed payload (not supported here)
constexpr uint16_t kFinal = 0x8000;       // the last block: the boot ROM then starts the program
constexpr unsigned kHeaderBytes = 10;
constexpr uint32_t kStartResVect = BF537_L1_CODE;
constexpr uint32_t kStartNoResVect = BF537_L1_CODE + 0x8000u;

struct BlockHeader {
  uint32_t address = 0;
  uint32_t count = 0;
  uint16_t flags = 0;
};

BlockHeader parse_header(const uint8_t* p);
void put_header(std::vector<uint8_t>* out, const BlockHeader& h);
// "zerofill init final" etc.
std::string flag_names(uint16_t flags);

struct WriterOptions {
  // Parallel-flash width the leading ignore block announces (8 or 16); the
  // SPI boot skips that block.
  unsigned flash_width = 16;
  // An init program (one loadable segment, entry at its start): loaded and
  // called before the application's blocks (SDRAM set-up, for instance).
  const isa::ElfImage* init = nullptr;
};

// An LDR stream for an ELF: one block per loadable segment (payload),
// a zero-fill block for the rest of its memory size (.bss), the optional
// init program first, a jump block at 0xFFA00000 when the entry is
// elsewhere, FINAL on the last block. Throws std::invalid_argument naming
// the problem when the ELF cannot be expressed.
std::vector<uint8_t> make_stream(const isa::ElfImage& app, const WriterOptions& options = {});

}  // namespace orgsim::models::ldr
