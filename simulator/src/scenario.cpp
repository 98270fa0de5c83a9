#include "gvins/simulator/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/common/units.h"
#include "yaml_reader.h"

namespace gvins::sim {

namespace {

using detail::YamlMap;

// Reads the IMU error keys on top of a named base profile. Units are in the key names.
ImuErrorProfile readImuProfile(const YamlMap& m, const std::string& default_profile) {
  const std::string name = m.getString("profile", default_profile);
  ImuErrorProfile p;
  try {
    p = imuProfile(name);
  } catch (const InputError& e) {
    m.fail("profile", e.what());
  }
  auto rd = [&](const char* key, double& field, double to_si) {
    if (m.has(key)) {
      const double v = m.getDouble(key);
      m.checkNonNegative(key, v);
      field = v * to_si;
    } else {
      m.getDouble(key, 0.0);  // marks the key as known
    }
  };
  rd("arw_deg_per_sqrt_hr", p.noise.gyro_arw, kDegPerSqrtHour);
  rd("vrw_m_per_s_per_sqrt_hr", p.noise.accel_vrw, kMPerSPerSqrtHour);
  rd("gyro_bias_gm_std_deg_per_hr", p.noise.gyro_bias_std, kDegPerHour);
  rd("gyro_bias_gm_tau_s", p.gyro_bias_gm_tau, 1.0);
  rd("accel_bias_gm_std_mgal", p.noise.accel_bias_std, kMilliGal);
  rd("accel_bias_gm_tau_s", p.accel_bias_gm_tau, 1.0);
  rd("gyro_bias_rw_deg_per_hr_per_sqrt_hr", p.gyro_bias_rw, kDegPerHourPerSqrtHour);
  rd("accel_bias_rw_mgal_per_sqrt_hr", p.accel_bias_rw, kMilliGalPerSqrtHour);
  rd("gyro_turn_on_deg_per_hr", p.gyro_turn_on, kDegPerHour);
  rd("accel_turn_on_mgal", p.accel_turn_on, kMilliGal);
  rd("gyro_scale_ppm", p.noise.gyro_scale_std, kPpm);
  rd("accel_scale_ppm", p.accel_scale, kPpm);
  rd("gyro_misalignment_deg", p.noise.gyro_misalignment_std, kDegToRad);
  rd("accel_misalignment_deg", p.accel_misalignment, kDegToRad);
  rd("gyro_quantum_rad", p.gyro_quantum, 1.0);
  rd("accel_quantum_m_per_s", p.accel_quantum, 1.0);
  rd("gyro_g_sensitivity_deg_per_hr_per_g", p.gyro_g_sensitivity, kDegPerHourPerG);
  rd("gyro_saturation_deg_per_s", p.gyro_saturation, kDegToRad);
  rd("accel_saturation_g", p.accel_saturation, kStandardGravity);
  rd("bias_corr_time_s", p.noise.bias_corr_time, 1.0);
  if (p.noise.gyro_bias_std > 0 && p.gyro_bias_gm_tau <= 0) m.fail("gyro_bias_gm_tau_s", "must be > 0");
  if (p.noise.accel_bias_std > 0 && p.accel_bias_gm_tau <= 0) m.fail("accel_bias_gm_tau_s", "must be > 0");
  if (p.noise.bias_corr_time <= 0) m.fail("bias_corr_time_s", "must be > 0");
  m.finish();
  return p;
}

GnssStateError readGnssState(const YamlMap& m, GnssStateError e) {
  auto rd = [&](const char* key, double& field) {
    field = m.getDouble(key, field);
    m.checkNonNegative(key, field);
  };
  rd("white_h_m", e.white_h);
  rd("white_v_m", e.white_v);
  rd("gm_h_m", e.gm_h);
  rd("gm_v_m", e.gm_v);
  e.gm_tau = m.getDouble("gm_tau_s", e.gm_tau);
  m.checkPositive("gm_tau_s", e.gm_tau);
  m.finish();
  return e;
}

using InsideRoute = Scenario::InsideRoute;

std::vector<TimeWindow> readWindows(const YamlMap& parent, const std::string& key, std::vector<InsideRoute>* inside) {
  std::vector<TimeWindow> out;
  for (const YamlMap& w : parent.getMapList(key)) {
    TimeWindow base;
    base.start = w.getDouble("start_s");
    inside->push_back({w.path() + ".start_s", base.start, false});
    base.length = w.getDouble("length_s");
    w.checkNonNegative("start_s", base.start);
    w.checkPositive("length_s", base.length);
    const double period = w.getDouble("period_s", 0.0);
    w.checkNonNegative("period_s", period);
    if (period > 0 && period <= base.length) w.fail("period_s", "must exceed length_s");
    const int count = w.getInt("count", period > 0 ? 1000000 : 1);
    if (count < 1) w.fail("count", "must be >= 1");
    if (period <= 0 && count != 1) w.fail("count", "needs period_s");
    // A schedule without count/until is expanded over one day (longer than any scenario), so the list stays
    // short and every window is explicit for the evaluation of outages.
    const double until = w.getDouble("until_s", 86400.0);
    w.finish();
    for (int i = 0; i < count; ++i) {
      const TimeWindow t{base.start + i * period, base.length};
      if (i > 0 && t.start >= until) break;
      out.push_back(t);
      if (period <= 0) break;
    }
  }
  return out;
}

GnssFixState parseFixState(const YamlMap& m, const std::string& key) {
  const std::string s = m.getString(key);
  if (s == "fixed") return GnssFixState::kFixed;
  if (s == "float") return GnssFixState::kFloat;
  if (s == "single") return GnssFixState::kSingle;
  if (s == "none") return GnssFixState::kNone;
  m.fail(key, "expected fixed, float, single or none");
}

// Real-log artefacts of one sensor's log (clock_artifacts.h) with nominal sample period `period` (s).
ClockArtifacts readClockArtifacts(const YamlMap& c, double period, std::vector<InsideRoute>* inside) {
  ClockArtifacts a;
  const double period_ms = period / kMilliSecond;
  a.offset = c.getDouble("offset_ms", 0.0);
  if (!(std::abs(a.offset) < period_ms)) {
    c.fail("offset_ms", "must lie inside (-" + std::to_string(period_ms) + ", " + std::to_string(period_ms) +
                            ") ms, one sample period (only the phase of the sampling matters)");
  }
  a.offset *= kMilliSecond;
  a.jitter_std = c.getDouble("jitter_ms", 0.0);
  // ±4σ clipping keeps the stamps increasing while 8σ < one period.
  c.checkRange("jitter_ms", a.jitter_std, 0.0, period_ms / 10.0);
  a.jitter_std *= kMilliSecond;
  a.drift = c.getDouble("drift_ppm", 0.0);
  c.checkRange("drift_ppm", a.drift, -1000.0, 1000.0);
  a.drift *= kPpm;
  a.drop_rate = c.getDouble("drop_rate", 0.0);
  c.checkRange("drop_rate", a.drop_rate, 0.0, 0.5);
  a.duplicate_rate = c.getDouble("duplicate_rate", 0.0);
  c.checkRange("duplicate_rate", a.duplicate_rate, 0.0, 0.5);
  for (const YamlMap& b : c.getMapList("lost_blocks")) {
    ClockWindow w;
    w.start = b.getDouble("start_s");
    b.checkNonNegative("start_s", w.start);
    w.length = b.getDouble("length_s");
    b.checkPositive("length_s", w.length);
    b.finish();
    inside->push_back({b.path() + ".start_s", w.start, false});
    a.lost_blocks.push_back(w);
  }
  c.finish();
  return a;
}

void readRoute(const YamlMap& r, const std::string& repo_root, RouteConfig& route) {
  const std::string type = r.getString("type");
  route.static_start = r.getDouble("static_start_s", route.static_start);
  r.checkRange("static_start_s", route.static_start, 10.0, 3600.0);
  route.static_end = r.getDouble("static_end_s", route.static_end);
  r.checkRange("static_end_s", route.static_end, 0.0, 3600.0);
  route.initial_heading = r.getDouble("initial_heading_deg", 0.0) * kDegToRad;
  {
    const Eigen::Vector3d ne = r.getVector3("start_ned_m", Eigen::Vector3d::Zero());
    if (ne.z() != 0.0) r.fail("start_ned_m", "the down component must be 0 (the route starts on the origin's height)");
    if (ne.head<2>().norm() > 50000.0) r.fail("start_ned_m", "more than 50 km from the origin");
    route.start_ne = ne.head<2>();
  }
  const YamlMap lim = r.getMap("limits");
  route.limits.max_accel = lim.getDouble("max_accel_mps2", route.limits.max_accel);
  lim.checkRange("max_accel_mps2", route.limits.max_accel, 0.01, 10.0);
  route.limits.max_jerk = lim.getDouble("max_jerk_mps3", route.limits.max_jerk);
  lim.checkRange("max_jerk_mps3", route.limits.max_jerk, 0.01, 50.0);
  route.limits.max_yaw_rate = lim.getDouble("max_yaw_rate_dps", 30.0) * kDegToRad;
  lim.checkRange("max_yaw_rate_dps", route.limits.max_yaw_rate * kRadToDeg, 0.1, 180.0);
  route.limits.max_yaw_accel = lim.getDouble("max_yaw_accel_dps2", 20.0) * kDegToRad;
  lim.checkRange("max_yaw_accel_dps2", route.limits.max_yaw_accel * kRadToDeg, 0.1, 360.0);
  route.limits.max_lateral_accel = lim.getDouble("max_lateral_accel_mps2", route.limits.max_lateral_accel);
  lim.checkRange("max_lateral_accel_mps2", route.limits.max_lateral_accel, 0.05, 10.0);
  lim.finish();
  if (r.has("speed_variation")) {
    if (type != "segments") r.fail("speed_variation", "only a segments route has it");
    const YamlMap v = r.getMap("speed_variation");
    route.speed_variation.fraction = v.getDouble("fraction", 0.0);
    v.checkRange("fraction", route.speed_variation.fraction, 0.0, 0.5);
    route.speed_variation.period = v.getDouble("period_s", route.speed_variation.period);
    v.checkRange("period_s", route.speed_variation.period, 2.0, 600.0);
    v.finish();
  }

  if (type == "segments") {
    route.kind = RouteConfig::Kind::kSegments;
    bool moved = false;
    for (const YamlMap& s : r.getMapList("segments", true)) {
      RouteSegment seg;
      const std::string kind = s.getString("type");
      if (kind == "straight") {
        seg.kind = RouteSegment::Kind::kStraight;
        seg.length = s.getDouble("length_m");
        s.checkRange("length_m", seg.length, 0.1, 1e6);
      } else if (kind == "arc") {
        seg.kind = RouteSegment::Kind::kArc;
        seg.radius = s.getDouble("radius_m");
        s.checkRange("radius_m", seg.radius, 0.5, 1e6);
        seg.angle = s.getDouble("angle_deg") * kDegToRad;
        if (seg.angle == 0.0 || std::abs(seg.angle) > 4 * kPi) s.fail("angle_deg", "must be non-zero, |angle| <= 720");
      } else if (kind == "stop") {
        seg.kind = RouteSegment::Kind::kStop;
        seg.duration = s.getDouble("duration_s");
        s.checkRange("duration_s", seg.duration, 0.0, 36000.0);
      } else {
        s.fail("type", "expected straight, arc or stop");
      }
      if (seg.kind != RouteSegment::Kind::kStop) {
        seg.speed = s.getDouble("speed_mps");
        s.checkRange("speed_mps", seg.speed, 0.1, 40.0);
        if (seg.speed > 0.5) moved = true;
      }
      s.finish();
      route.segments.push_back(seg);
    }
    if (route.segments.empty()) r.fail("segments", "needs at least one segment");
    if (!moved) r.fail("segments", "the route must move faster than 0.5 m/s somewhere");
  } else if (type == "waypoints") {
    route.kind = RouteConfig::Kind::kWaypoints;
    const YAML::Node wps = r.raw("waypoints_ne_m");
    if (!wps || !wps.IsSequence() || wps.size() < 2)
      r.fail("waypoints_ne_m", "expected a list of >= 2 [north, east] pairs");
    for (size_t i = 0; i < wps.size(); ++i) {
      if (!wps[i].IsSequence() || wps[i].size() != 2) {
        r.fail("waypoints_ne_m", "entry " + std::to_string(i) + " is not a [north, east] pair");
      }
      route.waypoints_ne.emplace_back(wps[i][0].as<double>(), wps[i][1].as<double>());
    }
    route.cruise_speed = r.getDouble("cruise_speed_mps", route.cruise_speed);
    r.checkRange("cruise_speed_mps", route.cruise_speed, 0.6, 40.0);
  } else if (type == "replay") {
    route.kind = RouteConfig::Kind::kReplay;
    std::string f = r.getString("file");
    std::filesystem::path p(f);
    if (p.is_relative() && !repo_root.empty()) p = std::filesystem::path(repo_root) / p;
    route.replay_file = p.lexically_normal().string();
    route.replay_max_duration = r.getDouble("max_duration_s", 0.0);
    r.checkNonNegative("max_duration_s", route.replay_max_duration);
    route.replay_min_spacing = r.getDouble("min_spacing_m", route.replay_min_spacing);
    r.checkRange("min_spacing_m", route.replay_min_spacing, 0.1, 100.0);
  } else {
    r.fail("type", "expected segments, waypoints or replay");
  }
  if (route.kind != RouteConfig::Kind::kSegments) {
    route.lookahead_min = r.getDouble("lookahead_min_m", route.lookahead_min);
    r.checkRange("lookahead_min_m", route.lookahead_min, 0.5, 100.0);
    route.lookahead_time = r.getDouble("lookahead_time_s", route.lookahead_time);
    r.checkRange("lookahead_time_s", route.lookahead_time, 0.1, 10.0);
  }
  r.finish();
}

void readTerrain(const YamlMap& t, TerrainConfig& terrain, std::vector<InsideRoute>* inside) {
  for (const YamlMap& f : t.getMapList("features")) {
    TerrainFeature tf;
    const std::string kind = f.getString("type");
    tf.at = f.getDouble("at_m");
    f.checkNonNegative("at_m", tf.at);
    inside->push_back({f.path() + ".at_m", tf.at, true});
    if (kind == "slope") {
      tf.kind = TerrainFeature::Kind::kSlope;
      tf.grade = f.getDouble("grade_percent") / 100.0;
      f.checkRange("grade_percent", tf.grade * 100.0, -30.0, 30.0);
      tf.length = f.getDouble("transition_m", 5.0);
      f.checkRange("transition_m", tf.length, 0.5, 1000.0);
      tf.hold = f.getDouble("hold_m", 0.0);
      f.checkNonNegative("hold_m", tf.hold);
    } else if (kind == "bump" || kind == "pothole") {
      tf.kind = kind == "bump" ? TerrainFeature::Kind::kBump : TerrainFeature::Kind::kPothole;
      tf.length = f.getDouble("length_m");
      f.checkRange("length_m", tf.length, 0.1, 20.0);
      tf.height = f.getDouble(kind == "bump" ? "height_m" : "depth_m");
      f.checkRange(kind == "bump" ? "height_m" : "depth_m", tf.height, 0.001, 0.5);
      const std::string side = f.getString("side", "both");
      if (side == "both")
        tf.side = TerrainFeature::Side::kBoth;
      else if (side == "left")
        tf.side = TerrainFeature::Side::kLeft;
      else if (side == "right")
        tf.side = TerrainFeature::Side::kRight;
      else
        f.fail("side", "expected both, left or right");
    } else {
      f.fail("type", "expected slope, bump or pothole");
    }
    f.finish();
    terrain.features.push_back(tf);
  }
  const YamlMap v = t.getMap("vibration");
  terrain.vibration_amplitude = v.getDouble("amplitude_m", 0.0);
  v.checkRange("amplitude_m", terrain.vibration_amplitude, 0.0, 0.05);
  terrain.vibration_frequency = v.getDouble("frequency_hz", terrain.vibration_frequency);
  v.checkRange("frequency_hz", terrain.vibration_frequency, 0.5, 40.0);
  v.finish();
  t.finish();
}

void readGnss(const YamlMap& g, GnssConfig& gnss, std::vector<InsideRoute>* inside) {
  gnss.enabled = g.getBool("enabled", true);
  gnss.rate = g.getDouble("rate_hz", 1.0);
  if (gnss.rate != 1.0 && gnss.rate != 2.0 && gnss.rate != 5.0 && gnss.rate != 10.0) {
    g.fail("rate_hz", "expected 1, 2, 5 or 10 (epochs at integer fractions of a GPS second)");
  }
  const YamlMap st = g.getMap("states");
  gnss.fixed = readGnssState(st.getMap("fixed"), gnss.fixed);
  gnss.floating = readGnssState(st.getMap("float"), gnss.floating);
  gnss.single = readGnssState(st.getMap("single"), gnss.single);
  st.finish();
  const std::string rep = g.getString("reported_sigma", "honest");
  if (rep == "honest")
    gnss.reported = GnssConfig::Reported::kHonest;
  else if (rep == "optimistic")
    gnss.reported = GnssConfig::Reported::kOptimistic;
  else if (rep == "pessimistic")
    gnss.reported = GnssConfig::Reported::kPessimistic;
  else
    g.fail("reported_sigma", "expected honest, optimistic or pessimistic");
  gnss.reported_factor = g.getDouble("reported_sigma_factor", gnss.reported_factor);
  g.checkRange("reported_sigma_factor", gnss.reported_factor, 1.0, 100.0);
  gnss.outages = readWindows(g, "outages", inside);
  gnss.no_gnss_after = g.getDouble("no_gnss_after_s", -1.0);
  if (gnss.no_gnss_after >= 0) inside->push_back({g.path() + ".no_gnss_after_s", gnss.no_gnss_after, false});
  for (const YamlMap& j : g.getMapList("jumps")) {
    GnssJump jump;
    jump.start = j.getDouble("start_s");
    j.checkNonNegative("start_s", jump.start);
    inside->push_back({j.path() + ".start_s", jump.start, false});
    jump.length = j.getDouble("length_s", 1.0);
    j.checkPositive("length_s", jump.length);
    jump.offset_ned = j.getVector3("offset_ned_m");
    jump.reported_std = j.getDouble("reported_std_m", jump.reported_std);
    j.checkPositive("reported_std_m", jump.reported_std);
    j.finish();
    gnss.jumps.push_back(jump);
  }
  for (const YamlMap& d : g.getMapList("degraded")) {
    GnssDegraded deg;
    deg.start = d.getDouble("start_s");
    d.checkNonNegative("start_s", deg.start);
    inside->push_back({d.path() + ".start_s", deg.start, false});
    deg.length = d.getDouble("length_s");
    d.checkPositive("length_s", deg.length);
    deg.state = parseFixState(d, "state");
    d.finish();
    gnss.degraded.push_back(deg);
  }
  g.finish();
}

WorldEnvironment::Type parseEnvironmentType(const YamlMap& m, const std::string& key) {
  const std::string s = m.getString(key);
  if (s == "open") return WorldEnvironment::Type::kOpen;
  if (s == "playground") return WorldEnvironment::Type::kPlayground;
  if (s == "campus") return WorldEnvironment::Type::kCampus;
  if (s == "corridor") return WorldEnvironment::Type::kCorridor;
  if (s == "tunnel") return WorldEnvironment::Type::kTunnel;
  if (s == "textureless") return WorldEnvironment::Type::kTextureless;
  m.fail(key, "expected open, playground, campus, corridor, tunnel or textureless");
}

// The `world:` section (doc/world_generator.md): environments by travelled distance, corridor and ground sizes.
void readWorld(const YamlMap& w, WorldConfig& world, std::vector<InsideRoute>* inside) {
  world.enabled = true;
  world.clear_corridor = w.getDouble("clear_corridor_m", world.clear_corridor);
  w.checkRange("clear_corridor_m", world.clear_corridor, 0.5, 15.0);
  world.road_width = w.getDouble("road_width_m", world.road_width);
  w.checkRange("road_width_m", world.road_width, 1.0, 30.0);
  if (world.road_width / 2.0 > world.clear_corridor) {
    w.fail("road_width_m", "half the road is wider than clear_corridor_m: objects would stand on the road");
  }
  world.margin = w.getDouble("margin_m", world.margin);
  w.checkRange("margin_m", world.margin, 10.0, 500.0);
  world.field_cell = w.getDouble("field_cell_m", world.field_cell);
  w.checkRange("field_cell_m", world.field_cell, 0.5, 20.0);
  double previous_end = 0.0;
  for (const YamlMap& e : w.getMapList("environments")) {
    WorldEnvironment env;
    env.type = parseEnvironmentType(e, "type");
    env.from = e.getDouble("from_m");
    e.checkNonNegative("from_m", env.from);
    if (env.from < previous_end) e.fail("from_m", "overlaps the previous environment (ends at " +
                                              std::to_string(previous_end) + " m); list them in order");
    inside->push_back({e.path() + ".from_m", env.from, true});
    env.to = e.getDouble("to_m");
    if (env.to <= env.from) e.fail("to_m", "must be greater than from_m");
    previous_end = env.to;
    env.density = e.getDouble("density", env.density);
    e.checkRange("density", env.density, 0.0, 4.0);
    if (env.type == WorldEnvironment::Type::kCampus) {
      env.canopy = e.getBool("canopy", env.canopy);
      if (e.has("canopy_gnss")) env.canopy_state = parseFixState(e, "canopy_gnss");
    }
    e.finish();
    world.environments.push_back(env);
  }
  w.finish();
}

void readOdometer(const YamlMap& o, OdometerConfig& odo, std::vector<InsideRoute>* inside) {
  odo.enabled = o.getBool("enabled", odo.enabled);
  odo.in_imu = o.getBool("in_imu", odo.in_imu);
  odo.rate = o.getDouble("rate_hz", odo.rate);
  o.checkRange("rate_hz", odo.rate, 1.0, 1000.0);
  odo.scale_std = o.getDouble("scale_std_percent", odo.scale_std * 100.0) / 100.0;
  o.checkRange("scale_std_percent", odo.scale_std * 100.0, 0.0, 20.0);
  odo.scale_drift_std = o.getDouble("scale_drift_std_percent", odo.scale_drift_std * 100.0) / 100.0;
  o.checkRange("scale_drift_std_percent", odo.scale_drift_std * 100.0, 0.0, 20.0);
  odo.scale_drift_tau = o.getDouble("scale_drift_tau_s", odo.scale_drift_tau);
  o.checkPositive("scale_drift_tau_s", odo.scale_drift_tau);
  odo.white = o.getDouble("white_mps", odo.white);
  o.checkRange("white_mps", odo.white, 0.0, 5.0);
  odo.quantum = o.getDouble("quantum_mps", odo.quantum);
  o.checkRange("quantum_mps", odo.quantum, 0.0, 1.0);
  odo.slips = readWindows(o, "slips", inside);
  odo.slip_factor = o.getDouble("slip_factor", odo.slip_factor);
  o.checkRange("slip_factor", odo.slip_factor, -1.0, 10.0);
  o.finish();
}

}  // namespace

namespace {
// One strict read of a loaded scenario tree (throws InputError at the first problem).
Scenario readScenario(const YAML::Node& root, const std::string& file, const std::string& repo_root,
                      const std::shared_ptr<YamlMap::Context>& context);
}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& file, const std::string& repo_root) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "", std::string("YAML syntax: ") + e.msg);
  }
  if (!root || root.IsNull()) {
    throw InputError(file, 1, "(top level)", "the file is empty: a scenario is a YAML map (doc/scenario_schema.md)");
  }
  if (!root.IsMap()) {
    throw InputError(
        file, root.Mark().line + 1, "(top level)",
        std::string("a scenario file must be a YAML map, got a ") + (root.IsSequence() ? "sequence" : "scalar"));
  }
  auto context = std::make_shared<YamlMap::Context>();
  try {
    return readScenario(root, file, repo_root, context);
  } catch (const InputError& missing) {
    if (!context->typo) throw;
    // A required key is missing and an unread key of its map is one typo away. Read again with a copy of that
    // key's value under the missing name (range checks of the copy skipped): if the read then asks for the other
    // key, it is a key of its own (report the missing key); if it calls it unknown, it was the misspelling.
    const YamlMap::Context::Typo t = *context->typo;
    const std::string candidate_path = t.map_path.empty() ? t.candidate : t.map_path + "." + t.candidate;
    YAML::Node map = t.map;
    map[t.missing] = YAML::Clone(map[t.candidate]);
    auto again = std::make_shared<YamlMap::Context>();
    again->lenient = t.map_path.empty() ? t.missing : t.map_path + "." + t.missing;
    bool misspelt = false;
    try {
      readScenario(root, file, repo_root, again);
    } catch (const InputError& e) {
      misspelt = std::string(e.what()).find(": " + candidate_path + ": unknown key") != std::string::npos;
    }
    if (!misspelt || again->asked.count(candidate_path) != 0) throw missing;
    throw InputError(file, t.line, candidate_path,
                     "unknown key '" + t.candidate + "' (did you mean '" + t.missing + "'?)");
  }
}

namespace {

Scenario readScenario(const YAML::Node& root, const std::string& file, const std::string& repo_root,
                      const std::shared_ptr<YamlMap::Context>& context) {
  Scenario sc;
  sc.file = file;
  const YamlMap top(root, file, "", context);
  try {
    sc.name = top.getString("name");
    sc.description = top.getString("description", "");

    const YamlMap o = top.getMap("origin", true);
    sc.origin.lat = o.getDouble("lat_deg") * kDegToRad;
    o.checkRange("lat_deg", sc.origin.lat * kRadToDeg, -85.0, 85.0);
    sc.origin.lon = o.getDouble("lon_deg") * kDegToRad;
    o.checkRange("lon_deg", sc.origin.lon * kRadToDeg, -180.0, 360.0);
    sc.origin.h = o.getDouble("h_m");
    o.checkRange("h_m", sc.origin.h, -500.0, 9000.0);
    o.finish();

    const YamlMap t = top.getMap("start_time", true);
    sc.start_week = t.getInt("gps_week");
    t.checkRange("gps_week", sc.start_week, 0, 9999);
    sc.start_sow = t.getDouble("sow_s");
    t.checkRange("sow_s", sc.start_sow, 0.0, 604800.0 - 86400.0);
    t.finish();
    sc.start_time = fromWeekSow(sc.start_week, sc.start_sow);

    const YamlMap seeds = top.getMap("seeds");
    sc.world_seed = seeds.getSeed("scenario", 1);
    sc.seed = seeds.getSeed("sensors", sc.world_seed);
    sc.camera_seed = seeds.getSeed("camera", sc.world_seed);
    seeds.finish();

    readRoute(top.getMap("route", true), repo_root, sc.route);
    readTerrain(top.getMap("terrain"), sc.terrain, &sc.inside_route);

    const YamlMap v = top.getMap("vehicle");
    sc.vehicle.wheelbase = v.getDouble("wheelbase_m", sc.vehicle.wheelbase);
    v.checkRange("wheelbase_m", sc.vehicle.wheelbase, 0.1, 10.0);
    sc.vehicle.track = v.getDouble("track_m", sc.vehicle.track);
    v.checkRange("track_m", sc.vehicle.track, 0.1, 5.0);
    sc.vehicle.antenna_lever_b = v.getVector3("antenna_lever_b_m", sc.vehicle.antenna_lever_b);
    sc.vehicle.odometer_lever_b = v.getVector3("odometer_lever_b_m", sc.vehicle.odometer_lever_b);
    sc.vehicle.imu_height = v.getDouble("imu_height_m", sc.vehicle.imu_height);
    v.checkRange("imu_height_m", sc.vehicle.imu_height, 0.0, 10.0);
    if (sc.vehicle.antenna_lever_b.norm() > 10.0) v.fail("antenna_lever_b_m", "longer than 10 m");
    if (sc.vehicle.odometer_lever_b.norm() > 10.0) v.fail("odometer_lever_b_m", "longer than 10 m");
    v.finish();

    const YamlMap sensors = top.getMap("sensors", true);
    const YamlMap imu = sensors.getMap("imu", true);
    sc.imu.rate = imu.getDouble("rate_hz", sc.imu.rate);
    if (sc.imu.rate != 100.0 && sc.imu.rate != 200.0 && sc.imu.rate != 400.0 && sc.imu.rate != 1000.0) {
      imu.fail("rate_hz", "expected 100, 200, 400 or 1000");
    }
    sc.imu.earth_rotation = imu.getBool("earth_rotation", true);
    sc.imu.truth = readImuProfile(imu.getMap("truth", true), "ideal");
    sc.imu.assumed = readImuProfile(imu.getMap("assumed"), "icgvins");
    sc.imu.clock = readClockArtifacts(imu.getMap("clock"), 1.0 / sc.imu.rate, &sc.inside_route);
    imu.finish();
    readGnss(sensors.getMap("gnss"), sc.gnss, &sc.inside_route);
    readOdometer(sensors.getMap("odometer"), sc.odometer, &sc.inside_route);
    // Camera extension point: kept raw for the camera simulator, which validates it with its own loader.
    sc.camera = sensors.raw("camera");
    sensors.finish();

    sc.scene = top.getString("scene", "");
    if (!sc.scene.empty()) {
      std::filesystem::path p(sc.scene);
      if (p.is_relative() && !repo_root.empty()) p = std::filesystem::path(repo_root) / p;
      sc.scene = p.lexically_normal().string();
    }
    if (top.has("world")) {
      if (!sc.scene.empty()) top.fail("world", "give either scene (a fixed scene file) or world (generated), not both");
      readWorld(top.getMap("world"), sc.world, &sc.inside_route);
    }

    const YamlMap e = top.getMap("expect");
    sc.expect.ate_position = e.getDouble("ate_position_m", -1.0);
    sc.expect.ate_attitude = e.getDouble("ate_attitude_deg", -1.0);
    if (sc.expect.ate_attitude > 0) sc.expect.ate_attitude *= kDegToRad;
    sc.expect.max_outage_drift = e.getDouble("max_outage_drift_m", -1.0);
    sc.expect.rte_percent = e.getDouble("rte_percent", -1.0);
    e.finish();
    top.finish();
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "", std::string("YAML: ") + e.msg);
  }
  sc.key_lines = context->lines;
  return sc;
}

}  // namespace

int Scenario::lineOf(const std::string& key_path) const {
  std::string p = key_path;
  while (!p.empty()) {
    const auto it = key_lines.find(p);
    if (it != key_lines.end()) return it->second;
    const size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  return 0;
}

void checkInsideRoute(const Scenario& sc, double duration, double distance) {
  for (const Scenario::InsideRoute& k : sc.inside_route) {
    const double end = k.distance ? distance : duration;
    if (k.value < end) continue;
    std::ostringstream msg;
    msg << k.value << (k.distance ? " m is beyond the end of the route (" : " s is after the end of the run (") << end
        << (k.distance ? " m travelled)" : " s)");
    throw InputError(sc.file, sc.lineOf(k.key_path), k.key_path, msg.str());
  }
}

Scenario loadScenario(const std::string& path, const std::string& repo_root) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string root = repo_root;
  if (root.empty()) {
    root = std::filesystem::absolute(std::filesystem::path(path)).parent_path().parent_path().string();
  }
  return parseScenario(ss.str(), path, root);
}

}  // namespace gvins::sim
