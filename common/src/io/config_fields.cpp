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
  if (!n.IsSequence() || n.size() != 3)
    throw InputError(source, yaml_strict::lineOf(n), key_path, "must be a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = yaml_strict::as<double>(n[i], source, key_path, "a list of 3 numbers");
  return v;
}

void readValue(const Field& f, const YAML::Node& n, const std::string& source, const std::string& key_path) {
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
        } else {
          target.set(readVector3(n, source, key_path) * s);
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
  // %g writes 20 as "2e+01"; a whole number below 2^53 reads better, and as exactly, without the exponent.
  if (std::strchr(buf, 'e') != nullptr && std::abs(v) >= 1.0 && std::abs(v) < 1e15 && v == std::floor(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

YAML::Node flowVector(const Eigen::Vector3d& si, double to_si) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) seq.push_back(keyText(si[i], to_si));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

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

Table geodeticFields(Geodetic& origin) {
  return {{"lat_deg", &origin.lat, kDegToRad}, {"lon_deg", &origin.lon, kDegToRad}, {"h_m", &origin.h}};
}

Table withPrefix(const std::string& section, Table rows) {
  for (Field& f : rows) f.key = section + "." + f.key;
  return rows;
}

void loadFields(const Table& table, const YAML::Node& root, const std::string& source, const std::string& path,
                const std::set<std::string>& also_known) {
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
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Field& f = table[i];
    const auto [parent, name] = splitKey(f.key);
    const YAML::Node map = sectionNode(root, parent, source, path);
    if (map.IsDefined()) {
      const YAML::Node value = map[name];
      if (value.IsDefined()) readValue(f, value, source, yaml_strict::keyPath(path, f.key));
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
          } else {
            map[name] = flowVector(target.get(), s);
          }
        },
        f.target);
  }
}

void validateFields(const Table& table, const std::string& source) {
  for (const Field& f : table) {
    if (!f.bounds.active()) continue;
    auto check = [&](double v) {
      if (!f.bounds.admits(v / f.to_si)) throw InputError(source, 0, f.key, f.bounds.message());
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
          } else if constexpr (std::is_same_v<T, Vector3View>) {
            const Eigen::Vector3d v = target.get();
            for (int i = 0; i < 3; ++i) check(v[i]);
          }
          // bool: nothing to bound.
        },
        f.target);
  }
}

}  // namespace gvins::config_fields
