# Stands for: Main job (README): the demo of GNSS/INS on a campus loop, not a paper experiment. Bounds:
# scenarios/bounds/default.MODE.yaml (doc/scenario_library.md).
name: default
description: "Main job (README): the demo of GNSS/INS on a campus loop, not a paper experiment. The README main scenario: a 5-minute campus loop with turns, a stop, a slope, speed bumps and one 30 s GNSS outage."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 10
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 60, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 50, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 60, speed_mps: 2.0}
    - {type: stop, duration_s: 8}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 50, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 40, speed_mps: 1.5}
    - {type: arc, radius_m: 10, angle_deg: -180, speed_mps: 1.5}
    - {type: straight, length_m: 30, speed_mps: 1.5}
terrain:
  features:
    - {type: slope, at_m: 20, grade_percent: 5, transition_m: 5, hold_m: 15}
    - {type: bump, at_m: 100, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 230, length_m: 0.5, height_m: 0.05}
    - {type: pothole, at_m: 300, length_m: 0.4, depth_m: 0.03, side: left}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    outages:
      - {start_s: 150, length_s: 30}
  odometer: {enabled: true}
