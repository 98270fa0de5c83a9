# Stands for: CI version of the paper's experiment-2 (open sky, RTK fixed all the time), GNSS/INS only. Bounds:
# scenarios/bounds/ci_gins.MODE.yaml (doc/scenario_library.md).
# CI: open-sky GNSS/INS, RTK fixed throughout, ADIS16465-class IMU. 20 s static, then a loop with turns.
name: ci_gins
description: "CI version of the paper's experiment-2 (open sky, RTK fixed all the time), GNSS/INS only. Open-sky loop with RTK fixed and an ADIS16465 IMU (about 100 s)."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357473}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 5
  initial_heading_deg: 30
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 20, speed_mps: 1.5}
    - {type: arc, radius_m: 5, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 15, speed_mps: 1.5}
    - {type: arc, radius_m: 5, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 15, speed_mps: 2.0}
    - {type: arc, radius_m: 4, angle_deg: 180, speed_mps: 1.5}
    - {type: straight, length_m: 12, speed_mps: 1.5}
terrain:
  features:
    - {type: slope, at_m: 10, grade_percent: 4, transition_m: 4, hold_m: 8}
    - {type: bump, at_m: 45, length_m: 0.6, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu:
    rate_hz: 200
    truth: {profile: adis16465}
    assumed: {profile: icgvins}
  gnss:
    states:
      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
