// libFuzzer target: OBJ files (and the MTL names they give) through loadScene.
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Obj
#include "fuzz_target.h"
