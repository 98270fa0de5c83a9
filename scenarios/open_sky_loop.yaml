# Stands for: Full-length analog of the paper's experiment-2 (Tables I and III), route and GNSS/INS only (no camera
# world yet). Bounds: scenarios/bounds/open_sky_loop.MODE.yaml (doc/scenario_library.md).
name: open_sky_loop
description: "Full-length analog of the paper's experiment-2 (Tables I and III), route and GNSS/INS only (no camera world yet). Route-only version of the paper's open-sky experiment: a ~1657 m loop around a mound at ~1.5 m/s (~1169 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 30
  static_end_s: 12
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 480, speed_mps: 1.5}
    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 480, speed_mps: 1.5}
    - {type: stop, duration_s: 10}
    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 28.5, speed_mps: 1.5}
terrain:
  features:
    - {type: slope, at_m: 600, grade_percent: 6, transition_m: 5, hold_m: 30}
    - {type: slope, at_m: 640, grade_percent: -6, transition_m: 5, hold_m: 30}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss: {}
  odometer: {enabled: true}
