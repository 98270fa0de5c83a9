#pragma once
/// Deterministic generator of the shipped scenes (scenes/): procedural geometry and textures written as glTF 2.0
/// (+ .bin + PNG textures, y-up axes as the glTF spec says, so Blender and assimp open them) with a scene file
/// (scene.yaml, see gvins/simulator/render/scene.h) per scene. The same seed gives byte-identical files.
///
/// World frame of every scene: NED, ground at z = 0 (down = 0) near the origin, x north.
///   playground:      open sky, rich ground texture, 300 m x 300 m, a 7 m mound centred at (60, 50); crates,
///                    posts and trees at radius >= 25 m; pedestrians and bicycles.
///   campus:          an avenue along x (|y| <= 7 m, two lanes at y = ±3.5) from x = -200 to 200 with sidewalks,
///                    buildings set back >= 16 m, trees at |y| = 12.5 m; cars in both lanes, bicycles, pedestrians.
///   corridor_tunnel: a 6 m wide corridor (|y| <= 3) from x = 0 to 150 between 12 m walls with identical windows
///                    (repetitive texture), a side corridor at x = 100..106 to the east, a dark tunnel (light zone,
///                    8 m wide, 5 m high) from x = 150 to 260, open ground beyond to x = 400; pedestrians.

#include <cstdint>
#include <string>
#include <vector>

namespace gvins::tools {

/// "playground", "campus", "corridor_tunnel".
std::vector<std::string> shippedSceneNames();

/// Writes the moving-object meshes (car, pedestrian, bicycle) into out_dir/objects/.
void generateObjects(const std::string& out_dir, uint64_t seed);

/// Writes scene `name` into out_dir/<name>/ (objects are expected in out_dir/objects/). Returns the scene file.
/// Throws InputError for an unknown name or when files cannot be written.
std::string generateScene(const std::string& out_dir, const std::string& name, uint64_t seed);

/// Runs the generator: `gvins_scene_gen [--out DIR] [--seed N] [NAME...]` (default: scenes/, seed 1, all scenes).
int runSceneGenerator(const std::vector<std::string>& args);

}  // namespace gvins::tools
