# Stands for: Test fixture of the IMU round-trip tests (noise-free; no estimator run, no bounds).
# Noise-free 10-minute route with turns, stops, slopes, speed humps and a pothole, for the round-trip tests
# (tests/simulator/imu_exactness_test.cpp, tests/tools/sim_roundtrip_test.cpp).
name: roundtrip_10min
description: "Test fixture of the IMU round-trip tests (noise-free; no estimator run, no bounds). Noise-free IMU round trip: turns, stops, slopes, speed humps, pothole (~605 s)."
origin: {lat_deg: 30.5, lon_deg: 114.3, h_m: 20.0}
start_time: {gps_week: 2200, sow_s: 100000}
route:
  type: segments
  static_start_s: 20
  static_end_s: 10
  initial_heading_deg: 10
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 60, speed_mps: 2.0}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 80, speed_mps: 2.5}
    - {type: stop, duration_s: 15}
    - {type: arc, radius_m: 8, angle_deg: -135, speed_mps: 1.5}
    - {type: straight, length_m: 120, speed_mps: 3.0}
    - {type: arc, radius_m: 5, angle_deg: 270, speed_mps: 1.5}
    - {type: straight, length_m: 100, speed_mps: 2.0}
    - {type: stop, duration_s: 20}
    - {type: arc, radius_m: 10, angle_deg: 180, speed_mps: 2.0}
    - {type: straight, length_m: 300, speed_mps: 2.0}
    - {type: arc, radius_m: 6, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 290, speed_mps: 2.0}
terrain:
  features:
    - {type: slope, at_m: 30, grade_percent: 8, transition_m: 6, hold_m: 20}
    - {type: slope, at_m: 300, grade_percent: -5, transition_m: 8, hold_m: 40}
    - {type: bump, at_m: 120, length_m: 1.0, height_m: 0.05}
    - {type: pothole, at_m: 200, length_m: 0.8, depth_m: 0.04, side: left}
    - {type: bump, at_m: 500, length_m: 1.0, height_m: 0.05, side: right}
    - {type: bump, at_m: 800, length_m: 1.0, height_m: 0.05}
sensors:
  imu: {rate_hz: 200, truth: {profile: ideal}}
  gnss: {enabled: false}
  odometer: {enabled: false}
