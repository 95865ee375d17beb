#!/usr/bin/env python3
"""Writes the texture maps of scenes/textured-ground.json (8-bit PNGs, standard
library only):

  checker.png     256² base colour (sRGB): 8 × 8 squares of 0.8 and 0.05 linear
                  reflectance, the classic minification test (a texture whose
                  mean is known: aliasing shows as moire, over-blur as grey).
  bumps_normal.png 256² tangent-space normal map (linear; glTF's convention:
                  +x right, +y up the image, +z out of the surface): a 4 × 4
                  grid of spherical-cap bumps.
  stripes_mr.png  256² metallic-roughness map (linear): g = roughness in
                  8 vertical bands from 0.1 to 0.9, b = metallic 1.

Run from anywhere: python3 scenes/textures/make_textures.py
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 256


def write_png(path, rows):
    """rows: SIZE lists of SIZE (r, g, b) tuples of 0–255 ints, row 0 the top."""
    raw = b"".join(b"\x00" + bytes(c for texel in row for c in texel) for row in rows)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0)  # 8-bit RGB
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def srgb8(linear):
    c = 12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055
    return round(255 * min(max(c, 0.0), 1.0))


def checker():
    light, dark = srgb8(0.8), srgb8(0.05)
    side = SIZE // 8
    return [[(light,) * 3 if (x // side + y // side) % 2 == 0 else (dark,) * 3 for x in range(SIZE)] for y in range(SIZE)]


def bumps():
    cell = SIZE // 4
    rows = []
    for y in range(SIZE):
        row = []
        for x in range(SIZE):
            # Position in the cell, [-1, 1]; v grows down the image, so the
            # tangent-space y (up the image, glTF's green) is −dy.
            dx = ((x % cell) + 0.5) / cell * 2 - 1
            dy = ((y % cell) + 0.5) / cell * 2 - 1
            r2 = dx * dx + dy * dy
            if r2 < 0.64:  # a spherical cap of radius 0.8 cells
                nz = math.sqrt(0.64 - r2)
                n = (dx, -dy, nz)
                length = math.sqrt(sum(c * c for c in n))
                n = tuple(c / length for c in n)
            else:
                n = (0.0, 0.0, 1.0)
            row.append(tuple(round(255 * (0.5 * c + 0.5)) for c in n))
        rows.append(row)
    return rows


def stripes():
    band = SIZE // 8
    return [[(0, round(255 * (0.1 + 0.8 * (x // band) / 7)), 255) for x in range(SIZE)] for _ in range(SIZE)]


if __name__ == "__main__":
    write_png(os.path.join(HERE, "checker.png"), checker())
    write_png(os.path.join(HERE, "bumps_normal.png"), bumps())
    write_png(os.path.join(HERE, "stripes_mr.png"), stripes())
