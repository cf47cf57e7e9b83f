#include "primitive_kinds.h"

#include <array>

#include "../core/error.h"

namespace curtain::oracle {

std::span<const OracleKind> oracleKinds() {
  static const std::array<OracleKind, 4> kinds = [] {
    std::array<OracleKind, 4> k{oracleTriangles(), oracleSpheres(), oracleCones(),
                                oracleHeightfields()};
    for (uint32_t i = 0; i < k.size(); ++i) CURTAIN_CHECK_EQ(k[i].kind, i);
    return k;
  }();
  return kinds;
}

}  // namespace curtain::oracle
