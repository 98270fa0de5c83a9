#pragma once
/// Seeded random streams, one per purpose (route, imu, gnss, odometer, camera, perturbation): the same
/// scenario seed gives bit-identical data, and changing one sensor's settings never shifts another sensor's
/// noise. Never std::random_device.

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

namespace gvins::sim {

/// A seed written as text (scenario file, `--seed`): decimal digits only, value in [0, 2^64 - 1]. Anything else
/// (a sign, a fraction, garbage, overflow) gives nullopt, so a seed is never silently wrapped or capped.
std::optional<uint64_t> parseSeed(std::string_view text);

/// One step of SplitMix64 (Steele, Lea & Flood 2014; the constants of Vigna's splitmix64.c): a bijective 64-bit
/// mix. It hashes the seed and purpose name of a stream, and the frame and pixel counters of the camera's noise.
inline uint64_t splitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Seed of the stream for one purpose: a SplitMix64 hash of the scenario seed and the purpose name.
uint64_t streamSeed(uint64_t scenario_seed, std::string_view purpose);

/// A random stream with normal and uniform draws. std::mt19937_64 is specified exactly by the standard;
/// the normal draws use our own Box-Muller transform (std::normal_distribution differs between libraries).
class RandomStream {
 public:
  RandomStream(uint64_t scenario_seed, std::string_view purpose) : engine_(streamSeed(scenario_seed, purpose)) {}

  /// Standard normal N(0, 1).
  double normal();
  /// Uniform in [0, 1).
  double uniform();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace gvins::sim
