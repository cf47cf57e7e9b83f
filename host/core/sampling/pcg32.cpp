#include "pcg32.h"

namespace curtain::sampling {

SampleTable randomPoints(uint32_t dims, uint32_t count, uint32_t seed) {
  SampleTable table = makeEmptyTable(dims, count);
  Pcg32 rng = makeRng(seed, 0x52414e44u);  // "RAND": a stream no other generator uses
  for (float& v : table.values) v = rng.nextFloat();
  return table;
}

}  // namespace curtain::sampling
