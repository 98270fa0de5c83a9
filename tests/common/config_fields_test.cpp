// Field tables: one row list drives loading (strict, with units), validation and write-back.
#include "gvins/common/io/config_fields.h"

#include <gtest/gtest.h>

#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/units.h"
#include "io_test_util.h"

namespace gvins::config_fields {
namespace {

struct Example {
  double rate = 100.0;            // Hz
  double bias = 1.0 * kDegPerHour;  // rad/s, key in deg/h
  int size = 3;
  bool on = true;
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> extra;
  double angle = 0.0;             // rad; the key gives the angles of a vector view in degrees
};

Table fieldsOf(Example& e) {
  return {{"rate_hz", &e.rate, 1.0, positive()},
          {"imu.bias_deg_per_hr", &e.bias, kDegPerHour, atLeast(0.0)},
          {"imu.size", &e.size, 1.0, atLeast(2)},
          {"on", &e.on},
          {"geometry.lever_m", &e.lever, 1.0, inRange(-10.0, 10.0)},
          {"geometry.extra_m", &e.extra},
          {"geometry.angles_deg", Vector3View{[&e] { return Eigen::Vector3d(e.angle, 0.0, 0.0); },
                                              [&e](const Eigen::Vector3d& v) { e.angle = v.x(); }},
           kDegToRad}};
}

Example load(const std::string& text, const std::string& path = "") {
  Example e;
  loadFields(fieldsOf(e), yaml_strict::parse(text, "f.yaml"), "f.yaml", path);
  return e;
}

TEST(ConfigFields, LoadsGivenKeysInSiAndKeepsTheOthersBitForBit) {
  const Example defaults;
  const Example e = load("imu: {bias_deg_per_hr: 36}\ngeometry:\n  lever_m: [1, 2, 3]\n  angles_deg: [90, 0, 0]\n");
  EXPECT_EQ(e.bias, 36.0 * kDegPerHour);
  EXPECT_EQ(e.lever, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(e.angle, 90.0 * kDegToRad);
  EXPECT_FALSE(e.extra.has_value());
  EXPECT_EQ(e.rate, defaults.rate);
  EXPECT_EQ(e.size, defaults.size);
  EXPECT_EQ(load("geometry: {extra_m: [0, 0, 1]}\n").extra, Eigen::Vector3d(0, 0, 1));
  // Empty and empty-section files give the defaults.
  EXPECT_EQ(load("").rate, defaults.rate);
  EXPECT_EQ(load("imu:\n").size, defaults.size);
}

TEST(ConfigFields, ErrorsNameFileLineAndKeyPath) {
  using test::expectInputError;
  expectInputError([] { load("imu: {sise: 3}\n"); }, {"f.yaml:1:", "imu.sise", "unknown key", "did you mean 'size'"});
  expectInputError([] { load("rate_hz: 1\nrate_hz: 2\n"); }, {"f.yaml:2:", "rate_hz", "duplicate key", "line 1"});
  expectInputError([] { load("rate_hz: fast\n"); }, {"f.yaml:1:", "rate_hz", "must be a number"});
  expectInputError([] { load("rate_hz: .inf\n"); }, {"f.yaml:1:", "rate_hz", "finite"});
  expectInputError([] { load("imu:\n  size: 2.5\n"); }, {"f.yaml:2:", "imu.size", "must be an integer"});
  expectInputError([] { load("on: maybe\n"); }, {"f.yaml:1:", "on", "true or false"});
  expectInputError([] { load("geometry: {lever_m: [1, 2]}\n"); }, {"f.yaml:1:", "geometry.lever_m", "list of 3"});
  expectInputError([] { load("imu: 3\n"); }, {"f.yaml:1:", "imu", "must be a map"});
  expectInputError([] { load("- 1\n"); }, {"f.yaml", "(top level)", "must be a map"});
  // Under a section of a larger file, the paths carry the section's name.
  expectInputError([] { load("imu: {size: x}\n", "estimator"); }, {"estimator.imu.size", "integer"});
}

TEST(ConfigFields, KeysReadByHandAreKnown) {
  Example e;
  EXPECT_NO_THROW(loadFields(fieldsOf(e), YAML::Load("origin: {lat_deg: 1}\nimu: {note: x}\n"), "f.yaml", "",
                             {"origin", "imu.note"}));
}

TEST(ConfigFields, BoundsMessagesAndValidation) {
  EXPECT_EQ(positive().message(), "must be > 0");
  EXPECT_EQ(atLeast(2).message(), "must be >= 2");
  EXPECT_EQ(inRange(0.0, 0.5).message(), "must be in [0, 0.5)");
  EXPECT_EQ(inRange(0.0, 9.0, "below g").message(), "must be in [0, 9) (below g)");
  EXPECT_FALSE(positive().admits(std::nan("")));
  EXPECT_FALSE(atLeast(0.0).admits(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(Bounds{}.admits(std::nan("")));  // no bounds: nothing to check
  Example e;
  EXPECT_NO_THROW(validateFields(fieldsOf(e), "v.yaml"));
  e.size = 1;
  test::expectInputError([&] { validateFields(fieldsOf(e), "v.yaml"); }, {"v.yaml: imu.size: must be >= 2"});
  e = Example{};
  e.lever.y() = 10.0;
  test::expectInputError([&] { validateFields(fieldsOf(e), "v.yaml"); }, {"geometry.lever_m", "in [-10, 10)"});
}

TEST(ConfigFields, WritesEveryKeyInItsUnitAndLoadsBack) {
  Example e;
  e.rate = 0.1;
  e.bias = 7.0 * kDegPerHour;
  e.size = 9;
  e.on = false;
  e.lever = Eigen::Vector3d(0.1, -0.2, 1e-17);
  e.angle = 0.25;
  e.extra = Eigen::Vector3d(20.0, 1e20, -3e-7);
  YAML::Node out(YAML::NodeType::Map);
  writeFields(fieldsOf(e), &out);
  EXPECT_FALSE(Example{}.extra.has_value());
  // The shortest text that loads back to the same double: 7, not the 6.9999999999999991 of bias / kDegPerHour.
  EXPECT_EQ(out["imu"]["bias_deg_per_hr"].Scalar(), "7");
  const Example back = load(YAML::Dump(out));
  EXPECT_EQ(back.rate, e.rate);
  EXPECT_EQ(back.bias, e.bias);
  EXPECT_EQ(back.angle, e.angle);
  EXPECT_EQ(back.lever, e.lever);
  EXPECT_EQ(back.size, e.size);
  EXPECT_EQ(back.on, e.on);
  // Sections in the order of their first row, vectors in flow style.
  EXPECT_EQ(YAML::Dump(out).substr(0, 22), "rate_hz: 0.1\nimu:\n  bi") << YAML::Dump(out);
  EXPECT_NE(YAML::Dump(out).find("lever_m: [0.1, -0.2, 1e-17]"), std::string::npos) << YAML::Dump(out);
  EXPECT_NE(YAML::Dump(out).find("extra_m: [20, 1e+20, -3e-07]"), std::string::npos) << YAML::Dump(out);
  EXPECT_EQ(back.extra, e.extra);
  // An unset optional is left out.
  YAML::Node defaults(YAML::NodeType::Map);
  Example d;
  writeFields(fieldsOf(d), &defaults);
  EXPECT_FALSE(defaults["geometry"]["extra_m"].IsDefined());
}

TEST(ConfigFields, PrefixNestsATableInAnother) {
  Example e;
  const Table t = withPrefix("inner", fieldsOf(e));
  EXPECT_EQ(t.front().key, "inner.rate_hz");
  loadFields(t, YAML::Load("inner: {imu: {size: 7}}\n"), "f.yaml", "");
  EXPECT_EQ(e.size, 7);
}

// What sensors.yaml needs: required keys, an optional integer, a section whose presence is the information, keys of
// odd shapes, and range checks that name the line.
struct Sensor {
  double gain = 1.0;
  std::optional<int> id;
};
struct Device {
  double rate = 0.0;                // Hz, required
  std::optional<Sensor> sensor;     // present <=> the file has `sensor:`
  std::vector<double> coefficients = {0.0, 0.0, 0.0};  // 2 or 3 numbers
};

Table sensorFields(Sensor& s) {
  return {{"gain_db", &s.gain, 1.0, {}, Need::required,
           [](double si, double) { return si < 100.0 ? "" : "must be < 100, got " + std::to_string(si); }},
          {"id", &s.id, 1.0, atLeast(0)}};
}

Table deviceFields(Device& d) {
  Custom coefficients{
      [&d](const YAML::Node& node, const std::string& source, const std::string& key_path, Lines*) {
        d.coefficients = readNumbers(node, source, key_path, 2, 3);
      },
      [&d] { return numberList(d.coefficients); }, {}};
  return {{"rate_hz", &d.rate, 1.0, positive(), Need::required},
          {"sensor", optionalSection(&d.sensor, sensorFields)},
          {"coefficients", coefficients}};
}

/// Loads and validates as a file reader does; `lines` gets the key lines.
Device loadDevice(const std::string& text, Lines* lines = nullptr) {
  Lines own;
  if (lines == nullptr) lines = &own;
  Device d;
  const Table t = deviceFields(d);
  loadFields(t, yaml_strict::parse(text, "d.yaml"), "d.yaml", "", {}, lines);
  validateFields(t, "d.yaml", lines);
  return d;
}

TEST(ConfigFields, RequiredKeysAndTheirMapsMustBeGiven) {
  using test::expectInputError;
  EXPECT_EQ(loadDevice("rate_hz: 5\n").rate, 5.0);
  expectInputError([] { loadDevice("coefficients: [1, 2]\n"); },
                   {"d.yaml:1:", "rate_hz", "missing required key 'rate_hz'"});
  // A misspelling beside the missing key is named with its line.
  expectInputError([] { loadDevice("coefficients: [1, 2]\nrate_hzz: 5\n"); },
                   {"d.yaml:2:", "rate_hz", "missing required key", "'rate_hzz' a misspelling"});
  // Inside a section that is given: required there, and the section's map is where the key is missing.
  expectInputError([] { loadDevice("rate_hz: 5\nsensor: {id: 3}\n"); },
                   {"d.yaml:2:", "sensor.gain_db", "missing required key 'gain_db'"});
  // A required key's map given empty is not a map (an optional key's would have no keys). yaml-cpp places the
  // empty value on the next line.
  Example e;
  Table t = fieldsOf(e);
  t[1].need = Need::required;  // imu.bias_deg_per_hr
  expectInputError([&] { loadFields(t, yaml_strict::parse("imu:\n", "f.yaml"), "f.yaml", ""); },
                   {"f.yaml:2: imu: must be a map"});
  expectInputError([&] { loadFields(t, yaml_strict::parse("on: true\n", "f.yaml"), "f.yaml", ""); },
                   {"f.yaml:1:", "imu", "missing required key 'imu'"});
}

TEST(ConfigFields, OptionalSectionIsPresentExactlyWhenGiven) {
  using test::expectInputError;
  EXPECT_FALSE(loadDevice("rate_hz: 5\n").sensor.has_value());
  const Device d = loadDevice("rate_hz: 5\nsensor:\n  gain_db: 3\n  id: 7\n");
  ASSERT_TRUE(d.sensor.has_value());
  EXPECT_EQ(d.sensor->gain, 3.0);
  EXPECT_EQ(d.sensor->id, 7);
  EXPECT_FALSE(loadDevice("rate_hz: 5\nsensor: {gain_db: 3}\n").sensor->id.has_value());
  expectInputError([] { loadDevice("rate_hz: 5\nsensor:\n"); }, {"d.yaml:3: sensor: must be a map"});
  expectInputError([] { loadDevice("rate_hz: 5\nsensor: {gain_db: 3, idd: 1}\n"); },
                   {"d.yaml:2:", "sensor.idd", "unknown key", "did you mean 'id'"});
  expectInputError([] { loadDevice("rate_hz: 5\nsensor: {gain_db: 3, id: 1.5}\n"); },
                   {"d.yaml:2:", "sensor.id", "must be an integer"});
  // Odd shapes: a list of 2 to 3 numbers.
  EXPECT_EQ(loadDevice("rate_hz: 5\ncoefficients: [1, 2]\n").coefficients, (std::vector<double>{1.0, 2.0}));
  expectInputError([] { loadDevice("rate_hz: 5\ncoefficients: [1]\n"); },
                   {"d.yaml:2:", "coefficients", "must be a list of 2 to 3 numbers"});
  expectInputError([] { loadDevice("rate_hz: 5\ncoefficients: [1, x]\n"); },
                   {"d.yaml:2:", "coefficients", "must be a number"});
}

TEST(ConfigFields, ValidationNamesTheLineOfTheValueAndChecksSetSectionsOnly) {
  using test::expectInputError;
  Lines lines;
  expectInputError([&] { loadDevice("rate_hz: 5\n\nsensor:\n  id: 2\n  gain_db: 120\n", &lines); },
                   {"d.yaml:5: sensor.gain_db: must be < 100, got 120.000000"});
  EXPECT_EQ(lineOf(&lines, "sensor.id"), 4);
  EXPECT_EQ(lineOf(&lines, "rate_hz"), 1);
  EXPECT_EQ(lineOf(&lines, "nothing"), 0);
  EXPECT_EQ(lineOf(nullptr, "rate_hz"), 0);
  expectInputError([] { loadDevice("rate_hz: 0\n"); }, {"d.yaml:1: rate_hz: must be > 0"});
  expectInputError([] { loadDevice("rate_hz: 5\nsensor: {gain_db: 1, id: -1}\n"); },
                   {"d.yaml:2: sensor.id: must be >= 0"});
  Device d;
  d.rate = 1.0;
  d.sensor = Sensor{};
  d.sensor->gain = 1000.0;
  expectInputError([&] { validateFields(deviceFields(d), "v"); }, {"v: sensor.gain_db: must be < 100"});
  d.sensor.reset();
  EXPECT_NO_THROW(validateFields(deviceFields(d), "v"));
}

TEST(ConfigFields, OptionalSectionsAndCustomRowsWriteBack) {
  Device d;
  d.rate = 0.3;
  d.coefficients = {0.1, -2.5, 1e-7};
  YAML::Node out(YAML::NodeType::Map);
  writeFields(deviceFields(d), &out);
  EXPECT_FALSE(out["sensor"].IsDefined()) << YAML::Dump(out);  // unset: left out
  EXPECT_NE(YAML::Dump(out).find("coefficients: [0.1, -2.5, 1e-07]"), std::string::npos) << YAML::Dump(out);
  d.sensor = Sensor{2.0 / 3.0, 12};
  YAML::Node with(YAML::NodeType::Map);
  writeFields(deviceFields(d), &with);
  const Device back = loadDevice(YAML::Dump(with));
  ASSERT_TRUE(back.sensor.has_value()) << YAML::Dump(with);
  EXPECT_EQ(back.sensor->gain, d.sensor->gain);
  EXPECT_EQ(back.sensor->id, 12);
  EXPECT_EQ(back.rate, d.rate);
  EXPECT_EQ(back.coefficients, d.coefficients);
}

}  // namespace
}  // namespace gvins::config_fields
