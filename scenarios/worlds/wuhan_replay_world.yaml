# Stands for: Real route with a camera: the recorded 1616 s Wuhan vehicle track (13.3 km driven, up to 13.4 m/s; not a paper
# experiment) replayed through the pure-pursuit driver, with a rendered forward camera on an urban world generated
# along it (doc/world_generator.md): campus-style streets (buildings with window grids, lamp posts, fences, parked
# and moving cars) all along, a tree-lined stretch over 3.0-3.4 km where GNSS is float, two open stretches.
# A render-at-full-length input (no stored bounds, no CI test: the track file is referenced, not shipped; see
# scenarios/wuhan_replay.yaml and GVINS_DATA_DIR).
name: wuhan_replay_world
description: "Real route with a camera: replay of the recorded 1616 s Wuhan vehicle track (13.3 km, up to 13.4 m/s) with an ADIS16465 IMU and a rendered forward camera (640x512, 10 Hz) on an urban world generated along it; GNSS float under trees over 3.0-3.4 km."
origin: {lat_deg: 30.4604325443, lon_deg: 114.4725046685, h_m: 23.0}
start_time: {gps_week: 2200, sow_s: 357453}
seeds: {scenario: 1}
route:
  type: replay
  file: ../shared/data/wuhan_rtk_1616s.pos
  min_spacing_m: 2.0
  static_start_s: 20
  static_end_s: 10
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
    - {type: campus, from_m: 0, to_m: 3000, canopy: false}
    - {type: campus, from_m: 3000, to_m: 3400, canopy: true, canopy_gnss: float}
    - {type: campus, from_m: 3400, to_m: 6000, canopy: false}
    - {type: open, from_m: 6000, to_m: 7000}
    - {type: campus, from_m: 7000, to_m: 11000, canopy: false}
    - {type: open, from_m: 11000, to_m: 11600}
    - {type: campus, from_m: 11600, to_m: 13500, canopy: false}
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
