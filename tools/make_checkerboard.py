#!/usr/bin/env python3
"""Writes Assets/Textures/checkerboard.png: 16x16 RGBA, a 2x2 checker of 8-pixel squares
(light 230, dark 130 grey), the texture GameTechRenderer tiles over the floor. Deterministic:
the same bytes every run (zlib level 9, filter 0)."""
import pathlib
import struct
import sys
import zlib

SIZE = 16
SQUARE = 8
LIGHT = 230
DARK = 130


def chunk(tag, data):
    body = tag + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else \
        pathlib.Path(__file__).resolve().parent.parent / "Assets" / "Textures" / "checkerboard.png"
    rows = bytearray()
    for y in range(SIZE):
        rows.append(0)
        for x in range(SIZE):
            v = LIGHT if ((x // SQUARE) + (y // SQUARE)) % 2 == 0 else DARK
            rows += bytes((v, v, v, 255))
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9))
    png += chunk(b"IEND", b"")
    out.write_bytes(png)


if __name__ == "__main__":
    main()
