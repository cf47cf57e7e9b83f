// Pins gpu::Environment's size and field offsets (shaders/shared/environment.h): the GLSL side
// reads it with the scalar block layout, embedded in the frame's uniform block.
#include <cstddef>

#include "../../../shaders/shared/environment.h"

namespace curtain::gpu {

static_assert(sizeof(vec3) == 12 && alignof(vec3) == 4, "glm::vec3 must be 12 bytes, 4-aligned");
static_assert(sizeof(Environment) == 32, "two 16-byte rows");
static_assert(offsetof(Environment, kind) == 0);
static_assert(offsetof(Environment, width) == 4);
static_assert(offsetof(Environment, height) == 8);
static_assert(offsetof(Environment, rotationRadians) == 12);
static_assert(offsetof(Environment, radiance) == 16, "a vec3 that starts a 16-byte row");
static_assert(offsetof(Environment, hiddenFromCamera) == 28);
static_assert(ENV_NONE == 0u && ENV_CONSTANT == 1u && ENV_MAP == 2u);

}  // namespace curtain::gpu
