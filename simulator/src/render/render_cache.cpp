#include "gvins/simulator/render/render_cache.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "gvins/common/error.h"

namespace gvins::sim::render {

namespace {

constexpr char kMagic[8] = {'G', 'V', 'R', 'C', 'A', 'C', 'H', '1'};
constexpr uint32_t kHasDepth = 1;
constexpr uint32_t kHasMask = 2;

// Fixed-size header; all fields little-endian (the hosts we build on).
struct Header {
  char magic[8];
  uint64_t key_a;
  uint64_t key_b;
  int32_t width;
  int32_t height;
  uint32_t flags;
  uint32_t reserved;
  uint64_t payload_bytes;
};
static_assert(sizeof(Header) == 48, "no padding in the file header");

uint64_t checksum(const std::string& bytes) {
  KeyHasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.key().a;
}

template <typename T>
void append(std::string* out, const std::vector<T>& v) {
  out->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <typename T>
bool take(const std::string& in, size_t* offset, size_t count, std::vector<T>* v) {
  const size_t bytes = count * sizeof(T);
  if (in.size() < *offset + bytes) return false;
  v->resize(count);
  std::memcpy(v->data(), in.data() + *offset, bytes);
  *offset += bytes;
  return true;
}

}  // namespace

RenderCache::RenderCache(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw InputError(dir_, 0, "render cache", "cannot create the cache folder: " + ec.message());
  }
}

std::string RenderCache::pathOf(const RenderKey& key) const {
  const std::string hex = key.hex();
  return (std::filesystem::path(dir_) / hex.substr(0, 2) / (hex + ".frame")).string();
}

std::optional<CachedFrame> RenderCache::load(const RenderKey& key) {
  std::ifstream in(pathOf(key), std::ios::binary);
  if (!in) {
    ++stats_.misses;
    return std::nullopt;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto bad = [&]() -> std::optional<CachedFrame> {
    ++stats_.misses;
    ++stats_.corrupt;
    return std::nullopt;
  };
  Header header{};
  if (bytes.size() < sizeof(Header) + sizeof(uint64_t)) return bad();
  std::memcpy(&header, bytes.data(), sizeof(Header));
  if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0 || header.key_a != key.a || header.key_b != key.b ||
      header.width <= 0 || header.height <= 0 || header.width > 4096 || header.height > 4096 ||
      bytes.size() != sizeof(Header) + header.payload_bytes + sizeof(uint64_t)) {
    return bad();
  }
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof(uint64_t), sizeof stored);
  if (stored != checksum(bytes.substr(0, bytes.size() - sizeof(uint64_t)))) return bad();
  CachedFrame frame;
  frame.width = header.width;
  frame.height = header.height;
  const size_t count = static_cast<size_t>(header.width) * static_cast<size_t>(header.height);
  size_t offset = sizeof(Header);
  if (!take(bytes, &offset, count, &frame.image)) return bad();
  if ((header.flags & kHasDepth) != 0 && !take(bytes, &offset, count, &frame.depth)) return bad();
  if ((header.flags & kHasMask) != 0 && !take(bytes, &offset, count, &frame.mask)) return bad();
  if (offset != sizeof(Header) + header.payload_bytes) return bad();
  ++stats_.hits;
  return frame;
}

void RenderCache::store(const RenderKey& key, const CachedFrame& frame) {
  const size_t count = static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  GVINS_ASSERT(frame.image.size() == count && (frame.depth.empty() || frame.depth.size() == count) &&
                   (frame.mask.empty() || frame.mask.size() == count),
               "cached frame channels must have width x height entries");
  Header header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.key_a = key.a;
  header.key_b = key.b;
  header.width = frame.width;
  header.height = frame.height;
  header.flags = (frame.depth.empty() ? 0 : kHasDepth) | (frame.mask.empty() ? 0 : kHasMask);
  header.payload_bytes = count + frame.depth.size() * sizeof(float) + frame.mask.size() * sizeof(uint16_t);
  std::string bytes(reinterpret_cast<const char*>(&header), sizeof header);
  append(&bytes, frame.image);
  append(&bytes, frame.depth);
  append(&bytes, frame.mask);
  const uint64_t sum = checksum(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);

  const std::filesystem::path path = pathOf(key);
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  // A name no other process or object uses: several processes may render the same frame at once.
  static std::atomic<uint64_t> counter{0};
  const std::string temporary = path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                                std::to_string(counter.fetch_add(1)) + "." +
                                std::to_string(reinterpret_cast<uintptr_t>(this));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      throw InputError(temporary, 0, "render cache", "cannot write the cache file");
    }
  }
  std::filesystem::rename(temporary, path, ec);  // atomic: readers see the old file, none, or the whole new one
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(path.string(), 0, "render cache", "cannot rename the cache file into place");
  }
  ++stats_.stores;
}

}  // namespace gvins::sim::render
