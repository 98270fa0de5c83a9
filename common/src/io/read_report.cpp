#include "gvins/common/io/read_report.h"

namespace gvins {

void ReadReport::warn(std::string_view kind, const std::string& message) {
  auto it = counts.find(kind);
  if (it == counts.end()) it = counts.emplace(std::string(kind), 0).first;
  ++it->second;
  if (messages.size() < kMaxMessages) messages.push_back(message);
}

std::size_t ReadReport::count(std::string_view kind) const {
  const auto it = counts.find(kind);
  return it == counts.end() ? 0 : it->second;
}

std::size_t ReadReport::total() const {
  std::size_t n = 0;
  for (const auto& [kind, c] : counts) n += c;
  return n;
}

void ReadReport::merge(const ReadReport& other) {
  for (const auto& [kind, c] : other.counts) counts[kind] += c;
  for (const std::string& m : other.messages) {
    if (messages.size() >= kMaxMessages) break;
    messages.push_back(m);
  }
}

}  // namespace gvins
