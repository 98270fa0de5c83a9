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
/// once its last row is read (unknown keys get the nearest valid name), the root map's last. A key is optional
/// unless its row says Need::required: an absent key keeps the field's value bit for bit, so a table loads over a
/// base configuration. A map given empty (`window:` with nothing after it) has no keys. Keys a caller reads itself
/// (special cases written by hand next to a table) are passed as `also_known` so that the key check accepts them.
///
/// Shapes the plain targets do not cover (a list of 4 to 5 numbers, a quaternion) are Custom rows with their own
/// functions; a whole optional section whose presence is itself the information is optionalSection().

#include <functional>
#include <limits>
#include <map>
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

/// The line (1-based) of every key loadFields read, by key path as errors name it ("camera.fx"), so that a value
/// found out of range afterwards (validateFields) is reported at its line.
using Lines = std::map<std::string, int>;

/// The line of `key_path` in `lines`; 0 when `lines` is null or lacks the key.
int lineOf(const Lines* lines, const std::string& key_path);

/// A key of an odd shape, read, written and checked by its own functions.
struct Custom {
  /// Reads the key's node (given in the file). Errors are InputError naming `source`, the node's line and
  /// `key_path`. `lines` (may be null) is for the keys of a section read below this one.
  std::function<void(const YAML::Node& node, const std::string& source, const std::string& key_path, Lines* lines)>
      load;
  /// The key's value as a node, or an undefined node to leave the key out.
  std::function<YAML::Node()> write;
  /// Throws InputError for an inadmissible value (optional).
  std::function<void(const std::string& source, const std::string& key_path, const Lines* lines)> validate;
};

/// What a row reads and writes. An optional is written only when set and set when given.
using Target = std::variant<double*, int*, bool*, Eigen::Vector3d*, std::optional<Eigen::Vector3d>*,
                            std::optional<int>*, std::optional<bool>*, Vector3View, Custom>;

/// Whether a file must give a key. A missing required key is the error yaml_strict::failMissing gives (which also
/// names a misspelt key beside it). The maps on a required key's path are required too, and each must be a map:
/// given empty (`imu:` with nothing after it) is "must be a map", not the "no keys" of optional keys.
enum class Need { optional, required };

/// A condition Bounds cannot say (a message with the value, a limit given by another field): the error message for
/// one number of the row, or "" when it is admissible. `si` is the field's value (each component of a vector),
/// `in_key_unit` the same in the key's unit (si / to_si) for the message.
using Check = std::function<std::string(double si, double in_key_unit)>;

/// One key of a configuration.
struct Field {
  std::string key;      ///< path below the table's root, '.'-separated
  Target target;        ///< the field of one configuration instance
  double to_si = 1.0;   ///< SI value = key value × to_si (units.h); 1 for keys in SI and for integers and flags
  Bounds bounds = {};   ///< checked by validateFields (numbers and each vector component)
  Need need = Need::optional;  ///< whether the file must give the key
  Check check = {};     ///< checked by validateFields after the bounds (numbers and each vector component)
};

using Table = std::vector<Field>;

/// The rows of a sub-configuration's table with `section` + "." prepended to their keys, for embedding one table in
/// another (the visual section of the estimator configuration).
Table withPrefix(const std::string& section, Table rows);

/// A w-frame origin as every configuration file gives it: `{lat_deg, lon_deg, h_m}`.
Table geodeticFields(Geodetic& origin);

/// Reads every key of `table` present below `root` into its field (× to_si). `root` undefined or null: nothing,
/// required keys included (what an empty file means is the caller's to say). Errors are InputError
/// "source:line: path.key: message": `path` prefixes the key paths ("estimator", or "" for a file's top level).
/// Wrong types ("must be a number", "an integer", "true or false", "a list of 3 numbers"), non-finite numbers, a
/// section that is not a map, missing required keys, and unknown or duplicate keys are errors. `lines`, if given,
/// gets the line of every key read.
void loadFields(const Table& table, const YAML::Node& root, const std::string& source, const std::string& path,
                const std::set<std::string>& also_known = {}, Lines* lines = nullptr);

/// Writes every row's field in its key's unit into the map `out`, creating the sections in the order of their first
/// row; vectors in flow style. A number is written as the shortest decimal that loads back to the same double
/// (text × to_si == field), so the write-back round-trips bit for bit (17 digits of field ÷ to_si in the rare case
/// that no decimal does). An unset optional is left out; a Custom row writes what its `write` gives.
void writeFields(const Table& table, YAML::Node* out);

/// Throws InputError(source, line, key, message) for the first row, in table order, whose value (each component,
/// for vectors) is outside its bounds or fails its check, or whose Custom validate throws. The line is the key's
/// in `lines` (loadFields), 0 without. Unset optionals are not checked.
void validateFields(const Table& table, const std::string& source, const Lines* lines = nullptr);

/// A list of numbers as loadFields reads a vector: a sequence of min_size to max_size entries ("must be a list of
/// 4 numbers", "... of 4 to 5 numbers"), each a finite number ("must be a number").
std::vector<double> readNumbers(const YAML::Node& node, const std::string& source, const std::string& key_path,
                                std::size_t min_size, std::size_t max_size);
/// A flow-style list of numbers (SI values) in the key's unit, each written as writeFields writes a number.
YAML::Node numberList(const std::vector<double>& si, double to_si = 1.0);

/// Throws InputError(source, line, key_path, "must be a map") unless `node` is a map.
void requireMap(const YAML::Node& node, const std::string& source, const std::string& key_path);

/// The target of a row whose key is a whole optional section (`gnss:` given: the dataset has a GNSS receiver).
/// Given, it must be a map; its keys are read with the table `fields_of(T&)` (keys relative to the section,
/// required ones required only here) over *target, or over T{} when unset, and *target is set. Written, and
/// validated, only when set.
template <typename T, typename FieldsOf>
Custom optionalSection(std::optional<T>* target, FieldsOf fields_of) {
  Custom c;
  c.load = [target, fields_of](const YAML::Node& node, const std::string& source, const std::string& key_path,
                               Lines* lines) {
    requireMap(node, source, key_path);
    T value = target->value_or(T{});
    loadFields(fields_of(value), node, source, key_path, {}, lines);
    *target = std::move(value);
  };
  c.write = [target, fields_of] {
    if (!target->has_value()) return YAML::Node(YAML::NodeType::Undefined);
    T copy = **target;  // the table points into a mutable value; writing only reads
    YAML::Node out(YAML::NodeType::Map);
    writeFields(fields_of(copy), &out);
    return out;
  };
  c.validate = [target, fields_of](const std::string& source, const std::string& key_path, const Lines* lines) {
    if (!target->has_value()) return;
    T copy = **target;
    validateFields(withPrefix(key_path, fields_of(copy)), source, lines);
  };
  return c;
}

}  // namespace gvins::config_fields
