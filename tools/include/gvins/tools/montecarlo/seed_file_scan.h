#pragma once
/// One streaming pass over a seed result file (seed_result.h) that reads its six NEES number lists
/// (nees.{position,attitude,heading}.{time_s,nees}) as numbers while it reads them, and keeps the rest of the
/// file as text: the "skeleton", the file with each of those lists emptied ("[" and "]" around the list's own
/// line breaks, so every other token stays on its line). The skeleton (a few hundred bytes) then goes through
/// the same YAML reading as a whole file, with its errors and their lines.
///
/// Why: yaml-cpp's node tree costs about 460 bytes per number, and a 24 h seed has half a million of them
/// (a study process reading it peaked near 350 MB); the lists read here cost 8 bytes per number, or nothing
/// when the caller does not want them (doc/memory.md, "Studies of long logs").
///
/// The scan understands plain JSON only, which is what writeSeedResult writes: a top-level object, double-quoted
/// keys, the lists' elements JSON numbers or null separated by commas, spaces and newlines. Anything else (YAML
/// syntax, comments, tabs in a list, a number that yaml-cpp would not read as a finite double, a trailing comma,
/// a list given twice) makes it give up, and the caller reads the whole text as before: the scan is a faster way
/// to the same result, never a second definition of the format.

#include <array>
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace gvins::tools::montecarlo {

/// The six lists, in this order.
enum class NeesList { kPositionTime, kPositionNees, kAttitudeTime, kAttitudeNees, kHeadingTime, kHeadingNees };
constexpr std::size_t kNeesListCount = 6;

/// What the scan found of one list.
struct ScannedList {
  bool found = false;          ///< the file has the list where the format puts it
  std::size_t count = 0;       ///< its elements
  std::vector<double> values;  ///< the elements (null: NaN), when the scan keeps values; else empty
};

struct SeedFileScan {
  std::string skeleton;  ///< the file with the six lists emptied (line breaks kept)
  std::array<ScannedList, kNeesListCount> lists;
  const ScannedList& list(NeesList l) const { return lists[static_cast<std::size_t>(l)]; }
};

/// Scans `in` to its end. nullopt when the text is not in the plain form above (read the whole text instead).
/// With keep_values false every element is still converted and checked, and counted, but not kept.
std::optional<SeedFileScan> scanSeedFile(std::istream& in, bool keep_values);

}  // namespace gvins::tools::montecarlo
