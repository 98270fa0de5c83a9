#include "gvins/tools/montecarlo/seed_file_scan.h"

#include <cmath>
#include <limits>
#include <streambuf>

#include "gvins/common/io/yaml_strict.h"

namespace gvins::tools::montecarlo {

namespace {

constexpr int kEof = std::char_traits<char>::eof();
constexpr int kMaxDepth = 32;       // the format nests 3 deep; deeper text is left to the whole-file reading
constexpr std::size_t kMaxToken = 64;  // longer than any %.17g number

/// Thrown inside the scan when the text leaves the plain form; caught by scanSeedFile.
struct NotPlain {};

bool isNumberChar(int c) { return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'; }
bool isTokenChar(int c) { return isNumberChar(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

class Scanner {
 public:
  Scanner(std::streambuf* in, bool keep_values, SeedFileScan* out) : in_(in), keep_(keep_values), out_(out) {}

  void document() {
    copySpace();
    if (peek() != '{') throw NotPlain{};
    value(0);
    copySpace();
    if (peek() != kEof) throw NotPlain{};
  }

 private:
  int peek() { return in_->sgetc(); }
  int take() { return in_->sbumpc(); }
  /// Copies one character to the skeleton.
  int copy() {
    const int c = take();
    if (c == kEof) throw NotPlain{};
    out_->skeleton.push_back(static_cast<char>(c));
    return c;
  }
  /// Whitespace outside the lists goes to the skeleton as it is: YAML judges it there.
  void copySpace() {
    for (int c = peek(); c == ' ' || c == '\n' || c == '\r' || c == '\t'; c = peek()) copy();
  }

  /// A value at `path_` (keys from the root; "" for an array element).
  void value(int depth) {
    if (depth > kMaxDepth) throw NotPlain{};
    copySpace();
    const int c = peek();
    if (c == '{') {
      object(depth);
    } else if (c == '[') {
      const int list = targetList();
      if (list >= 0) {
        numberList(out_->lists[static_cast<std::size_t>(list)]);
      } else {
        array(depth);
      }
    } else if (c == '"') {
      string(nullptr);
    } else if (isTokenChar(c)) {
      while (isTokenChar(peek())) copy();
    } else {
      throw NotPlain{};
    }
  }

  void object(int depth) {
    copy();  // {
    copySpace();
    if (peek() == '}') {
      copy();
      return;
    }
    for (;;) {
      copySpace();
      if (peek() != '"') throw NotPlain{};
      std::string key;
      string(&key);
      copySpace();
      if (peek() != ':') throw NotPlain{};
      copy();
      path_.push_back(key);
      value(depth + 1);
      path_.pop_back();
      copySpace();
      const int c = copy();
      if (c == '}') return;
      if (c != ',') throw NotPlain{};
    }
  }

  void array(int depth) {
    copy();  // [
    copySpace();
    if (peek() == ']') {
      copy();
      return;
    }
    for (;;) {
      path_.emplace_back();
      value(depth + 1);
      path_.pop_back();
      copySpace();
      const int c = copy();
      if (c == ']') return;
      if (c != ',') throw NotPlain{};
    }
  }

  /// A double-quoted string, copied; its raw text into *key when asked (a key with an escape is left to YAML).
  void string(std::string* key) {
    copy();  // "
    for (;;) {
      const int c = copy();
      if (c == '"') return;
      if (c == '\\') {
        if (key) throw NotPlain{};
        copy();
      } else if (key) {
        key->push_back(static_cast<char>(c));
      }
    }
  }

  /// The list the format puts at path_, or -1.
  int targetList() const {
    if (path_.size() != 3 || path_[0] != "nees") return -1;
    int base = -1;
    if (path_[1] == "position") base = 0;
    if (path_[1] == "attitude") base = 2;
    if (path_[1] == "heading") base = 4;
    if (base < 0) return -1;
    if (path_[2] == "time_s") return base;
    if (path_[2] == "nees") return base + 1;
    return -1;
  }

  /// Skips the spaces and line breaks inside a list, keeping the line breaks in the skeleton.
  void listSpace() {
    for (int c = peek(); c == ' ' || c == '\n'; c = peek()) {
      take();
      if (c == '\n') out_->skeleton.push_back('\n');
    }
  }

  void numberList(ScannedList& list) {
    if (list.found) throw NotPlain{};  // given twice: YAML's duplicate-key error says it
    list.found = true;
    take();  // [
    out_->skeleton.push_back('[');
    listSpace();
    if (peek() == ']') {
      take();
      out_->skeleton.push_back(']');
      return;
    }
    for (;;) {
      listSpace();
      token_.clear();
      while (isTokenChar(peek())) {
        if (token_.size() == kMaxToken) throw NotPlain{};
        token_.push_back(static_cast<char>(take()));
      }
      const double v = number();
      ++list.count;
      if (keep_) list.values.push_back(v);
      listSpace();
      const int c = take();
      if (c == ']') break;
      if (c != ',') throw NotPlain{};
    }
    out_->skeleton.push_back(']');
  }

  /// The token as the whole-file reading converts it (seed_result.cpp's readNumberList: null is NaN, anything
  /// else must convert to a finite double through yaml-cpp), here limited to JSON's characters.
  double number() {
    if (token_ == "null") return std::numeric_limits<double>::quiet_NaN();
    if (token_.empty()) throw NotPlain{};
    for (char c : token_) {
      if (!isNumberChar(static_cast<unsigned char>(c))) throw NotPlain{};
    }
    double v = 0.0;
    if (!yaml_strict::decode(YAML::Node(token_), &v) || !std::isfinite(v)) throw NotPlain{};
    return v;
  }

  std::streambuf* in_;
  bool keep_;
  SeedFileScan* out_;
  std::vector<std::string> path_;
  std::string token_;
};

}  // namespace

std::optional<SeedFileScan> scanSeedFile(std::istream& in, bool keep_values) {
  SeedFileScan scan;
  try {
    Scanner(in.rdbuf(), keep_values, &scan).document();
  } catch (const NotPlain&) {
    return std::nullopt;
  }
  return scan;
}

}  // namespace gvins::tools::montecarlo
