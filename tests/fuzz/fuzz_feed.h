// One input of a fuzz target handed to the project's own loaders, shared by the libFuzzer
// targets (tests/fuzz/fuzz_*.cpp, built with -DCURTAIN_FUZZ=ON) and the replay test of the
// plain build (tests/import/test_fuzz_regressions.cpp), so that both feed bytes the same way.
//
// Scene formats go through loadScene (scene_loader.h), the whole importer as `curtain` runs it:
// the bytes are written to a file with the format's extension in a folder of this process's own
// (relative uris and mtllibs resolve there, and find nothing). Images go to the decoders from
// memory. Every call must return a Result, ok or not: a crash, an exception, a sanitizer report or
// a leak is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/environment/environment_map.h"
#include "core/heightfield/heightfield_files.h"
#include "core/import/gltf_textures.h"
#include "core/import/json_document.h"
#include "core/scene_loader.h"

namespace curtain::fuzz {

// The fuzz targets, by the name of their folder under tests/fuzz/regressions and dict/.
enum class Target { Gltf, Json, Nff, Obj, Heightfield, Image };

inline const char* targetName(Target t) {
  switch (t) {
    case Target::Gltf: return "gltf";
    case Target::Json: return "json";
    case Target::Nff: return "nff";
    case Target::Obj: return "obj";
    case Target::Heightfield: return "heightfield";
    case Target::Image: return "image";
  }
  return "?";
}

// A scratch folder of this process (under /dev/shm when there is one: no disk per input).
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    std::error_code ec;
    std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::filesystem::path f = base / ("curtain-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(f, ec);
    return f;
  }();
  return folder;
}

inline std::filesystem::path writeScratch(const char* extension, const uint8_t* data, size_t size) {
  std::filesystem::path path = scratchFolder() / (std::string("input") + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// Scenes are bounded by a small host-memory limit (scene_validation.h) so that a clean refusal,
// not the fuzzer's RSS limit, meets a file that would flatten into gigabytes.
inline void limitHostMemory() { setenv("CURTAIN_HOST_MEMORY_MB", "512", 1); }

// With CURTAIN_FUZZ_VERBOSE set, each outcome is printed (to see what the seeds reach).
template <typename T>
bool report(const Result<T>& r, const char* what) {
  if (std::getenv("CURTAIN_FUZZ_VERBOSE")) {
    std::fprintf(stderr, "%s: %s\n", what, r.ok() ? "ok" : r.error().message.c_str());
  }
  return r.ok();
}

// Loads or decodes one input; returns whether it was accepted (both outcomes are fine).
inline bool feed(Target target, const uint8_t* data, size_t size) {
  switch (target) {
    case Target::Gltf: {
      // One file name for both kinds: the importer tells .glb from .gltf by the magic.
      const bool glb = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
      return report(loadScene(writeScratch(glb ? ".glb" : ".gltf", data, size)), "gltf");
    }
    case Target::Json: return report(loadScene(writeScratch(".json", data, size)), "json");
    case Target::Nff: return report(loadScene(writeScratch(".nff", data, size)), "nff");
    case Target::Obj: return report(loadScene(writeScratch(".obj", data, size)), "obj");
    case Target::Heightfield: {
      // P2/P5 PGM by its magic, else PNG (stb_image's 16-bit path).
      const bool pgm = size >= 2 && data[0] == 'P' && (data[1] == '2' || data[1] == '5');
      return report(loadHeightMap(writeScratch(pgm ? ".pgm" : ".png", data, size)), "height map");
    }
    case Target::Image: {
      // Every decoder sees every input: each refuses what is not its format first.
      const std::vector<unsigned char> bytes(data, data + size);
      bool any = report(decodeEnvironmentMap(bytes, true, "input.exr"), "exr");
      any = report(decodeEnvironmentMap(bytes, false, "input.hdr"), "hdr") || any;
      tinygltf::Image image;
      GltfImageFailures failures;
      decodeGltfImage(&image, 0, nullptr, nullptr, 0, 0, bytes.empty() ? nullptr : bytes.data(),
                      int(size), &failures);
      const bool decoded = !image.image.empty();
      report(decoded ? Result<bool>(true) : Result<bool>(Error{failures.reasons[0]}), "png/jpeg");
      return any || decoded;
    }
  }
  return false;
}

}  // namespace curtain::fuzz
