#!/usr/bin/env python3
"""The instancing issue's memory test (docs/instancing.md): a 100 x 100 grid of instances of an
80,000-triangle sphere (7.9e8 triangles flattened, 140 GB) renders at 320x240 with the two-level
BVH in under 2 GiB of resident memory, and the image is neither black nor blown out.

  test_grid_memory.py CURTAIN_BINARY OUT_DIR
Peak resident memory is the child's ru_maxrss (Linux: KiB)."""
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gltf_gallery  # noqa: E402
import make_instance_grid  # noqa: E402

LIMIT_KIB = 2 * 1024 * 1024  # 2 GiB


def png_rgb_means(path):
    """Mean R, G, B in [0, 1] of a PNG, decoded by the gallery's reader."""
    width, height, rows = gltf_gallery.read_png(path)
    data = b"".join(rows)
    return [sum(data[k::3]) / (255.0 * width * height) for k in range(3)]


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
