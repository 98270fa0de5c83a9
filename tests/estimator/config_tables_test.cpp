// The field tables of the estimator and front-end configurations: every key of a table is written by the writer
// and read back by the loader (the public ones: ginsConfigToYaml / parseGinsConfig, toYaml / loadFrontendConfig),
// checked with a configuration whose every field differs from its default.
#include <gtest/gtest.h>

#include "gvins/common/io/config_fields.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/gins_config.h"

namespace gvins {
namespace {

using config_fields::Field;
using config_fields::Table;

/// A field's value as numbers (SI), whatever its kind; empty for an unset optional.
std::vector<double> valuesOf(const Field& f) {
  return std::visit(
      [](auto&& target) -> std::vector<double> {
        using T = std::decay_t<decltype(target)>;
        if constexpr (std::is_same_v<T, config_fields::Vector3View>) {
          const Eigen::Vector3d v = target.get();
          return {v.x(), v.y(), v.z()};
        } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
          return {target->x(), target->y(), target->z()};
        } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3d>*>) {
          if (!target->has_value()) return {};
          return {(*target)->x(), (*target)->y(), (*target)->z()};
        } else if constexpr (std::is_same_v<T, std::optional<int>*> || std::is_same_v<T, std::optional<bool>*>) {
          if (!target->has_value()) return {};
          return {static_cast<double>(**target)};
        } else if constexpr (std::is_same_v<T, config_fields::Custom>) {
          ADD_FAILURE() << "a custom row: this test cannot read it";  // sensors.yaml's kinds, not the estimator's
          return {};
        } else {
          return {static_cast<double>(*target)};
        }
      },
      f.target);
}

/// Moves a number off its default and keeps it valid for the configurations' checks: positive values below 1
/// shrink (σ, ratios, probabilities), others grow, zeros become 0.5.
double moved(double v) { return v == 0.0 ? 0.5 : std::abs(v) < 1.0 ? 0.8 * v : 1.25 * v; }

/// Sets every field of a table to a value other than its default: numbers moved, integers + 2 (odd stays odd:
/// window sizes), flags flipped, vectors moved per component, optional vectors set, angle views turned.
void changeEveryField(const Table& table) {
  for (const Field& f : table) {
    std::visit(
        [](auto&& target) {
          using T = std::decay_t<decltype(target)>;
          if constexpr (std::is_same_v<T, double*>) {
            *target = moved(*target);
          } else if constexpr (std::is_same_v<T, int*>) {
            *target += 2;
          } else if constexpr (std::is_same_v<T, bool*>) {
            *target = !*target;
          } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
            const Eigen::Vector3d zero_to(0.5, -0.25, 0.125);
            for (int i = 0; i < 3; ++i) (*target)[i] = (*target)[i] == 0.0 ? zero_to[i] : moved((*target)[i]);
          } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3d>*>) {
            *target = Eigen::Vector3d(1.5, -0.5, 0.25);
          } else if constexpr (std::is_same_v<T, std::optional<int>*>) {
            *target = target->value_or(1) + 2;
          } else if constexpr (std::is_same_v<T, std::optional<bool>*>) {
            *target = !target->value_or(false);
          } else if constexpr (std::is_same_v<T, config_fields::Custom>) {
            ADD_FAILURE() << "a custom row: this test cannot change it";
          } else {
            target.set(target.get() + Eigen::Vector3d(0.01, -0.02, 0.5));
          }
        },
        f.target);
  }
}

/// Every row of `changed` differs from the same row of `defaults` and equals the same row of `back`: bit for bit
/// (the writer writes the shortest text that loads back to the same double), angle views (Euler angles through a
/// rotation matrix) to 1e-12.
void expectSameFields(const Table& changed, const Table& defaults, const Table& back) {
  ASSERT_EQ(changed.size(), back.size());
  for (size_t i = 0; i < changed.size(); ++i) {
    const Field& f = changed[i];
    EXPECT_NE(valuesOf(f), valuesOf(defaults[i])) << f.key << " was not changed: the test would not see it";
    const std::vector<double> want = valuesOf(f), got = valuesOf(back[i]);
    ASSERT_EQ(want.size(), got.size()) << f.key;
    for (size_t k = 0; k < want.size(); ++k) {
      if (std::holds_alternative<config_fields::Vector3View>(f.target)) {
        EXPECT_NEAR(got[k], want[k], 1e-12) << f.key;
      } else {
        EXPECT_EQ(got[k], want[k]) << f.key;
      }
    }
  }
}

TEST(ConfigTables, EveryEstimatorKeyIsWrittenAndReadBack) {
  GinsConfig defaults, changed;
  changeEveryField(ginsConfigFields(changed));
  changed.origin = Geodetic{0.5, 2.0, 23.0};
  const std::string text = ginsConfigToYaml(changed);
  GinsConfig back = parseGinsConfig(text, "config.yaml");  // over the defaults: nothing comes from a base
  expectSameFields(ginsConfigFields(changed), ginsConfigFields(defaults), ginsConfigFields(back));
  ASSERT_TRUE(back.origin.has_value());  // the key beside the table
  EXPECT_EQ(back.origin->lat, 0.5);
  EXPECT_EQ(back.origin->lon, 2.0);
  EXPECT_EQ(back.origin->h, 23.0);
}

TEST(ConfigTables, EveryFrontendKeyIsWrittenAndReadBack) {
  FrontendConfig defaults, changed;
  changeEveryField(frontendConfigFields(changed));
  FrontendConfig back = loadFrontendConfig(YAML::Load(YAML::Dump(toYaml(changed))), "config.yaml");
  expectSameFields(frontendConfigFields(changed), frontendConfigFields(defaults), frontendConfigFields(back));
}

TEST(ConfigTables, KeysAreUnique) {
  GinsConfig g;
  FrontendConfig f;
  for (const Table& t : {ginsConfigFields(g), frontendConfigFields(f)}) {
    std::set<std::string> keys;
    for (const Field& row : t) EXPECT_TRUE(keys.insert(row.key).second) << "twice: " << row.key;
  }
}

}  // namespace
}  // namespace gvins
