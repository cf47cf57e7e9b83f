// Small scenes built in code, one per distribution effect of docs/distribution.md, for the GPU
// against oracle image tests and the convergence measurement. Few primitives each: the oracle is
// brute force.
#pragma once

#include <cstdint>

#include "core/scene.h"

namespace curtain::test {

// An area light of the given LIGHT_* shape (rectangle, disk or sphere) of radiance `radiance`,
// centred at `centre`; rectangle and disk face -Y.
Light makeAreaLight(uint32_t type, glm::vec3 centre, float size, glm::vec3 radiance);

// A 20-unit Lambertian floor (y = 0), a diffuse sphere floating above it and one area light of
// the given shape above both: a soft shadow under the sphere. Oblique pinhole camera.
Scene softShadowScene(uint32_t lightType);

// A rough metal floor (roughness 0.35) and a rough mirror sphere (0.6) reflecting two coloured
// diffuse spheres, lit by a point light and a rectangle light: glossy reflections at bounces 0
// and 1.
Scene glossyScene();

// Spheres at depths 3, 5 and 9 in front of a back wall, with the thin lens focused at 5.
Scene depthOfFieldScene();

// Two spheres and a box-shaped instance moving over the shutter [0.25, 1.25] above a floor, lit by
// a point light: their shadows move too (every ray of a sample uses its time).
Scene motionBlurScene();

// A bar turning a quarter turn about +Y (18 motion keys) and a sphere moving on an arc while it
// grows (9 keys of centre and radius), over the shutter [0.5, 1.5] above a lit floor.
Scene rotationBlurScene();

// A shiny UV-sphere mesh (24 x 48 quads; vertex normals when `smooth`) turning by `spin` radians
// about its own tilted axis over the shutter [0, 1] (keyed: segmentsForRotation), above a floor.
// A turning sphere occupies the same place at every time, so with normals carried by the motion
// its image is that of the sphere at rest (spin 0).
Scene spinningSphereScene(double spin, bool smooth);

// A ring of coloured spheres around the camera over a floor, for projections that see all around
// (fisheye 220 degrees, dome, equirectangular).
Scene allAroundScene(uint32_t projection);

// Meshes placed many times (docs/instancing.md): a smooth glass sphere mesh and a mirror box mesh,
// each under five transforms (identity, a rotation about a skew axis, a non-uniform scale, a
// mirroring scale and all three with a translation), over a diffuse floor (one instance, so it is
// flattened), lit by a point light and a white sky.
Scene instancedScene();

// Every effect at once: area light, glossy floor, thin lens and motion (all sample dimensions).
Scene everyEffectScene();

}  // namespace curtain::test
