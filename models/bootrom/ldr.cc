#include "orgsim/models/bootrom/ldr.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace orgsim::models::ldr {

namespace {
void put16(std::vector<uint8_t>* out, uint16_t v) {
  out->push_back(uint8_t(v));
  out->push_back(uint8_t(v >> 8));
}
void put32(std::vector<uint8_t>* out, uint32_t v) {
  put16(out, uint16_t(v));
  put16(out, uint16_t(v >> 16));
}
std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

// The blocks of the stream before FINAL is set on the last one.
struct Block {
  BlockHeader header;
  const uint8_t* payload = nullptr;
};

void add_segments(const isa::ElfImage& elf, std::vector<Block>* blocks, const char* what) {
  for (const isa::ElfSegment& s : elf.segments) {
    if (s.filesz > s.memsz) {
      throw std::invalid_argument(std::string(what) + ": segment at " + hex(s.paddr) +
                                  " has more file bytes than memory bytes");
    }
    if (uint64_t(s.offset) + s.filesz > elf.bytes.size()) {
      throw std::invalid_argument(std::string(what) + ": segment at " + hex(s.paddr) +
                                  " lies outside the file");
    }
    if (s.filesz) {
      blocks->push_back({{s.paddr, s.filesz, kResVect}, elf.bytes.data() + s.offset});
    }
    if (s.memsz > s.filesz) {
      blocks->push_back(
          {{s.paddr + s.filesz, s.memsz - s.filesz, uint16_t(kResVect | kZeroFill)}, nullptr});
    }
  }
}
}  // namespace

BlockHeader parse_header(const uint8_t* p) {
  BlockHeader h;
  h.address = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
  h.count = uint32_t(p[4]) | uint32_t(p[5]) << 8 | uint32_t(p[6]) << 16 | uint32_t(p[7]) << 24;
  h.flags = uint16_t(p[8] | p[9] << 8);
  return h;
}

void put_header(std::vector<uint8_t>* out, const BlockHeader& h) {
  put32(out, h.address);
  put32(out, h.count);
  put16(out, h.flags);
}

std::string flag_names(uint16_t flags) {
  std::string s;
  auto add = [&s](const char* n) {
    if (!s.empty()) s += ' ';
    s += n;
  };
  if (flags & kZeroFill) add("zerofill");
  if (flags & kResVect) add("resvect");
  if (flags & kInit) add("init");
  if (flags & kIgnore) add("ignore");
  if (flags & kCompressed) add("compressed");
  if (flags & kFinal) add("final");
  return s;
}

std::vector<uint8_t> make_stream(const isa::ElfImage& app, const WriterOptions& options) {
  if (options.flash_width != 8 && options.flash_width != 16) {
    throw std::invalid_argument("flash width must be 8 or 16, not " +
                                std::to_string(options.flash_width));
  }
  std::vector<Block> blocks;
  // The leading ignore block: in parallel-flash boot its address's low byte
  // tells the boot ROM the flash width (0x40: 8-bit, 0x20: 16-bit with
  // 16-bit DMA; ldr-utils lfd_bf537.c); count 0.
  blocks.push_back({{kStartResVect | (options.flash_width == 16 ? 0x20u : 0x40u), 0,
                     uint16_t(kResVect | kIgnore)},
                    nullptr});
  if (options.init) {
    const isa::ElfImage& init = *options.init;
    std::vector<Block> init_blocks;
    add_segments(init, &init_blocks, "init program");
    auto entry_block = std::find_if(init_blocks.begin(), init_blocks.end(), [&](const Block& b) {
      return b.payload && b.header.address == init.entry;
    });
    if (entry_block == init_blocks.end()) {
      throw std::invalid_argument("init program: its entry " + hex(init.entry) +
                                  " is not the start of a loaded segment");
    }
    // The block the boot ROM calls comes last, after the init program's data.
    Block call = *entry_block;
    call.header.flags |= kInit;
    init_blocks.erase(entry_block);
    init_blocks.push_back(call);
    blocks.insert(blocks.end(), init_blocks.begin(), init_blocks.end());
  }
  const size_t app_first = blocks.size();
  add_segments(app, &blocks, "application");
  if (blocks.size() == app_first) throw std::invalid_argument("application: no loadable segment");

  // The boot ROM starts the program at 0xFFA00000; another entry gets a
  // jump there (P0 = entry; JUMP (P0)), unless the program's own code
  // occupies that place.
  std::vector<uint8_t> jump_code;
  if (app.entry != kStartResVect) {
    for (size_t k = app_first; k < blocks.size(); ++k) {
      const BlockHeader& h = blocks[k].header;
      if (h.address < kStartResVect + 10 && kStartResVect < h.address + h.count) {
        throw std::invalid_argument("application: entry " + hex(app.entry) +
                                    " is not 0xFFA00000 and its code occupies 0xFFA00000, "
                                    "where the boot ROM starts the program");
      }
    }
    const uint16_t code[5] = {0xE108, uint16_t(app.entry), 0xE148, uint16_t(app.entry >> 16),
                              0x0050};  // P0.L = lo; P0.H = hi; JUMP (P0)
    for (uint16_t hw : code) put16(&jump_code, hw);
  }

  std::vector<uint8_t> out;
  const size_t last = jump_code.empty() ? blocks.size() - 1 : blocks.size();
  for (size_t k = 0; k < blocks.size(); ++k) {
    BlockHeader h = blocks[k].header;
    if (k == last) h.flags |= kFinal;
    put_header(&out, h);
    if (blocks[k].payload) out.insert(out.end(), blocks[k].payload, blocks[k].payload + h.count);
  }
  if (!jump_code.empty()) {
    put_header(&out, {kStartResVect, uint32_t(jump_code.size()), uint16_t(kResVect | kFinal)});
    out.insert(out.end(), jump_code.begin(), jump_code.end());
  }
  return out;
}

}  // namespace orgsim::models::ldr
