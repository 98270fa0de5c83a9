# Stands for: Full-length analog of the paper's experiment-3b (Tables II and III, Fig. 11), route and GNSS/INS only
# (no camera world yet). Bounds: scenarios/bounds/campus_2554.MODE.yaml (doc/scenario_library.md).
name: campus_2554
description: "Full-length analog of the paper's experiment-3b (Tables II and III, Fig. 11), route and GNSS/INS only (no camera world yet). Route-only version of the paper's long campus experiment: 2554 m / ~1801 s at ~1.5 m/s with speed bumps."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 30
  static_end_s: 12
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 400, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 350, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 400, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 350, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 354, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 100, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 330, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 560, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 800, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1050, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1300, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1520, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 1760, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 2000, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 2250, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 2450, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    degraded:
      - {start_s: 900, length_s: 60, state: float}
  odometer: {enabled: true}
