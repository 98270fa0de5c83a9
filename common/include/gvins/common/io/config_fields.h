#pragma once
/// Field tables: one list of a configuration's YAML keys that loading, validation and write-back share, so that
/// adding a key is adding one row, and no key can be read but not written (or written but not checked).
///
/// A row names a key by its path below the table's root map ("window.size": key `size` of the map `window`),
/// points at the field of one configuration instance, gives the factor that turns the key's unit into the SI
/// value the field holds (units.h; loading multiplies, writing divides) and optionally the bounds of the value.
/// The table of a configuration is a function of the instance, `Table fieldsOf(Config& c)`; const users (a
/// writer, a validator) build it over a copy.
///
/// Loading is strict (yaml_strict rules): values are read in row order, and the keys of each map are checked
/// once its last row is read (unknown keys get the nearest valid name), the root map's last. Every key is
/// optional: an absent key keeps the field's value bit for bit, so a table loads over a base configuration. A map
/// given empty (`window:` with nothing after it) has no keys. Keys a caller reads itself (special cases written
/// by hand next to a table) are passed as `also_known` so that the key check accepts them.

#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include <yaml-cpp/yaml.h>

#include "gvins/common/earth.h"

namespace gvins::config_fields {

/// The admissible values of a field: finite and within [min, max] (either end optionally open), in the key's
/// unit. No bounds (the default): anything the YAML reader accepts (a finite value) is admissible.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is not admissible
  bool max_open = false;  ///< max itself is not admissible
  std::string note;       ///< appended to the message in parentheses ("below g")

  /// False for the default (no bounds).
  bool active() const;
  /// True if `value` (in the key's unit) is admissible; NaN and ±inf never are when bounds are active.
  bool admits(double value) const;
  /// "must be > 0", "must be >= 2", "must be in [0, 0.5)", with the note.
  std::string message() const;
};

/// (0, ∞): a σ, a rate, a threshold.
Bounds positive();
/// [min, ∞).
Bounds atLeast(double min);
/// [min, max): `note` says why the upper end (e.g. "below g").
Bounds inRange(double min, double max_excluded, std::string note = {});

/// A vector key whose field is stored in another form (e.g. mounting angles in degrees of a stored rotation
/// matrix): `get` gives the field as the vector in SI, `set` stores one.
struct Vector3View {
  std::function<Eigen::Vector3d()> get;
  std::function<void(const Eigen::Vector3d&)> set;
};

/// What a row reads and writes. An optional vector is written only when set and set when given.
using Target = std::variant<double*, int*, bool*, Eigen::Vector3d*, std::optional<Eigen::Vector3d>*, Vector3View>;

/// One key of a configuration.
struct Field {
  std::string key;      ///< path below the table's root, '.'-separated
  Target target;        ///< the field of one configuration instance
  double to_si = 1.0;   ///< SI value = key value × to_si (units.h); 1 for keys in SI and for integers and flags
  Bounds bounds = {};   ///< checked by validateFields (numbers and each vector component)
};

using Table = std::vector<Field>;

/// The rows of a sub-configuration's table with `section` + "." prepended to their keys, for embedding one table in
/// another (the visual section of the estimator configuration).
Table withPrefix(const std::string& section, Table rows);

/// A w-frame origin as every configuration file gives it: `{lat_deg, lon_deg, h_m}`.
Table geodeticFields(Geodetic& origin);

/// Reads every key of `table` present below `root` into its field (× to_si). `root` undefined or null: nothing.
/// Errors are InputError "source:line: path.key: message": `path` prefixes the key paths ("estimator", or "" for
/// a file's top level). Wrong types ("must be a number", "an integer", "true or false", "a list of 3 numbers"),
/// non-finite numbers, a section that is not a map, and unknown or duplicate keys are errors.
void loadFields(const Table& table, const YAML::Node& root, const std::string& source, const std::string& path,
                const std::set<std::string>& also_known = {});

/// Writes every row's field in its key's unit into the map `out`, creating the sections in the order of their first
/// row; vectors in flow style. A number is written as the shortest decimal that loads back to the same double
/// (text × to_si == field), so the write-back round-trips bit for bit (17 digits of field ÷ to_si in the rare case
/// that no decimal does). An unset optional vector is left out.
void writeFields(const Table& table, YAML::Node* out);

/// Throws InputError(source, 0, key, bounds message) for the first row, in table order, whose value (each
/// component, for vectors) is outside its bounds. Unset optionals are not checked.
void validateFields(const Table& table, const std::string& source);

}  // namespace gvins::config_fields
