// libFuzzer target: .gltf and .glb files through loadScene (tinygltf and the glTF importer).
#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::Gltf
#include "fuzz_target.h"
