#!/usr/bin/env python3
"""Compares the R, G, B channels of two scanline OpenEXR files pixel by pixel.

  exr_compare.py A.exr B.exr [--bound B]

Prints the size, the maximum relative difference |a - b| / max(|a|, |b|) over every pixel and
channel (0 where both are 0), where it occurs and the maximum absolute difference; exits 1 when the
sizes differ or the maximum relative difference exceeds the bound. Standard library only (CI has no
numpy): reads FLOAT and HALF channels, NO/ZIPS/ZIP compression (OpenEXR file layout,
openexr.com "OpenEXR File Layout"; ZIP predictor and byte interleave as in its "ZIP compression").
"""
import argparse
import struct
import sys
import zlib

MAGIC = 20000630
LINES_PER_CHUNK = {0: 1, 2: 1, 3: 16}  # NO_COMPRESSION, ZIPS, ZIP


def read_header(data):
    if struct.unpack_from("<i", data, 0)[0] != MAGIC:
        raise ValueError("not an OpenEXR file (bad magic number)")
    version = struct.unpack_from("<i", data, 4)[0]
    if version & 0x200 or version & 0x1000:
        raise ValueError("tiled or multi-part EXR is not supported")
    pos, header = 8, {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        pos = end + 1
        end = data.index(b"\0", pos)
        kind = data[pos:end].decode()
        pos = end + 1
        size = struct.unpack_from("<i", data, pos)[0]
        pos += 4
        header[name] = (kind, data[pos:pos + size])
        pos += size
    return header, pos + 1


def parse_channels(raw):
    channels, pos = [], 0
    while raw[pos] != 0:
        end = raw.index(b"\0", pos)
        name = raw[pos:end].decode()
        pixel_type, _, xs, ys = struct.unpack_from("<iB3xii", raw, end + 1)
        if xs != 1 or ys != 1:
            raise ValueError(f"channel {name} is subsampled")
        channels.append((name, pixel_type))
        pos = end + 1 + 16
    return channels  # stored in this (alphabetical) order


def unzip(chunk, expected):
    raw = bytearray(zlib.decompress(chunk))
    if len(raw) != expected:
        raise ValueError("ZIP chunk has the wrong size")
    for i in range(1, len(raw)):  # undo the predictor
        raw[i] = (raw[i - 1] + raw[i] - 128) & 0xFF
    half = (len(raw) + 1) // 2  # undo the interleave: even bytes first, then odd
    out = bytearray(len(raw))
    out[0::2] = raw[:half]
    out[1::2] = raw[half:]
    return bytes(out)


def read_exr(path):
    """Returns (width, height, {channel: list of floats in row-major order})."""
    with open(path, "rb") as f:
        data = f.read()
    header, pos = read_header(data)
    xmin, ymin, xmax, ymax = struct.unpack("<iiii", header["dataWindow"][1])
    width, height = xmax - xmin + 1, ymax - ymin + 1
    compression = header["compression"][1][0]
    if compression not in LINES_PER_CHUNK:
        raise ValueError(f"compression {compression} is not supported")
    channels = parse_channels(header["channels"][1])
    lines = LINES_PER_CHUNK[compression]
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    sizes = [4 if t == 2 or t == 0 else 2 for _, t in channels]
    planes = {name: [0.0] * (width * height) for name, _ in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        rows = min(lines, ymax + 1 - y)
        expected = rows * width * sum(sizes)
        block = chunk if size == expected else unzip(chunk, expected)
        p = 0
        for r in range(rows):
            row = (y - ymin + r) * width
            for (name, t), s in zip(channels, sizes):
                fmt = {0: "I", 1: "e", 2: "f"}[t]
                values = struct.unpack_from(f"<{width}{fmt}", block, p)
                planes[name][row:row + width] = [float(v) for v in values]
                p += width * s
    return width, height, planes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--bound", type=float, default=1e-6)
    args = parser.parse_args()
    wa, ha, pa = read_exr(args.a)
    wb, hb, pb = read_exr(args.b)
    if (wa, ha) != (wb, hb):
        print(f"exr_compare: sizes differ: {args.a} {wa}x{ha}, {args.b} {wb}x{hb}")
        return 1
    worst, worst_at, worst_abs = 0.0, None, 0.0
    for c in "RGB":
        if c not in pa or c not in pb:
            print(f"exr_compare: channel {c} missing")
            return 1
        for i, (x, y) in enumerate(zip(pa[c], pb[c])):
            diff = abs(x - y)
            scale = max(abs(x), abs(y))
            rel = diff / scale if scale > 0 else 0.0
            worst_abs = max(worst_abs, diff)
            if rel > worst or rel != rel:
                worst, worst_at = rel, (i % wa, i // wa, c, x, y)
    verdict = "PASS" if worst <= args.bound else "FAIL"
    where = ""
    if worst_at:
        x, y, c, va, vb = worst_at
        where = f" at pixel ({x}, {y}) {c}: {va!r} vs {vb!r}"
    print(f"exr_compare: {wa}x{ha}, max relative difference {worst:.3g} (bound {args.bound:g})"
          f"{where}, max absolute difference {worst_abs:.3g}: {verdict}")
    return 0 if verdict == "PASS" else 1


if __name__ == "__main__":
    sys.exit(main())
