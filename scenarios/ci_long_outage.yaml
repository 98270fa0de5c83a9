# Stress case "long outages", CI version: one GNSS outage of 60 s while driving (the paper's tunnel of
# experiment-1 is 110 m; here 60 s at 1.5 m/s, ~90 m, with turns), the IMU and the wheel odometer alone in between.
# Bounds: scenarios/bounds/ci_long_outage.gins.yaml (doc/scenario_library.md). About 115 s.
name: ci_long_outage
description: "Stress case long outages (CI): GNSS/INS + odometer through one 60 s GNSS outage with turns (about 115 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 3
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 25, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 30, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 30, speed_mps: 1.5}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 1.5}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    outages:
      - {start_s: 35, length_s: 60}
  odometer: {enabled: true}
