// The one place where C++ and GLSL differ. Every other file in shaders/shared is written in the
// common subset of both languages and includes this first.
#ifndef CURTAIN_SHARED_BRIDGE_H
#define CURTAIN_SHARED_BRIDGE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace curtain::gpu {
using uint = std::uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
}  // namespace curtain::gpu
#define CURTAIN_BEGIN_SHARED namespace curtain::gpu {
#define CURTAIN_END_SHARED }
#define CURTAIN_CONST(type, name, value) inline constexpr type name = value
// A constant float table: CURTAIN_FLOAT_TABLE(NAME, n) v0, v1, ... CURTAIN_TABLE_END;
#define CURTAIN_FLOAT_TABLE(name, n) inline constexpr float name[n] = {
#define CURTAIN_TABLE_END }
#else
#define CURTAIN_BEGIN_SHARED
#define CURTAIN_END_SHARED
#define CURTAIN_CONST(type, name, value) const type name = value
#define CURTAIN_FLOAT_TABLE(name, n) const float name[n] = float[n](
#define CURTAIN_TABLE_END )
#endif

#endif
