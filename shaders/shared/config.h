// Tunables read by both the host and the shaders. Change them here only.
#ifndef CURTAIN_SHARED_CONFIG_H
#define CURTAIN_SHARED_CONFIG_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED

// Trace kernel workgroup (pixels): 8x8 keeps a tile coherent on GPUs, and trace.comp orders a
// group's pixels along an 8x8 Morton curve.
CURTAIN_CONST(uint, TRACE_GROUP_X, 8u);
CURTAIN_CONST(uint, TRACE_GROUP_Y, 8u);
// 1D test and utility kernels.
CURTAIN_CONST(uint, LINEAR_GROUP_SIZE, 64u);

// Fixed-size BVH traversal stack. The builder refuses trees deeper than this (a tree of depth D
// needs at most D entries on the stack, since the near child is visited without pushing).
CURTAIN_CONST(uint, BVH_STACK_SIZE, 64u);
CURTAIN_CONST(uint, BVH_MAX_DEPTH, 63u);
// Largest primitive count in one BVH leaf.
CURTAIN_CONST(uint, BVH_MAX_LEAF_SIZE, 8u);
// The traversal carries a node as one word (lib/bvh.glsl): primCount in the top 4 bits (it is at
// most BVH_MAX_LEAF_SIZE), leftOrFirst below; the builder refuses trees whose node or primitive
// reference indices reach BVH_PACKED_FIRST_MASK.
CURTAIN_CONST(uint, BVH_PACKED_COUNT_SHIFT, 28u);
CURTAIN_CONST(uint, BVH_PACKED_FIRST_MASK, 0x0FFFFFFFu);
// An unused child slot of a 4-wide node (core/bvh_wide.h): count bits 15 with every index bit set,
// a word no leaf has (indices stay below BVH_PACKED_FIRST_MASK).
CURTAIN_CONST(uint, BVH_WIDE_EMPTY, 0xFFFFFFFFu);

// The ray-tree depth can be set up to this (--max-depth). The pending-ray stack needs at most
// depth + 1 entries: each popped ray pushes at most two (reflected, refracted).
CURTAIN_CONST(uint, MAX_RAY_DEPTH_LIMIT, 128u);
CURTAIN_CONST(uint, DEFAULT_MAX_DEPTH, 8u);
// A pending ray whose weight (max channel) falls below this contributes less than 1/1024 of the
// light that reaches it and is dropped (Whitted's adaptive tree depth).
CURTAIN_CONST(float, DEFAULT_MIN_CONTRIBUTION, 1.0f / 1024.0f);

// Length of the host-made per-dimension sample tables (sample index modulo this).
CURTAIN_CONST(uint, SAMPLE_TABLE_SIZE, 4096u);

// Test-only fault injection (tests/support/fault_injection.h, issue 17): RenderOptions::testFault
// sets specialisation constant 3 of the trace kernel to one of these; the default, none, leaves
// every faulted branch a constant false that the driver's compiler removes.
CURTAIN_CONST(uint, TEST_FAULT_NONE, 0u);
CURTAIN_CONST(uint, TEST_FAULT_POINT_LIGHT_UNSHADOWED, 1u);  // point lights trace no shadow ray
CURTAIN_CONST(uint, TEST_FAULT_AREA_LIGHT_PDF, 2u);          // area-light sample pdf 5% too high
CURTAIN_CONST(uint, TEST_FAULT_REFRACTION_TILT, 3u);         // refracted rays turned by 1e-3 rad
#ifndef __cplusplus
layout(constant_id = 3) const uint TEST_FAULT = TEST_FAULT_NONE;
#endif

CURTAIN_END_SHARED
#endif
