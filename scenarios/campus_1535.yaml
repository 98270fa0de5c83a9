# Stands for: Full-length analog of the paper's experiment-3a (Tables II and III), route and GNSS/INS only (no camera
# world yet). Bounds: scenarios/bounds/campus_1535.MODE.yaml (doc/scenario_library.md).
name: campus_1535
description: "Full-length analog of the paper's experiment-3a (Tables II and III), route and GNSS/INS only (no camera world yet). Route-only version of the paper's campus experiment: 1535 m / ~1087 s at ~1.5 m/s with speed bumps."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 30
  static_end_s: 10
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 200, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 250, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 200, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 213, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 80, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 260, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 420, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 610, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 800, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1010, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1200, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1400, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    degraded:
      - {start_s: 500, length_s: 40, state: float}
  odometer: {enabled: true}
