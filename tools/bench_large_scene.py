#!/usr/bin/env python3
"""Large unique scenes (issue 20, docs/instancing.md): a UV sphere of about 1M, 4M and 16M
triangles with normals (tools/make_instance_grid.py --grid 1), rendered once at 64x48, 1 spp;
prints the renderer's start-up split (scene load, BVH build, upload and kernels), the wall time
and the peak resident memory (the child's ru_maxrss) as a Markdown table.

  tools/bench_large_scene.py CURTAIN_BINARY [--sizes 1000000,4000000,16000000] [--dir DIR]
"""
import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("curtain")
    ap.add_argument("--sizes", default="1000000,4000000,16000000")
    ap.add_argument("--dir", default=None)
    a = ap.parse_args()
    work = a.dir or tempfile.mkdtemp(prefix="curtain-large-")
    os.makedirs(work, exist_ok=True)
    rows = []
    for n in [int(x) for x in a.sizes.split(",")]:
        scene = os.path.join(work, "sphere_%d.glb" % n)
        subprocess.run([sys.executable, os.path.join(HERE, "make_instance_grid.py"), scene,
                        "--grid", "1", "--triangles", str(n)], check=True, capture_output=True)
        # A fresh process per size: ru_maxrss of RUSAGE_CHILDREN is the largest child so far,
        # so sizes run in increasing order.
        start = time.time()
        r = subprocess.run([a.curtain, "render", scene, "--size", "64x48", "--spp", "1", "-o",
                            os.path.join(work, "out.png")], capture_output=True, text=True)
        wall = time.time() - start
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0 / 1024.0
        m = re.search(r"start-up: ([\d.]+) s \(device ([\d.]+), scene load ([\d.]+), BVH ([\d.]+), "
                      r"sample tables ([\d.]+), upload and kernels ([\d.]+)\)", r.stderr)
        tri = re.search(r"(\d+) triangles", subprocess.run(
            [a.curtain, "info", scene], capture_output=True, text=True).stdout)
        if r.returncode != 0 or not m:
            rows.append("| %d | refused: %s |" % (n, r.stderr.strip().splitlines()[-1]))
            continue
        rows.append("| %s | %s | %s | %s | %.1f | %.2f |" % (
            tri.group(1) if tri else n, m.group(3), m.group(4), m.group(6), wall, peak))
        os.remove(scene)
    print("| triangles | scene load s | BVH build s | upload and kernels s | wall s | peak GiB |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
