# Stands for: Stress case long outages, periodic CI version (ci_long_outage has one 60 s outage). Bounds:
# scenarios/bounds/ci_outage.MODE.yaml (doc/scenario_library.md).
name: ci_outage
description: "Stress case long outages, periodic CI version (ci_long_outage has one 60 s outage). GNSS/INS with scheduled outages: 20 s every 45 s after 40 s (about 120 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 20
  static_end_s: 3
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 30, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 25, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 30, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 14, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 20, length_m: 0.5, height_m: 0.04}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    outages:
      - {start_s: 40, length_s: 20, period_s: 45}
  odometer: {enabled: true}
