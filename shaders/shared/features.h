// Feature bits: what a scene uses (host/core/feature_set.h computes them from the Scene). The trace
// kernel takes the mask as a specialisation constant, so the driver's compiler removes every code
// path the scene does not need; FEATURE_ALL is the full ("uber") variant.
#ifndef CURTAIN_SHARED_FEATURES_H
#define CURTAIN_SHARED_FEATURES_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED
CURTAIN_CONST(uint, FEATURE_TRIANGLES, 1u << 0);
CURTAIN_CONST(uint, FEATURE_SHADING_NORMALS, 1u << 1);
CURTAIN_CONST(uint, FEATURE_SPHERES, 1u << 2);
CURTAIN_CONST(uint, FEATURE_CONES, 1u << 3);
CURTAIN_CONST(uint, FEATURE_REFLECTION, 1u << 4);     // secondary reflected rays
CURTAIN_CONST(uint, FEATURE_REFRACTION, 1u << 5);     // secondary refracted rays
CURTAIN_CONST(uint, FEATURE_ABSORPTION, 1u << 6);     // Beer-Lambert inside volumes
CURTAIN_CONST(uint, FEATURE_FRESNEL, 1u << 7);        // exact dielectric Fresnel weights
CURTAIN_CONST(uint, FEATURE_SCHLICK, 1u << 8);        // Schlick conductor weights
CURTAIN_CONST(uint, FEATURE_THIN_WALLED, 1u << 9);
CURTAIN_CONST(uint, FEATURE_EMISSION, 1u << 10);
CURTAIN_CONST(uint, FEATURE_NORMALIZED_BRDF, 1u << 11);
CURTAIN_CONST(uint, FEATURE_CLASSIC_BRDF, 1u << 12);
CURTAIN_CONST(uint, FEATURE_POINT_LIGHTS, 1u << 13);
CURTAIN_CONST(uint, FEATURE_SPOT_LIGHTS, 1u << 14);
CURTAIN_CONST(uint, FEATURE_DIRECTIONAL_LIGHTS, 1u << 15);
CURTAIN_CONST(uint, FEATURE_AREA_LIGHTS, 1u << 16);
CURTAIN_CONST(uint, FEATURE_GLOSSY, 1u << 17);
CURTAIN_CONST(uint, FEATURE_DEPTH_OF_FIELD, 1u << 18);
CURTAIN_CONST(uint, FEATURE_MOTION_BLUR, 1u << 19);
CURTAIN_CONST(uint, FEATURE_AMBIENT, 1u << 20);
CURTAIN_CONST(uint, FEATURE_HEIGHTFIELDS, 1u << 21);
CURTAIN_CONST(uint, FEATURE_CAMERA_FISHEYE, 1u << 22);
CURTAIN_CONST(uint, FEATURE_CAMERA_PANORAMA, 1u << 23);  // equirectangular
CURTAIN_CONST(uint, FEATURE_CAMERA_DOME, 1u << 24);
CURTAIN_CONST(uint, FEATURE_ENVIRONMENT, 1u << 25);  // light from outside (shared/environment.h)
CURTAIN_CONST(uint, FEATURE_GLTF_BRDF, 1u << 26);    // MATERIAL_GLTF materials
CURTAIN_CONST(uint, FEATURE_TEXTURES, 1u << 27);     // textures and vertex colours (shared/textures.h)
// glTF alphaMode MASK: the traversal skips triangle hits whose coverage is below the cutoff.
CURTAIN_CONST(uint, FEATURE_ALPHA_MASK, 1u << 28);
// Two-level BVH: meshes placed more than once are traced in their own space (shared/gpu_types.h
// Instance, docs/instancing.md).
CURTAIN_CONST(uint, FEATURE_INSTANCES, 1u << 29);
// Hero-wavelength spectral transport (dispersion, wavelength-dependent media; docs/spectral.md).
CURTAIN_CONST(uint, FEATURE_SPECTRAL, 1u << 30);
// Participating media: single scattering and transmittance in homogeneous media (docs/media.md).
CURTAIN_CONST(uint, FEATURE_MEDIA, 1u << 31);
CURTAIN_CONST(uint, FEATURE_COUNT, 32u);
CURTAIN_CONST(uint, FEATURE_ALL, 0xFFFFFFFFu);
CURTAIN_END_SHARED
#endif
