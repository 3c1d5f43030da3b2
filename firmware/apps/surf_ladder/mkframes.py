#!/usr/bin/env python3
"""Host step of the SURF ladder build (firmware/apps/surf_ladder): reads the
opencv-doc images, converts them to 8-bit grey, cuts the frames and writes
them as C arrays.

  mkframes.py DATA_DIR OUT.c [--vga]

The object model is box.png (324 x 223, whole). The frames have the
thesis' size, 320 x 240 (6.2): a window of box_in_scene.png (512 x 384)
around the box (x 40, y 100), and one without it, the middle of
basketball1.png (640 x 480; x 320, y 120, a patterned shirt: every 320 x 240 window of
box_in_scene.png holds part of the box). The PNGs are 8-bit grey; RGB(A) PNGs would be converted with the library's integer
weights (thesis 4.2: 0.30 R + 0.59 G + 0.11 B). Pure Python (zlib): no
imaging package needed.

--vga (ladder step 6, Harris windows + resolution switching): 640 x 480
frames instead, built like tests/vision/test_surf_pre.cc's: a canvas with a
chequerboard "wall" in the top 110 rows (discarded by the pre-processing)
and a floor ramp with uniform +-6 grey-level noise below, with 256 x 192
crops of box_in_scene.png pasted in (the box at x 60, y 120; the top right
corner, without it, at x 256, y 0):
  0  the box crop far in the middle (at x 192, y 180)
  1  the box crop far on the left (at 0, 180) and a textured distractor
     (80 x 60 random 8 x 8 cells of grey 30..220, centre 340, 270) in the
     middle: the middle window fails, the left one succeeds
  2  the crop without the box far in the middle (at 192, 180)
The noise comes from a fixed xorshift32 generator (not the test's
std::mt19937: same distribution, other values).
"""
import struct
import sys
import zlib

MODEL = ("box.png", None)
FRAMES = [
    # name, file, crop (x, y, w, h), object expected in the frame (1 box, 0 none)
    ("box_in_scene_box", "box_in_scene.png", (40, 100, 320, 240), 1),
    ("basketball_empty", "basketball1.png", (320, 120, 320, 240), 0),
]


def read_png_grey(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, hdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = hdr
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise SystemExit(f"{path}: only 8-bit non-interlaced grey/RGB(A) PNGs")
    raw = zlib.decompress(idat)
    bpp, stride = channels, w * channels
    rows, prev, k = [], bytearray(stride), 0
    for _ in range(h):
        ftype = raw[k]
        line = bytearray(raw[k + 1:k + 1 + stride])
        k += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    grey = bytearray()
    for line in rows:
        if channels <= 2:
            grey += line[0::channels]
        else:
            for x in range(w):
                r, g, b = line[x * channels:x * channels + 3]
                grey.append((30 * r + 59 * g + 11 * b + 50) // 100)
    return w, h, bytes(grey)


VGA_W, VGA_H = 640, 480
VGA_FRAMES = [
    # name, crops pasted (crop, x, y), distractor centre or None, expected object
    ("vga_box_far_middle", [((60, 120, 256, 192), 192, 180)], None, 1),
    ("vga_box_far_left_distractor", [((60, 120, 256, 192), 0, 180)], (340, 270), 1),
    ("vga_empty_far_middle", [((256, 0, 256, 192), 192, 180)], None, 0),
]


class XorShift32:
    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFF or 1

    def next(self):
        x = self.s
        x ^= (x << 13) & 0xFFFFFFFF
        x ^= x >> 17
        x ^= (x << 5) & 0xFFFFFFFF
        self.s = x
        return x


def vga_canvas(seed=1):
    rng = XorShift32(seed)
    pix = bytearray(VGA_W * VGA_H)
    for y in range(VGA_H):
        for x in range(VGA_W):
            if y < 110:
                v = 40 if ((x // 10 + y // 10) & 1) else 200
            else:
                v = 90 + (y - 110) // 8 + rng.next() % 13 - 6
            pix[y * VGA_W + x] = v
    return pix


def paste(pix, img, x0, y0):
    w, h, src = img
    for y in range(h):
        pix[(y0 + y) * VGA_W + x0:(y0 + y) * VGA_W + x0 + w] = src[y * w:(y + 1) * w]


def paste_object(pix, cx, cy, w, h, seed):
    rng = XorShift32(seed)
    cw = (w + 7) // 8
    cells = [30 + rng.next() % 191 for _ in range(cw * ((h + 7) // 8))]
    for y in range(h):
        for x in range(w):
            pix[(cy - h // 2 + y) * VGA_W + cx - w // 2 + x] = cells[(y // 8) * cw + x // 8]


def vga_frames(scene):
    out = []
    for name, crops, distractor, expect in VGA_FRAMES:
        pix = vga_canvas()
        if distractor:
            paste_object(pix, distractor[0], distractor[1], 80, 60, 99)
        for box, x, y in crops:
            paste(pix, crop(scene, box), x, y)
        out.append((name, VGA_W, VGA_H, bytes(pix), expect))
    return out


def crop(img, box):
    w, h, pix = img
    if box is None:
        return img
    x0, y0, cw, ch = box
    if x0 + cw > w or y0 + ch > h:
        raise SystemExit("crop outside the image")
    return cw, ch, b"".join(pix[(y0 + y) * w + x0:(y0 + y) * w + x0 + cw] for y in range(ch))


def c_array(name, pix):
    out = [f"static const uint8_t {name}[] __attribute__((aligned(32))) = {{"]
    for i in range(0, len(pix), 24):
        out.append("  " + ",".join(str(v) for v in pix[i:i + 24]) + ",")
    out.append("};")
    return "\n".join(out)


def main():
    vga = len(sys.argv) == 4 and sys.argv[3] == "--vga"
    if len(sys.argv) != 3 and not vga:
        raise SystemExit(__doc__)
    data_dir, out_path = sys.argv[1], sys.argv[2]
    cache = {}

    def load(name):
        if name not in cache:
            cache[name] = read_png_grey(f"{data_dir}/{name}")
        return cache[name]

    parts = ["/* Generated by mkframes.py from the opencv-doc images: do not edit. */",
             '#include "sl_frames.h"', ""]
    mw, mh, mpix = crop(load(MODEL[0]), MODEL[1])
    parts.append(c_array("model_pix", mpix))
    parts.append(f"const sl_image sl_model = {{\"{MODEL[0]}\", {mw}, {mh}, model_pix, 0}};")
    entries = []
    if vga:
        frames = vga_frames(load("box_in_scene.png"))
    else:
        frames = [(name, *crop(load(fname), box), expect) for name, fname, box, expect in FRAMES]
    for k, (name, fw, fh, fpix, expect) in enumerate(frames):
        parts.append(c_array(f"frame{k}_pix", fpix))
        entries.append(f"  {{\"{name}\", {fw}, {fh}, frame{k}_pix, {expect}}},")
    parts.append("const sl_image sl_frames[] = {")
    parts += entries
    parts.append("};")
    parts.append(f"const int32_t sl_nframes = {len(frames)};")
    with open(out_path, "w") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main()
