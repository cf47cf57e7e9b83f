"""Scenes both Curtain and Mitsuba 3 can express, each written once here and translated to a
Curtain JSON scene (scenes/FORMAT.md) and a Mitsuba scene dict.

Only what means the same thing in both is used:
- "diffuse": Curtain's normalised Lambertian (`"normalized": true`, radiance kd/pi cos E), Mitsuba's
  `diffuse` wrapped in `twosided` (Curtain shades both sides of a surface, docs/whitted.md step 2);
- "mirror": Curtain `kr: 1` (a perfect mirror, no Fresnel), Mitsuba `conductor` with
  `material: none` (reflectance 1 at every angle);
- "dielectric": Curtain `kr: 1, kt: 1, fresnel: true` (exact unpolarised Fresnel), Mitsuba
  `dielectric` (the same Fresnel term; its radiance scaling by eta^2 on refraction cancels on every
  path that enters and leaves, the only paths a Whitted image has through glass);
- "point" lights: radiant intensity with inverse-square falloff in both;
- "rectangle" area lights: one-sided radiance, Curtain `visible: true` so that it is geometry in
  both (Mitsuba's emitter is always a shape that blocks rays). Kept out of the camera's view:
  Curtain shows a visible light's back as emitting, Mitsuba as black (FORMAT.md).
- quads (parallelograms: centre, full edges u and v) are two triangles in Curtain and Mitsuba's
  `rectangle` shape; spheres are analytic in both.
No ambient light; Curtain's minContribution is 0 so that both trace every branch to maxDepth.
"""

import json

SCENES = {}


def scene(fn):
    SCENES[fn.__name__] = fn()
    return fn


def _ground(size=8.0, material="ground", y=0.0):
    return {"center": [0.0, y, 0.0], "u": [size, 0.0, 0.0], "v": [0.0, 0.0, -size], "material": material}


def _checker(n=6, size=6.0, materials=("white", "red")):
    """A floor of n x n quads in two materials, so that mirrors and glass show a pattern."""
    quads = []
    s = size / n
    for i in range(n):
        for j in range(n):
            cx = -size / 2 + (i + 0.5) * s
            cz = -size / 2 + (j + 0.5) * s
            quads.append({"center": [cx, 0.0, cz], "u": [s, 0.0, 0.0], "v": [0.0, 0.0, -s],
                          "material": materials[(i + j) % 2]})
    return quads


@scene
def diffuse_point():
    return {
        "camera": {"position": [0.0, 2.0, 6.0], "lookAt": [0.0, 0.7, 0.0], "fov": 40.0},
        "background": [0.05, 0.06, 0.08],
        "maxDepth": 1,
        "materials": {"ground": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                      "red": {"type": "diffuse", "albedo": [0.8, 0.2, 0.15]},
                      "blue": {"type": "diffuse", "albedo": [0.15, 0.3, 0.8]}},
        "lights": [{"type": "point", "position": [2.0, 4.0, 3.0], "intensity": [30.0, 28.0, 25.0]},
                   {"type": "point", "position": [-3.0, 2.5, 1.0], "intensity": [4.0, 5.0, 8.0]}],
        "spheres": [{"center": [-0.8, 0.7, 0.0], "radius": 0.7, "material": "red"},
                    {"center": [1.0, 0.45, 0.6], "radius": 0.45, "material": "blue"}],
        "quads": [_ground()],
    }


@scene
def mirror():
    return {
        "camera": {"position": [0.0, 1.8, 6.0], "lookAt": [0.0, 0.8, 0.0], "fov": 40.0},
        "background": [0.2, 0.3, 0.5],
        "maxDepth": 6,
        "materials": {"white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                      "red": {"type": "diffuse", "albedo": [0.8, 0.15, 0.1]},
                      "green": {"type": "diffuse", "albedo": [0.2, 0.7, 0.2]},
                      "mirror": {"type": "mirror"}},
        "lights": [{"type": "point", "position": [3.0, 5.0, 4.0], "intensity": [60.0, 60.0, 55.0]}],
        "spheres": [{"center": [-0.6, 1.0, 0.0], "radius": 1.0, "material": "mirror"},
                    {"center": [1.3, 0.5, 0.8], "radius": 0.5, "material": "green"},
                    {"center": [0.9, 0.35, -1.2], "radius": 0.35, "material": "mirror"}],
        # A wall behind the camera, facing the scene, so that the mirrors show more than the sky.
        "quads": _checker() + [{"center": [0.0, 2.0, 8.0], "u": [-12.0, 0.0, 0.0], "v": [0.0, 4.0, 0.0],
                                "material": "red"}],
    }


@scene
def dielectric():
    return {
        "camera": {"position": [0.0, 1.6, 5.5], "lookAt": [0.0, 0.8, 0.0], "fov": 40.0},
        "background": [0.3, 0.35, 0.45],
        "maxDepth": 8,
        "materials": {"white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                      "red": {"type": "diffuse", "albedo": [0.8, 0.15, 0.1]},
                      "yellow": {"type": "diffuse", "albedo": [0.8, 0.7, 0.1]},
                      "glass": {"type": "dielectric", "ior": 1.5}},
        "lights": [{"type": "point", "position": [-2.0, 5.0, 4.0], "intensity": [50.0, 50.0, 50.0]}],
        "spheres": [{"center": [0.0, 0.9, 0.8], "radius": 0.9, "material": "glass"},
                    {"center": [-1.3, 0.5, -1.5], "radius": 0.5, "material": "yellow"}],
        "quads": _checker(materials=("white", "red")),
    }


@scene
def area_light():
    return {
        "camera": {"position": [0.0, 2.2, 6.5], "lookAt": [0.0, 0.6, 0.0], "fov": 38.0},
        "background": [0.02, 0.02, 0.03],
        "maxDepth": 3,
        "materials": {"ground": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                      "red": {"type": "diffuse", "albedo": [0.7, 0.15, 0.1]},
                      "mirror": {"type": "mirror"}},
        # Facing down (edgeU x edgeV = -y), above the top of the image.
        "lights": [{"type": "rectangle", "center": [0.0, 3.0, 0.0], "u": [1.5, 0.0, 0.0],
                    "v": [0.0, 0.0, 1.0], "radiance": [12.0, 11.0, 9.0]}],
        "spheres": [{"center": [-0.7, 0.6, 0.0], "radius": 0.6, "material": "red"},
                    {"center": [1.0, 0.5, 0.4], "radius": 0.5, "material": "mirror"}],
        "quads": [_ground()],
    }


@scene
def environment_constant():
    """Light from outside only (docs/environment.md): a constant sky lights diffuse spheres and a
    ground through their shadow rays, and a mirror sphere reflects it. Curtain's diffuse term
    under the sky is Mitsuba's emitter-sampled direct light from a `constant` emitter (its Phong
    highlight would see only scene lights; there is none here)."""
    return {
        "camera": {"position": [0.0, 1.6, 5.0], "lookAt": [0.0, 0.6, 0.0], "fov": 40.0},
        "background": [0.0, 0.0, 0.0],
        "environment": {"kind": "constant", "radiance": [0.6, 0.8, 1.0]},
        "maxDepth": 3,
        "materials": {"ground": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                      "clay": {"type": "diffuse", "albedo": [0.8, 0.45, 0.3]},
                      "mirror": {"type": "mirror"}},
        "lights": [],
        "spheres": [{"center": [-1.1, 0.6, 0.0], "radius": 0.6, "material": "clay"},
                    {"center": [0.3, 0.6, -0.4], "radius": 0.6, "material": "mirror"},
                    {"center": [1.4, 0.35, 0.6], "radius": 0.35, "material": "clay"}],
        "quads": [_ground()],
    }


def sky_map(width=1024, height=512):
    """A latitude-longitude map (rows top to bottom, shared/environment.h) that is not symmetric
    about any axis: a blue sky brightening towards the horizon, a brown ground, and a warm sun of
    radius 0.06 in uv at u = 0.25 (+X before rotation), v = 0.3. float64 (height, width, 3)."""
    import numpy as np
    v, u = np.meshgrid((np.arange(height) + 0.5) / height, (np.arange(width) + 0.5) / width,
                       indexing="ij")
    sky = np.stack([0.25 + 0.4 * v, 0.35 + 0.4 * v, 0.7 + 0.2 * v], axis=-1)
    ground = np.broadcast_to(np.array([0.25, 0.2, 0.15]), sky.shape)
    m = np.where((v < 0.5)[..., None], sky, ground).copy()
    sun = (u - 0.25) ** 2 + (v - 0.3) ** 2 < 0.06 ** 2
    m[sun] = [12.0, 10.0, 7.0]
    return m


@scene
def environment_map():
    """A map environment turned by 60 degrees about +Y (docs/environment.md): camera misses and the
    mirror sphere show the map, the diffuse spheres and ground are lit by its importance-sampled
    shadow rays. The sun sits off the axes, so a rotation of the wrong sign (or a mirrored u) moves
    it and its shadows to another side; this pins Curtain's rotation against Mitsuba's
    to_world = rotate(+Y, angle)."""
    return {
        "camera": {"position": [0.0, 1.6, 5.0], "lookAt": [0.0, 0.6, 0.0], "fov": 50.0},
        "background": [0.0, 0.0, 0.0],
        "environment": {"kind": "map", "map": sky_map, "rotation": 60.0},
        "maxDepth": 3,
        "materials": {"ground": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                      "clay": {"type": "diffuse", "albedo": [0.8, 0.45, 0.3]},
                      "mirror": {"type": "mirror"}},
        "lights": [],
        "spheres": [{"center": [-1.1, 0.6, 0.0], "radius": 0.6, "material": "clay"},
                    {"center": [0.3, 0.6, -0.4], "radius": 0.6, "material": "mirror"},
                    {"center": [1.4, 0.35, 0.6], "radius": 0.35, "material": "clay"}],
        "quads": [_ground()],
    }


def _curtain_environment(env):
    if env["kind"] == "constant":
        return {"kind": "constant", "radiance": env["radiance"]}
    # The map is written beside the scene file by crosscheck.py (env["path"]).
    import os
    return {"kind": "map", "file": os.path.basename(env["path"]), "rotation": env["rotation"]}


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _corners(q):
    c, u, v = q["center"], q["u"], q["v"]
    return [[c[k] + su * u[k] / 2 + sv * v[k] / 2 for k in range(3)]
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]


def to_curtain(s, width, height, spp):
    """The Curtain JSON scene (a dict; json.dumps it)."""
    mats = {}
    for name, m in s["materials"].items():
        if m["type"] == "diffuse":
            mats[name] = {"kd": m["albedo"], "normalized": True}
        elif m["type"] == "mirror":
            mats[name] = {"kr": 1.0, "normalized": True}
        elif m["type"] == "dielectric":
            mats[name] = {"kr": 1.0, "kt": 1.0, "ior": m["ior"], "fresnel": True, "normalized": True}
        else:
            raise ValueError(f"material {name}: unknown type {m['type']}")
    lights = []
    for l in s["lights"]:
        if l["type"] == "point":
            lights.append({"type": "point", "position": l["position"], "intensity": l["intensity"]})
        elif l["type"] == "rectangle":
            lights.append({"type": "rectangle", "position": l["center"], "edgeU": l["u"], "edgeV": l["v"],
                           "radiance": l["radiance"], "visible": True})
        else:
            raise ValueError(f"light type {l['type']}")
    meshes = []
    for i, q in enumerate(s.get("quads", [])):
        # Corners in the order that makes (p1 - p0) x (p2 - p0) = u x v, the quad's normal.
        meshes.append({"name": f"quad {i}", "material": q["material"], "positions": _corners(q),
                       "indices": [0, 1, 2, 0, 2, 3]})
    cam = s["camera"]
    return {
        "camera": {"position": cam["position"], "lookAt": cam["lookAt"], "up": cam.get("up", [0, 1, 0]),
                   "fov": cam["fov"]},
        "settings": {"width": width, "height": height, "spp": spp, "maxDepth": s["maxDepth"],
                     "minContribution": 0},
        "background": s["background"],
        "materials": mats,
        "lights": lights,
        "spheres": [{"center": sp["center"], "radius": sp["radius"], "material": sp["material"]}
                    for sp in s.get("spheres", [])],
        "meshes": meshes,
        **({"environment": _curtain_environment(s["environment"])} if "environment" in s else {}),
    }


def to_mitsuba(s, width, height):
    """The Mitsuba scene dict (mi.load_dict it with an llvm_* or scalar_* RGB variant set)."""
    import mitsuba as mi

    def rgb(v):
        return {"type": "rgb", "value": v}

    bsdfs = {}
    for name, m in s["materials"].items():
        if m["type"] == "diffuse":
            bsdfs[name] = {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": rgb(m["albedo"])}}
        elif m["type"] == "mirror":
            bsdfs[name] = {"type": "conductor", "material": "none"}
        elif m["type"] == "dielectric":
            bsdfs[name] = {"type": "dielectric", "int_ior": m["ior"], "ext_ior": 1.0}

    def quad_transform(c, u, v):
        n = _cross(u, v)
        ln = sum(x * x for x in n) ** 0.5
        n = [x / ln for x in n]
        # Mitsuba's rectangle is [-1, 1]^2 in z = 0 with normal +z: columns u/2, v/2, n, centre.
        return mi.ScalarTransform4f([[u[0] / 2, v[0] / 2, n[0], c[0]],
                                     [u[1] / 2, v[1] / 2, n[1], c[1]],
                                     [u[2] / 2, v[2] / 2, n[2], c[2]],
                                     [0, 0, 0, 1]])

    cam = s["camera"]
    d = {
        "type": "scene",
        "sensor": {
            "type": "perspective", "fov": cam["fov"], "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(origin=cam["position"], target=cam["lookAt"],
                                                       up=cam.get("up", [0, 1, 0])),
            "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                     "pixel_format": "rgb"},
            "sampler": {"type": "independent"},
        },
    }
    for name, b in bsdfs.items():
        d["bsdf_" + name] = dict(b, id=name)
    for i, sp in enumerate(s.get("spheres", [])):
        d[f"sphere_{i}"] = {"type": "sphere", "center": sp["center"], "radius": sp["radius"],
                            "bsdf": {"type": "ref", "id": sp["material"]}}
    for i, q in enumerate(s.get("quads", [])):
        d[f"quad_{i}"] = {"type": "rectangle", "to_world": quad_transform(q["center"], q["u"], q["v"]),
                          "bsdf": {"type": "ref", "id": q["material"]}}
    for i, l in enumerate(s["lights"]):
        if l["type"] == "point":
            d[f"light_{i}"] = {"type": "point", "position": l["position"], "intensity": rgb(l["intensity"])}
        else:
            # Black: Curtain's visible light surface only emits (its material has kd = 0).
            d[f"light_{i}"] = {"type": "rectangle", "to_world": quad_transform(l["center"], l["u"], l["v"]),
                               "bsdf": {"type": "diffuse", "reflectance": rgb([0.0, 0.0, 0.0])},
                               "emitter": {"type": "area", "radiance": rgb(l["radiance"])}}
    env = s.get("environment")
    if env and env["kind"] == "constant":
        d["environment"] = {"type": "constant", "radiance": rgb(env["radiance"])}
    elif env:
        d["environment"] = {"type": "envmap", "filename": env["path"],
                            "to_world": mi.ScalarTransform4f().rotate([0, 1, 0], env["rotation"])}
    return d


if __name__ == "__main__":
    for name, s in SCENES.items():
        print(name, json.dumps(to_curtain(s, 64, 48, 16))[:120], "...")
