#!/usr/bin/env python3
"""Generates the texture-mapping examples' assets (committed; rerun to change them):
shaders/examples/models/barrel.obj  a capped cylinder with UVs and normals (tangents are computed
                                    by pipette when it loads the OBJ),
shaders/examples/textures/bricks.png         a brick wall, sRGB colour, 128x128, tiles seamlessly,
shaders/examples/textures/bricks_normal.png  its tangent-space normal map (+x along u, +y along v).
Standard library only (zlib for PNG)."""
import math, os, struct, zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "shaders", "examples")

def write_png(path, w, h, pixels):  # pixels: rows top first, each a list of (r, g, b) bytes
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in pixels)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)

SIZE, BRICK_W, BRICK_H, MORTAR = 128, 32, 16, 2

def brick_at(x, y):
    """(brick id, distance to the nearest mortar edge in texels) at texel (x, y), y from the top."""
    row = y // BRICK_H
    shifted = (x + (BRICK_W // 2) * (row % 2)) % SIZE
    col = shifted // BRICK_W
    dx = min(shifted % BRICK_W, BRICK_W - 1 - (shifted % BRICK_W))
    dy = min(y % BRICK_H, BRICK_H - 1 - (y % BRICK_H))
    return (row * 7 + col * 13) % 17, min(dx, dy) - MORTAR + 1

def height(x, y):  # 0 in the mortar, rising over 3 texels to 1 on the brick face
    return max(0.0, min(1.0, brick_at(x % SIZE, y % SIZE)[1] / 3.0))

def bricks():
    rows = []
    for y in range(SIZE):
        row = []
        for x in range(SIZE):
            brick, edge = brick_at(x, y)
            if edge <= 0:
                row.append((150, 146, 138))  # mortar
                continue
            shade = 0.85 + 0.15 * ((brick * 37 + (x * 3 + y * 5) % 11) % 17) / 16.0
            row.append(tuple(int(c * shade) for c in (168, 74, 52)))
        rows.append(row)
    return rows

def bricks_normal(strength=2.5):
    rows = []
    for y in range(SIZE):
        row = []
        for x in range(SIZE):
            dhdu = (height(x + 1, y) - height(x - 1, y)) * 0.5
            dhdv = -(height(x, y + 1) - height(x, y - 1)) * 0.5  # rows run down, v runs up
            n = (-dhdu * strength, -dhdv * strength, 1.0)
            length = math.sqrt(sum(c * c for c in n))
            row.append(tuple(int(round((c / length * 0.5 + 0.5) * 255)) for c in n))
        rows.append(row)
    return rows

def barrel(segments=32, radius=0.5, half_height=0.8):
    v, vt, vn, faces = [], [], [], []
    for i in range(segments + 1):  # the side: the u = 2 seam is a second column of vertices
        a = 2 * math.pi * i / segments
        x, z = math.sin(a), math.cos(a)
        for k, y in enumerate((-half_height, half_height)):
            v.append((radius * x, y, radius * z)); vt.append((2.0 * i / segments, float(k))); vn.append((x, 0.0, z))
    for i in range(segments):
        b = 2 * i + 1  # OBJ indices count from 1
        faces += [((b, b, b), (b + 2, b + 2, b + 2), (b + 3, b + 3, b + 3)), ((b, b, b), (b + 3, b + 3, b + 3), (b + 1, b + 1, b + 1))]
    for y, ny in ((half_height, 1.0), (-half_height, -1.0)):  # caps, planar UVs
        centre = len(v) + 1
        v.append((0.0, y, 0.0)); vt.append((0.5, 0.5)); vn.append((0.0, ny, 0.0))
        for i in range(segments):
            a = 2 * math.pi * i / segments
            v.append((radius * math.sin(a), y, radius * math.cos(a)))
            vt.append((0.5 + 0.5 * math.sin(a), 0.5 - 0.5 * ny * math.cos(a))); vn.append((0.0, ny, 0.0))
        for i in range(segments):
            p, q = centre + 1 + i, centre + 1 + (i + 1) % segments
            tri = (centre, p, q) if ny > 0 else (centre, q, p)
            faces.append(tuple((j, j, j) for j in tri))
    out = ["# A capped cylinder (a barrel) with texture coordinates: the side wraps u from 0 to 2",
           "# (the texture twice around) and v from 0 at the bottom to 1 at the top; the caps are",
           "# mapped flat. Made by scripts/make_texture_examples.py."]
    out += ["v %.5f %.5f %.5f" % p for p in v] + ["vt %.5f %.5f" % t for t in vt] + ["vn %.5f %.5f %.5f" % n for n in vn]
    out += ["f " + " ".join("%d/%d/%d" % c for c in f) for f in faces]
    return "\n".join(out) + "\n"

write_png(os.path.join(ROOT, "textures", "bricks.png"), SIZE, SIZE, bricks())
write_png(os.path.join(ROOT, "textures", "bricks_normal.png"), SIZE, SIZE, bricks_normal())
open(os.path.join(ROOT, "models", "barrel.obj"), "w").write(barrel())
