#include "gvins/common/io/config_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/units.h"

namespace gvins::config_fields {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string formatBound(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// "a.b.c" -> ("a.b", "c"); "c" -> ("", "c").
std::pair<std::string, std::string> splitKey(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

/// The maps a table reads: for each, the names it may hold and the last row read from it or below it (its keys
/// are checked after that row, so a section's bad value is reported before a later section's unknown key, and
/// the root map's keys last).
struct Section {
  std::set<std::string> names;
  std::size_t last_row = 0;
  std::size_t depth = 0;
};

void addPath(std::map<std::string, Section>* sections, const std::string& key, std::optional<std::size_t> row) {
  std::string child = key;
  while (true) {
    const auto [parent, name] = splitKey(child);
    Section& s = (*sections)[parent];
    s.names.insert(name);
    if (row) s.last_row = std::max(s.last_row, *row);
    s.depth = parent.empty() ? 0 : static_cast<std::size_t>(std::count(parent.begin(), parent.end(), '.')) + 1;
    if (parent.empty()) return;
    child = parent;
  }
}

/// The map at `section` ("a.b"; "" for `root` itself) below `root`; undefined when it or a map above it is absent or
/// empty. Throws if a node on the way is something other than a map.
YAML::Node sectionNode(const YAML::Node& root, const std::string& section, const std::string& source,
                       const std::string& path) {
  YAML::Node node = root;
  std::string walked;
  std::size_t begin = 0;
  while (true) {
    if (!node.IsDefined() || node.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    if (!node.IsMap()) {
      const std::string where = yaml_strict::keyPath(path, walked);
      throw InputError(source, yaml_strict::lineOf(node), where.empty() ? "(top level)" : where, "must be a map");
    }
    if (walked == section) return node;
    std::size_t end = section.find('.', begin);
    if (end == std::string::npos) end = section.size();
    const std::string name = section.substr(begin, end - begin);
    walked = yaml_strict::keyPath(walked, name);
    begin = end + 1;
    const YAML::Node& map = node;  // const: looking a key up must not insert it
    const YAML::Node child = map[name];
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(child);
  }
}

Eigen::Vector3d readVector3(const YAML::Node& n, const std::string& source, const std::string& key_path) {
  const std::vector<double> v = readNumbers(n, source, key_path, 3, 3);
  return {v[0], v[1], v[2]};
}

/// The value of a required row: throws for the first map on the key's path, or the key itself, that is absent
/// (yaml_strict::failMissing, told the names of that map the rows so far have asked for), or that is not a map.
YAML::Node requiredValue(const YAML::Node& root, const std::string& key, const std::string& source,
                         const std::string& path, const std::map<std::string, std::set<std::string>>& asked) {
  YAML::Node node = root;
  std::string walked;
  std::size_t begin = 0;
  while (true) {
    const std::string where = yaml_strict::keyPath(path, walked);
    if (!node.IsMap()) throw InputError(source, yaml_strict::lineOf(node), where.empty() ? "(top level)" : where,
                                        "must be a map");
    std::size_t end = key.find('.', begin);
    if (end == std::string::npos) end = key.size();
    const std::string name = key.substr(begin, end - begin);
    const YAML::Node& map = node;  // const: looking a key up must not insert it
    const YAML::Node child = map[name];
    if (!child.IsDefined()) yaml_strict::failMissing(node, source, where, name, asked.at(walked));
    if (end == key.size()) return child;
    walked = yaml_strict::keyPath(walked, name);
    begin = end + 1;
    node.reset(child);
  }
}

void readValue(const Field& f, const YAML::Node& n, const std::string& source, const std::string& key_path,
               Lines* lines) {
  const double s = f.to_si;
  std::visit(
      [&](auto&& target) {
        using T = std::decay_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double*>) {
          *target = yaml_strict::as<double>(n, source, key_path, "a number") * s;
        } else if constexpr (std::is_same_v<T, int*>) {
          *target = yaml_strict::as<int>(n, source, key_path, "an integer");
        } else if constexpr (std::is_same_v<T, bool*>) {
          *target = yaml_strict::as<bool>(n, source, key_path, "true or false");
        } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
          *target = readVector3(n, source, key_path) * s;
        } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3d>*>) {
          *target = Eigen::Vector3d(readVector3(n, source, key_path) * s);
        } else if constexpr (std::is_same_v<T, std::optional<int>*>) {
          *target = yaml_strict::as<int>(n, source, key_path, "an integer");
        } else if constexpr (std::is_same_v<T, std::optional<bool>*>) {
          *target = yaml_strict::as<bool>(n, source, key_path, "true or false");
        } else if constexpr (std::is_same_v<T, Vector3View>) {
          target.set(readVector3(n, source, key_path) * s);
        } else {
          target.load(n, source, key_path, lines);
        }
      },
      f.target);
}

/// The key's text of an SI value: the shortest decimal (at most 17 significant digits) that the loader turns back
/// into exactly `si` (text × to_si), so that config.yaml reads "2000" for 0.02 m/s² in mGal, not the
/// 1999.9999999999998 of si / to_si, and loads back bit for bit. 17 digits of si / to_si when no text does.
std::string keyText(double si, double to_si) {
  const double v = si / to_si;
  if (!std::isfinite(v)) return YAML::Node(v).Scalar();  // YAML's .inf / .nan spelling
  char buf[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) * to_si == si) break;
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  // %g writes 20 as "2e+01"; a whole number below 2^53 reads better, and as exactly, without the exponent. The
  // number the text says, not v: 250 mGal is "2.5e+02" for a v of 250.00000000000003.
  const double t = std::strtod(buf, nullptr);
  if (std::strchr(buf, 'e') != nullptr && std::abs(t) >= 1.0 && std::abs(t) < 1e15 && t == std::floor(t))
    std::snprintf(buf, sizeof buf, "%.0f", t);
  return buf;
}

YAML::Node flowVector(const Eigen::Vector3d& si, double to_si) { return numberList({si[0], si[1], si[2]}, to_si); }

}  // namespace

bool Bounds::active() const { return min_open || max_open || min != -kInf || max != kInf; }

bool Bounds::admits(double value) const {
  if (!active()) return true;
  if (!std::isfinite(value)) return false;
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;
}

std::string Bounds::message() const {
  std::string m = "must be ";
  if (max == kInf) {
    m += (min_open ? "> " : ">= ") + formatBound(min);
  } else if (min == -kInf) {
    m += (max_open ? "< " : "<= ") + formatBound(max);
  } else {
    m += std::string("in ") + (min_open ? "(" : "[") + formatBound(min) + ", " + formatBound(max) +
         (max_open ? ")" : "]");
  }
  if (!note.empty()) m += " (" + note + ")";
  return m;
}

Bounds positive() { return Bounds{0.0, kInf, true, false, {}}; }
Bounds atLeast(double min) { return Bounds{min, kInf, false, false, {}}; }
Bounds inRange(double min, double max_excluded, std::string note) {
  return Bounds{min, max_excluded, false, true, std::move(note)};
}

int lineOf(const Lines* lines, const std::string& key_path) {
  if (lines == nullptr) return 0;
  const auto it = lines->find(key_path);
  return it == lines->end() ? 0 : it->second;
}

std::vector<double> readNumbers(const YAML::Node& node, const std::string& source, const std::string& key_path,
                                std::size_t min_size, std::size_t max_size) {
  if (!node.IsSequence() || node.size() < min_size || node.size() > max_size) {
    const std::string sizes =
        min_size == max_size ? std::to_string(min_size) : std::to_string(min_size) + " to " + std::to_string(max_size);
    throw InputError(source, yaml_strict::lineOf(node), key_path, "must be a list of " + sizes + " numbers");
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < node.size(); ++i)
    v.push_back(yaml_strict::as<double>(node[i], source, key_path, "a number"));
  return v;
}

YAML::Node numberList(const std::vector<double>& si, double to_si) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (double v : si) seq.push_back(keyText(v, to_si));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

void requireMap(const YAML::Node& node, const std::string& source, const std::string& key_path) {
  if (!node.IsMap()) yaml_strict::failType(node, source, key_path, "a map");
}

Table geodeticFields(Geodetic& origin) {
  return {{"lat_deg", &origin.lat, kDegToRad}, {"lon_deg", &origin.lon, kDegToRad}, {"h_m", &origin.h}};
}

Table withPrefix(const std::string& section, Table rows) {
  for (Field& f : rows) f.key = section + "." + f.key;
  return rows;
}

void loadFields(const Table& table, const YAML::Node& root, const std::string& source, const std::string& path,
                const std::set<std::string>& also_known, Lines* lines) {
  if (!root.IsDefined() || root.IsNull()) return;
  std::map<std::string, Section> sections;
  for (std::size_t i = 0; i < table.size(); ++i) addPath(&sections, table[i].key, i);
  for (const std::string& key : also_known) addPath(&sections, key, std::nullopt);
  // The order of the key checks: by last row, and among the maps done at the same row the deepest first (a map's
  // keys before its parent's).
  std::vector<const std::pair<const std::string, Section>*> checks;
  for (const auto& entry : sections) checks.push_back(&entry);
  std::sort(checks.begin(), checks.end(), [](const auto* a, const auto* b) {
    if (a->second.last_row != b->second.last_row) return a->second.last_row < b->second.last_row;
    return a->second.depth > b->second.depth;
  });
  auto next_check = checks.begin();
  // For each map, the names the rows so far have asked for: a missing required key's misspelling is looked for
  // among the others (a key that a later row reads may be it).
  std::map<std::string, std::set<std::string>> asked;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Field& f = table[i];
    for (std::string child = f.key; !child.empty();) {
      const auto [parent, name] = splitKey(child);
      asked[parent].insert(name);
      child = parent;
    }
    const YAML::Node value = [&] {
      if (f.need == Need::required) return requiredValue(root, f.key, source, path, asked);
      const auto [parent, name] = splitKey(f.key);
      const YAML::Node map = sectionNode(root, parent, source, path);
      return map.IsDefined() ? map[name] : YAML::Node(YAML::NodeType::Undefined);  // a missing key's node is invalid
    }();
    if (value.IsDefined()) {
      const std::string key_path = yaml_strict::keyPath(path, f.key);
      if (lines != nullptr) (*lines)[key_path] = yaml_strict::lineOf(value);
      readValue(f, value, source, key_path, lines);
    }
    for (; next_check != checks.end() && (*next_check)->second.last_row <= i; ++next_check) {
      const auto& [section, s] = **next_check;
      yaml_strict::checkKeys(sectionNode(root, section, source, path), source, yaml_strict::keyPath(path, section),
                             s.names);
    }
  }
}

void writeFields(const Table& table, YAML::Node* out) {
  for (const Field& f : table) {
    // Named copies, not a structured binding: the lambda below uses `name`, and clang 14 (the fuzz build) does not
    // capture structured bindings yet.
    const auto split = splitKey(f.key);
    const std::string& parent = split.first;
    const std::string& name = split.second;
    YAML::Node map = *out;
    std::size_t begin = 0;
    while (begin < parent.size()) {
      std::size_t end = parent.find('.', begin);
      if (end == std::string::npos) end = parent.size();
      // reset(), not '=': assigning one yaml-cpp node to another overwrites the first one's content.
      map.reset(map[parent.substr(begin, end - begin)]);
      begin = end + 1;
    }
    const double s = f.to_si;
    std::visit(
        [&](auto&& target) {
          using T = std::decay_t<decltype(target)>;
          if constexpr (std::is_same_v<T, double*>) {
            map[name] = keyText(*target, s);
          } else if constexpr (std::is_same_v<T, int*> || std::is_same_v<T, bool*>) {
            map[name] = *target;
          } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
            map[name] = flowVector(*target, s);
          } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3d>*>) {
            if (target->has_value()) map[name] = flowVector(**target, s);
          } else if constexpr (std::is_same_v<T, std::optional<int>*> || std::is_same_v<T, std::optional<bool>*>) {
            if (target->has_value()) map[name] = **target;
          } else if constexpr (std::is_same_v<T, Vector3View>) {
            map[name] = flowVector(target.get(), s);
          } else {
            const YAML::Node value = target.write();
            if (value.IsDefined()) map[name] = value;
          }
        },
        f.target);
  }
}

void validateFields(const Table& table, const std::string& source, const Lines* lines) {
  for (const Field& f : table) {
    auto check = [&](double v) {
      const double in_key_unit = v / f.to_si;
      if (!f.bounds.admits(in_key_unit)) throw InputError(source, lineOf(lines, f.key), f.key, f.bounds.message());
      if (!f.check) return;
      const std::string message = f.check(v, in_key_unit);
      if (!message.empty()) throw InputError(source, lineOf(lines, f.key), f.key, message);
    };
    std::visit(
        [&](auto&& target) {
          using T = std::decay_t<decltype(target)>;
          if constexpr (std::is_same_v<T, double*>) {
            check(*target);
          } else if constexpr (std::is_same_v<T, int*>) {
            check(static_cast<double>(*target));
          } else if constexpr (std::is_same_v<T, Eigen::Vector3d*>) {
            for (int i = 0; i < 3; ++i) check((*target)[i]);
          } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3d>*>) {
            if (target->has_value()) for (int i = 0; i < 3; ++i) check((**target)[i]);
          } else if constexpr (std::is_same_v<T, std::optional<int>*>) {
            if (target->has_value()) check(static_cast<double>(**target));
          } else if constexpr (std::is_same_v<T, Vector3View>) {
            const Eigen::Vector3d v = target.get();
            for (int i = 0; i < 3; ++i) check(v[i]);
          } else if constexpr (std::is_same_v<T, Custom>) {
            if (target.validate) target.validate(source, f.key, lines);
          }
          // bool: nothing to bound.
        },
        f.target);
  }
}

}  // namespace gvins::config_fields
