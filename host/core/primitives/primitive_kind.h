// One primitive kind as the host sees it: everything the flattener (core/gpu_geometry.h), the BVH
// builder (core/bvh.h) and its statistics need, as one table entry per gpu::PRIM_* kind, each
// kind's functions in its own file here (triangle_primitive.cpp, sphere_, cone_,
// heightfield_primitive.cpp). Adding a kind: docs/architecture.md.
#pragma once

#include <cstdint>
#include <span>

#include "core/gpu_geometry.h"

namespace curtain {

struct PrimitiveKindOps {
  uint32_t kind;     // gpu::PRIM_*; also its place in primitiveKinds()
  const char* name;  // singular, lower case: "triangle"
  // Appends the scene's primitives of this kind to g in the GPU's layout, numbered in the order
  // of docs/whitted.md ("Primitive references"); g's shutter is set before any kind runs.
  void (*flatten)(const Scene& scene, GpuGeometry& g);
  size_t (*count)(const GpuGeometry& g);
  // False for a primitive kept for numbering but never hit (a degenerate triangle): it stays out
  // of the tree.
  bool (*inTree)(const GpuGeometry& g, uint32_t index);
  // World-space bounds over the whole shutter, padded so that float rounding in the kind's GPU
  // test never reaches outside.
  Bounds3 (*bounds)(const GpuGeometry& g, uint32_t index);
  // Surface area (the BVH's occlusion priority: by Cauchy's formula a random line that meets a
  // box meets a convex body inside it with probability area(body) / area(box)); INFINITY for a
  // kind assumed to stop every ray that enters its box.
  double (*area)(const GpuGeometry& g, uint32_t index);
  // Spatial splits (core/bvh.cpp): whether the builder may cut this primitive, and the bounds of
  // its part between the planes lo and hi on `axis` (not yet cut to its current box: the builder
  // does that). `exact`: computed in double and rounded outward, for the references a split
  // makes; else in float, for the binning that only estimates their cost. Null when never cut.
  bool (*splittable)(const GpuGeometry& g, uint32_t index);
  Bounds3 (*clip)(const GpuGeometry& g, uint32_t index, int axis, float lo, float hi, bool exact);
};

// Every kind, indexed by gpu::PRIM_*.
std::span<const PrimitiveKindOps> primitiveKinds();
// The kind of a primitive reference ((kind << PRIM_KIND_SHIFT) | index).
const PrimitiveKindOps& primitiveKindOf(uint32_t primRef);

// Each kind's entry (its own file).
const PrimitiveKindOps& trianglePrimitive();
const PrimitiveKindOps& spherePrimitive();
const PrimitiveKindOps& conePrimitive();
const PrimitiveKindOps& heightfieldPrimitive();
const PrimitiveKindOps& instancePrimitive();

// Appends mesh `mesh`'s triangles in its own space (the identity transform) to g, with normals and
// attributes exactly as the flattener makes them for the scene (instance_primitive.cpp).
void appendObjectMesh(const Scene& scene, uint32_t mesh, GpuGeometry& g);

}  // namespace curtain
