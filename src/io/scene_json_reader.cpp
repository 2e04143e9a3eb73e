// A SAX handler for nlohmann-json that builds the document while tracking
// byte positions, so that syntax and validation errors carry line:column.
#include "io/scene_json_reader.hpp"

#include <cstdio>
#include <iterator>
#include <vector>

#include "base/input_error.hpp"
#include "base/quote.hpp"
#include "scene/scene_limits.hpp"

namespace pv::scene_json {
namespace {

// A char iterator that publishes how far the parser has read.
struct TrackingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* at = nullptr;
  const char** cursor = nullptr;

  reference operator*() const { return *at; }
  TrackingIterator& operator++() {
    *cursor = ++at;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const TrackingIterator& o) const { return at == o.at; }
};

// Turns byte offsets (never decreasing) into line:column by scanning once.
class LineCounter {
 public:
  explicit LineCounter(std::string_view text) : text_(text) {}
  TextPos at(std::size_t offset) {
    if (offset > text_.size()) offset = text_.size();
    if (offset < scanned_) offset = scanned_;  // positions only move forward
    for (; scanned_ < offset; ++scanned_)
      if (text_[scanned_] == '\n') {
        ++line_;
        line_start_ = scanned_ + 1;
      }
    return {line_, static_cast<int>(offset - line_start_) + 1};
  }

 private:
  std::string_view text_;
  std::size_t scanned_ = 0, line_start_ = 0;
  int line_ = 1;
};

// The reason from a nlohmann exception, without its "[json.exception...]" and
// "parse error at line L, column C: " prefixes (we give our own position).
std::string nlohmann_reason(const std::string& what) {
  std::string s = what;
  if (auto p = s.find("] "); p != std::string::npos && s.rfind("[json.exception", 0) == 0)
    s = s.substr(p + 2);
  if (s.rfind("parse error", 0) == 0)
    if (auto p = s.find(": "); p != std::string::npos) s = s.substr(p + 2);
  const std::string overflow = "number overflow parsing ";
  if (s.rfind(overflow, 0) == 0) s = "number is out of range (not finite): " + s.substr(overflow.size());
  return printable(s, 160);
}

class DomBuilder {
 public:
  DomBuilder(std::string_view text, const std::string& file, const std::string& key, bool with_positions,
             JsonDocument& doc)
      : text_(text), lines_(text), file_(file), key_(key), positions_(with_positions), doc_(doc) {}

  const char* cursor = nullptr;  // written by TrackingIterator

  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(json::number_integer_t v) { return put(v); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v); }
  bool number_float(json::number_float_t v, const std::string& s) {
    if (!std::isfinite(v)) fail(key_path(), "number is out of range (not finite): " + printable(s));
    return put(v);
  }
  bool string(std::string& v) {
    if (v.size() > kMaxStringBytes)
      fail(key_path(), "string of " + std::to_string(v.size()) + " bytes is longer than the limit of " +
                           std::to_string(kMaxStringBytes));
    return put(std::move(v));
  }
  bool binary(json::binary_t&) { return fail(key_path(), "binary values are not JSON"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k);
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    const std::size_t at = position > 0 ? position - 1 : 0;  // the offending byte
    const TextPos p = positions_ ? lines_.at(at) : TextPos{};
    // A number too large for a double (1e999) names its key; syntax errors only their place.
    const std::string key = ex.id == 406 && key_.empty() ? key_path() : key_;
    throw InputError(file_, key, nlohmann_reason(ex.what()), p.line, p.column);
  }

 private:
  struct Frame {
    json* node;
    std::string path;
    std::size_t next_index = 0;
  };

  std::string key_path() const {
    if (stack_.empty()) return key_;
    const Frame& f = stack_.back();
    return f.node->is_object() ? child_path(f.path, pending_) : index_path(f.path, f.next_index);
  }
  bool fail(const std::string& path, const std::string& msg) {
    const TextPos p = positions_ ? lines_.at(offset()) : TextPos{};
    throw InputError(file_, key_.empty() ? path : key_, msg, p.line, p.column);
  }
  std::size_t offset() const { return cursor ? static_cast<std::size_t>(cursor - text_.data()) : 0; }
  void record(const std::string& path, std::size_t at) {
    if (positions_ && doc_.positions.size() < kMaxPositions) doc_.positions.emplace(path, lines_.at(at));
  }
  json* insert(json&& v);
  bool put(json&& v) {
    insert(std::move(v));
    return true;
  }
  bool open(json&& container);
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::string_view text_;
  LineCounter lines_;
  const std::string& file_;
  const std::string& key_;
  bool positions_;
  JsonDocument& doc_;
  std::vector<Frame> stack_;
  std::string pending_;  // the key whose value comes next
  std::size_t values_ = 0;
  void check_growth();
};

bool DomBuilder::key(std::string& k) {
  if (k.size() > kMaxStringBytes)
    fail(stack_.back().path, "key longer than the limit of " + std::to_string(kMaxStringBytes) + " bytes");
  // The key ends just before the cursor; find its opening quote.
  std::size_t start = offset() >= 2 ? offset() - 2 : 0;
  while (start > 0 && !(text_[start] == '"' && text_[start - 1] != '\\')) --start;
  pending_ = std::move(k);
  const Frame& f = stack_.back();
  const std::string path = child_path(f.path, pending_);
  if (f.node->contains(pending_)) {
    const TextPos p = positions_ ? lines_.at(start) : TextPos{};
    throw InputError(file_, key_.empty() ? path : key_, "duplicate key '" + printable(pending_) + "'", p.line,
                     p.column);
  }
  record(path, start);
  return true;
}

// Counts are refused as they grow, before the values they would allocate
// (docs/contract.md, Errors and limits): the values of the whole document and
// the entries of "objects".
void DomBuilder::check_growth() {
  if (++values_ > kMaxJsonValues)
    fail(key_path(), "more than " + std::to_string(kMaxJsonValues) +
                         " values in the scene (the limit; put large geometry in mesh files)");
  const Frame& f = stack_.back();
  if (stack_.size() == 2 && f.path == "objects" && f.node->is_array() && f.node->size() >= kMaxObjects)
    fail("objects", "more than " + std::to_string(kMaxObjects) + " objects; the limit is " +
                        std::to_string(kMaxObjects));
}

json* DomBuilder::insert(json&& v) {
  if (!stack_.empty()) check_growth();
  if (stack_.empty()) {
    doc_.root = std::move(v);
    return &doc_.root;
  }
  Frame& f = stack_.back();
  if (f.node->is_array()) {
    ++f.next_index;
    f.node->push_back(std::move(v));
    return &f.node->back();
  }
  json& slot = (*f.node)[pending_];
  slot = std::move(v);
  return &slot;
}

bool DomBuilder::open(json&& container) {
  if (stack_.size() >= kMaxJsonDepth)
    fail("", "nested deeper than the limit of " + std::to_string(kMaxJsonDepth) + " levels");
  std::string path = key_path();
  if (!stack_.empty() && stack_.back().node->is_array()) record(path, offset() > 0 ? offset() - 1 : 0);
  json* node = insert(std::move(container));
  stack_.push_back({node, std::move(path)});
  return true;
}

}  // namespace

TextPos JsonDocument::locate(const std::string& path) const {
  std::string p = path;
  while (!p.empty()) {
    if (auto it = positions.find(p); it != positions.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    p.resize(cut == std::string::npos ? 0 : cut);
  }
  return {};
}

JsonDocument parse_json_text(std::string_view text, const std::string& file, const std::string& key,
                             bool with_positions) {
  JsonDocument doc;
  DomBuilder builder(text, file, key, with_positions, doc);
  builder.cursor = text.data();
  TrackingIterator first{text.data(), &builder.cursor}, last{text.data() + text.size(), &builder.cursor};
  if (!json::sax_parse(first, last, &builder)) throw InputError(file, key, "not valid JSON");
  return doc;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string printable(std::string_view s, std::size_t max_len) { return quote_input(s, max_len); }

}  // namespace pv::scene_json
