// 64-bit FNV-1a (Fowler, Noll, Vo; offset basis and prime from the reference at
// isthe.com/chongo/tech/comp/fnv): the scene content hash (scene_hash.h) and the BVH cache's keys
// and checksum (bvh_cache.h). Not cryptographic: it tells honest inputs apart.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace curtain {

class Fnv1a64 {
 public:
  void bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ull;
    }
  }
  // Trivially copyable values without implicit padding (glm vectors and matrices of 4-byte
  // components, the shared GPU structs of 4-byte fields, integers).
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  // A vector's length, then its elements' bytes.
  template <typename T>
  void vec(const std::vector<T>& v) {
    pod(uint64_t(v.size()));
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 14695981039346656037ull;
};

}  // namespace curtain
