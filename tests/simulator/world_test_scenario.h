#pragma once
// A ~420 m route for the world generator's tests: a straight with a bump across the road and one on the left track,
// a 90° right turn (radius 15 m) with a pothole under the right track, a straight with a 5 % hill; every environment
// type along it. Fast to integrate (5 m/s), long enough for the Earth's curvature of w (~14 mm at 420 m).
#include <string>

#include "gvins/simulator/scenario.h"

namespace gvins::sim::test {

inline std::string worldScenarioYaml(const std::string& terrain_extra = "", const std::string& world_extra = "") {
  return "name: world_test\n"
         "origin: {lat_deg: 30.46, lon_deg: 114.47, h_m: 23.0}\n"
         "start_time: {gps_week: 2200, sow_s: 357473}\n"
         "seeds: {scenario: 3}\n"
         "route:\n"
         "  type: segments\n"
         "  static_start_s: 10\n"
         "  static_end_s: 2\n"
         "  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}\n"
         "  segments:\n"
         "    - {type: straight, length_m: 150, speed_mps: 5.0}\n"
         "    - {type: arc, radius_m: 15, angle_deg: 90, speed_mps: 3.0}\n"
         "    - {type: straight, length_m: 250, speed_mps: 5.0}\n"
         "terrain:\n"
         "  features:\n"
         "    - {type: bump, at_m: 40, length_m: 0.5, height_m: 0.08}\n"
         "    - {type: bump, side: left, at_m: 100, length_m: 0.4, height_m: 0.05}\n"
         "    - {type: pothole, side: right, at_m: 160, length_m: 0.6, depth_m: 0.04}\n"
         "    - {type: slope, at_m: 250, grade_percent: 5, transition_m: 5, hold_m: 30}\n"
         "    - {type: slope, at_m: 300, grade_percent: -5, transition_m: 5, hold_m: 30}\n" +
         terrain_extra +
         "vehicle: {wheelbase_m: 0.6, track_m: 0.5, imu_height_m: 0.3}\n"
         "world:\n"
         "  clear_corridor_m: 2.5\n" +
         world_extra +
         "  environments:\n"
         "    - {type: campus, from_m: 0, to_m: 140}\n"
         "    - {type: tunnel, from_m: 190, to_m: 240}\n"
         "    - {type: playground, from_m: 240, to_m: 320}\n"
         "    - {type: corridor, from_m: 320, to_m: 370}\n"
         "    - {type: textureless, from_m: 370, to_m: 410}\n"
         "sensors:\n"
         "  imu: {rate_hz: 200, truth: {profile: ideal}}\n"
         "  odometer: {enabled: false}\n";
}

inline Scenario worldScenario(const std::string& terrain_extra = "", const std::string& world_extra = "") {
  return parseScenario(worldScenarioYaml(terrain_extra, world_extra), "world_test.yaml");
}

}  // namespace gvins::sim::test
