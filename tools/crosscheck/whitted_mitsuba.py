"""Whitted's integrator (docs/whitted.md) on Mitsuba 3's Python API, for the cross-check.

Mitsuba's path tracer does not compute Whitted's image (a diffuse point there also gathers light
from diffuse surfaces seen through mirrors and glass), so this is a small integrator built only from
Mitsuba's own parts: its ray intersection (Scene.ray_intersect, ray_test), its emitters' direct
sampling (Emitter.sample_direction: I/d^2 for point lights, radiance A cos/d^2 for area lights),
its BSDF evaluation at smooth surfaces (BSDF.eval, which includes the cosine) and its BSDF
sampling at delta surfaces, one lobe at a time (a BSDFContext naming the component), so that the
ray tree branches into reflection and refraction with weights F and 1 - F exactly as Whitted's
does, instead of choosing one at random. Nothing here comes from Curtain's code.

The rules that make it the same function as Curtain's (docs/whitted.md):
- a miss returns the background (a constant, not a Mitsuba emitter, so it lights nothing), or
  the scene's environment emitter's radiance in the ray's direction when it has one (that
  emitter is then also sampled, like every light, at smooth surfaces: docs/environment.md);
- a hit adds its emission, then, at a smooth (non-delta) surface, every light once, shadowed by
  any surface (Mitsuba's ray_test treats glass as opaque, as Curtain's shadow rays do);
- at a delta surface, depth < maxDepth: the reflected and the transmitted rays, each with its
  BSDF weight; depth is 1 for camera rays.
Pixel values are box-filtered means over uniformly random positions in the pixel, like Curtain's.
"""

import drjit as dr
import mitsuba as mi
import numpy as np


def _gather(arr, idx):
    return dr.gather(type(arr), arr, idx)


def _join(a, b):
    """a followed by b (Dr.Jit arrays of one type)."""
    na, nb = dr.width(a), dr.width(b)
    out = dr.zeros(type(a), na + nb)
    dr.scatter(out, a, dr.arange(mi.UInt32, na))
    dr.scatter(out, b, na + dr.arange(mi.UInt32, nb))
    return out


def _trace(scene, emitters, ray, n, max_depth, background, seed):
    """Radiance of n camera rays. The ray tree is walked breadth first: every ray of one depth
    (camera rays, then all reflected and refracted rays of depth 2, ...) is one flat wavefront
    carrying its throughput (the product of the weights from the camera) and the camera sample it
    belongs to, so that its local radiance times the throughput is added to that sample. This is
    the same sum as the recursion of docs/whitted.md step 6, with kernels per depth instead of per
    branch (2^depth)."""
    acc = dr.zeros(mi.Color3f, n)
    owner = dr.arange(mi.UInt32, n)
    throughput = dr.full(mi.Color3f, 1.0, n)
    ctx = mi.BSDFContext()
    for depth in range(1, max_depth + 1):
        m = dr.width(owner)
        active = dr.full(mi.Bool, True, m)
        si = scene.ray_intersect(ray, active)
        hit = si.is_valid()
        env = scene.environment()
        sky = env.eval(si, ~hit) if env is not None else background
        L = dr.select(hit, mi.Color3f(0.0), sky)
        L += dr.select(hit, si.emitter(scene, hit).eval(si, hit), mi.Color3f(0.0))
        bsdf = si.bsdf(ray)
        flags = bsdf.flags()
        smooth = hit & mi.has_flag(flags, mi.BSDFFlags.Smooth)
        for k, emitter in enumerate(emitters):
            # Independent uniform light samples per (camera sample, depth, light).
            rng = mi.PCG32(m, seed * 0x9E3779B1 + depth * 7919 + k * 104729, owner)
            u = mi.Point2f(rng.next_float32(), rng.next_float32())
            ds, weight = emitter.sample_direction(si, u, smooth)
            lit = smooth & (ds.pdf > 0.0) & dr.any(weight > 0.0)
            lit &= ~scene.ray_test(si.spawn_ray_to(ds.p), lit)
            f = bsdf.eval(ctx, si, si.to_local(ds.d), lit)
            L += dr.select(lit, f * weight, mi.Color3f(0.0))
        dr.scatter_reduce(dr.ReduceOp.Add, acc, throughput * L, owner)
        if depth == max_depth:
            break
        delta = hit & mi.has_flag(flags, mi.BSDFFlags.Delta)
        children = []
        # Component 0 is the reflection of conductor and dielectric, 1 the dielectric's
        # transmission; a BSDF without that component returns pdf 0.
        for component in (0, 1):
            lobe = mi.BSDFContext(mi.TransportMode.Radiance, mi.BSDFFlags.All, component)
            bs, w = bsdf.sample(lobe, si, 0.5, mi.Point2f(0.5, 0.5), delta)
            follow = delta & (bs.pdf > 0.0) & dr.any(w > 0.0)
            idx = dr.compress(follow)
            if dr.width(idx) == 0:
                continue
            child = si.spawn_ray(si.to_world(bs.wo))
            children.append((mi.Point3f(_gather(child.o, idx)), mi.Vector3f(_gather(child.d, idx)),
                             _gather(throughput * w, idx), _gather(owner, idx)))
        if not children:
            break
        o, d, throughput, owner = children[0]
        for c in children[1:]:
            o, d, throughput, owner = _join(o, c[0]), _join(d, c[1]), _join(throughput, c[2]), _join(owner, c[3])
        ray = mi.Ray3f(o, d)
        dr.eval(ray, throughput, owner, acc)
    return acc


def render(scene, width, height, spp, max_depth, background, seed=0, spp_per_pass=16):
    """Per-pixel mean and per-sample variance (unbiased) of the radiance, float64 numpy arrays of
    shape (height, width, 3); y = 0 is the top row."""
    sensor = scene.sensors()[0]
    emitters = scene.emitters()
    pixels = width * height
    total = np.zeros((pixels, 3))
    total_sq = np.zeros((pixels, 3))
    bg = mi.Color3f(*background)
    done = 0
    while done < spp:
        k = min(spp_per_pass, spp - done)
        n = pixels * k
        sampler = mi.load_dict({"type": "independent"})
        sampler.seed(seed * 1000003 + done, n)
        idx = dr.arange(mi.UInt32, n)
        pixel = idx // k
        x = mi.Float(pixel % width)
        y = mi.Float(pixel // width)
        jitter = sampler.next_2d()
        pos = mi.Point2f((x + jitter.x) / width, (y + jitter.y) / height)
        ray, _ = sensor.sample_ray(0.0, 0.5, pos, mi.Point2f(0.5, 0.5))
        L = _trace(scene, emitters, ray, n, max_depth, bg, seed * 65537 + done)
        v = np.stack([np.array(L.x), np.array(L.y), np.array(L.z)], axis=-1).astype(np.float64)
        v = v.reshape(pixels, k, 3)
        total += v.sum(axis=1)
        total_sq += (v * v).sum(axis=1)
        done += k
    mean = total / spp
    var = np.maximum(total_sq / spp - mean * mean, 0.0) * spp / max(spp - 1, 1)
    return mean.reshape(height, width, 3), var.reshape(height, width, 3)
