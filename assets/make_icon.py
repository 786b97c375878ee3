#!/usr/bin/env python3
"""Writes assets/slerpviz.svg and assets/slerpviz.png (256x256): the icon of slerpviz.

The unit sphere seen from the front, two keys on it, SLERP's great-circle arc between them (teal)
and LERP's straight chord (pink), in the dark theme's colours (src/render/palette.hpp). The PNG is
rasterised here from the same shapes (4x4 samples a pixel), so that no SVG renderer is needed.
Run: python3 assets/make_icon.py (writes next to this script).
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 256

BACKGROUND = (0x1C, 0x1F, 0x26)  # the renderer's background, 0.11 0.12 0.15
SPHERE_LIGHT, SPHERE_DARK, SPHERE_RIM = (0x4A, 0x53, 0x66), (0x23, 0x28, 0x31), (0x6B, 0x76, 0x89)
SLERP, LERP = (0x2E, 0xD9, 0xCC), (0xED, 0x4A, 0x99)  # teal 0.18 0.85 0.80, pink 0.93 0.29 0.60
KEY = (0xF4, 0xF6, 0xFA)

RECT = (8.0, 8.0, 240.0, 44.0)  # x/y, side, corner radius
SPHERE = (128.0, 128.0, 100.0)
GRADIENT = (104.0, 92.0, 150.0)  # centre and radius of the sphere's shading
ARC = (128.0, 168.0, 84.0, 30.0, 150.0)  # centre, radius, from/to degrees (y up)
KEY_R, KEY_RING = 12.0, 3.0
ARC_W, CHORD_W, RIM_W = 11.0, 9.0, 3.0


def arc_point(deg):
    cx, cy, r = ARC[:3]
    return (cx + r * math.cos(math.radians(deg)), cy - r * math.sin(math.radians(deg)))


A, B = arc_point(ARC[4]), arc_point(ARC[3])


def svg():
    x, side, rx = RECT[0], RECT[2], RECT[3]
    cx, cy, r = SPHERE
    gx, gy, gr = GRADIENT
    hexc = lambda c: "#%02x%02x%02x" % c
    f = lambda v: ("%.1f" % v).rstrip("0").rstrip(".")
    keys = "".join(
        f'  <circle cx="{f(p[0])}" cy="{f(p[1])}" r="{f(KEY_R)}" fill="{hexc(KEY)}" '
        f'stroke="{hexc(BACKGROUND)}" stroke-width="{f(KEY_RING)}"/>\n' for p in (A, B))
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{SIZE}" height="{SIZE}" viewBox="0 0 {SIZE} {SIZE}">\n'
        f'  <title>slerpviz</title>\n'
        f'  <defs><radialGradient id="shade" gradientUnits="userSpaceOnUse" cx="{f(gx)}" cy="{f(gy)}" r="{f(gr)}">'
        f'<stop offset="0" stop-color="{hexc(SPHERE_LIGHT)}"/><stop offset="1" stop-color="{hexc(SPHERE_DARK)}"/>'
        f'</radialGradient></defs>\n'
        f'  <rect x="{f(x)}" y="{f(x)}" width="{f(side)}" height="{f(side)}" rx="{f(rx)}" fill="{hexc(BACKGROUND)}"/>\n'
        f'  <circle cx="{f(cx)}" cy="{f(cy)}" r="{f(r)}" fill="url(#shade)" stroke="{hexc(SPHERE_RIM)}" '
        f'stroke-width="{f(RIM_W)}"/>\n'
        f'  <line x1="{f(A[0])}" y1="{f(A[1])}" x2="{f(B[0])}" y2="{f(B[1])}" stroke="{hexc(LERP)}" '
        f'stroke-width="{f(CHORD_W)}" stroke-linecap="round"/>\n'
        f'  <path d="M {f(A[0])} {f(A[1])} A {f(ARC[2])} {f(ARC[2])} 0 0 1 {f(B[0])} {f(B[1])}" fill="none" '
        f'stroke="{hexc(SLERP)}" stroke-width="{f(ARC_W)}" stroke-linecap="round"/>\n'
        + keys + "</svg>\n")


def seg_dist(p, a, b):
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def arc_dist(p):
    cx, cy, r, lo, hi = ARC
    deg = math.degrees(math.atan2(cy - p[1], p[0] - cx))
    if lo <= deg <= hi:
        return abs(math.hypot(p[0] - cx, p[1] - cy) - r)
    return min(math.hypot(p[0] - A[0], p[1] - A[1]), math.hypot(p[0] - B[0], p[1] - B[1]))


def in_rounded_rect(p):
    x0, side, rx = RECT[0], RECT[2], RECT[3]
    qx = min(max(p[0], x0 + rx), x0 + side - rx)
    qy = min(max(p[1], x0 + rx), x0 + side - rx)
    return math.hypot(p[0] - qx, p[1] - qy) <= rx


def sample(p):
    """The colour at p, painted in the SVG's order, or None outside the icon."""
    if not in_rounded_rect(p):
        return None
    c = BACKGROUND
    cx, cy, r = SPHERE
    d = math.hypot(p[0] - cx, p[1] - cy)
    if d <= r:
        t = min(1.0, math.hypot(p[0] - GRADIENT[0], p[1] - GRADIENT[1]) / GRADIENT[2])
        c = tuple(round(l + (k - l) * t) for l, k in zip(SPHERE_LIGHT, SPHERE_DARK))
    if abs(d - r) <= RIM_W / 2:
        c = SPHERE_RIM
    if seg_dist(p, A, B) <= CHORD_W / 2:
        c = LERP
    if arc_dist(p) <= ARC_W / 2:
        c = SLERP
    for k in (A, B):
        dk = math.hypot(p[0] - k[0], p[1] - k[1])
        if dk <= KEY_R + KEY_RING / 2:
            c = KEY if dk <= KEY_R - KEY_RING / 2 else BACKGROUND
    return c


def png():
    n = 4
    rows = []
    for y in range(SIZE):
        row = bytearray([0])  # filter: none
        for x in range(SIZE):
            acc, hits = [0, 0, 0], 0
            for sy in range(n):
                for sx in range(n):
                    c = sample((x + (sx + 0.5) / n, y + (sy + 0.5) / n))
                    if c is not None:
                        hits += 1
                        for i in range(3):
                            acc[i] += c[i]
            if hits:
                row += bytes(round(v / hits) for v in acc) + bytes([round(255 * hits / (n * n))])
            else:
                row += bytes(4)
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0)  # 8-bit RGBA
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))


if __name__ == "__main__":
    with open(os.path.join(HERE, "slerpviz.svg"), "w") as out:
        out.write(svg())
    with open(os.path.join(HERE, "slerpviz.png"), "wb") as out:
        out.write(png())
