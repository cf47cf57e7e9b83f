#!/usr/bin/env python3
"""The instancing issue's memory test (docs/instancing.md): a 100 x 100 grid of instances of an
80,000-triangle sphere (7.9e8 triangles flattened, 140 GB) renders at 320x240 with the two-level
BVH in under 2 GiB of resident memory, and the image is neither black nor blown out.

  test_grid_memory.py CURTAIN_BINARY OUT_DIR
Peak resident memory is the child's ru_maxrss (Linux: KiB)."""
import os
import resource
import struct
import subprocess
import sys
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import make_instance_grid  # noqa: E402

LIMIT_KIB = 2 * 1024 * 1024  # 2 GiB


def png_rgb_means(path):
    """Mean R, G, B in [0, 1] of an 8-bit non-interlaced RGB/RGBA PNG (what curtain writes)."""
    data = open(path, "rb").read()
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), "unexpected PNG format"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    prev, sums = bytearray(stride), [0, 0, 0]
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(width):
            for k in range(3):
                sums[k] += line[x * channels + k]
        prev = line
    return [s / (255.0 * width * height) for s in sums]


def main():
    curtain, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    scene, image = os.path.join(out, "instance_grid.glb"), os.path.join(out, "instance_grid.png")
    sys.argv = ["make_instance_grid.py", scene, "--grid", "100", "--triangles", "80000"]
    make_instance_grid.main()
    start = time.time()
    run = subprocess.run([curtain, "render", scene, "--size", "320x240", "--spp", "1", "-o", image],
                         capture_output=True, text=True)
    seconds = time.time() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    print(run.stderr.strip())
    print("render: exit %d, %.1f s, peak resident %.0f MiB (limit %.0f MiB)" %
          (run.returncode, seconds, peak / 1024.0, LIMIT_KIB / 1024.0))
    if run.returncode != 0:
        return 1
    means = png_rgb_means(image)
    print("image mean RGB: %.3f %.3f %.3f" % tuple(means))
    ok = peak < LIMIT_KIB
    # Lit spheres on a black background cover most of the frame: neither black nor white.
    ok = ok and 0.05 < sum(means) / 3.0 < 0.95
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
