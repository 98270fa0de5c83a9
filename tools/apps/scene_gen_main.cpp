// gvins_scene_gen: regenerates the shipped scenes (scenes/) deterministically. See gvins/tools/scene_generator.h.
#include <string>
#include <vector>

#include "gvins/tools/scene_generator.h"

int main(int argc, char** argv) {
  return gvins::tools::runSceneGenerator(std::vector<std::string>(argv + 1, argv + argc));
}
