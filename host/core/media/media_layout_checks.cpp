// Pins the shared Medium record (shaders/shared/media.h) to the scalar block layout the GLSL side
// reads.
#include <cstddef>

#include "../../../shaders/shared/media.h"

namespace curtain::gpu {

static_assert(sizeof(Medium) == 48);
static_assert(offsetof(Medium, phase) == 12);
static_assert(offsetof(Medium, sigmaS) == 16);
static_assert(offsetof(Medium, g) == 28);
static_assert(offsetof(Medium, center) == 32);
static_assert(offsetof(Medium, radius) == 44);

}  // namespace curtain::gpu
