#!/usr/bin/env python3
"""Writes a .glb: an N x N grid of EXT_mesh_gpu_instancing instances of one UV sphere of about
T triangles (positions, normals, indices), under a directional light, for the instancing test and
benchmark (docs/instancing.md). Flattened, N=100 and T=80,000 is 8e8 triangles.

  tools/make_instance_grid.py OUT.glb [--grid N] [--triangles T]
"""
import argparse
import array
import json
import math
import struct


def sphere(triangles):
    # rings x segments quads, two triangles each, segments = 2 rings; the poles lose one each.
    rings = max(2, int(math.sqrt(triangles / 4.0)))
    segments = 2 * rings
    pos, nrm, idx = [], [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2.0 * math.pi * j / segments
            p = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            pos.append(p)
            nrm.append(p)
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            b = a + segments + 1
            if i > 0:
                idx += [a, b, a + 1]
            if i + 1 < rings:
                idx += [a + 1, b, b + 1]
    return pos, nrm, idx


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--grid", type=int, default=100)
    ap.add_argument("--triangles", type=int, default=80000)
    a = ap.parse_args()
    pos, nrm, idx = sphere(a.triangles)
    n = a.grid
    offsets = [(3.0 * (x - (n - 1) / 2.0), 0.0, 3.0 * (z - (n - 1) / 2.0))
               for z in range(n) for x in range(n)]
    def floats(vectors):
        return array.array("f", [c for v in vectors for c in v]).tobytes()  # little-endian hosts

    blobs = [floats(pos), floats(nrm), array.array("I", idx).tobytes(), floats(offsets)]
    views, data = [], b""
    for b in blobs:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(b)})
        data += b + b"\0" * (-len(b) % 4)
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "curtain tools/make_instance_grid.py"},
        "extensionsUsed": ["EXT_mesh_gpu_instancing", "KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "intensity": 3.0}]}},
        "buffers": [{"byteLength": len(data)}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(idx), "type": "SCALAR"},
            {"bufferView": 3, "componentType": 5126, "count": len(offsets), "type": "VEC3"}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1.0],
                                                "metallicFactor": 0.0, "roughnessFactor": 0.6}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "material": 0}]}],
        "nodes": [
            {"mesh": 0, "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 3}}}},
            {"rotation": [-0.3826834, 0.0, 0.0, 0.9238795],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"camera": 0, "translation": [0.0, 0.45 * 3 * n, 0.62 * 3 * n],
             "rotation": [-0.3420201, 0.0, 0.0, 0.9396926]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        "scenes": [{"nodes": [0, 1, 2]}],
        "scene": 0,
    }
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    glb = struct.pack("<3I", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(data))
    glb += struct.pack("<2I", len(js), 0x4E4F534A) + js
    glb += struct.pack("<2I", len(data), 0x004E4942) + data
    with open(a.out, "wb") as f:
        f.write(glb)
    print("%s: %d instances of %d triangles (%d flattened)" %
          (a.out, len(offsets), len(idx) // 3, len(offsets) * (len(idx) // 3)))


if __name__ == "__main__":
    main()
