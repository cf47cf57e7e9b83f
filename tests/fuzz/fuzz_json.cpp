// libFuzzer target: Curtain JSON scenes through loadScene.
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Json
#include "fuzz_target.h"
