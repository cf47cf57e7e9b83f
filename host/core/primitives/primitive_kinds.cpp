#include <array>
#include <functional>

#include "core/error.h"
#include "primitive_kind.h"

namespace curtain {

std::span<const PrimitiveKindOps> primitiveKinds() {
  static const std::array<PrimitiveKindOps, 5> kinds = [] {
    std::array<PrimitiveKindOps, 5> k{trianglePrimitive(), spherePrimitive(), conePrimitive(),
                                      heightfieldPrimitive(), instancePrimitive()};
    for (uint32_t i = 0; i < k.size(); ++i) CURTAIN_CHECK_EQ(k[i].kind, i);
    return k;
  }();
  return kinds;
}

const PrimitiveKindOps& primitiveKindOf(uint32_t primRef) {
  const uint32_t kind = primRef >> gpu::PRIM_KIND_SHIFT;
  CURTAIN_CHECK_LT(kind, primitiveKinds().size());
  return primitiveKinds()[kind];
}

}  // namespace curtain
