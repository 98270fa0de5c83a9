# Worked example of "a user's own world" (examples/own_world/README.md): your mesh, your route, our sensors.
# The scene (../scenes/courtyard/scene.yaml) is a hand-made OBJ in Blender's axes; the route is a loop of
# waypoints around its middle building, 12 m from it, driven by the pure-pursuit driver at 2 m/s: four left turns,
# about 180 m, 15 s static at the start. A forward camera at 10 Hz (640x512), RTK GNSS, an ADIS16465-class IMU.
# Relative paths resolve against the parent of this file's folder (examples/own_world), as a scenario in
# scenarios/ resolves against the repository root.
name: courtyard_loop
description: "Worked example of a user's own world: a loop around the courtyard's middle building with a forward camera (about 110 s)."
origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}
start_time: {gps_week: 2200, sow_s: 302400}
seeds: {scenario: 1}
route:
  type: waypoints
  static_start_s: 15
  static_end_s: 5
  initial_heading_deg: 90
  cruise_speed_mps: 2.0
  # north, east (m) of the origin; the courtyard's walls are at north +-40 m and east +-50 m, the building at
  # north +-8 m and east +-15 m.
  waypoints_ne_m: [[-20, 0], [-20, 27], [20, 27], [20, -27], [-20, -27], [-20, -5]]
vehicle:
  wheelbase_m: 0.6
  track_m: 0.5
  imu_height_m: 0.3
  antenna_lever_b_m: [-0.37, 0.008, -0.353]
  odometer_lever_b_m: [-0.3, 0.0, 0.2]
scene: scenes/courtyard/scene.yaml
sensors:
  imu: {rate_hz: 200, truth: {profile: adis16465}, assumed: {profile: icgvins}}
  odometer: {enabled: true, in_imu: false, rate_hz: 50}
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
    # Camera z forward = body x, camera x right = body y, camera y down = body z; 1.5 m above the ground.
    T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]}
    photometric: {exposure_ms: 6, auto_exposure: true}
