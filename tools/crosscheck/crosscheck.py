#!/usr/bin/env python3
"""Cross-check of Curtain against Mitsuba 3: each scene of scenes.py rendered by `curtain render
--exr` and by a Whitted integrator on Mitsuba's API (whitted_mitsuba.py), compared pixel by pixel.

    crosscheck.py --curtain build/curtain --out DIR [--scene NAME]... [--size WxH]
                  [--spp N] [--mitsuba-spp N]

Run it with the venv of setup_venv.sh. Writes, per scene, DIR/NAME.json (the Curtain scene),
DIR/NAME_curtain.exr, DIR/NAME_mitsuba.exr, DIR/NAME_diff.png (|difference| x 10, sRGB), and
DIR/report.md / DIR/report.json with every figure. Exit status 1 when a scene fails.

The tolerance, and why. Both images are Monte Carlo estimates of the same box-filtered pixel
integral (the only random dimensions are the position in the pixel and, with area lights, the
point on the light), so a correct pair differs by noise alone. Per pixel and channel:
  z = (c - m) / sqrt(s2 (1/Nc + 1/Nm) + tau^2)
- s2 is Mitsuba's per-sample variance of that pixel (unbiased, from its Nm independent samples),
  taken as the largest over the 3x3 neighbourhood: an edge or penumbra that crosses a pixel also
  crosses a neighbour, and a pixel whose sliver of a feature Mitsuba's samples happened to miss
  would otherwise get a variance of 0. Curtain's stratified samples have at most the variance of
  independent ones (a stratified estimator never has more variance than plain Monte Carlo with the
  same count), so s2/Nc bounds its share.
- tau = 1e-3 max(|c|, |m|) + 1e-5: float32 sums and the two renderers' different ray-offset
  schemes (Curtain: the hit point's error bound, pbrt-v4's OffsetRayOrigin in
  shaders/lib/offset.glsl; Mitsuba: its own epsilon) move noise-free pixels by ~1e-5
  relative; 1e-3 leaves room for the shadow terminator and grazing hits, never for a wrong factor.
A scene passes when no |z| exceeds the Bonferroni bound for 3 x pixels tests at a family-wise
false-alarm rate of 1e-3 (about 5.4 for 128x96), and when the image means agree within 4 of their
standard errors plus 0.1%: a wrong normalisation (pi, 1/d^2, an eta^2, a missing Fresnel term) moves
thousands of pixels by far more than their noise and the whole mean by percents.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

LLVM_CANDIDATES = [
    "/usr/lib/x86_64-linux-gnu/libLLVM-19.so.1", "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1",
    "/usr/lib/llvm-19/lib/libLLVM-19.so.1", "/usr/lib/llvm-19/lib/libLLVM.so.1",
]
if "DRJIT_LIBLLVM_PATH" not in os.environ:
    # Dr.Jit otherwise finds Mesa's LLVM 15 first, with which the llvm_* variants abort.
    for p in LLVM_CANDIDATES:
        if os.path.exists(p):
            os.environ["DRJIT_LIBLLVM_PATH"] = p
            break

import numpy as np  # noqa: E402
import mitsuba as mi  # noqa: E402

mi.set_variant("llvm_ad_rgb")

import scenes  # noqa: E402
import whitted_mitsuba  # noqa: E402


def read_exr(path):
    a = np.array(mi.Bitmap(path), dtype=np.float64)
    return a[:, :, :3]


def write_exr(path, a):
    mi.Bitmap(a.astype(np.float32), mi.Bitmap.PixelFormat.RGB).write(path)


def write_png(path, a):
    b = mi.Bitmap(np.clip(a, 0.0, 1.0).astype(np.float32), mi.Bitmap.PixelFormat.RGB)
    b.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.UInt8, True).write(path)


def neighbourhood_max(a):
    """Largest value over each pixel's 3x3 neighbourhood (edges clamp)."""
    p = np.pad(a, ((1, 1), (1, 1), (0, 0)), mode="edge")
    h, w = a.shape[:2]
    return np.max([p[dy:dy + h, dx:dx + w] for dy in range(3) for dx in range(3)], axis=0)


def compare(c, m, var, nc, nm):
    h, w, _ = c.shape
    tests = 3 * h * w
    alpha = 1e-3
    z_crit = statistics.NormalDist().inv_cdf(1.0 - alpha / (2.0 * tests))
    s2 = neighbourhood_max(var)
    tau = 1e-3 * np.maximum(np.abs(c), np.abs(m)) + 1e-5
    se = np.sqrt(s2 * (1.0 / nc + 1.0 / nm) + tau * tau)
    d = c - m
    z = d / se
    mean_m = float(m.mean())
    mean_d = float(d.mean())
    # Standard error of the mean difference: pixels are independent, channels are not (take them
    # as fully correlated, the larger bound).
    se_mean = float(np.sqrt((s2 * (1.0 / nc + 1.0 / nm)).max(axis=2).sum()) / (h * w))
    mean_tol = 4.0 * se_mean + 1e-3 * abs(mean_m)
    worst = np.unravel_index(np.argmax(np.abs(z)), z.shape)
    r = {
        "pixels": h * w,
        "mean_curtain": float(c.mean()), "mean_mitsuba": mean_m,
        "mean_difference": mean_d, "mean_difference_relative": mean_d / mean_m if mean_m else 0.0,
        "mean_tolerance": mean_tol,
        "mean_abs_difference": float(np.abs(d).mean()),
        "rms_difference": float(np.sqrt((d * d).mean())),
        "max_abs_difference": float(np.abs(d).max()),
        "p99_abs_difference": float(np.quantile(np.abs(d), 0.99)),
        "noise_free_pixels": int((var.max(axis=2) == 0).sum()),
        "noise_free_max_abs_difference": float(np.abs(d)[var.max(axis=2) == 0].max(initial=0.0)),
        "z_crit": z_crit, "max_abs_z": float(np.abs(z).max()),
        "worst_pixel": [int(worst[1]), int(worst[0]), int(worst[2])],
        "worst_values": [float(c[worst]), float(m[worst])],
        "outliers": int((np.abs(z) > z_crit).sum()),
    }
    r["passed"] = r["outliers"] == 0 and abs(mean_d) <= mean_tol
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--curtain", required=True, help="the curtain binary")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scene", action="append", help="a scene of scenes.py (default: all)")
    ap.add_argument("--size", default="128x96")
    ap.add_argument("--spp", type=int, default=256, help="Curtain's samples per pixel")
    ap.add_argument("--mitsuba-spp", type=int, default=256)
    ap.add_argument("--device", default="", help="curtain --device")
    a = ap.parse_args()
    width, height = (int(v) for v in a.size.split("x"))
    names = a.scene or list(scenes.SCENES)
    os.makedirs(a.out, exist_ok=True)
    results = {}
    for name in names:
        if name not in scenes.SCENES:
            sys.exit(f"crosscheck: unknown scene '{name}' (have: {', '.join(scenes.SCENES)})")
        s = scenes.SCENES[name]
        base = os.path.join(a.out, name)
        env = s.get("environment")
        if env and env["kind"] == "map":
            # Both renderers read the same file: Curtain relative to the scene, Mitsuba by path.
            path = os.path.abspath(base + "_sky.exr")
            write_exr(path, env["map"]())
            s = dict(s, environment=dict(env, path=path))
        with open(base + ".json", "w") as f:
            json.dump(scenes.to_curtain(s, width, height, a.spp), f, indent=1)
        t0 = time.time()
        cmd = [a.curtain, "render", base + ".json", "--exr", base + "_curtain.exr", "-o",
               base + "_curtain.png", "--stats", base + "_stats.json", "--quiet"]
        if a.device:
            cmd += ["--device", a.device]
        subprocess.run(cmd, check=True)
        t1 = time.time()
        c = read_exr(base + "_curtain.exr")
        scene = mi.load_dict(scenes.to_mitsuba(s, width, height))
        m, var = whitted_mitsuba.render(scene, width, height, a.mitsuba_spp, s["maxDepth"], s["background"])
        t2 = time.time()
        write_exr(base + "_mitsuba.exr", m)
        write_png(base + "_mitsuba.png", m)
        write_png(base + "_diff.png", 10.0 * np.abs(c - m))
        r = compare(c, m, var, a.spp, a.mitsuba_spp)
        r.update({"curtain_seconds": t1 - t0, "mitsuba_seconds": t2 - t1, "curtain_spp": a.spp,
                  "mitsuba_spp": a.mitsuba_spp, "size": [width, height]})
        results[name] = r
        print(f"crosscheck {name}: {'PASS' if r['passed'] else 'FAIL'}  mean {r['mean_curtain']:.5f} vs "
              f"{r['mean_mitsuba']:.5f} ({100 * r['mean_difference_relative']:+.3f}%, tolerance "
              f"{r['mean_tolerance']:.2g}), |d| mean {r['mean_abs_difference']:.2e} p99 "
              f"{r['p99_abs_difference']:.2e} max {r['max_abs_difference']:.2e}, noise-free pixels "
              f"{r['noise_free_pixels']} (max |d| {r['noise_free_max_abs_difference']:.1e}), max |z| "
              f"{r['max_abs_z']:.2f} of {r['z_crit']:.2f} at {r['worst_pixel']} "
              f"{r['worst_values']}, outliers {r['outliers']}; "
              f"curtain {r['curtain_seconds']:.1f} s, mitsuba {r['mitsuba_seconds']:.1f} s", flush=True)
    # CTest runs one scene per process into one folder: merge with the scenes already reported.
    report_path = os.path.join(a.out, "report.json")
    merged = {}
    if os.path.exists(report_path):
        with open(report_path) as f:
            merged = json.load(f)
    merged.update(results)
    with open(report_path, "w") as f:
        json.dump(merged, f, indent=1)
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("# Curtain against Mitsuba 3 (Whitted integrator on its API, llvm_ad_rgb)\n\n")
        f.write("| scene | result | mean rel. diff | mean |d| | p99 |d| | max |d| | max |z| (bound) | outliers |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        for name, r in merged.items():
            f.write(f"| {name} | {'pass' if r['passed'] else 'FAIL'} | {100 * r['mean_difference_relative']:+.3f}% | "
                    f"{r['mean_abs_difference']:.2e} | {r['p99_abs_difference']:.2e} | {r['max_abs_difference']:.2e} | "
                    f"{r['max_abs_z']:.2f} ({r['z_crit']:.2f}) | {r['outliers']} |\n")
    return 0 if all(r["passed"] for r in results.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
