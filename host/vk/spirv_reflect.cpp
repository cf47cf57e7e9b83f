#include "spirv_reflect.h"

#include <algorithm>
#include <map>
#include <optional>

namespace curtain::vk {
namespace {

// Opcodes, decorations and storage classes used here (SPIR-V 1.6, section 3).
enum Op : uint32_t {
  OpName = 5,
  OpTypeInt = 21,
  OpTypeFloat = 22,
  OpTypeVector = 23,
  OpTypeMatrix = 24,
  OpTypeImage = 25,
  OpTypeSampler = 26,
  OpTypeSampledImage = 27,
  OpTypeArray = 28,
  OpTypeRuntimeArray = 29,
  OpTypeStruct = 30,
  OpTypePointer = 32,
  OpConstant = 43,
  OpVariable = 59,
  OpDecorate = 71,
  OpMemberDecorate = 72,
};
constexpr uint32_t kDecorationBlock = 2, kDecorationBufferBlock = 3, kDecorationArrayStride = 6,
                   kDecorationMatrixStride = 7, kDecorationBinding = 33,
                   kDecorationDescriptorSet = 34, kDecorationOffset = 35;
constexpr uint32_t kStorageUniformConstant = 0, kStorageUniform = 2, kStoragePushConstant = 9,
                   kStorageStorageBuffer = 12;
constexpr uint32_t kDimBuffer = 5;
constexpr uint32_t kSpirvMagic = 0x07230203u;

struct TypeInfo {
  uint32_t op = 0;
  std::vector<uint32_t> operands;  // the words after the result id
};

struct Module {
  std::map<uint32_t, TypeInfo> types;
  std::map<uint32_t, uint32_t> constants;  // 32-bit scalar OpConstant values
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, std::map<uint32_t, uint32_t>> decorations;  // id -> decoration -> first literal
  std::map<uint32_t, std::map<uint32_t, uint32_t>> memberOffsets;  // struct id -> member -> offset
  std::map<uint32_t, uint32_t> matrixStrides;                      // struct id << 16 | member
  struct Variable {
    uint32_t id, pointerType, storageClass;
  };
  std::vector<Variable> variables;

  std::optional<uint32_t> decoration(uint32_t id, uint32_t d) const {
    auto it = decorations.find(id);
    if (it == decorations.end()) return std::nullopt;
    auto jt = it->second.find(d);
    if (jt == it->second.end()) return std::nullopt;
    return jt->second;
  }
  const TypeInfo* type(uint32_t id) const {
    auto it = types.find(id);
    return it == types.end() ? nullptr : &it->second;
  }
};

std::string literalString(std::span<const uint32_t> words) {
  std::string s;
  for (uint32_t w : words) {
    for (int b = 0; b < 4; ++b) {
      char c = char((w >> (8 * b)) & 0xFFu);
      if (c == '\0') return s;
      s += c;
    }
  }
  return s;
}

Result<Module> parse(const std::string& kernel, std::span<const uint32_t> spirv) {
  if (spirv.size() < 5 || spirv[0] != kSpirvMagic) {
    return Error{"kernel " + kernel + ": not a SPIR-V module (bad header)"};
  }
  Module m;
  size_t i = 5;
  while (i < spirv.size()) {
    const uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xFFFFu;
    if (count == 0 || i + count > spirv.size()) {
      return Error{"kernel " + kernel + ": SPIR-V instruction at word " + std::to_string(i) +
                   " runs past the module's end"};
    }
    std::span<const uint32_t> w = spirv.subspan(i + 1, count - 1);
    switch (op) {
      case OpName:
        if (!w.empty()) m.names[w[0]] = literalString(w.subspan(1));
        break;
      case OpDecorate:
        if (w.size() >= 2) m.decorations[w[0]][w[1]] = w.size() >= 3 ? w[2] : 0u;
        break;
      case OpMemberDecorate:
        if (w.size() >= 4 && w[2] == kDecorationOffset) m.memberOffsets[w[0]][w[1]] = w[3];
        if (w.size() >= 4 && w[2] == kDecorationMatrixStride) {
          m.matrixStrides[(w[0] << 16) | w[1]] = w[3];
        }
        break;
      case OpTypeInt: case OpTypeFloat: case OpTypeVector: case OpTypeMatrix: case OpTypeImage:
      case OpTypeSampler: case OpTypeSampledImage: case OpTypeArray: case OpTypeRuntimeArray:
      case OpTypeStruct: case OpTypePointer:
        if (!w.empty()) m.types[w[0]] = TypeInfo{op, std::vector<uint32_t>(w.begin() + 1, w.end())};
        break;
      case OpConstant:
        if (w.size() >= 3) m.constants[w[1]] = w[2];
        break;
      case OpVariable:
        if (w.size() >= 3) m.variables.push_back({w[1], w[0], w[2]});
        break;
      default:
        break;
    }
    i += count;
  }
  return m;
}

// Size in bytes of a type inside a block, from its decorations (offsets, strides); nullopt for a
// type with no fixed size (a runtime array).
std::optional<uint32_t> typeSize(const Module& m, uint32_t id) {
  const TypeInfo* t = m.type(id);
  if (!t) return std::nullopt;
  switch (t->op) {
    case OpTypeInt:
    case OpTypeFloat:
      return t->operands.at(0) / 8;
    case OpTypeVector: {
      auto c = typeSize(m, t->operands.at(0));
      return c ? std::optional<uint32_t>(*c * t->operands.at(1)) : std::nullopt;
    }
    case OpTypeArray: {
      auto stride = m.decoration(id, kDecorationArrayStride);
      auto len = m.constants.find(t->operands.at(1));
      if (!stride || len == m.constants.end()) return std::nullopt;
      return *stride * len->second;
    }
    case OpTypeStruct: {
      uint32_t size = 0;
      auto offsets = m.memberOffsets.find(id);
      for (uint32_t k = 0; k < t->operands.size(); ++k) {
        uint32_t offset = 0;
        if (offsets != m.memberOffsets.end() && offsets->second.count(k)) {
          offset = offsets->second.at(k);
        }
        std::optional<uint32_t> member;
        const TypeInfo* mt = m.type(t->operands[k]);
        if (mt && mt->op == OpTypeMatrix) {
          auto stride = m.matrixStrides.find((id << 16) | k);
          if (stride == m.matrixStrides.end()) return std::nullopt;
          member = stride->second * mt->operands.at(1);
        } else {
          member = typeSize(m, t->operands[k]);
        }
        if (!member) return std::nullopt;
        size = std::max(size, offset + *member);
      }
      return size;
    }
    default:
      return std::nullopt;
  }
}

// The descriptor type of a resource variable of type `pointee` in `storageClass`, or an Error.
Result<VkDescriptorType> descriptorType(const Module& m, uint32_t pointee, uint32_t storageClass,
                                        const std::string& what) {
  const TypeInfo* t = m.type(pointee);
  if (!t) return Error{what + ": its type is not declared"};
  if (storageClass == kStorageStorageBuffer) return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  if (storageClass == kStorageUniform) {
    if (m.decoration(pointee, kDecorationBufferBlock)) return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (m.decoration(pointee, kDecorationBlock)) return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    return Error{what + ": a uniform that is not a block"};
  }
  // UniformConstant: images, samplers and texel buffers.
  if (t->op == OpTypeSampler) return VK_DESCRIPTOR_TYPE_SAMPLER;
  const bool combined = t->op == OpTypeSampledImage;
  const TypeInfo* image = combined ? m.type(t->operands.at(0)) : t;
  if (!image || image->op != OpTypeImage) return Error{what + ": an opaque type Kernel cannot bind"};
  const uint32_t dim = image->operands.at(1), sampled = image->operands.at(5);
  if (dim == kDimBuffer) {
    return sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER
                        : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
  }
  if (combined) return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  return sampled == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
}

}  // namespace

const char* descriptorTypeName(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER: return "storage buffer";
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER: return "uniform buffer";
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER: return "uniform texel buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER: return "storage texel buffer";
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER: return "combined image sampler";
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE: return "sampled image";
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE: return "storage image";
    case VK_DESCRIPTOR_TYPE_SAMPLER: return "sampler";
    default: return "descriptor";
  }
}

Result<KernelInterface> reflectKernel(const std::string& kernelName,
                                      std::span<const uint32_t> spirv) {
  Result<Module> parsed = parse(kernelName, spirv);
  if (!parsed.ok()) return parsed.error();
  const Module& m = parsed.value();
  KernelInterface out;
  for (const Module::Variable& v : m.variables) {
    const TypeInfo* ptr = m.type(v.pointerType);
    if (!ptr || ptr->op != OpTypePointer) continue;
    uint32_t pointee = ptr->operands.at(1);
    auto name = m.names.count(v.id) ? m.names.at(v.id) : std::string{};
    if (name.empty() && m.names.count(pointee)) name = m.names.at(pointee);
    const std::string what = "kernel " + kernelName + ": resource '" + name + "'";
    if (v.storageClass == kStoragePushConstant) {
      std::optional<uint32_t> size = typeSize(m, pointee);
      if (!size) return Error{what + ": push-constant block of unknown size"};
      out.pushConstantBytes = *size;
      continue;
    }
    if (v.storageClass != kStorageUniformConstant && v.storageClass != kStorageUniform &&
        v.storageClass != kStorageStorageBuffer) {
      continue;  // inputs, outputs, private and workgroup variables
    }
    std::optional<uint32_t> binding = m.decoration(v.id, kDecorationBinding);
    if (!binding) return Error{what + ": no binding decoration"};
    if (m.decoration(v.id, kDecorationDescriptorSet).value_or(0) != 0) {
      return Error{what + ": descriptor set other than 0"};
    }
    ReflectedBinding b;
    b.binding = *binding;
    b.name = name;
    const TypeInfo* t = m.type(pointee);
    if (t && t->op == OpTypeArray && v.storageClass == kStorageUniformConstant) {
      auto len = m.constants.find(t->operands.at(1));
      if (len == m.constants.end()) return Error{what + ": descriptor array of unknown length"};
      b.count = len->second;
      pointee = t->operands.at(0);
    }
    Result<VkDescriptorType> type = descriptorType(m, pointee, v.storageClass, what);
    if (!type.ok()) return type.error();
    b.type = type.value();
    for (const ReflectedBinding& other : out.bindings) {
      if (other.binding == b.binding) {
        return Error{what + ": binding " + std::to_string(b.binding) + " also used by '" +
                     other.name + "'"};
      }
    }
    out.bindings.push_back(std::move(b));
  }
  std::sort(out.bindings.begin(), out.bindings.end(),
            [](const ReflectedBinding& a, const ReflectedBinding& b) { return a.binding < b.binding; });
  return out;
}

}  // namespace curtain::vk
