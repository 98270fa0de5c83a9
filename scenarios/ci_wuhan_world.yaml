# Stands for: Real route with a camera, CI cut: the Wuhan replay on its urban camera world
# (scenarios/worlds/wuhan_replay_world.yaml, IC-GVINS mode; not a paper experiment): a literal 88 s slice of the
# recorded track, shipped in the repository (scenarios/data/wuhan_rtk_excerpt_357809_357897.pos, rows 337-425 of
# wuhan_rtk_1616s.pos, SOW 357809-357897), so CI needs no data folder. Bounds: scenarios/bounds/ci_wuhan_world.*.yaml
# (doc/scenario_library.md). The car waits at a junction, turns left by about 85 deg while speeding up, drives about 600
# m straight at 9-11.3 m/s, slows to 5 m/s and turns right by about 80 deg (about 750 m). Campus-style streets all along
# (buildings with window grids, lamp posts, fences, parked and moving cars), as the full world. The full world's
# tree-lined stretch begins 374 m into this slice (global 3000 m): here trees with GNSS float over 370-620 m, on the
# fast straight, and GNSS back for the turn at the end. 10 s static, the 88 s of the track, braking to a stop, 5 s
# static (107 s). 640x512 at 10 Hz.
name: ci_wuhan_world
description: "Real route with a camera, CI cut: the Wuhan replay on its urban camera world (wuhan_replay_world, IC-GVINS mode; not a paper experiment): 88 s of the recorded track shipped as an excerpt, a stop, a left turn, 600 m straight at up to 11.3 m/s with trees and GNSS float over 370-620 m, a right turn; campus-style streets, forward camera 640x512 at 10 Hz (107 s)."
origin: {lat_deg: 30.4567957421, lon_deg: 114.4679803809, h_m: 30.5}
# start_time.sow_s = first recorded SOW (357809) - static_start_s, so simulated and recorded SOW agree.
start_time: {gps_week: 2200, sow_s: 357799}
seeds: {scenario: 1}
route:
  type: replay
  file: scenarios/data/wuhan_rtk_excerpt_357809_357897.pos
  min_spacing_m: 2.0
  static_start_s: 10
  static_end_s: 5
  lookahead_min_m: 4.0
  lookahead_time_s: 0.8
  limits: {max_accel_mps2: 3.0, max_jerk_mps3: 3.0, max_yaw_rate_dps: 45, max_yaw_accel_dps2: 60, max_lateral_accel_mps2: 4.0}
vehicle:
  wheelbase_m: 2.7
  track_m: 1.6
  antenna_lever_b_m: [-0.37, 0.008, -1.2]
  odometer_lever_b_m: [-1.3, 0.0, 0.3]
world:
  clear_corridor_m: 4.0
  environments:
    - {type: campus, from_m: 0, to_m: 370, canopy: false}
    - {type: campus, from_m: 370, to_m: 620, canopy: true, canopy_gnss: float}
    - {type: campus, from_m: 620, to_m: 800, canopy: false}
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  gnss: {}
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
