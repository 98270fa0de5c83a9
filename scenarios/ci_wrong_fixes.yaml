# Stress case "GNSS wrong fixes", CI version: RTK fixes that are wrong by 0.5 to 3 m while reporting 2 cm
# (wrong ambiguity fixes: the receiver says fixed, the position is off), four episodes of 1 to 4 s, the rest
# RTK fixed. The estimator must reject or down-weight them (chi-square test on the GNSS factors) instead of
# following them. Bounds: scenarios/bounds/ci_wrong_fixes.gins.yaml (doc/scenario_library.md). About 100 s.
name: ci_wrong_fixes
description: "Stress case GNSS wrong fixes (CI): four episodes of fixes 0.5-3 m off that report 2 cm, ADIS16465 IMU, odometer (about 100 s)."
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
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    jumps:
      - {start_s: 35, length_s: 2, offset_ned_m: [0.5, 0.3, 0.0], reported_std_m: 0.02}
      - {start_s: 50, length_s: 4, offset_ned_m: [-1.5, 1.0, 0.8], reported_std_m: 0.02}
      - {start_s: 65, length_s: 1, offset_ned_m: [3.0, 0.0, 0.0], reported_std_m: 0.02}
      - {start_s: 80, length_s: 3, offset_ned_m: [0.0, -2.0, -1.0], reported_std_m: 0.02}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
