# Stands for: CI cut of the paper's experiment-1 on its camera world (scenarios/worlds/corridor_tunnel_world.yaml, IC-GVINS
# mode): the end of the corridor, the turn and the tunnel entrance with its GNSS loss. Bounds:
# scenarios/bounds/ci_corridor_tunnel_world.*.yaml (doc/scenario_library.md). The route's pieces at their sizes and speed
# (1.5 m/s, turns of radius 6 m, 5 cm bumps): a corridor of identical facades (0-25 m) with GNSS float between its walls,
# a 90° right turn, then the dark tunnel with lamps from 45 m to the end, a bump inside it at 60 m, and no GNSS from the
# tunnel entrance on (the full world's outage). 10 s static, 5 s static at the end (76 s). 640x512 at 10 Hz.
name: ci_corridor_tunnel_world
description: "CI cut of the paper's experiment-1 on its camera world (corridor_tunnel_world, IC-GVINS mode): a corridor of identical facades with GNSS float, a 90 deg turn (radius 6 m), the dark tunnel with lamps and a 5 cm bump, no GNSS from the tunnel entrance on, forward camera 640x512 at 10 Hz (76 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: segments
  static_start_s: 10
  static_end_s: 5
  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}
  segments:
    - {type: straight, length_m: 30, speed_mps: 1.5}
    - {type: arc, radius_m: 6, angle_deg: 90, speed_mps: 1.5}
    - {type: straight, length_m: 40, speed_mps: 1.5}
terrain:
  features:
    - {type: bump, at_m: 60, length_m: 0.5, height_m: 0.05}
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
world:
  clear_corridor_m: 2.5
  environments:
    - {type: corridor, from_m: 0, to_m: 25}
    - {type: tunnel, from_m: 45, to_m: 79.4}
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss:
    degraded:
      - {start_s: 10, length_s: 20, state: float}  # the corridor: from the start of motion to s = 25 m (30 s)
    outages:
      - {start_s: 43.3, length_s: 40}  # from the tunnel entrance (s = 45 m at 43.3 s) to the end
  odometer: {enabled: true}
  camera:
    width: 640
    height: 512
    fx: 400
    fy: 400
    cx: 319.5
    cy: 255.5
    k1: -0.05
    k2: 0.01
    p1: 0.0
    p2: 0.0
    rate_hz: 10
    td_ms: 0
    # Camera z forward = body x, camera x right = body y, camera y down = body z.
    T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]}
    photometric: {exposure_ms: 6, auto_exposure: true}
    dynamic_level: low
