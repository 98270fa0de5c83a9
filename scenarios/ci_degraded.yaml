# Stands for: Stress case GNSS degraded and wrong fixes, CI version (float, single point, one wrong fix;
# ci_wrong_fixes has four). Bounds: scenarios/bounds/ci_degraded.MODE.yaml (doc/scenario_library.md).
name: ci_degraded
description: "Stress case GNSS degraded and wrong fixes, CI version (float, single point, one wrong fix; ci_wrong_fixes has four). Float and single-point periods, a wrong fix with a small reported sigma, optimistic sigma (about 110 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: waypoints
  static_start_s: 15
  static_end_s: 5
  cruise_speed_mps: 1.5
  waypoints_ne_m: [[0, 0], [40, 0], [40, 30], [0, 30], [0, 5]]
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_lateral_accel_mps2: 1.0}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    reported_sigma: optimistic
    reported_sigma_factor: 2
    degraded:
      - {start_s: 40, length_s: 15, state: float}
      - {start_s: 70, length_s: 10, state: single}
    jumps:
      - {start_s: 60, length_s: 3, offset_ned_m: [1.5, -1.0, 0.5], reported_std_m: 0.02}
  odometer: {enabled: true, in_imu: true}
