#include "solver/spec/scene_guard.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "common/errors.h"
#include "common/limits.h"

namespace gimbal {

namespace {

constexpr int kMaxReports = 20;

class Reporter {
 public:
  Reporter(const std::string& file, Diagnostics* diag) : file_(file), diag_(diag) {}
  // False once kMaxReports problems were reported (the caller stops looking).
  bool report(int line, int column, const std::string& message) {
    if (count_ == kMaxReports) {
      SourceLoc l;
      l.file = file_;
      diag_->error(l, "more problems follow; fix these first");
    }
    if (count_++ >= kMaxReports) return false;
    SourceLoc l;
    l.file = file_;
    l.line = line;
    l.column = column;
    diag_->error(l, message);
    return true;
  }
  bool report(const YAML::Mark& m, const std::string& message) {
    return report(m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, message);
  }
  int count() const { return count_; }

 private:
  const std::string& file_;
  Diagnostics* diag_;
  int count_ = 0;
};

std::string hex_byte(unsigned char c) {
  static const char* kDigits = "0123456789abcdef";
  return std::string("0x") + kDigits[c >> 4] + kDigits[c & 15];
}

// The length of the UTF-8 sequence starting at s[i] (1..4), or 0 when it is not valid UTF-8
// (bad lead byte, missing continuation, overlong form, surrogate, beyond U+10FFFF).
size_t utf8_length(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  uint32_t cp = 0;
  if (c >= 0xc2 && c <= 0xdf) n = 2, cp = c & 0x1f;
  else if (c >= 0xe0 && c <= 0xef) n = 3, cp = c & 0x0f;
  else if (c >= 0xf0 && c <= 0xf4) n = 4, cp = c & 0x07;
  else return 0;
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3f);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)) || (cp >= 0xd800 && cp <= 0xdfff))
    return 0;
  return n;
}

// UTF-8 and no control characters other than tab, line feed and carriage return.
void check_bytes(const std::string& text, Reporter* rep) {
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int column = static_cast<int>(i - line_start) + 1;
    if (c == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
      if (!rep->report(line, column, "control character " + hex_byte(c) + " (a scene file is text)")) return;
      ++i;
      continue;
    }
    const size_t n = utf8_length(text, i);
    if (n == 0) {
      if (!rep->report(line, column, "invalid UTF-8 byte " + hex_byte(c) + " (a scene file is UTF-8 text)"))
        return;
      ++i;
      continue;
    }
    i += n;
  }
}

struct Stop {};  // ends the event pass early (a limit was passed, or too many problems)

// Walks the parser's events: duplicate and non-scalar keys, name lengths, depth, alias cycles and
// the expanded node count. Linear in the number of events (hash sets of keys per open map).
class GuardHandler : public YAML::EventHandler {
 public:
  GuardHandler(Reporter* rep, std::vector<DuplicateKey>* duplicates) : rep_(rep), duplicates_(duplicates) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2)
      fail_if_stop(mark, "a second YAML document starts here: a scene file holds one ('---' separates documents)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    begin(mark, Kind::kNull, nullptr, 1);
    set_anchor(anchor, 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    long nodes = 1;
    if (anchor < anchor_nodes_.size()) {
      if (anchor_nodes_[anchor] < 0) {
        fail_if_stop(mark, "an alias inside the node its anchor names: a cycle");
        throw Stop();
      }
      nodes = anchor_nodes_[anchor];
    }
    begin(mark, Kind::kAlias, nullptr, nodes);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    begin(mark, Kind::kScalar, &value, 1);
    set_anchor(anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, false, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, true, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  enum class Kind { kNull, kAlias, kScalar, kCollection };
  struct Frame {
    bool is_map = false;
    bool expect_key = true;
    bool value_is_name = false;
    YAML::anchor_t anchor = YAML::NullAnchor;
    long nodes = 1;                                    // this node and its contents, aliases expanded
    std::unordered_map<std::string, int> key_lines;   // map keys seen, and the line of each
  };

  void fail_if_stop(const YAML::Mark& mark, const std::string& message) {
    if (!rep_->report(mark, message)) throw Stop();
  }

  // A node starts: its role in the enclosing map (key or value), and its count.
  void begin(const YAML::Mark& mark, Kind kind, const std::string* scalar, long nodes) {
    add_nodes(mark, nodes);
    if (stack_.empty() || !stack_.back().is_map) return;
    Frame& map = stack_.back();
    if (map.expect_key) {
      map.expect_key = false;
      map.value_is_name = false;
      if (kind != Kind::kScalar) {
        fail_if_stop(mark, "a key must be a plain name, not " +
                               std::string(kind == Kind::kNull ? "empty" : kind == Kind::kAlias ? "an alias" : "a list or map"));
        return;
      }
      if (scalar->size() > limits::kMaxNameBytes) {
        fail_if_stop(mark, "a key of " + std::to_string(scalar->size()) + " bytes: at most " +
                               std::to_string(limits::kMaxNameBytes));
        return;
      }
      map.value_is_name = *scalar == "name";
      const auto [it, fresh] = map.key_lines.emplace(*scalar, mark.line + 1);
      if (!fresh) duplicates_->push_back({*scalar, mark.line + 1, mark.column + 1, it->second});
      return;
    }
    map.expect_key = true;
    if (map.value_is_name && scalar && scalar->size() > limits::kMaxNameBytes)
      fail_if_stop(mark, "a name of " + std::to_string(scalar->size()) + " bytes: at most " +
                             std::to_string(limits::kMaxNameBytes));
  }

  void open(const YAML::Mark& mark, bool is_map, YAML::anchor_t anchor) {
    if (static_cast<int>(stack_.size()) >= limits::kMaxYamlDepth) {
      fail_if_stop(mark, "maps and lists nested more than " + std::to_string(limits::kMaxYamlDepth) + " deep");
      throw Stop();
    }
    begin(mark, Kind::kCollection, nullptr, 0);  // its subtree goes to the parent when it closes
    count(mark, 1);
    set_anchor(anchor, -1);                      // open: an alias to it now is a cycle
    Frame f;
    f.is_map = is_map;
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void close() {
    const long nodes = stack_.back().nodes;
    const YAML::anchor_t anchor = stack_.back().anchor;
    stack_.pop_back();
    set_anchor(anchor, nodes);
    if (!stack_.empty()) stack_.back().nodes = saturate(stack_.back().nodes + nodes);
  }

  // A leaf or an alias (`nodes` of them, expanded) in the innermost open collection.
  void add_nodes(const YAML::Mark& mark, long nodes) {
    if (!stack_.empty()) stack_.back().nodes = saturate(stack_.back().nodes + nodes);
    count(mark, nodes);
  }
  // The document's running total, checked as it grows: an alias bomb stops before it overflows.
  void count(const YAML::Mark& mark, long nodes) {
    total_ = saturate(total_ + nodes);
    if (total_ > limits::kMaxYamlNodes) {
      fail_if_stop(mark, "the document has more than " + std::to_string(limits::kMaxYamlNodes) +
                             " nodes with its aliases expanded");
      throw Stop();
    }
  }

  void set_anchor(YAML::anchor_t anchor, long nodes) {
    if (anchor == YAML::NullAnchor) return;
    if (anchor >= anchor_nodes_.size()) anchor_nodes_.resize(anchor + 1, 1);
    anchor_nodes_[anchor] = nodes;
  }

  static long saturate(long n) { return n > limits::kMaxYamlNodes ? limits::kMaxYamlNodes + 1 : n; }

  Reporter* rep_;
  std::vector<DuplicateKey>* duplicates_;
  std::vector<Frame> stack_;
  std::vector<long> anchor_nodes_;  // by anchor id; -1 while the anchored collection is open
  long total_ = 0;
  int documents_ = 0;
};

}  // namespace

bool check_scene_text(const std::string& text, const std::string& file, Diagnostics* diag,
                      std::vector<DuplicateKey>* duplicates) {
  Reporter rep(file, diag);
  if (text.size() > limits::kMaxSceneBytes) {
    rep.report(0, 0, "the file has " + std::to_string(text.size()) + " bytes; a scene file has at most " +
                         std::to_string(limits::kMaxSceneBytes >> 20) + " MiB");
    return false;
  }
  check_bytes(text, &rep);
  if (rep.count() > 0) return false;
  std::istringstream in(text);
  GuardHandler handler(&rep, duplicates);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(handler)) {
    }
  } catch (const Stop&) {
  } catch (const YAML::ParserException& e) {
    rep.report(e.mark, "YAML syntax: " + e.msg);
  }
  return rep.count() == 0;
}

std::string read_scene_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": error: a folder, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": error: cannot open the scene file (" + std::strerror(errno) + ")");
  std::string text;
  char buf[65536];
  while (in && text.size() <= limits::kMaxSceneBytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path + ": error: cannot read the scene file");
  return text;
}

}  // namespace gimbal
