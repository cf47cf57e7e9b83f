// Area lights of the Curtain JSON format (scenes/FORMAT.md, docs/distribution.md "Area lights"):
// rectangle, disk and sphere, each emitting a constant radiance from one side. The light itself is
// only sampled for direct light, never hit by camera or secondary rays; "visible": true also adds
// the emitting surface as geometry so that it is seen (and mirrored). That surface is flagged
// Mesh::lightSurface, so appendEmissiveTriangleLights does not make it a second, triangle light.
#pragma once

#include <string>

#include "../error.h"
#include "../scene.h"
#include "json_fields.h"

namespace curtain {

// One entry of "lights" and whether its emitting surface is also geometry (area lights only).
struct JsonLight {
  Light light{};
  bool visible = false;
};

// True for "rectangle", "disk" and "sphere".
bool isAreaLightType(const std::string& type);

// Reads an area light whose "type" (already checked) is `type`.
Result<JsonLight> parseJsonAreaLight(const JsonNode& node, const std::string& type);

// Segments of the triangle fan that shows a visible disk light (the fan's area is 99.8% of the
// disk's; the light itself samples the exact disk).
inline constexpr uint32_t kDiskLightSegments = 64;

// How far behind the emitting face of a visible rectangle or disk its black back lies, relative to
// the light's size: far enough that the closest hit from the front is always the emitting face,
// close enough to look like one lamp (shadow rays stop 1e-4 of their length short of the face).
inline constexpr float kLightBackOffset = 1e-3f;
// How much larger the back face is (2%: a 1% dark rim each side, seen from the front), so that it
// hides the emitting face from behind at every view more than about 6 degrees off its plane.
inline constexpr float kLightBackMargin = 0.02f;

// Adds the emitting surface of area light `light` to `scene`: a material named `name` that only
// emits the light's radiance, and two triangles (rectangle), a fan (disk) or an analytic sphere,
// the triangles wound so that their geometric normal is the light's emitting side. A rectangle or
// disk also gets a black back face ("<name> back", its own black material) just behind it, so
// that it looks one-sided, as it lights.
void appendLightSurface(Scene& scene, const Light& light, const std::string& name);

}  // namespace curtain
