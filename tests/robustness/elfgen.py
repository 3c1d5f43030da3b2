"""Minimal ELF32 writer for Blackfin test programs (no toolchain needed).

build_elf() lays a file out as: ELF header, program headers, segment data,
then (when symbols are given) .symtab, .strtab, .shstrtab and the section
header table. Fields can be corrupted afterwards with patch16/patch32.
"""
import struct

EM_BLACKFIN = 106
ET_EXEC = 2
PT_LOAD = 1
PF_X, PF_W, PF_R = 1, 2, 4
STT_FUNC, STT_OBJECT = 2, 1
STB_GLOBAL = 1
SHN_ABS = 0xFFF1

EHDR_SIZE, PHDR_SIZE, SHDR_SIZE, SYM_SIZE = 52, 32, 40, 16
# Offsets of the fields the tests corrupt.
E_MACHINE = 18
PHDR0 = EHDR_SIZE
P_OFFSET, P_FILESZ, P_MEMSZ = 4, 16, 20


def words(*halfwords):
    """Little-endian bytes of 16-bit instruction words."""
    return b"".join(struct.pack("<H", w) for w in halfwords)


def build_elf(segments, entry, symbols=(), machine=EM_BLACKFIN):
    """segments: (paddr, data, memsz or None, flags); symbols: (name, value, size, type)."""
    phnum = len(segments)
    off = EHDR_SIZE + PHDR_SIZE * phnum
    phdrs, blobs = b"", b""
    for paddr, data, memsz, flags in segments:
        memsz = len(data) if memsz is None else memsz
        phdrs += struct.pack("<8I", PT_LOAD, off + len(blobs), paddr, paddr, len(data), memsz, flags,
                             4)
        blobs += data
        blobs += b"\0" * (-len(blobs) % 4)
    body = phdrs + blobs
    shoff = shnum = shstrndx = 0
    tail = b""
    if symbols:
        strtab = b"\0"
        symtab = b"\0" * SYM_SIZE
        for name, value, size, typ in symbols:
            symtab += struct.pack("<IIIBBH", len(strtab), value, size, STB_GLOBAL << 4 | typ, 0,
                                  SHN_ABS)
            strtab += name.encode() + b"\0"
        shstrtab = b"\0.symtab\0.strtab\0.shstrtab\0"
        base = EHDR_SIZE + len(body)
        sym_off = base
        str_off = sym_off + len(symtab)
        shs_off = str_off + len(strtab)
        tail = symtab + strtab + shstrtab
        tail += b"\0" * (-(base + len(tail)) % 4)
        shoff = base + len(tail)
        shdrs = b"\0" * SHDR_SIZE
        shdrs += struct.pack("<10I", 1, 2, 0, 0, sym_off, len(symtab), 2, 1, 4, SYM_SIZE)
        shdrs += struct.pack("<10I", 9, 3, 0, 0, str_off, len(strtab), 0, 0, 1, 0)
        shdrs += struct.pack("<10I", 17, 3, 0, 0, shs_off, len(shstrtab), 0, 0, 1, 0)
        tail += shdrs
        shnum, shstrndx = 4, 3
    ident = b"\x7fELF" + bytes([1, 1, 1, 0]) + b"\0" * 8
    ehdr = ident + struct.pack("<HHIIIIIHHHHHH", ET_EXEC, machine, 1, entry, EHDR_SIZE, shoff, 0,
                               EHDR_SIZE, PHDR_SIZE, phnum, SHDR_SIZE, shnum, shstrndx)
    return ehdr + body + tail


def patch16(image, offset, value):
    return image[:offset] + struct.pack("<H", value) + image[offset + 2:]


def patch32(image, offset, value):
    return image[:offset] + struct.pack("<I", value) + image[offset + 4:]


def program(code, base=0x1000, symbols=None):
    """An executable whose only segment is `code` at `base`, entry at base,
    with a `_start` symbol covering it (so reports can say <_start+off>)."""
    if symbols is None:
        symbols = [("_start", base, len(code), STT_FUNC)]
    return build_elf([(base, code, None, PF_R | PF_X)], base, symbols)
