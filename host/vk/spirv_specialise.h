// Specialisation of a kernel's SPIR-V on the host, before the driver sees it: the specialisation
// constants are frozen to their values, the expressions on them folded, and the branches and
// functions they make unreachable removed (SPIRV-Tools' dead-branch, dead-function and
// aggressive dead-code passes, repeated until the module stops shrinking). Nothing that runs is
// rewritten: no inlining, no arithmetic folding, so the kernel computes the same bits.
// Why: Mesa's lavapipe inlines every function before it removes dead code, so a variant that
// leaves most features out still paid, at pipeline creation, for the whole uber-kernel
// (bench/kernel_creation.md has the figures).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"

namespace curtain::vk {

// `values[i]` is the value of the constant with SpecId i (32-bit, as in VkSpecializationInfo);
// ids the module does not declare are ignored. `name` is for the error message only.
Result<std::vector<uint32_t>> specialiseSpirv(const std::string& name,
                                              std::span<const uint32_t> spirv,
                                              std::span<const uint32_t> values);

}  // namespace curtain::vk
