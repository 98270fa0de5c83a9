#pragma once
// Procedural grayscale textures for the generated scenes. Deterministic: every texture draws from its own seeded
// RandomStream. All tile seamlessly (features wrap around the edges), since the scenes repeat them.

#include <string>

#include "gvins/common/measurements.h"
#include "gvins/simulator/random_stream.h"

namespace gvins::sim::world {

/// Rich natural ground: multi-scale noise plus hundreds of pebbles, leaves and patches (many trackable corners).
GrayImage groundTexture(int size, RandomStream& rng, double brightness = 0.5);
/// Asphalt: fine grain and speckles, dark.
GrayImage asphaltTexture(int size, RandomStream& rng);
/// A road strip: asphalt across u in [0, 1], white edge lines and a dashed centre line along v.
GrayImage roadTexture(int size, RandomStream& rng);
/// Speed-bump paint: bright stripes across u (8 per tile) on dark asphalt; marks bumps and potholes in a world's road.
GrayImage bumpPaintTexture(int size, RandomStream& rng);
/// A facade of `columns` x `rows` windows per texture tile. `variation` 0: every window identical (repetitive
/// texture that aliases a tracker), 1: windows differ in brightness, blinds and frames.
GrayImage facadeTexture(int size, int columns, int rows, double variation, RandomStream& rng);
/// Concrete panels with seams and stains (tunnel walls).
GrayImage concreteTexture(int size, RandomStream& rng);
/// Tree bark (vertical streaks) and foliage (dense blotches).
GrayImage barkTexture(int size, RandomStream& rng);
GrayImage foliageTexture(int size, RandomStream& rng);
/// Crates / obstacles: planks with stencilled random shapes.
GrayImage crateTexture(int size, RandomStream& rng);
/// Vehicle body: panel lines, dark window band, light stripes.
GrayImage vehicleTexture(int size, RandomStream& rng);
/// Clothes for pedestrians / riders: stripes and checks.
GrayImage clothesTexture(int size, RandomStream& rng);

}  // namespace gvins::sim::world
