#include "gltf_accessor.h"

#include <algorithm>
#include <cstring>

namespace curtain {
namespace {

// A strided run of `count` elements of `components` values of one component type, checked to lie
// inside its buffer.
struct ElementView {
  const unsigned char* data = nullptr;  // null: every value is zero (accessor without bufferView)
  size_t stride = 0;
  size_t count = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
};

std::string accessorWhere(const std::string& file, int accessor) {
  return file + ": accessor " + std::to_string(accessor);
}

const char* typeName(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    case 9: return "MAT3";
    case 16: return "MAT4";
    default: return "MAT2";
  }
}

// Bytes [offset, offset + (count - 1) * stride + elementSize) of the buffer view must exist.
Result<ElementView> makeView(const tinygltf::Model& model, int bufferView, size_t byteOffset,
                             size_t count, int componentType, int components, bool normalized,
                             bool allowStride, const std::string& where) {
  ElementView view;
  view.count = count;
  view.componentType = componentType;
  view.components = components;
  view.normalized = normalized;
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(componentType));
  if (componentSize <= 0) {
    return makeError(where, "unsupported component type " + std::to_string(componentType));
  }
  const size_t elementSize = static_cast<size_t>(componentSize) * static_cast<size_t>(components);
  if (bufferView < 0) {  // spec §3.6.2.3: no bufferView means all zeros
    // No data backs the count, so it is bounded by the file's own size (kMaxUnbackedAccessorBytes).
    size_t bufferBytes = 0;
    for (const tinygltf::Buffer& b : model.buffers) bufferBytes += b.data.size();
    const size_t limit = std::max(bufferBytes, kMaxUnbackedAccessorBytes);
    if (count > limit / elementSize) {
      return makeError(where, "has no bufferView and " + std::to_string(count) + " elements of " +
                                  std::to_string(elementSize) + " bytes, more than the " +
                                  std::to_string(limit) + " bytes allowed for zeros");
    }
    return view;
  }
  if (static_cast<size_t>(bufferView) >= model.bufferViews.size()) {
    return makeError(where, "bufferView " + std::to_string(bufferView) + " is out of range (" +
                                std::to_string(model.bufferViews.size()) + " buffer views)");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(bufferView)];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size()) {
    return makeError(where, "bufferView " + std::to_string(bufferView) + " names buffer " +
                                std::to_string(bv.buffer) + ", which does not exist");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<size_t>(bv.buffer)];
  if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset) {
    return makeError(where, "bufferView " + std::to_string(bufferView) +
                                " lies outside its buffer (" + std::to_string(buffer.data.size()) +
                                " bytes)");
  }
  view.stride = (allowStride && bv.byteStride != 0) ? bv.byteStride : elementSize;
  if (byteOffset > bv.byteLength) {
    return makeError(where, "byteOffset " + std::to_string(byteOffset) + " lies past bufferView " +
                                std::to_string(bufferView) + " (" + std::to_string(bv.byteLength) +
                                " bytes)");
  }
  if (count > 0) {
    const size_t last = byteOffset + (count - 1) * view.stride + elementSize;
    if (last > bv.byteLength || (count - 1) > (bv.byteLength / std::max<size_t>(view.stride, 1))) {
      return makeError(where, "reads " + std::to_string(last) + " bytes of bufferView " +
                                  std::to_string(bufferView) + ", which has " +
                                  std::to_string(bv.byteLength));
    }
  }
  view.data = buffer.data.data() + bv.byteOffset + byteOffset;
  return view;
}

template <typename T>
T loadUnaligned(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

// One component as a double (exact for every glTF component type, including UNSIGNED_INT).
double componentAt(const ElementView& v, size_t element, int component) {
  if (v.data == nullptr) return 0.0;
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(v.componentType));
  const unsigned char* p = v.data + element * v.stride + static_cast<size_t>(component * size);
  switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return loadUnaligned<float>(p);
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return loadUnaligned<double>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      double c = loadUnaligned<uint8_t>(p);
      return v.normalized ? c / 255.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      double c = loadUnaligned<int8_t>(p);
      return v.normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      double c = loadUnaligned<uint16_t>(p);
      return v.normalized ? c / 65535.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      double c = loadUnaligned<int16_t>(p);
      return v.normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      double c = loadUnaligned<uint32_t>(p);
      return v.normalized ? c / 4294967295.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: return loadUnaligned<int32_t>(p);
    default: return 0.0;
  }
}

// Reads the dense part and then applies the sparse substitution, as doubles.
Result<std::vector<double>> readAccessor(const tinygltf::Model& model, int accessor, int components,
                                         const std::string& file) {
  const std::string where = accessorWhere(file, accessor);
  if (accessor < 0 || static_cast<size_t>(accessor) >= model.accessors.size()) {
    return makeError(file, "accessor " + std::to_string(accessor) + " is out of range (" +
                               std::to_string(model.accessors.size()) + " accessors)");
  }
  const tinygltf::Accessor& acc = model.accessors[static_cast<size_t>(accessor)];
  const int actual = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  if (actual != components) {
    return makeError(where, std::string("has type ") + typeName(actual) + ", expected " +
                                typeName(components));
  }
  Result<ElementView> dense = makeView(model, acc.bufferView, acc.byteOffset, acc.count,
                                       acc.componentType, components, acc.normalized, true, where);
  if (!dense) return dense.error();
  std::vector<double> out(acc.count * static_cast<size_t>(components));
  for (size_t e = 0; e < acc.count; ++e) {
    for (int c = 0; c < components; ++c) {
      out[e * static_cast<size_t>(components) + static_cast<size_t>(c)] = componentAt(dense.value(), e, c);
    }
  }
  if (!acc.sparse.isSparse) return out;

  // Sparse indices and values are tightly packed (spec §3.6.2.3: their buffer views have no stride).
  const size_t sparseCount = static_cast<size_t>(std::max(acc.sparse.count, 0));
  const int indexType = acc.sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return makeError(where, "sparse indices have component type " + std::to_string(indexType) +
                                ", expected an unsigned integer type");
  }
  if (acc.sparse.indices.bufferView < 0 || acc.sparse.values.bufferView < 0) {
    return makeError(where, "sparse indices and values need a bufferView");
  }
  Result<ElementView> indices =
      makeView(model, acc.sparse.indices.bufferView,
               static_cast<size_t>(std::max(acc.sparse.indices.byteOffset, 0)), sparseCount,
               indexType, 1, false, false, where + " sparse indices");
  if (!indices) return indices.error();
  Result<ElementView> values =
      makeView(model, acc.sparse.values.bufferView,
               static_cast<size_t>(std::max(acc.sparse.values.byteOffset, 0)), sparseCount,
               acc.componentType, components, acc.normalized, false, where + " sparse values");
  if (!values) return values.error();
  for (size_t k = 0; k < sparseCount; ++k) {
    const double target = componentAt(indices.value(), k, 0);
    if (target >= static_cast<double>(acc.count)) {
      return makeError(where, "sparse index " + std::to_string(static_cast<uint64_t>(target)) +
                                  " is out of range (" + std::to_string(acc.count) + " elements)");
    }
    const size_t t = static_cast<size_t>(target);
    for (int c = 0; c < components; ++c) {
      out[t * static_cast<size_t>(components) + static_cast<size_t>(c)] = componentAt(values.value(), k, c);
    }
  }
  return out;
}

}  // namespace

size_t accessorCount(const tinygltf::Model& model, int accessor) {
  if (accessor < 0 || static_cast<size_t>(accessor) >= model.accessors.size()) return 0;
  return model.accessors[static_cast<size_t>(accessor)].count;
}

Result<std::vector<float>> readAccessorFloats(const tinygltf::Model& model, int accessor,
                                              int components, const std::string& file) {
  Result<std::vector<double>> values = readAccessor(model, accessor, components, file);
  if (!values) return values.error();
  return std::vector<float>(values->begin(), values->end());
}

Result<std::vector<uint32_t>> readAccessorIndices(const tinygltf::Model& model, int accessor,
                                                  const std::string& file) {
  if (accessor >= 0 && static_cast<size_t>(accessor) < model.accessors.size()) {
    const int type = model.accessors[static_cast<size_t>(accessor)].componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      return makeError(accessorWhere(file, accessor),
                       "indices have component type " + std::to_string(type) +
                           ", expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    }
  }
  Result<std::vector<double>> values = readAccessor(model, accessor, 1, file);
  if (!values) return values.error();
  std::vector<uint32_t> out(values->size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<uint32_t>(values.value()[i]);
  return out;
}

}  // namespace curtain
