#pragma once
/// On-disk cache of rendered camera frames, so that a study over sensor-noise seeds renders each frame once.
///
/// A frame's key is a 128-bit hash of everything that determines it (render_key.h): the scene's loaded contents
/// (geometry, textures, materials, movers, light), the camera configuration (intrinsics, distortion, resolution,
/// photometry, blur, rolling shutter, illumination, faults, ground-truth outputs, GL backend, texture filter), the
/// image-noise key (from the scenario's camera seed), the frame's stamp, exposure and gain, the camera pose at every
/// instant the renderer queries (so the truth trajectory and the extrinsic enter as they affect the view), the GL
/// renderer string and the cache format version. The IMU/GNSS/odometer noise (`--seed`) is not part of it.
///
/// Files: DIR/<2 hex>/<32 hex>.frame, raw (width x height bytes, plus depth floats and mask ids when configured),
/// with a header repeating the key and sizes and a checksum over all of it. Writes go to a uniquely named temporary
/// file beside the final one and are renamed into place, so processes sharing a cache never see a partial file and
/// two writers of the same frame write the same bytes. A file that is truncated, corrupt or holds another key is
/// counted as corrupt, ignored and re-rendered (and overwritten), never used.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gvins/simulator/render/render_key.h"

namespace gvins::sim::render {

/// What a cache file holds: the 8-bit image and, when configured, the ground truth.
struct CachedFrame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> image;   ///< width x height
  std::vector<float> depth;     ///< empty or width x height
  std::vector<uint16_t> mask;   ///< empty or width x height
};

/// The cache in one folder; one object per process (or per camera), any number of processes per folder.
class RenderCache {
 public:
  /// Lookup counts since construction.
  struct Stats {
    size_t hits = 0;     ///< frames read from the cache
    size_t misses = 0;   ///< frames not in the cache (rendered, then stored)
    size_t corrupt = 0;  ///< files found unusable (counted in misses too)
    size_t stores = 0;   ///< files written
  };

  /// Creates `dir` if needed. Throws InputError naming the folder when it cannot be created.
  explicit RenderCache(std::string dir);

  /// The frame of `key`, or nullopt (miss; a bad file is a miss and counted as corrupt).
  std::optional<CachedFrame> load(const RenderKey& key);
  /// Writes the frame of `key` (temporary file + rename). Throws InputError naming the file on an I/O failure.
  void store(const RenderKey& key, const CachedFrame& frame);

  /// Where the file of `key` lives.
  std::string pathOf(const RenderKey& key) const;
  const std::string& dir() const { return dir_; }
  const Stats& stats() const { return stats_; }

 private:
  std::string dir_;
  Stats stats_;
};

}  // namespace gvins::sim::render
