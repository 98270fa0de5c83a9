#pragma once
/// The render cache as the `gvins` commands offer it (doc/camera_pipeline.md): `--render-cache DIR`, else the
/// environment variable GVINS_RENDER_CACHE, else off.

#include <optional>
#include <string>

#include "gvins/simulator/render/render_cache.h"

namespace gvins::tools {

/// Name of the environment variable that switches the render cache on for every command.
inline constexpr const char* kRenderCacheEnv = "GVINS_RENDER_CACHE";

/// The cache folder for a run: `option` when given, else $GVINS_RENDER_CACHE when set and not empty, else "" (off).
std::string renderCacheFolder(const std::optional<std::string>& option);

/// One line: "render cache DIR: H hits, M misses (C corrupt files re-rendered), S frames stored, hit rate P %".
std::string formatRenderCacheStats(const std::string& dir, const sim::render::RenderCache::Stats& stats);

}  // namespace gvins::tools
