// Height fields traced directly, never as 2n^2 triangles (the seed lecture's "Ray-Tracing Height
// Fields"). The ray, projected onto the xz base plane, walks the cells it crosses in order
// with a 2D DDA (Amanatides & Woo 1987, "A Fast Voxel Traversal Algorithm for Ray Tracing"); each
// cell's surface is the bilinear patch through its four corner heights, which the ray meets where
// a quadratic in t vanishes. A min-max quadtree (the "maximum mipmap" of Tevs, Ihrke & Seidel 2008,
// "Maximum Mipmaps for Fast, Accurate, and Scalable Dynamic Height Field Rendering", with minima
// too so that rays from below skip as well) lets the walk step over whole 2^k x 2^k blocks whose
// height range the ray's segment over the block does not reach, so a ray costs about log n block
// visits where the plain walk costs n cells.
//
// Grid space: x and z in cell units from sample (0, 0), y in world units. Scaling each axis
// separately keeps the ray parameter t, so t is a world distance throughout.
#ifndef CURTAIN_LIB_HEIGHTFIELD_GLSL
#define CURTAIN_LIB_HEIGHTFIELD_GLSL
#include "lib/hit.glsl"
#include "lib/ray_box.glsl"
#include "lib/scene_buffers.glsl"

// Corner heights of cell (ix, iz): (h00, h10, h01, h11), h10 at (ix + 1, iz).
vec4 heightfieldCorners(Heightfield f, int ix, int iz) {
  uint i = f.heightOffset + uint(iz) * f.width + uint(ix);
  return vec4(heightfieldHeights[i], heightfieldHeights[i + 1u], heightfieldHeights[i + f.width],
              heightfieldHeights[i + f.width + 1u]);
}

// The ray (u0 + s du, y0 + s dy, v0 + s dv) in cell-local coordinates against the bilinear patch
// y = h00 + (h10 - h00) u + (h01 - h00) v + (h00 - h10 - h01 + h11) u v: the smallest root s of
// A s^2 + B s + C in [sLo, sHi]. The roots are taken as q / A and C / q with
// q = -(B + sign(B) sqrt(B^2 - 4AC)) / 2 (no cancellation; Press et al., Numerical Recipes §5.6):
// when the cell is planar along the ray (A -> 0, e.g. a flat cell) C / q tends to the linear root
// -C / B and q / A leaves every range, so the degenerate case needs no threshold.
bool heightfieldPatch(vec4 h, float u0, float v0, float y0, vec3 d, float sLo, float sHi,
                      out float s) {
  s = 0.0;
  float b = h.y - h.x, c = h.z - h.x, e = h.x - h.y - h.z + h.w;
  float qa = e * d.x * d.z;
  float qb = b * d.x + c * d.z + e * (u0 * d.z + v0 * d.x) - d.y;
  float qc = h.x + b * u0 + c * v0 + e * u0 * v0 - y0;
  float disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return false;
  float q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
  // q = 0: B = 0 and AC = 0; a double root at 0 when A != 0 (C = 0), else a ray inside a flat
  // cell's plane or parallel to it, which does not cross the surface.
  if (q == 0.0) {
    if (qa == 0.0) return false;
    s = 0.0;
    return sLo <= 0.0 && 0.0 <= sHi;
  }
  float r0 = qc / q;
  float r1 = qa != 0.0 ? q / qa : INFINITY;
  float lo = min(r0, r1), hi = max(r0, r1);
  if (lo >= sLo && lo <= sHi) { s = lo; return true; }
  if (hi >= sLo && hi <= sHi) { s = hi; return true; }
  return false;
}

// Closest hit with 0 < t < tMax on height field `index`; `cell` is the hit cell.
bool intersectHeightfield(vec3 org, vec3 dir, uint index, float tMax, out float tHit, out ivec2 cell) {
  tHit = 0.0;
  cell = ivec2(0);
  Heightfield f = heightfields[index];
  int cellsX = int(f.width) - 1, cellsZ = int(f.height) - 1;
  vec3 o = vec3((org.x - f.origin.x) / f.cellSize.x, org.y, (org.z - f.origin.z) / f.cellSize.y);
  vec3 d = vec3(dir.x / f.cellSize.x, dir.y, dir.z / f.cellSize.y);
  // The part of the ray inside the field's box (lib/ray_box.glsl's slab test, which keeps a ray
  // lying in one of the box's planes, e.g. along the field's max-x edge).
  SlabRay slab = slabRay(o, d);
  vec3 invD = slab.invDir;
  float t, tEnd;
  if (!slabInterval(slab, vec3(0.0, f.boundsMin.y, 0.0),
                    vec3(float(cellsX), f.boundsMax.y, float(cellsZ)), tMax, t, tEnd)) {
    return false;
  }

  // Level-0 cell of the walk's current point; the block at level k is (ix, iz) >> k. Stepping
  // moves this integer cell strictly forward (the crossed axis by one block, the other clamped to
  // the block just left), so rounding of the float position can neither stall nor skip the walk.
  int ix = clamp(int(floor(o.x + t * d.x)), 0, cellsX - 1);
  int iz = clamp(int(floor(o.z + t * d.z)), 0, cellsZ - 1);
  bool quadtree = (f.flags & HEIGHTFIELD_NO_QUADTREE) == 0u;
  int top = quadtree ? int(f.levels) - 1 : 0;
  int level = top;
  // A fractional cell of slack on either side of a cell's segment: a root on a shared edge found
  // by neither neighbour through rounding would be a crack (the patches agree on the edge).
  float slack = 1e-4 / max(max(abs(d.x), abs(d.z)), 1e-30);
  uint maxSteps = uint(cellsX + cellsZ + 4) * uint(2 * top + 2);
  for (uint step = 0u; step < maxSteps; ++step) {
    int size = 1 << level;
    int x0 = (ix >> level) << level, z0 = (iz >> level) << level;
    int x1 = min(x0 + size, cellsX), z1 = min(z0 + size, cellsZ);
    float txExit = d.x > 0.0 ? (float(x1) - o.x) * invD.x
                             : (d.x < 0.0 ? (float(x0) - o.x) * invD.x : INFINITY);
    float tzExit = d.z > 0.0 ? (float(z1) - o.z) * invD.z
                             : (d.z < 0.0 ? (float(z0) - o.z) * invD.z : INFINITY);
    float tExit = max(min(min(txExit, tzExit), tEnd), t);
    bool test = true;
    if (quadtree) {
      uint levelWidth = uint((cellsX + size - 1) >> level);
      vec2 range = heightfieldMinMax[heightfields[index].levelOffset[level] +
                                     uint(z0 >> level) * levelWidth + uint(x0 >> level)];
      float ya = o.y + t * d.y, yb = o.y + tExit * d.y;
      // Padded by a few ulps of the values compared: skipping is only ever conservative.
      float pad = 4e-7 * (abs(ya) + abs(yb) + abs(range.x) + abs(range.y)) + 1e-30;
      test = min(ya, yb) <= range.y + pad && max(ya, yb) >= range.x - pad;
      if (test && level > 0) {
        --level;
        continue;
      }
    }
    if (test) {
      vec4 h = heightfieldCorners(f, ix, iz);
      float s;
      float u0 = (o.x - float(ix)) + t * d.x, v0 = (o.z - float(iz)) + t * d.z;
      if (heightfieldPatch(h, u0, v0, o.y + t * d.y, d, -slack, tExit - t + slack, s)) {
        float th = t + s;
        if (th > 0.0 && th < tMax) {
          tHit = th;
          cell = ivec2(ix, iz);
          return true;
        }
      }
    }
    if (tExit >= tEnd) return false;
    if (txExit <= tzExit) {
      ix = d.x > 0.0 ? x1 : x0 - 1;
      iz = clamp(int(floor(o.z + tExit * d.z)), z0, z1 - 1);
    } else {
      iz = d.z > 0.0 ? z1 : z0 - 1;
      ix = clamp(int(floor(o.x + tExit * d.x)), x0, x1 - 1);
    }
    if (ix < 0 || ix >= cellsX || iz < 0 || iz >= cellsZ) return false;
    t = tExit;
    // Back up one level after each step: the next block's parent is likely empty too.
    level = min(level + 1, top);
  }
  return false;
}

// The surface at a hit on cell `cell`: the point's height re-evaluated on the patch (its error is
// then that of the heights, which the origin offset is scaled for) and the upward unit normal
// (-dy/dx, 1, -dy/dz) from the bilinear surface's partial derivatives.
void heightfieldSurface(uint index, vec3 org, vec3 dir, float t, ivec2 cell, out vec3 position,
                        out vec3 normal, out uint material) {
  Heightfield f = heightfields[index];
  vec3 p = org + t * dir;
  float u = clamp((p.x - f.origin.x) / f.cellSize.x - float(cell.x), 0.0, 1.0);
  float v = clamp((p.z - f.origin.z) / f.cellSize.y - float(cell.y), 0.0, 1.0);
  vec4 h = heightfieldCorners(f, cell.x, cell.y);
  float b = h.y - h.x, c = h.z - h.x, e = h.x - h.y - h.z + h.w;
  p.y = h.x + b * u + c * v + e * u * v;
  position = p;
  normal = normalize(vec3(-(b + e * v) / f.cellSize.x, 1.0, -(c + e * u) / f.cellSize.y));
  material = f.material;
}

// heightfieldSurface as the shading reads it: x and z of the point are the root's (rootPointError).
SurfaceHit heightfieldSurfaceHit(uint index, vec3 org, vec3 dir, float t, ivec2 cell) {
  SurfaceHit s = noSurface();
  heightfieldSurface(index, org, dir, t, cell, s.position, s.geometricNormal, s.material);
  s.shadingNormal = s.geometricNormal;
  s.positionError = rootPointError(org, dir, t);
  return s;
}
#endif
