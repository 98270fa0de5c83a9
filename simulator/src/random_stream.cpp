#include "gvins/simulator/random_stream.h"

#include <cmath>

namespace gvins::sim {

std::optional<uint64_t> parseSeed(std::string_view text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  uint64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const uint64_t d = static_cast<uint64_t>(c - '0');
    if (v > (UINT64_MAX - d) / 10) return std::nullopt;  // v * 10 + d would overflow
    v = v * 10 + d;
  }
  return v;
}

uint64_t streamSeed(uint64_t scenario_seed, std::string_view purpose) {
  uint64_t h = splitMix64(scenario_seed);
  for (char c : purpose) h = splitMix64(h ^ static_cast<unsigned char>(c));
  return h;
}

double RandomStream::uniform() {
  // 53 random bits into [0, 1): exact and identical on every platform.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * 3.14159265358979323846 * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace gvins::sim
