#pragma once
/// Keys of the render cache (render_cache.h): a streaming 128-bit hash and the keys of a scene and of a camera
/// configuration. Not cryptographic: it guards against accidental collisions between frames, not against an
/// adversary (two 64-bit SplitMix64 chains with different seeds and mixing, over 8-byte words).

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace gvins::sim::render {

struct Scene;
struct CameraSimConfig;

/// A 128-bit key.
struct RenderKey {
  uint64_t a = 0;
  uint64_t b = 0;
  bool operator==(const RenderKey& o) const { return a == o.a && b == o.b; }
  bool operator!=(const RenderKey& o) const { return !(*this == o); }
  /// 32 lower-case hex digits.
  std::string hex() const;
};

/// Streaming hash: add values in a fixed order, then key().
class KeyHasher {
 public:
  void bytes(const void* data, size_t size);
  /// A trivially copyable value, by its bytes (doubles: bit patterns, so -0.0 != 0.0 and every change counts).
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  /// A fixed-size Eigen matrix or vector, by its coefficients.
  template <typename M>
  void matrix(const M& m) {
    bytes(m.data(), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
  }
  /// A vector of trivially copyable values or fixed-size Eigen vectors (contiguous, no padding), with its length.
  template <typename T>
  void vector(const std::vector<T>& v) {
    value(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
  void key(const RenderKey& k) {
    value(k.a);
    value(k.b);
  }
  RenderKey key() const;

 private:
  void word(uint64_t w);
  uint64_t a_ = 0x6a09e667f3bcc908ULL;
  uint64_t b_ = 0xbb67ae8584caa73bULL;
  uint64_t pending_ = 0;
  unsigned pending_bytes_ = 0;
  uint64_t length_ = 0;
};

/// Key of a loaded scene: sky, sun, every static instance (pose, meshes, materials, texture pixels), every moving
/// object (model, path, level, instance id) and the light zones — what the renderer draws, not file names.
RenderKey sceneKey(const Scene& scene);
/// Key of a camera configuration: every field of CameraSimConfig.
RenderKey cameraConfigKey(const CameraSimConfig& config);

}  // namespace gvins::sim::render
