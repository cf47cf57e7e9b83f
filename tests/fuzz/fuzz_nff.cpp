// libFuzzer target: NFF scenes through loadScene.
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Nff
#include "fuzz_target.h"
