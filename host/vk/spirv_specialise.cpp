#include "spirv_specialise.h"

#include <spirv-tools/optimizer.hpp>

#include <unordered_map>

namespace curtain::vk {

Result<std::vector<uint32_t>> specialiseSpirv(const std::string& name,
                                              std::span<const uint32_t> spirv,
                                              std::span<const uint32_t> values) {
  std::string messages;
  auto consumer = [&messages](spv_message_level_t level, const char*, const spv_position_t&,
                              const char* message) {
    if (level <= SPV_MSG_ERROR) messages += std::string(message) + "; ";
  };
  std::unordered_map<uint32_t, std::vector<uint32_t>> byId;
  for (uint32_t i = 0; i < values.size(); ++i) byId[i] = {values[i]};

  spvtools::Optimizer freeze(SPV_ENV_VULKAN_1_2);
  freeze.SetMessageConsumer(consumer);
  freeze.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(byId))
      .RegisterPass(spvtools::CreateFreezeSpecConstantValuePass())
      .RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass())
      .RegisterPass(spvtools::CreateEliminateDeadConstantPass());
  // The kernels use scalar block layout (GL_EXT_scalar_block_layout), which the validator that
  // checks the input must be told; the pruning rounds take their input from this one.
  spvtools::ValidatorOptions layout;
  layout.SetScalarBlockLayout(true);
  spvtools::OptimizerOptions validated;
  validated.set_validator_options(layout);
  spvtools::OptimizerOptions trusted;
  trusted.set_run_validator(false);
  std::vector<uint32_t> out;
  if (!freeze.Run(spirv.data(), spirv.size(), &out, validated)) {
    return Error{"kernel " + name + ": freezing its specialisation constants failed: " + messages};
  }
  // Removing a branch can leave a function without callers and the reverse, so the three passes
  // run until a round removes nothing (three rounds on trace.comp; eight is a safety cap).
  for (int round = 0; round < 8; ++round) {
    spvtools::Optimizer prune(SPV_ENV_VULKAN_1_2);
    prune.SetMessageConsumer(consumer);
    prune.RegisterPass(spvtools::CreateDeadBranchElimPass())
        .RegisterPass(spvtools::CreateEliminateDeadFunctionsPass())
        .RegisterPass(spvtools::CreateAggressiveDCEPass());
    std::vector<uint32_t> next;
    if (!prune.Run(out.data(), out.size(), &next, trusted)) {
      return Error{"kernel " + name + ": removing its dead code failed: " + messages};
    }
    const bool shrank = next.size() < out.size();
    out = std::move(next);
    if (!shrank) break;
  }
  return out;
}

}  // namespace curtain::vk
