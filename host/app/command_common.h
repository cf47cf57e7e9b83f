// What every `curtain` command does the same way: report an error, load the scene (or the
// built-in one) and print its warnings, derive the render options from the command line and the
// scene, open the Vulkan device, and turn validation messages into a failure.
#pragma once

#include <cstdint>
#include <memory>

#include "app/cli_args.h"
#include "core/error.h"
#include "core/scene.h"
#include "render/renderer.h"
#include "vk/context.h"

namespace curtain {

// Prints "curtain: error: <message>" once and returns the process's exit status (1).
int fail(const Error& e);

// The scene named on the command line (its warnings printed), or the built-in default scene, with
// the environment the command line asks for (--env FILE|none, --env-intensity, --env-rotation);
// a scene with no light of any kind gets the default sky (applyDefaultEnvironment), with a note.
// --time T (or --frame N --fps F) loads it at that instant (SceneLoadOptions::time).
[[nodiscard]] Result<Scene> loadCommandScene(const CliOptions& o);

// The scene's settings overridden by the command line; the image size is checked (an Error
// names --size).
[[nodiscard]] Result<RenderOptions> renderOptionsFor(const CliOptions& o, const Scene& scene);

// The device options the command line asks for (--device, --validation); a window adds its
// extensions and surface.
vk::ContextOptions deviceOptions(const CliOptions& o);

// 0, or fail()'s status when the run produced Vulkan validation messages.
int validationStatus(uint64_t messages);

}  // namespace curtain
