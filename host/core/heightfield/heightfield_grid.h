// The height-field model downstream of the importers: validity, world bounds, and the GPU form of
// a HeightfieldDesc (scene.h): world heights in float and the min-max quadtree that the trace
// kernel's walk skips empty space with (shaders/lib/heightfield.glsl, shaders/shared/gpu_types.h
// "Heightfield").
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../error.h"
#include "../scene.h"

namespace curtain {

// A grid of heights as a loader or generator makes it, before placement in a scene.
struct HeightSamples {
  uint32_t width = 0;          // samples along x
  uint32_t height = 0;         // samples along z
  std::vector<float> heights;  // row-major, heights[z * width + x]
};

// Largest side in samples: the quadtree has at most HEIGHTFIELD_MAX_LEVELS levels.
inline constexpr uint32_t kMaxHeightfieldSide = (1u << (gpu::HEIGHTFIELD_MAX_LEVELS - 1)) + 1;

// At least 2 x 2 samples, at most kMaxHeightfieldSide per side, heights.size() == width * height,
// every height, the origin and the scale finite (a scale of 0 flattens the field), both extents
// > 0, material < materialCount. Messages: "<where>: <what>".
Status validateHeightfield(const HeightfieldDesc& h, size_t materialCount, const std::string& where);

// World height of sample (x, z) in double: origin.y + heightScale * heights[z * width + x].
double heightfieldSampleY(const HeightfieldDesc& h, uint32_t x, uint32_t z);

// World bounds of the whole field (x and z from the extent, y over every sample).
Bounds3 heightfieldBounds(const HeightfieldDesc& h);

// The min-max quadtree of a grid of cellsX x cellsZ cells whose corner heights are `heights`
// (cellsX + 1 samples per row): level 0 holds each cell's (min, max) over its four corners,
// level k + 1 the (min, max) over each 2 x 2 group of level-k blocks (a partial group at the
// right or far edge over the blocks it has), until one block covers the grid. levelOffset[k] is
// level k's first entry; level k is ceil(cellsX / 2^k) wide.
struct MinMaxQuadtree {
  std::vector<glm::vec2> ranges;
  std::vector<uint32_t> levelOffset;
  uint32_t levelWidth(uint32_t level) const { return (cellsX + (1u << level) - 1) >> level; }
  uint32_t levelHeight(uint32_t level) const { return (cellsZ + (1u << level) - 1) >> level; }
  uint32_t cellsX = 0, cellsZ = 0;
};
MinMaxQuadtree buildMinMaxQuadtree(const std::vector<float>& heights, uint32_t cellsX, uint32_t cellsZ);

// Appends field `h` to the GPU arrays: its heights (float), its quadtree and its header, every
// position and height relative to worldOrigin (render/gpu_scene.h). Each height is taken from
// origin.y + heightScale * sample in double and rounded to float once, after the subtraction, so
// that a field far from the origin keeps float precision near worldOrigin.
void appendGpuHeightfield(const HeightfieldDesc& h, std::vector<gpu::Heightfield>& fields,
                          std::vector<float>& heights, std::vector<glm::vec2>& minMax,
                          const glm::dvec3& worldOrigin = glm::dvec3(0.0));

}  // namespace curtain
