#!/usr/bin/env python3
# Writes the conformance textures (PNG, top row first as image files are):
#   colors8.png    8x8 RGBA: a distinct color per texel, alpha from 0 to 255
#                  (magnification, wrap, environment modes)
#   pattern256.png 256x256 RGB: thin lines and a checker of several
#                  frequencies, so every mip level looks different (minification)
#   odd12x10.png   12x10 RGBA, not a power of two (odd mip sizes, repeat)
import struct
import zlib


def write_png(path, w, h, channels, pixel):
    raw = bytearray()
    for y in range(h):
        raw.append(0)  # filter: none
        for x in range(w):
            raw.extend(pixel(x, y))
    color_type = {3: 2, 4: 6}[channels]

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, color_type, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def colors8(x, y):
    return ((x * 37 + y * 11) % 256, (x * 13 + y * 61 + 40) % 256, (255 - x * 29 - y * 7) % 256, (x + 8 * y) * 4 + 3)


def pattern256(x, y):
    if x % 32 == 0 or y % 32 == 0:
        return (255, 255, 40)
    cell = ((x // 8) + (y // 8)) % 2
    fine = ((x // 2) + (y // 2)) % 2
    return (220 * cell + 30 * fine, 60 + 120 * fine, 200 - 150 * cell)


def odd(x, y):
    return ((x * 21) % 256, (y * 25) % 256, 128 + ((x + y) % 2) * 100, 255 - x * 10)


write_png("colors8.png", 8, 8, 4, colors8)
write_png("pattern256.png", 256, 256, 3, pattern256)
write_png("odd12x10.png", 12, 10, 4, odd)
