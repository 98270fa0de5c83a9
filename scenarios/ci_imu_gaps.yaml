# Stress case "IMU gaps and clock jitter", CI version: the IMU log of a cheap logger — stamps off the GNSS second
# grid (-0.588 ms, as i2Nav files) with 0.3 ms of jitter and a 20 ppm fast clock, 1 % of the records dropped at
# random, 0.5 % written twice, and three lost blocks of 0.2, 0.5 and 1.5 s while moving (sensors.imu.clock).
# ci_gins_offgrid is the milder one (jitter and one 1 s block). Bounds: scenarios/bounds/ci_imu_gaps.gins.yaml
# (doc/scenario_library.md). About 100 s.
name: ci_imu_gaps
description: "Stress case IMU gaps and clock jitter (CI): jittered, drifting, off-grid IMU stamps, 1 % dropped and 0.5 % duplicated records, three lost blocks up to 1.5 s (about 100 s)."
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
  imu:
    rate_hz: 200
    truth: {profile: adis16465}
    assumed: {profile: icgvins}
    clock:
      offset_ms: -0.588
      jitter_ms: 0.3
      drift_ppm: 20
      drop_rate: 0.01
      duplicate_rate: 0.005
      lost_blocks: [{start_s: 40, length_s: 0.2}, {start_s: 55, length_s: 0.5}, {start_s: 75, length_s: 1.5}]
  gnss:
    states:
      fixed: {white_h_m: 0.005, white_v_m: 0.01, gm_h_m: 0.005, gm_v_m: 0.01, gm_tau_s: 60}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
