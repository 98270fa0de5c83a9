# Test input of tests/tools/gins_run_scorer_test.cpp (not a CI scenario: no bounds): two laps of a 20 x 30 m loop
# at 3 m/s (about 200 m, so that the relative errors at 50..200 m all have pairs and the scorer's window settles),
# GNSS outages of 10 s every 30 s after 35 s.
name: scorer_two_laps
description: "Test input: two laps at 3 m/s with periodic 10 s GNSS outages (about 95 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 15
  static_end_s: 2
  limits: {max_accel_mps2: 0.8, max_jerk_mps3: 0.8, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 30, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 20, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 30, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 20, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 30, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 20, speed_mps: 3.0}
    - {type: arc, radius_m: 8, angle_deg: 90, speed_mps: 3.0}
    - {type: straight, length_m: 30, speed_mps: 3.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    outages:
      - {start_s: 35, length_s: 10, period_s: 30}
  odometer: {enabled: true}
