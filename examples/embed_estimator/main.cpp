// Embedding the gvins GNSS/INS estimator in a program (README.md, "Use the estimator as a library").
// Reads a dataset folder (imu.txt, gnss.pos, odometer.txt, sensors.yaml; e.g. from `gvins simulate`), feeds every
// measurement to gvins::GinsEstimator in time order and prints the IMU-rate output once per second, then a summary.
// A robot program does the same with its live measurements instead of the DatasetReader.
#include <cstdio>
#include <optional>
#include <variant>

#include <gvins/common/error.h>
#include <gvins/common/io/dataset_reader.h>
#include <gvins/estimator/gins_estimator.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATASET_DIR\n", argv[0]);
    return 2;
  }
  try {
    gvins::DatasetReader reader(argv[1]);
    // sensors.yaml (IMU noise, lever arms, origin) as the estimator's configuration, as `gvins run` does.
    const gvins::GinsConfig config = gvins::ginsConfigFromSensors(reader.sensors());
    config.validate();
    gvins::GinsEstimator estimator(config);

    long outputs = 0;
    gvins::TimeNs first_t = 0;
    gvins::GinsOutput last;
    while (const std::optional<gvins::Measurement> m = reader.next()) {
      if (const auto* imu = std::get_if<gvins::ImuSample>(&*m)) {
        // The INS state at this IMU sample, once the estimator has initialized (it never waits for the optimizer).
        const std::optional<gvins::GinsOutput> out = estimator.addImu(*imu);
        if (!out) continue;
        if (outputs++ == 0) first_t = out->nav.t;
        last = *out;
        if (outputs % static_cast<long>(config.imu_rate_hz) == 1) {
          const Eigen::Vector3d& p = out->nav.p_w_b;  // IMU centre in w (NED at the origin), m
          std::printf("sow %.3f p_w_b %.3f %.3f %.3f\n", gvins::toWeekSow(out->nav.t).sow, p.x(), p.y(), p.z());
        }
      } else if (const auto* fix = std::get_if<gvins::GnssFix>(&*m)) {
        estimator.addGnss(*fix);
      } else if (const auto* odo = std::get_if<gvins::OdometerSample>(&*m)) {
        estimator.addOdometer(*odo);
      }
    }
    if (outputs == 0) {
      std::fprintf(stderr, "no output: the estimator never initialized (%s)\n",
                   gvins::toString(estimator.status()).c_str());
      return 1;
    }
    const Eigen::Vector3d& p = last.nav.p_w_b;
    std::printf("outputs %ld first_sow %.3f last_sow %.3f p_w_b %.4f %.4f %.4f\n", outputs,
                gvins::toWeekSow(first_t).sow, gvins::toWeekSow(last.nav.t).sow, p.x(), p.y(), p.z());
    return 0;
  } catch (const gvins::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
