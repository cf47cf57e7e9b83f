// libFuzzer target: height maps (PGM P2/P5, 16-bit PNG) through loadHeightMap.
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Heightfield
#include "fuzz_target.h"
