#include "dynamics/util/json_parse.hpp"

#include <optional>
#include <set>
#include <vector>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/util/json_reader.hpp"

namespace glint {
namespace {

using json = nlohmann::json;

// Rejections found by the SAX layer carry the pointer; the byte offset comes from the parser.
struct StrictReject {
  ErrorCode code;
  std::string pointer, message;
};

// Forwards every event to nlohmann's own DOM builder while tracking the path (for pointers),
// the depth and the keys seen per open object.
class StrictSax {
 public:
  explicit StrictSax(json& root) : dom_(root) {}

  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return value() && dom_.number_float(v, s); }
  bool string(json::string_t& v) { return value() && dom_.string(v); }
  bool binary(json::binary_t& v) { return value() && dom_.binary(v); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      f.key = k;
      reject_ = StrictReject{ErrorCode::duplicate, pointer(), "duplicate key \"" + printable(k) + "\" in one object (each key may appear once)"};
      return false;
    }
    f.key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  template <class Exception>  // keeps the exception's own type (parse_error carries the byte)
  bool parse_error(std::size_t pos, const std::string& token, const Exception& e) {
    return dom_.parse_error(pos, token, e);
  }

  const std::optional<StrictReject>& rejected() const { return reject_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // of the element being read (arrays)
    bool started = false;
    std::string key;        // of the member being read (objects)
    std::set<std::string> keys;
  };

  // Called before every value: advances the enclosing array's index.
  bool value() {
    if (!frames_.empty() && frames_.back().array) {
      Frame& f = frames_.back();
      if (f.started) ++f.index;
      f.started = true;
    }
    return true;
  }
  bool open(bool array) {
    value();
    if (frames_.size() >= kMaxJsonDepth) {
      reject_ = StrictReject{ErrorCode::too_deep, pointer(),
                             "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels of arrays/objects (docs/limits.md)"};
      return false;  // stops the parser; what was built so far is freed iteratively
    }
    Frame f;
    f.array = array;
    frames_.push_back(std::move(f));
    return true;
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) p += "/" + std::to_string(f.index);
      else if (!f.key.empty() || !f.keys.empty()) p = json_pointer_append(p, f.key);
    }
    return p.empty() ? "/" : p;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
  std::optional<StrictReject> reject_;
};

std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& origin) {
  json root;
  StrictSax sax(root);
  try {
    json::sax_parse(text, &sax);
  } catch (const json::parse_error& e) {
    // The byte offset as line:column for people; the parser's excerpt may hold raw bytes.
    std::string what = e.what();
    auto pos = what.find("syntax error");
    throw InputError(ErrorCode::invalid_json, origin + ":" + line_col(text, e.byte),
                     "not valid JSON (" + printable(pos == std::string::npos ? what : what.substr(pos)) + ")");
  } catch (const json::exception& e) {
    // e.g. a number too large for a double (found by fuzzing: tests/fuzz/regressions/scenario/)
    throw InputError(ErrorCode::invalid_json, origin, "not valid JSON (" + printable(e.what()) + ")");
  }
  if (const auto& r = sax.rejected()) throw InputError(r->code, r->pointer, r->message);
  return root;
}

json parse_json_file(const std::string& path, const std::string& what) {
  return parse_json_text(read_input_file(path, path, what), path);
}

}  // namespace glint
