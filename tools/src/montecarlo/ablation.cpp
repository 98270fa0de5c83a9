#include "gvins/tools/montecarlo/ablation.h"

#include <cstdio>

#include "gvins/common/error.h"

namespace gvins::tools::montecarlo {

namespace {

struct OutageSchedule {
  double start = 0.0, length = 0.0, period = 0.0;
};

/// "START:LENGTH:PERIOD" with START >= 0, LENGTH > 0, PERIOD 0 or > LENGTH; nullopt when malformed.
std::optional<OutageSchedule> parseOutages(const std::string& text) {
  OutageSchedule s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf:%lf:%lf%c", &s.start, &s.length, &s.period, &tail) != 3) return std::nullopt;
  if (!(s.start >= 0.0) || !(s.length > 0.0) || !(s.period == 0.0 || s.period > s.length)) return std::nullopt;
  if (s.start > 1e7 || s.length > 1e7 || s.period > 1e7) return std::nullopt;
  return s;
}

void scaleNoise(sim::ImuErrorProfile* p, double k) {
  ImuNoiseModel& n = p->noise;
  n.gyro_arw *= k;
  n.accel_vrw *= k;
  n.gyro_bias_std *= k;
  n.accel_bias_std *= k;
  p->gyro_bias_rw *= k;
  p->accel_bias_rw *= k;
  p->gyro_turn_on *= k;
  p->accel_turn_on *= k;
}

std::string onOff(bool b) { return b ? "on" : "off"; }

}  // namespace

void validateAblation(const StudyAblation& a, const std::string& source) {
  if (!a.outages.empty() && a.outages != "none" && !parseOutages(a.outages)) {
    throw InputError(source, 0, "--outages",
                     "expected none or START:LENGTH:PERIOD in s (START >= 0, LENGTH > 0, PERIOD 0 or > LENGTH), got '" +
                         a.outages + "'");
  }
  if (!(a.noise_scale > 0.0 && a.noise_scale < 1e6)) throw InputError(source, 0, "--noise-scale", "must be > 0");
  if (!(a.truth_noise_scale > 0.0 && a.truth_noise_scale < 1e6)) {
    throw InputError(source, 0, "--truth-noise-scale", "must be > 0");
  }
}

void applyAblation(const StudyAblation& a, sim::Scenario* sc) {
  if (a.odometer.value_or(false) && !sc->odometer.enabled) {
    throw InputError(sc->file, 0, "--odometer", "on needs an odometer in the scenario (sensors.odometer)");
  }
  if (a.outages == "none") {
    sc->gnss.outages.clear();
  } else if (const std::optional<OutageSchedule> s = parseOutages(a.outages)) {
    sc->gnss.outages.clear();
    // Windows past the end of the data are harmless (outagesInside keeps those inside the run); stop at a week.
    for (double t = s->start; t < 7 * 86400.0; t += s->period) {
      sc->gnss.outages.push_back({t, s->length});
      if (s->period <= 0.0) break;
    }
  }
  scaleNoise(&sc->imu.truth, a.noise_scale * a.truth_noise_scale);
  scaleNoise(&sc->imu.assumed, a.noise_scale);
}

void applyAblation(const StudyAblation& a, RunConfig* rc) {
  if (a.odometer) rc->estimator.odometer_enabled = *a.odometer;
  if (a.earth_rotation) rc->estimator.earth_rotation = *a.earth_rotation;
  if (a.ins_aiding) rc->frontend.tracker.use_ins_prediction = *a.ins_aiding;
}

std::string describeAblation(const StudyAblation& a) {
  std::string s;
  auto add = [&s](const std::string& item) { s += (s.empty() ? "" : ", ") + item; };
  if (!a.outages.empty()) add("GNSS outages " + a.outages);
  if (a.odometer) add("odometer " + onOff(*a.odometer));
  if (a.earth_rotation) add("Earth rotation " + onOff(*a.earth_rotation));
  if (a.ins_aiding) add("INS aiding of tracking " + onOff(*a.ins_aiding));
  char buf[64];
  if (a.noise_scale != 1.0) {
    std::snprintf(buf, sizeof buf, "IMU noise x%g", a.noise_scale);
    add(buf);
  }
  if (a.truth_noise_scale != 1.0) {
    std::snprintf(buf, sizeof buf, "true IMU noise x%g over the assumed", a.truth_noise_scale);
    add(buf);
  }
  return s.empty() ? "none" : s;
}

}  // namespace gvins::tools::montecarlo
