#include "gvins/simulator/render/camera_config.h"

#include <cmath>
#include <set>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"

namespace gvins::sim::render {

void CameraSimConfig::validate(const std::string& where) const {
  intrinsics.validate(where.c_str());
  auto check = [&](bool ok, const char* key, const char* message) {
    if (!ok) throw InputError(where, 0, key, message);
  };
  check(intrinsics.width <= 4096 && intrinsics.height <= 4096, "width/height", "at most 4096 pixels");
  check(rate_hz > 0.0 && rate_hz <= 1000.0, "rate_hz", "must be in (0, 1000]");
  check(std::isfinite(td) && std::abs(td) < 1.0, "td_ms", "must be finite and below 1 s");
  assumed.intrinsics.validate((where + ".assumed").c_str());
  check(std::abs(assumed.td) < 1.0, "assumed.td_ms", "must be below 1 s");
  const PhotometricConfig& p = photometric;
  check(p.exposure_ms > 0.0 && p.exposure_ms < 1000.0 / rate_hz, "photometric.exposure_ms",
        "must be > 0 and shorter than the frame period");
  check(p.gain > 0.0, "photometric.gain", "must be > 0");
  check(p.responsivity > 0.0, "photometric.responsivity", "must be > 0");
  check(p.target_mean > 0.0 && p.target_mean < 255.0, "photometric.target_mean", "must be in (0, 255)");
  check(p.ae_rate > 0.0 && p.ae_rate <= 1.0, "photometric.ae_rate", "must be in (0, 1]");
  check(p.min_exposure_ms > 0.0 && p.min_exposure_ms <= p.max_exposure_ms, "photometric.min_exposure_ms",
        "must be > 0 and <= max_exposure_ms");
  check(p.max_exposure_ms < 1000.0 / rate_hz, "photometric.max_exposure_ms", "must be shorter than the frame period");
  check(p.max_gain >= 1.0, "photometric.max_gain", "must be >= 1");
  check(p.vignetting >= 0.0 && p.vignetting < 1.0, "photometric.vignetting", "must be in [0, 1)");
  check(p.full_well > 0.0 && p.read_noise >= 0.0, "photometric.full_well", "full_well > 0, read_noise >= 0");
  check(blur.subframes >= 1 && blur.subframes <= 64, "blur_subframes", "must be in 1..64");
  check(rolling_shutter.line_time_us >= 0.0, "rolling_shutter.line_time_us", "must be >= 0");
  check(rolling_shutter.bands >= 1 && rolling_shutter.bands <= 256, "rolling_shutter.bands", "must be in 1..256");
  for (const IlluminationEvent& e : illumination_events) {
    check(e.end >= e.start && e.factor >= 0.0 && e.ramp >= 0.0, "illumination_events",
          "need end >= start, factor >= 0, ramp >= 0");
  }
  check(clouds.strength >= 0.0 && clouds.strength <= 1.0 && clouds.scale_m > 0.0, "clouds",
        "strength in [0, 1], scale_m > 0");
}

double illuminationFactor(const std::vector<IlluminationEvent>& events, double t) {
  double factor = 1.0;
  for (const IlluminationEvent& e : events) {
    double w = 0.0;  // 0 = no effect, 1 = full effect
    if (t >= e.start && t <= e.end) {
      w = e.ramp > 0.0 ? std::min(1.0, (t - e.start) / e.ramp) : 1.0;
    } else if (t > e.end && e.ramp > 0.0 && t < e.end + e.ramp) {
      const double at_end = std::min(1.0, (e.end - e.start) / e.ramp);
      w = at_end * (1.0 - (t - e.end) / e.ramp);
    }
    factor *= 1.0 + w * (e.factor - 1.0);
  }
  return factor;
}

namespace {

class Keys {
 public:
  Keys(std::string file, std::string path) : file_(std::move(file)), path_(std::move(path)) {}
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
    throw InputError(file_, node.IsDefined() ? node.Mark().line + 1 : 0, key.empty() ? path_ : path_ + "." + key,
                     message);
  }
  void check(const YAML::Node& map, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, "", "expected a mapping");
    yaml_strict::checkKeys(map, file_, path_, allowed);
  }
  template <typename T>
  void read(const YAML::Node& map, const std::string& key, T* value, bool required = false) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) {
      if (required) fail(map, key, "missing required key");
      return;
    }
    if (!yaml_strict::decode(node, value)) fail(node, key, "wrong type");
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(*value)) fail(node, key, "must be finite");
    }
  }
  std::vector<double> list(const YAML::Node& node, const std::string& key, size_t size) const {
    if (!node.IsSequence() || node.size() != size) fail(node, key, "expected a list of " + std::to_string(size) + " numbers");
    std::vector<double> v;
    for (size_t i = 0; i < size; ++i) {
      double x = 0.0;
      if (!yaml_strict::decode(node[i], &x)) fail(node, key, "expected numbers");
      v.push_back(x);
    }
    return v;
  }
  Keys child(const std::string& key) const { return Keys(file_, path_ + "." + key); }

 private:
  std::string file_;
  std::string path_;
};

std::vector<TimeInterval> intervals(const Keys& keys, const YAML::Node& node, const std::string& key) {
  std::vector<TimeInterval> out;
  if (!node.IsDefined()) return out;
  if (!node.IsSequence()) keys.fail(node, key, "expected a list of [start, end] pairs");
  for (size_t i = 0; i < node.size(); ++i) {
    const std::vector<double> v = keys.list(node[i], key + "[" + std::to_string(i) + "]", 2);
    if (v[1] < v[0]) keys.fail(node[i], key, "end before start");
    out.push_back({v[0], v[1]});
  }
  return out;
}

// `T_b_c: {translation, rpy_deg}` of `map` into *T (each key overrides its part; absent: *T unchanged).
void readExtrinsic(const Keys& keys, const YAML::Node& map, Eigen::Isometry3d* T) {
  const YAML::Node t = map["T_b_c"];
  if (!t.IsDefined()) return;
  const Keys tk = keys.child("T_b_c");
  tk.check(t, {"translation", "rpy_deg"});
  if (t["translation"].IsDefined()) {
    const std::vector<double> v = tk.list(t["translation"], "translation", 3);
    T->translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (t["rpy_deg"].IsDefined()) {
    const std::vector<double> v = tk.list(t["rpy_deg"], "rpy_deg", 3);
    T->linear() = rotationFromEuler(Eigen::Vector3d(v[0], v[1], v[2]) * kDegToRad);
  }
}

}  // namespace

CameraSimConfig loadCameraSimConfig(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  const Keys keys(file, key_path);
  keys.check(node, {"width", "height", "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "rate_hz", "td_ms",
                    "T_b_c", "photometric", "blur_subframes", "rolling_shutter", "illumination_events", "clouds",
                    "faults", "dynamic_level", "depth", "mask", "backend", "texture_filter", "assumed"});
  CameraSimConfig c;
  CameraIntrinsics& k = c.intrinsics;
  keys.read(node, "width", &k.width, true);
  keys.read(node, "height", &k.height, true);
  keys.read(node, "fx", &k.fx, true);
  keys.read(node, "fy", &k.fy, true);
  keys.read(node, "cx", &k.cx, true);
  keys.read(node, "cy", &k.cy, true);
  keys.read(node, "k1", &k.k1);
  keys.read(node, "k2", &k.k2);
  keys.read(node, "p1", &k.p1);
  keys.read(node, "p2", &k.p2);
  keys.read(node, "k3", &k.k3);
  keys.read(node, "rate_hz", &c.rate_hz);
  double td_ms = 0.0;
  keys.read(node, "td_ms", &td_ms);
  c.td = td_ms * kMilliSecond;
  readExtrinsic(keys, node, &c.T_b_c);
  if (const YAML::Node p = node["photometric"]; p.IsDefined()) {
    const Keys pk = keys.child("photometric");
    pk.check(p, {"exposure_ms", "gain", "responsivity", "auto_exposure", "target_mean", "ae_rate", "min_exposure_ms",
                 "max_exposure_ms", "max_gain", "vignetting", "noise", "full_well", "read_noise"});
    PhotometricConfig& ph = c.photometric;
    pk.read(p, "exposure_ms", &ph.exposure_ms);
    pk.read(p, "gain", &ph.gain);
    pk.read(p, "responsivity", &ph.responsivity);
    pk.read(p, "auto_exposure", &ph.auto_exposure);
    pk.read(p, "target_mean", &ph.target_mean);
    pk.read(p, "ae_rate", &ph.ae_rate);
    pk.read(p, "min_exposure_ms", &ph.min_exposure_ms);
    pk.read(p, "max_exposure_ms", &ph.max_exposure_ms);
    pk.read(p, "max_gain", &ph.max_gain);
    pk.read(p, "vignetting", &ph.vignetting);
    pk.read(p, "noise", &ph.noise);
    pk.read(p, "full_well", &ph.full_well);
    pk.read(p, "read_noise", &ph.read_noise);
  }
  keys.read(node, "blur_subframes", &c.blur.subframes);
  if (const YAML::Node r = node["rolling_shutter"]; r.IsDefined()) {
    const Keys rk = keys.child("rolling_shutter");
    rk.check(r, {"enabled", "line_time_us", "bands"});
    rk.read(r, "enabled", &c.rolling_shutter.enabled);
    rk.read(r, "line_time_us", &c.rolling_shutter.line_time_us);
    rk.read(r, "bands", &c.rolling_shutter.bands);
  }
  if (const YAML::Node events = node["illumination_events"]; events.IsDefined()) {
    if (!events.IsSequence()) keys.fail(events, "illumination_events", "expected a list");
    for (size_t i = 0; i < events.size(); ++i) {
      const Keys ek = keys.child("illumination_events[" + std::to_string(i) + "]");
      ek.check(events[i], {"start", "end", "factor", "ramp"});
      IlluminationEvent e;
      ek.read(events[i], "start", &e.start, true);
      ek.read(events[i], "end", &e.end, true);
      ek.read(events[i], "factor", &e.factor, true);
      ek.read(events[i], "ramp", &e.ramp);
      c.illumination_events.push_back(e);
    }
  }
  if (const YAML::Node cl = node["clouds"]; cl.IsDefined()) {
    const Keys ck = keys.child("clouds");
    ck.check(cl, {"strength", "scale_m", "wind_ne"});
    ck.read(cl, "strength", &c.clouds.strength);
    ck.read(cl, "scale_m", &c.clouds.scale_m);
    if (cl["wind_ne"].IsDefined()) {
      const std::vector<double> v = ck.list(cl["wind_ne"], "wind_ne", 2);
      c.clouds.wind_ne = Eigen::Vector2d(v[0], v[1]);
    }
  }
  if (const YAML::Node f = node["faults"]; f.IsDefined()) {
    const Keys fk = keys.child("faults");
    fk.check(f, {"drops", "black"});
    c.faults.drops = intervals(fk, f["drops"], "drops");
    c.faults.black = intervals(fk, f["black"], "black");
  }
  std::string level = "mid";
  keys.read(node, "dynamic_level", &level);
  c.dynamic_level = parseDynamicLevel(level, file + ": " + key_path);
  keys.read(node, "depth", &c.output_depth);
  keys.read(node, "mask", &c.output_mask);
  std::string backend = "osmesa";
  keys.read(node, "backend", &backend);
  c.backend = parseGlBackend(backend, file + ": " + key_path);
  std::string filter = "trilinear";
  keys.read(node, "texture_filter", &filter);
  if (filter == "trilinear") {
    c.texture_filter = TextureFilter::kTrilinear;
  } else if (filter == "bilinear") {
    c.texture_filter = TextureFilter::kBilinearNearestMip;
  } else {
    keys.fail(node["texture_filter"], "texture_filter", "expected trilinear or bilinear");
  }
  // The assumed calibration starts as the truth; its section overrides what it names.
  c.assumed = c.truth();
  if (const YAML::Node a = node["assumed"]; a.IsDefined()) {
    const Keys ak = keys.child("assumed");
    ak.check(a, {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "td_ms", "T_b_c"});
    CameraIntrinsics& ka = c.assumed.intrinsics;
    ak.read(a, "fx", &ka.fx);
    ak.read(a, "fy", &ka.fy);
    ak.read(a, "cx", &ka.cx);
    ak.read(a, "cy", &ka.cy);
    ak.read(a, "k1", &ka.k1);
    ak.read(a, "k2", &ka.k2);
    ak.read(a, "p1", &ka.p1);
    ak.read(a, "p2", &ka.p2);
    ak.read(a, "k3", &ka.k3);
    if (a["td_ms"].IsDefined()) {
      double ms = 0.0;
      ak.read(a, "td_ms", &ms);
      c.assumed.td = ms * kMilliSecond;
    }
    readExtrinsic(ak, a, &c.assumed.T_b_c);
    for (const char* f : {"fx", "fy"}) {
      if (a[f].IsDefined() && !(std::string(f) == "fx" ? ka.fx > 0.0 : ka.fy > 0.0)) ak.fail(a[f], f, "must be > 0");
    }
    if (!(std::abs(c.assumed.td) < 1.0)) ak.fail(a["td_ms"], "td_ms", "must be below 1 s");
  }
  c.validate(file + ": " + key_path);
  return c;
}

}  // namespace gvins::sim::render
