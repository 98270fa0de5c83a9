#include "gvins/tools/render_cache_option.h"

#include <cstdio>
#include <cstdlib>

namespace gvins::tools {

std::string renderCacheFolder(const std::optional<std::string>& option) {
  if (option) return *option;
  const char* env = std::getenv(kRenderCacheEnv);
  return env != nullptr ? std::string(env) : std::string();
}

std::string formatRenderCacheStats(const std::string& dir, const sim::render::RenderCache::Stats& stats) {
  const size_t lookups = stats.hits + stats.misses;
  char line[512];
  std::snprintf(line, sizeof line,
                "render cache %s: %zu hits, %zu misses (%zu corrupt files re-rendered), %zu frames stored, hit rate "
                "%.1f %%",
                dir.c_str(), stats.hits, stats.misses, stats.corrupt, stats.stores,
                lookups > 0 ? 100.0 * static_cast<double>(stats.hits) / static_cast<double>(lookups) : 0.0);
  return line;
}

}  // namespace gvins::tools
