#pragma once
// scenarios/ci_camera.yaml shortened (15 m at 1.5 m/s, 10 s static start) and at 320x256, 2 Hz, td 3 ms: small
// enough to render in a unit test that checks the camera wiring, not the image content. Shared by the simulator's
// camera-stream test and the tools' `gvins simulate` camera test.

#include <string>

#include <yaml-cpp/yaml.h>

namespace gvins::test {

/// Makes a scenario's camera section the small unit-test camera: 320x256, f 200 px, centred, 2 Hz.
inline void useSmallTestCamera(YAML::Node cam) {
  cam["width"] = 320;
  cam["height"] = 256;
  cam["fx"] = 200;
  cam["fy"] = 200;
  cam["cx"] = 159.5;
  cam["cy"] = 127.5;
  cam["rate_hz"] = 2;
}

/// The scenario as a YAML tree (callers may edit it further before parsing or writing it).
inline YAML::Node shortCameraScenarioYaml() {
  YAML::Node n = YAML::LoadFile(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_camera.yaml");
  n["route"]["segments"][0]["length_m"] = 15;
  n["route"]["segments"][0]["speed_mps"] = 1.5;
  n["route"]["static_start_s"] = 10;
  n["route"]["static_end_s"] = 2;
  useSmallTestCamera(n["sensors"]["camera"]);
  n["sensors"]["camera"]["td_ms"] = 3;
  return n;
}

}  // namespace gvins::test
