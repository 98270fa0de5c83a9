#include "gvins/simulator/render/render_key.h"

#include <cstdio>
#include <map>

#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/scene.h"

namespace gvins::sim::render {

std::string RenderKey::hex() const {
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return text;
}

void KeyHasher::word(uint64_t w) {
  a_ = splitMix64(a_ ^ w);
  b_ = splitMix64(b_ + ((w << 23) | (w >> 41)) * 0xff51afd7ed558ccdULL);
}

void KeyHasher::bytes(const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  length_ += size;
  size_t i = 0;
  while (pending_bytes_ != 0 && i < size) {  // finish a partial word first
    pending_ |= static_cast<uint64_t>(p[i++]) << (8 * pending_bytes_);
    if (++pending_bytes_ == 8) {
      word(pending_);
      pending_ = 0;
      pending_bytes_ = 0;
    }
  }
  for (; i + 8 <= size; i += 8) {
    uint64_t w = 0;
    std::memcpy(&w, p + i, 8);  // little-endian hosts only (x86-64, arm64): keys are per machine type
    word(w);
  }
  for (; i < size; ++i) {
    pending_ |= static_cast<uint64_t>(p[i]) << (8 * pending_bytes_);
    ++pending_bytes_;
  }
}

RenderKey KeyHasher::key() const {
  KeyHasher h = *this;
  h.word(h.pending_ ^ (static_cast<uint64_t>(h.pending_bytes_) << 56));
  h.word(h.length_);
  return RenderKey{splitMix64(h.a_ ^ h.b_), splitMix64(h.b_ + 0x3c6ef372fe94f82bULL)};
}

namespace {

void addModel(KeyHasher* h, const Model& model) {
  h->value(model.meshes.size());
  for (const MeshGeometry& m : model.meshes) {
    h->vector(m.positions);
    h->vector(m.normals);
    h->vector(m.uvs);
    h->vector(m.shade);
    h->vector(m.indices);
    h->value(m.material);
  }
  h->value(model.materials.size());
  for (const Material& m : model.materials) {
    h->value(m.base_albedo);
    h->value(m.texture != nullptr);
    if (m.texture) {
      h->value(m.texture->width);
      h->value(m.texture->height);
      h->vector(m.texture->pixels);
    }
  }
}

}  // namespace

RenderKey sceneKey(const Scene& scene) {
  // Models are shared by many instances and movers: each is hashed once, instances refer to its key.
  std::map<const Model*, RenderKey> models;
  auto modelKey = [&](const Model& model) {
    auto it = models.find(&model);
    if (it == models.end()) {
      KeyHasher h;
      addModel(&h, model);
      it = models.emplace(&model, h.key()).first;
    }
    return it->second;
  };
  KeyHasher h;
  h.text("scene v1");
  h.value(scene.sky_radiance);
  h.matrix(scene.sun_direction_w);
  h.value(scene.ambient);
  h.value(scene.diffuse);
  h.value(scene.statics.size());
  for (const StaticInstance& s : scene.statics) {
    h.key(modelKey(*s.model));
    h.matrix(s.T_w_m.matrix());
  }
  h.value(scene.moving.size());
  for (const MovingObject& m : scene.moving) {
    h.key(modelKey(*m.model));
    h.vector(m.path.waypoints_w);
    h.value(m.path.mode);
    h.value(m.path.speed);
    h.value(m.path.start_offset);
    h.value(m.level);
    h.value(m.instance_id);
  }
  h.value(scene.light_zones.size());
  for (const LightZone& z : scene.light_zones) {
    h.matrix(z.min_w);
    h.matrix(z.max_w);
    h.value(z.factor);
    h.value(z.soft_edge);
  }
  // Only hashed when present, so the keys of scenes without segment zones (and their cached frames) stay valid.
  if (!scene.segment_zones.empty()) {
    h.text("segment zones");
    h.value(scene.segment_zones.size());
    for (const SegmentZone& z : scene.segment_zones) {
      h.matrix(z.a);
      h.matrix(z.b);
      h.value(z.half_width);
      h.value(z.z_min);
      h.value(z.z_max);
      h.value(z.factor);
      h.value(z.soft_edge);
    }
  }
  return h.key();
}

RenderKey cameraConfigKey(const CameraSimConfig& c) {
  KeyHasher h;
  h.text("camera v1");
  const CameraIntrinsics& k = c.intrinsics;
  h.value(k.width);
  h.value(k.height);
  for (double v : {k.fx, k.fy, k.cx, k.cy, k.k1, k.k2, k.p1, k.p2, k.k3}) h.value(v);
  h.value(c.rate_hz);
  h.matrix(c.T_b_c.matrix());
  h.value(c.td);
  const PhotometricConfig& p = c.photometric;
  for (double v : {p.exposure_ms, p.gain, p.responsivity, p.target_mean, p.ae_rate, p.min_exposure_ms,
                   p.max_exposure_ms, p.max_gain, p.vignetting, p.full_well, p.read_noise}) {
    h.value(v);
  }
  h.value(p.auto_exposure);
  h.value(p.noise);
  h.value(c.blur.subframes);
  h.value(c.rolling_shutter.enabled);
  h.value(c.rolling_shutter.line_time_us);
  h.value(c.rolling_shutter.bands);
  h.value(c.illumination_events.size());
  for (const IlluminationEvent& e : c.illumination_events) {
    for (double v : {e.start, e.end, e.factor, e.ramp}) h.value(v);
  }
  h.value(c.clouds.strength);
  h.value(c.clouds.scale_m);
  h.matrix(c.clouds.wind_ne);
  for (const std::vector<TimeInterval>* list : {&c.faults.drops, &c.faults.black}) {
    h.value(list->size());
    for (const TimeInterval& i : *list) {
      h.value(i.start);
      h.value(i.end);
    }
  }
  h.value(c.dynamic_level);
  h.value(c.output_depth);
  h.value(c.output_mask);
  h.value(c.backend);
  h.value(c.texture_filter);
  return h.key();
}

}  // namespace gvins::sim::render
