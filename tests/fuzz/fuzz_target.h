// The body of every libFuzzer target: `#define CURTAIN_FUZZ_TARGET curtain::fuzz::Target::X`
// and include this (tests/fuzz/fuzz_<x>.cpp). See fuzz_feed.h for what one input does.
#pragma once

#include "fuzz_feed.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  curtain::fuzz::limitHostMemory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  curtain::fuzz::feed(CURTAIN_FUZZ_TARGET, data, size);
  return 0;
}
