# Stands for: Full-length analog of the paper's experiment-1 (narrow corridors and a tunnel; figures only in the
# paper), route and GNSS/INS only. Bounds: scenarios/bounds/corridor_tunnel.MODE.yaml (doc/scenario_library.md).
name: corridor_tunnel
description: "Full-length analog of the paper's experiment-1 (narrow corridors and a tunnel; figures only in the paper), route and GNSS/INS only. Route-only version of the paper's narrow-corridor and tunnel experiment: 1151 m / ~832 s at ~1.5 m/s; degraded GNSS between buildings, no GNSS in the tunnel."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 30
  static_end_s: 10
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 350, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 250, speed_mps: 1.5}
    - {type: stop, duration_s: 12}
    - {type: arc, radius_m: 6, angle_deg: -90, speed_mps: 1.5}
    - {type: straight, length_m: 300, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 216, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 150, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 500, length_m: 0.5, height_m: 0.05}
    - {type: bump, at_m: 900, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    degraded:
      - {start_s: 200, length_s: 60, state: float}
      - {start_s: 300, length_s: 30, state: single}
    outages:
      - {start_s: 430, length_s: 80}
  odometer: {enabled: true}
