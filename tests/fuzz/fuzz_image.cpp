// libFuzzer target: the image decoders: Radiance HDR and OpenEXR environment maps, PNG/JPEG glTF images.
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Image
#include "fuzz_target.h"
