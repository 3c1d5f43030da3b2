#include "orgsim/isa/elf.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "orgsim/isa/memory.h"

namespace orgsim::isa {

namespace {

// ELF32 field offsets (System V ABI, "ELF Header", "Program Header",
// "Section Header", "Symbol Table").
constexpr unsigned kEhdrSize = 52;
constexpr unsigned kPhdrMin = 32;
constexpr unsigned kShdrMin = 40;
constexpr unsigned kSymSize = 16;
constexpr uint32_t kPtLoad = 1;
constexpr uint32_t kShtSymtab = 2;
constexpr uint16_t kEtExec = 2;
constexpr uint8_t kSttObject = 1, kSttFunc = 2, kSttNotype = 0;

// Little-endian reads from a bounds-checked view of the file.
class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& bytes) : b_(bytes) {}
  bool has(uint64_t off, uint64_t len) const { return off <= b_.size() && len <= b_.size() - off; }
  uint8_t u8(uint64_t off) const { return b_[off]; }
  uint16_t u16(uint64_t off) const { return uint16_t(b_[off] | b_[off + 1] << 8); }
  uint32_t u32(uint64_t off) const {
    return uint32_t(b_[off]) | uint32_t(b_[off + 1]) << 8 | uint32_t(b_[off + 2]) << 16 |
           uint32_t(b_[off + 3]) << 24;
  }
  size_t size() const { return b_.size(); }

 private:
  const std::vector<uint8_t>& b_;
};

std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

bool fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// Reads the first SHT_SYMTAB and its string table. A file without section
// headers or without a symbol table is fine (stripped); a broken one is not.
bool parse_symbols(const Reader& r, ElfImage* image, std::string* error) {
  const uint32_t shoff = r.u32(32);
  const uint16_t shentsize = r.u16(46), shnum = r.u16(48);
  if (shoff == 0 || shnum == 0) return true;
  if (shentsize < kShdrMin) return fail(error, "section header entry size too small");
  if (!r.has(shoff, uint64_t(shnum) * shentsize)) {
    return fail(error, "section header table at " + hex(shoff) + " is outside the file");
  }
  auto sh = [&](unsigned n, unsigned field) {
    return r.u32(shoff + uint64_t(n) * shentsize + field);
  };
  for (unsigned n = 0; n < shnum; ++n) {
    if (sh(n, 4) != kShtSymtab) continue;
    const uint32_t off = sh(n, 16), size = sh(n, 20), link = sh(n, 24), entsize = sh(n, 36);
    if (entsize != kSymSize) return fail(error, "symbol table entry size is not 16");
    if (!r.has(off, size)) return fail(error, "symbol table is outside the file");
    if (link >= shnum) return fail(error, "symbol table's string table index out of range");
    const uint32_t str_off = sh(link, 16), str_size = sh(link, 20);
    if (!r.has(str_off, str_size)) return fail(error, "string table is outside the file");
    for (uint64_t s = off; s + kSymSize <= uint64_t(off) + size; s += kSymSize) {
      const uint32_t name = r.u32(s);
      const uint8_t info = r.u8(s + 12);
      const uint16_t shndx = r.u16(s + 14);
      const uint8_t type = info & 15;
      if (shndx == 0) continue;  // undefined
      if (type != kSttFunc && type != kSttObject && type != kSttNotype) continue;
      if (name >= str_size) return fail(error, "symbol name outside the string table");
      const char* begin = reinterpret_cast<const char*>(image->bytes.data()) + str_off + name;
      const char* end = static_cast<const char*>(std::memchr(begin, 0, str_size - name));
      if (!end) return fail(error, "unterminated symbol name");
      if (begin == end) continue;
      ElfSymbol sym;
      sym.name.assign(begin, end);
      sym.value = r.u32(s + 4);
      sym.size = r.u32(s + 8);
      sym.type = type;
      sym.bind = info >> 4;
      image->symbols.push_back(std::move(sym));
    }
    break;
  }
  std::stable_sort(image->symbols.begin(), image->symbols.end(),
                   [](const ElfSymbol& a, const ElfSymbol& b) { return a.value < b.value; });
  return true;
}

}  // namespace

bool parse_elf(std::vector<uint8_t> bytes, ElfImage* image, std::string* error) {
  *image = ElfImage{};
  image->bytes = std::move(bytes);
  const Reader r(image->bytes);
  if (!r.has(0, kEhdrSize)) return fail(error, "file too short for an ELF header");
  if (std::memcmp(image->bytes.data(),
                  "\x7f"
                  "ELF",
                  4) != 0)
    return fail(error, "not an ELF file");
  if (r.u8(4) != 1) return fail(error, "not a 32-bit ELF file");
  if (r.u8(5) != 1) return fail(error, "not a little-endian ELF file");
  if (r.u8(6) != 1) return fail(error, "unknown ELF version");
  const uint16_t machine = r.u16(18);
  if (machine != kEmBlackfin) {
    return fail(error, "not a Blackfin ELF file (e_machine " + std::to_string(machine) + ")");
  }
  if (r.u16(16) != kEtExec)
    return fail(error, "not an executable (e_type " + std::to_string(r.u16(16)) + ")");
  image->entry = r.u32(24);
  image->flags = r.u32(36);

  const uint32_t phoff = r.u32(28);
  const uint16_t phentsize = r.u16(42), phnum = r.u16(44);
  if (phnum == 0) return fail(error, "no program headers");
  if (phnum == 0xFFFF) return fail(error, "extended program header count not supported");
  if (phentsize < kPhdrMin) return fail(error, "program header entry size too small");
  if (!r.has(phoff, uint64_t(phnum) * phentsize)) {
    return fail(error, "program header table at " + hex(phoff) + " is outside the file");
  }
  for (unsigned n = 0; n < phnum; ++n) {
    const uint64_t p = phoff + uint64_t(n) * phentsize;
    if (r.u32(p) != kPtLoad) continue;
    ElfSegment seg;
    seg.offset = r.u32(p + 4);
    seg.vaddr = r.u32(p + 8);
    seg.paddr = r.u32(p + 12);
    seg.filesz = r.u32(p + 16);
    seg.memsz = r.u32(p + 20);
    seg.flags = r.u32(p + 24);
    const std::string which = "segment " + std::to_string(n);
    if (seg.filesz > seg.memsz) return fail(error, which + ": file size larger than memory size");
    if (!r.has(seg.offset, seg.filesz)) return fail(error, which + ": data outside the file");
    if (uint64_t(seg.paddr) + seg.memsz > (uint64_t(1) << 32)) {
      return fail(error, which + ": wraps past the end of the address space");
    }
    image->segments.push_back(seg);
  }
  if (image->segments.empty()) return fail(error, "no loadable segments");
  return parse_symbols(r, image, error);
}

bool read_elf_file(const std::string& path, ElfImage* image, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(error, "cannot open " + path);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  if (in.bad()) return fail(error, "cannot read " + path);
  if (!parse_elf(std::move(bytes), image, error)) {
    if (error) *error = path + ": " + *error;
    return false;
  }
  return true;
}

bool load_elf(const ElfImage& image, Memory& memory, std::string* error) {
  for (const ElfSegment& seg : image.segments) {
    if (!memory.write_block(seg.paddr, image.bytes.data() + seg.offset, seg.filesz)) {
      return fail(error, "segment at " + hex(seg.paddr) + " (size " + hex(seg.memsz) +
                             ") is not in mapped memory");
    }
    static const uint8_t zeros[256] = {};
    for (uint32_t done = seg.filesz; done < seg.memsz;) {
      const uint32_t chunk = std::min<uint32_t>(sizeof zeros, seg.memsz - done);
      if (!memory.write_block(seg.paddr + done, zeros, chunk)) {
        return fail(error, "bss at " + hex(seg.paddr + done) + " is not in mapped memory");
      }
      done += chunk;
    }
  }
  return true;
}

const ElfSymbol* ElfImage::symbol_at(uint32_t addr) const {
  auto it = std::upper_bound(symbols.begin(), symbols.end(), addr,
                             [](uint32_t a, const ElfSymbol& s) { return a < s.value; });
  if (it == symbols.begin()) return nullptr;
  --it;
  // Prefer a sized symbol that covers addr; otherwise the nearest below.
  if (it->size && addr >= it->value + it->size) return nullptr;
  return &*it;
}

bool ElfImage::lookup(const std::string& name, uint32_t* value) const {
  for (const ElfSymbol& s : symbols) {
    if (s.name == name) {
      *value = s.value;
      return true;
    }
  }
  return false;
}

std::string describe_address(const ElfImage& image, uint32_t addr) {
  const ElfSymbol* s = image.symbol_at(addr);
  if (!s) return {};
  if (addr == s->value) return s->name;
  return s->name + "+" + hex(addr - s->value);
}

}  // namespace orgsim::isa
