"""Media cross-check (docs/media.md): single scattering of a point light in an infinite
homogeneous medium (media_airlight.json), by Mitsuba 3's volumetric path tracer limited to one
scattering event (volpath, max_depth = 2: emitters seen directly, and one medium interaction with
emitter sampling), by Curtain (an EXR rendered from the same JSON), and by the closed form of Sun
et al. 2005 (as in tests/effects/test_media.cpp, F by adaptive quadrature) averaged over each
pixel on an 8 x 8 grid. Prints the mean and worst per-pixel relative differences.
  build/crosscheck-venv/bin/python tools/crosscheck/media_mitsuba.py CURTAIN.exr [SPP]
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import crosscheck  # noqa: E402  (sets the LLVM path and the variant)
import mitsuba as mi  # noqa: E402
import numpy as np  # noqa: E402

W, H, FOV = 16, 12, 57.29578
BETA, I0, LIGHT = 0.25, 10.0, np.array([0.0, 0.3, -2.5])


def airlight(d):
    dist = np.linalg.norm(LIGHT)
    cos_g = float(np.dot(LIGHT, d) / dist)
    g = math.acos(max(-1.0, min(1.0, cos_g)))
    h = dist * math.sin(g)
    u = BETA * h
    # F(u, pi/2) - F(u, g/2) by composite Simpson on 2000 panels (the integrand is smooth).
    a, b, n = g / 2, math.pi / 2, 2000
    xs = np.linspace(a, b, 2 * n + 1)
    with np.errstate(over="ignore"):
        f = np.where(xs >= math.pi / 2, 0.0, np.exp(-u * np.tan(np.minimum(xs, math.pi / 2 - 1e-15))))
    s = (b - a) / (6 * n) * (f[0:-1:2] + 4 * f[1::2] + f[2::2]).sum()
    return BETA * I0 * math.exp(-BETA * dist * cos_g) / (2 * math.pi * h) * s


def closed_form_image():
    t = math.tan(math.radians(FOV) / 2)
    img = np.zeros((H, W))
    for y in range(H):
        for x in range(W):
            acc = 0.0
            for j in range(8):
                for i in range(8):
                    nx = (2 * (x + (i + 0.5) / 8) / W - 1) * t * W / H
                    ny = (1 - 2 * (y + (j + 0.5) / 8) / H) * t
                    d = np.array([nx, ny, -1.0])
                    acc += airlight(d / np.linalg.norm(d))
            img[y, x] = acc / 64
    return img


def mitsuba_image(spp):
    scene = mi.load_dict({
        "type": "scene",
        "integrator": {"type": "volpath", "max_depth": 2},
        "sensor": {
            "type": "perspective", "fov": FOV, "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, 0], target=[0, 0, -1], up=[0, 1, 0]),
            "film": {"type": "hdrfilm", "width": W, "height": H, "rfilter": {"type": "box"}},
            "sampler": {"type": "independent", "sample_count": spp},
            "medium": {"type": "homogeneous", "albedo": 1.0, "sigma_t": BETA,
                       "phase": {"type": "isotropic"}},
        },
        "light": {"type": "point", "position": LIGHT.tolist(), "intensity": {"type": "rgb", "value": I0}},
        "ball": {"type": "sphere", "center": [0, -0.5, 30], "radius": 0.1,
                 "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": 0.0}}},
    })
    return np.array(mi.render(scene), dtype=np.float64)[:, :, 1]


def report(name, a, ref):
    rel = (a - ref) / ref
    print(f"[media-crosscheck] {name:28s} mean rel {rel.mean():+.2e}  worst |rel| {np.abs(rel).max():.2e}")


def main():
    spp = int(sys.argv[2]) if len(sys.argv) > 2 else 1024
    ref = closed_form_image()
    mit = mitsuba_image(spp)
    report(f"Mitsuba volpath vs closed", mit, ref)
    if len(sys.argv) > 1 and sys.argv[1]:
        cur = crosscheck.read_exr(sys.argv[1])[:, :, 1]
        report("Curtain vs closed form", cur, ref)
        report("Curtain vs Mitsuba", cur, mit)
        # Mitsuba's image may be mirrored in x relative to Curtain's; the light at x = 0 makes the
        # scene symmetric, so this only shows that both agree on orientation.
        report("Curtain vs Mitsuba (x-flip)", cur, mit[:, ::-1])


if __name__ == "__main__":
    main()
