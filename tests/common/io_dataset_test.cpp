// DatasetReader over a folder written by writeDataset: contents, merge order with ties, optional files, errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/dataset_writer.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/rotation.h"
#include "io_test_util.h"

namespace gvins {
namespace {

using test::expectInputError;
using test::freshDir;

constexpr int kWeek = 2190;

DatasetContents makeContents() {
  DatasetContents c;
  c.sensors.imu.rate_hz = 100.0;
  CameraConfig cam;
  cam.intrinsics.width = 640;
  cam.intrinsics.height = 480;
  cam.intrinsics.fx = cam.intrinsics.fy = 400.0;
  cam.intrinsics.cx = 320.0;
  cam.intrinsics.cy = 240.0;
  c.sensors.camera = cam;
  c.sensors.gnss = GnssConfig{Eigen::Vector3d(0.1, 0.2, -0.3)};
  const TimeNs t0 = fromWeekSow(kWeek, 604798.0);  // the stream crosses a week rollover after 2 s
  for (int i = 1; i <= 400; ++i) {                  // 4 s of 100 Hz IMU
    ImuSample s;
    s.t = t0 + i * 10'000'000LL;
    s.dt = 0.01;
    s.dtheta = Eigen::Vector3d(1e-5 * i, 0, 0);
    s.dvel = Eigen::Vector3d(0, 0, -0.098);
    c.imu.push_back(s);
  }
  for (int i = 0; i <= 4; ++i) {  // 1 Hz GNSS at integer seconds: ties with IMU samples
    GnssFix f;
    f.t = t0 + i * kNsPerSecond;
    f.position = Geodetic{30.0 * kDegToRad, 114.0 * kDegToRad, 20.0 + i};
    f.std_ned = Eigen::Vector3d(0.01, 0.01, 0.03);
    c.gnss.push_back(f);
  }
  for (int i = 0; i < 40; ++i) {  // 10 Hz odometer, ties with IMU
    OdometerSample o;
    o.t = t0 + i * 100'000'000LL;
    o.speed = 2.0;
    c.odometer.push_back(o);
  }
  for (int i = 0; i < 20; ++i) {  // 5 Hz camera, ties with everything at whole seconds
    ImageFrame f;
    f.t = t0 + i * 200'000'000LL;
    c.images.push_back(f);
  }
  NavRecord n;
  n.t = t0;
  n.position = Geodetic{30.0 * kDegToRad, 114.0 * kDegToRad, 20.0};
  c.truth.push_back(n);
  return c;
}

TEST(Dataset, WriteThenReadMergesInTimeAndRankOrder) {
  const std::string dir = freshDir("dataset_rt");
  const DatasetContents c = makeContents();
  writeDataset(dir, c);
  for (const char* f : {"sensors.yaml", "imu.txt", "gnss.pos", "odometer.txt", "cam0.txt", "truth.nav"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/cam0"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/truth_imu_err.txt"));

  DatasetReader reader(dir);
  ASSERT_TRUE(reader.sensors().gps_week.has_value());
  EXPECT_EQ(*reader.sensors().gps_week, kWeek);  // set by the writer from the data
  EXPECT_EQ(reader.sensors().camera->intrinsics.fx, 400.0);
  EXPECT_EQ(reader.imu().size(), c.imu.size());
  EXPECT_EQ(reader.gnss().size(), c.gnss.size());
  EXPECT_EQ(reader.odometer().size(), c.odometer.size());
  EXPECT_EQ(reader.images().size(), c.images.size());
  EXPECT_EQ(reader.size(), 400u + 5u + 40u + 20u);
  EXPECT_EQ(reader.totalReport().total(), 0u);
  EXPECT_EQ(reader.reports().count("gnss.pos"), 1u);
  EXPECT_EQ(reader.imu().back().t, c.imu.back().t);  // absolute time restored across the rollover
  EXPECT_EQ(reader.gnss()[3].t, c.gnss[3].t);
  EXPECT_EQ(reader.images()[5].path, (std::filesystem::path(dir) / "cam0" / imageFileName(c.images[5].t)).string());
  EXPECT_DOUBLE_EQ(reader.imu()[0].dt, 0.01);

  // Merge: non-decreasing time; at equal time the rank never decreases (IMU, odometer, GNSS, image).
  std::size_t n = 0;
  std::size_t ties_checked = 0;
  std::optional<Measurement> prev;
  std::array<std::size_t, 4> per_type{};
  while (std::optional<Measurement> m = reader.next()) {
    ++n;
    ++per_type[m->index()];
    if (prev) {
      ASSERT_LE(measurementTime(*prev), measurementTime(*m));
      if (measurementTime(*prev) == measurementTime(*m)) {
        ASSERT_LT(measurementOrderRank(*prev), measurementOrderRank(*m));
        ++ties_checked;
      }
    }
    prev = m;
  }
  EXPECT_EQ(n, reader.size());
  EXPECT_EQ(per_type[0], 400u);
  EXPECT_EQ(per_type[1], 5u);
  EXPECT_EQ(per_type[2], 40u);
  EXPECT_EQ(per_type[3], 20u);
  // Ties: IMU-odometer at 39 tenths (t0 itself has no IMU), GNSS at 5 s, camera at 20 frames.
  EXPECT_GT(ties_checked, 50u);
  // The first measurements at t0: odometer, then GNSS, then image (no IMU sample at t0).
  reader.rewind();
  EXPECT_TRUE(std::holds_alternative<OdometerSample>(*reader.next()));
  EXPECT_TRUE(std::holds_alternative<GnssFix>(*reader.next()));
  EXPECT_TRUE(std::holds_alternative<ImageFrame>(*reader.next()));
  const std::optional<Measurement> fourth = reader.next();
  ASSERT_TRUE(std::holds_alternative<ImuSample>(*fourth));
  EXPECT_EQ(std::get<ImuSample>(*fourth).t, c.imu[0].t);
}

TEST(Dataset, OptionalFilesMayBeAbsentRequiredOnesNot) {
  const std::string dir = freshDir("dataset_min");
  DatasetContents c = makeContents();
  c.gnss.clear();
  c.odometer.clear();
  c.images.clear();
  c.sensors.camera.reset();
  writeDataset(dir, c);
  DatasetReader reader(dir);
  EXPECT_EQ(reader.size(), 400u);
  EXPECT_FALSE(reader.sensors().camera.has_value());
  EXPECT_EQ(reader.reports().count("gnss.pos"), 0u);
  expectInputError([&] { DatasetReader r(dir, DatasetReaderOptions{true, false}); }, {"gnss.pos", "not found"});

  std::filesystem::remove(dir + "/imu.txt");
  expectInputError([&] { DatasetReader r(dir); }, {"imu.txt", "required file not found"});
  std::filesystem::remove(dir + "/sensors.yaml");
  expectInputError([&] { DatasetReader r(dir); }, {"sensors.yaml", "cannot open"});
  expectInputError([&] { DatasetReader r(dir + "/nope"); }, {"nope", "dataset folder not found"});
}

TEST(Dataset, ErrorsAndWarningsOfFilesPropagate) {
  const std::string dir = freshDir("dataset_bad");
  writeDataset(dir, makeContents());
  // Append a σ = 0 epoch: counted in the report of gnss.pos, epoch skipped.
  {
    std::ofstream out(dir + "/gnss.pos", std::ios::app);
    out << "3.000000000 30 114 20 0 0.01 0.03\n";
  }
  DatasetReader reader(dir);
  EXPECT_EQ(reader.gnss().size(), 5u);
  EXPECT_EQ(reader.reports().at("gnss.pos").count(read_warning::kGnssSigmaZero), 1u);
  EXPECT_EQ(reader.totalReport().count(read_warning::kGnssSigmaZero), 1u);
  // A broken IMU line names its file and line.
  {
    std::ofstream out(dir + "/imu.txt", std::ios::app);
    out << "3.5 0 0 0 0 0\n";
  }
  expectInputError([&] { DatasetReader r(dir); }, {"imu.txt:403:", "columns"});
}

TEST(Dataset, WriterRejectsInconsistentWeekAndEmptyImu) {
  DatasetContents c = makeContents();
  c.sensors.gps_week = kWeek + 1;
  expectInputError([&] { writeDataset(freshDir("dataset_week"), c); }, {"sensors.gps_week", "differs"});
  c.imu.clear();
  expectInputError([&] { writeDataset(freshDir("dataset_empty"), c); }, {"imu", "at least one IMU sample"});
}

}  // namespace
}  // namespace gvins

namespace gvins {
namespace {

/// The two readers yield the same measurements: kind, time, and every value of every record.
void expectSameStreams(DatasetReader& kept, DatasetReader& streamed) {
  std::size_t n = 0;
  for (;;) {
    const std::optional<Measurement> a = kept.next(), b = streamed.next();
    ASSERT_EQ(a.has_value(), b.has_value()) << "at measurement " << n;
    if (!a) break;
    ASSERT_EQ(a->index(), b->index()) << n;
    ASSERT_EQ(measurementTime(*a), measurementTime(*b)) << n;
    if (const auto* s = std::get_if<ImuSample>(&*a)) {
      const ImuSample& t = std::get<ImuSample>(*b);
      EXPECT_EQ(s->dt, t.dt);
      EXPECT_EQ(s->dtheta, t.dtheta);
      EXPECT_EQ(s->dvel, t.dvel);
      EXPECT_EQ(s->odometer_speed, t.odometer_speed);
    }
    if (const auto* o = std::get_if<OdometerSample>(&*a)) {
      EXPECT_EQ(o->speed, std::get<OdometerSample>(*b).speed);
      EXPECT_EQ(o->wheel_speeds, std::get<OdometerSample>(*b).wheel_speeds);
    }
    if (const auto* g = std::get_if<GnssFix>(&*a)) {
      const GnssFix& h = std::get<GnssFix>(*b);
      EXPECT_EQ(g->position.lat, h.position.lat) << n;
      EXPECT_EQ(g->position.lon, h.position.lon) << n;
      EXPECT_EQ(g->position.h, h.position.h) << n;
      EXPECT_EQ(g->std_ned, h.std_ned) << n;
      EXPECT_EQ(g->state, h.state) << n;
      EXPECT_EQ(g->velocity_ned, h.velocity_ned) << n;
      EXPECT_EQ(g->velocity_std_ned, h.velocity_std_ned) << n;
    }
    if (const auto* f = std::get_if<ImageFrame>(&*a)) {
      EXPECT_EQ(f->path, std::get<ImageFrame>(*b).path) << n;
      EXPECT_FALSE(std::get<ImageFrame>(*b).image) << n;
    }
    ++n;
  }
  EXPECT_EQ(n, kept.size());
}

TEST(Dataset, StreamedSamplesAreTheKeptOnesInTheSameOrder) {
  const std::string dir = freshDir("dataset_streamed");
  const DatasetContents c = makeContents();
  writeDataset(dir, c);
  DatasetReader kept(dir);
  DatasetReaderOptions o;
  o.keep_samples = false;
  DatasetReader streamed(dir, o);
  EXPECT_EQ(streamed.size(), kept.size());
  EXPECT_EQ(streamed.imuSummary().count, c.imu.size());
  EXPECT_EQ(streamed.imuSummary().first, c.imu.front().t);
  EXPECT_EQ(streamed.imuSummary().last, c.imu.back().t);
  EXPECT_FALSE(streamed.imuSummary().any_odometer_speed);
  EXPECT_EQ(streamed.odometerSummary().count, c.odometer.size());
  EXPECT_EQ(streamed.odometerSummary().last, c.odometer.back().t);
  EXPECT_EQ(streamed.gnssSummary().count, c.gnss.size());
  EXPECT_EQ(streamed.gnssSummary().first, c.gnss.front().t);
  EXPECT_EQ(streamed.gnssSummary().last, c.gnss.back().t);
  EXPECT_EQ(streamed.imageSummary().count, c.images.size());
  EXPECT_EQ(streamed.imageSummary().first, c.images.front().t);
  EXPECT_EQ(streamed.imageSummary().last, c.images.back().t);
  expectSameStreams(kept, streamed);
  // rewind() starts the files again.
  kept.rewind();
  streamed.rewind();
  expectSameStreams(kept, streamed);
}

TEST(Dataset, StreamedReaderStillRaisesEveryErrorAtConstruction) {
  const std::string dir = freshDir("dataset_streamed_bad");
  writeDataset(dir, makeContents());
  {
    std::ofstream out(dir + "/odometer.txt", std::ios::app);
    out << "3.95 2.0 1.0\n";  // a column more than the lines before
  }
  DatasetReaderOptions o;
  o.keep_samples = false;
  expectInputError([&] { DatasetReader r(dir, o); }, {"odometer.txt:", "columns"});
  writeDataset(dir, makeContents());
  {
    std::ofstream out(dir + "/imu.txt", std::ios::app);
    out << "3.5 0 0 0 0 0\n";
  }
  expectInputError([&] { DatasetReader r(dir, o); }, {"imu.txt:403:", "columns"});
}

TEST(Dataset, StreamedBinaryImuMatchesTheWholeFileReader) {
  const std::string dir = freshDir("dataset_streamed_bin");
  const DatasetContents c = makeContents();
  writeDataset(dir, c);
  writeImuBinaryFile(dir + "/imu.bin", c.imu);
  std::filesystem::remove(dir + "/imu.txt");
  const ReadResult<ImuSample> whole = readImuFile(dir + "/imu.bin", ImuReadOptions{kWeek, 100.0});
  ImuFileReader reader(dir + "/imu.bin", ImuFileFormat::kBinary, ImuReadOptions{kWeek, 100.0});
  std::size_t i = 0;
  while (std::optional<ImuSample> s = reader.next()) {
    ASSERT_LT(i, whole.records.size());
    EXPECT_EQ(s->t, whole.records[i].t);
    EXPECT_EQ(s->dt, whole.records[i].dt);
    EXPECT_EQ(s->dtheta, whole.records[i].dtheta);
    ++i;
  }
  EXPECT_EQ(i, c.imu.size());
  DatasetReader kept(dir);
  DatasetReaderOptions o;
  o.keep_samples = false;
  DatasetReader streamed(dir, o);
  expectSameStreams(kept, streamed);
}

/// The last data line of a text file (without its newline).
std::string lastLine(const std::string& path) {
  const std::string text = test::fileBytes(path);
  const std::size_t end = text.find_last_not_of('\n') + 1;
  const std::size_t newline = text.rfind('\n', end - 1);
  const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
  return text.substr(start, end - start);
}

void appendLines(const std::string& path, const std::string& lines) {
  std::ofstream out(path, std::ios::app);
  out << lines;
}

/// Both readers' reports: the same files, counts and messages.
void expectSameReports(const DatasetReader& kept, const DatasetReader& streamed) {
  ASSERT_EQ(kept.reports().size(), streamed.reports().size());
  for (const auto& [file, report] : kept.reports()) {
    ASSERT_EQ(streamed.reports().count(file), 1u) << file;
    const ReadReport& other = streamed.reports().at(file);
    EXPECT_EQ(report.counts, other.counts) << file;
    EXPECT_EQ(report.messages, other.messages) << file;
  }
}

TEST(Dataset, StreamedGnssAndFramesWithWarningsAreTheKeptOnes) {
  const std::string dir = freshDir("dataset_streamed_warn");
  DatasetContents c = makeContents();
  for (std::size_t i = 0; i < c.gnss.size(); ++i) {  // 13-column gnss.pos
    c.gnss[i].velocity_ned = Eigen::Vector3d(1.0 + 0.1 * static_cast<double>(i), -0.5, 0.02);
    c.gnss[i].velocity_std_ned = Eigen::Vector3d(0.05, 0.05, 0.1);
  }
  writeDataset(dir, c);
  // gnss.pos (the last epoch at SOW 2 of the next week, after the rollover): the last line again (duplicate,
  // skipped), an epoch with a position σ of 0 (skipped), one with a velocity σ of 0 (velocity dropped), that one
  // again (duplicate), then a good epoch.
  const std::string gnss = dir + "/gnss.pos";
  const std::string velocity_sigma_zero = "3.0 30 114 21 0.01 0.01 0.03 1 2 3 0.05 0 0.1\n";
  appendLines(gnss, lastLine(gnss) + "\n" + "2.5 30 114 21 0.01 0 0.03 1.0 -0.5 0.02 0.05 0.05 0.1\n" +
                        velocity_sigma_zero + velocity_sigma_zero +
                        "3.5 30.000001 114 21.5 0.02 0.02 0.04 1.0 -0.5 0.02 0.05 0.05 0.1\n");
  // cam0.txt (the last frame at SOW 1.8): the last line again (duplicate), then new stamps that show an earlier
  // frame's image again (allowed: the rule is on stamps).
  const std::string cam = dir + "/cam0.txt";
  const std::string first_name = imageFileName(c.images.front().t);
  appendLines(cam, lastLine(cam) + "\n2.0 " + first_name + "\n2.2 " + first_name + "\n");
  // With check_image_files, every listed image must exist.
  std::filesystem::create_directories(dir + "/cam0");
  for (const ImageFrame& f : c.images) std::ofstream(dir + "/cam0/" + imageFileName(f.t)) << "png";

  DatasetReaderOptions ko;
  ko.check_image_files = true;
  DatasetReader kept(dir, ko);
  DatasetReaderOptions so = ko;
  so.keep_samples = false;
  DatasetReader streamed(dir, so);

  const ReadReport& g = kept.reports().at("gnss.pos");
  EXPECT_EQ(g.count(read_warning::kDuplicateLine), 2u);
  EXPECT_EQ(g.count(read_warning::kGnssSigmaZero), 1u);
  EXPECT_EQ(g.count(read_warning::kGnssVelocitySigmaZero), 1u);
  EXPECT_EQ(kept.reports().at("cam0.txt").count(read_warning::kDuplicateLine), 1u);
  expectSameReports(kept, streamed);

  ASSERT_EQ(kept.gnss().size(), c.gnss.size() + 2);
  EXPECT_FALSE(kept.gnss()[c.gnss.size()].velocity_ned);  // the velocity σ = 0 epoch
  EXPECT_TRUE(kept.gnss().back().velocity_ned);
  ASSERT_EQ(kept.images().size(), c.images.size() + 2);
  EXPECT_EQ(kept.images().back().path, kept.images().front().path);
  EXPECT_EQ(streamed.gnssSummary().count, kept.gnss().size());
  EXPECT_EQ(streamed.gnssSummary().first, kept.gnss().front().t);
  EXPECT_EQ(streamed.gnssSummary().last, kept.gnss().back().t);
  EXPECT_EQ(streamed.imageSummary().count, kept.images().size());
  EXPECT_EQ(streamed.imageSummary().first, kept.images().front().t);
  EXPECT_EQ(streamed.imageSummary().last, kept.images().back().t);
  EXPECT_EQ(streamed.size(), kept.size());

  expectSameStreams(kept, streamed);
  kept.rewind();
  streamed.rewind();
  expectSameStreams(kept, streamed);
  expectSameReports(kept, streamed);  // the second read changes no report
}

TEST(Dataset, StreamedReaderRaisesGnssAndCameraErrorsAtConstruction) {
  const std::string dir = freshDir("dataset_streamed_bad_gnss_cam");
  DatasetReaderOptions so;
  so.keep_samples = false;
  // Each case: a line appended to one file, and what its error names; kept and streamed give the same error.
  struct Case {
    const char* file;
    const char* line;
    const char* location;
    const char* field;
  };
  const Case cases[] = {
      {"gnss.pos", "1.5 30 114 20 0.01 0.01 0.03\n", "gnss.pos:8:", "time goes backwards"},
      {"gnss.pos", "3.0 30 114 20 0.01 -0.01 0.03\n", "gnss.pos:8:", "sigma_east"},
      {"gnss.pos", "3.0 30 114 20 0.01 0.01\n", "gnss.pos:8:", "columns"},
      {"cam0.txt", "1.7 late.png\n", "cam0.txt:23:", "time goes backwards"},
      {"cam0.txt", "2.0 ../escape.png\n", "cam0.txt:23:", "'..'"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(std::string(k.file) + ": " + k.line);
    writeDataset(dir, makeContents());
    appendLines(dir + "/" + k.file, k.line);
    const std::string whole = test::inputErrorOf([&] { DatasetReader r(dir); });
    EXPECT_NE(whole.find(k.location), std::string::npos) << whole;
    EXPECT_NE(whole.find(k.field), std::string::npos) << whole;
    EXPECT_EQ(test::inputErrorOf([&] { DatasetReader r(dir, so); }), whole);
  }
  // A missing image (check_image_files): the constructor says so in both modes.
  writeDataset(dir, makeContents());
  so.check_image_files = true;
  const std::string missing = test::inputErrorOf([&] { DatasetReader r(dir, so); });
  EXPECT_NE(missing.find("cam0.txt:3: image: file not found"), std::string::npos) << missing;
}

}  // namespace
}  // namespace gvins
