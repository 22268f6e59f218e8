#include "runner/input/json_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

// Builds a Json DOM like nlohmann's own parser, but tracks the key path so that a key written
// twice in one object is reported (nlohmann silently keeps the last one), and keeps the
// byte position of syntax errors and of number overflows (which the DOM parser drops).
class CheckingSax : public nlohmann::json_sax<Json> {
 public:
  struct Error {
    bool set = false;
    bool duplicate_key = false;
    std::string key_path;      // duplicate key: its path
    std::size_t offset = 0;    // syntax error: 0-based byte offset of the offending character
    std::string message;
  };

  Json& root() { return root_; }
  const Error& error() const { return error_; }

  bool null() override { return Add(Json(nullptr)); }
  bool boolean(bool v) override { return Add(Json(v)); }
  bool number_integer(number_integer_t v) override { return Add(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return Add(Json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) override {
    return Add(Json(v));
  }
  bool string(string_t& v) override { return Add(Json(std::move(v))); }
  bool binary(binary_t& v) override { return Add(Json::binary(std::move(v))); }

  bool start_object(std::size_t /*elements*/) override {
    Json* obj = Insert(Json(Json::value_t::object));
    frames_.push_back(Frame{obj, /*is_array=*/false, {}, {}});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      error_.set = true;
      error_.duplicate_key = true;
      error_.key_path = PathTo(k);
      error_.message = "key `" + k + "` is written twice in the same object; keep one";
      return false;
    }
    f.key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) override {
    Json* arr = Insert(Json(Json::value_t::array));
    frames_.push_back(Frame{arr, /*is_array=*/true, {}, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    error_.set = true;
    // position counts the characters read so far (1-based index of the offending one).
    error_.offset = position > 0 ? position - 1 : 0;
    if (ex.id == 406 && position >= last_token.size()) {  // number overflow: point at its start
      error_.offset = position - last_token.size();
    }
    std::string what = ex.what();
    // Drop "[json.exception.parse_error.101] " and "parse error at line L, column C: ".
    if (!what.empty() && what[0] == '[') {
      const auto end = what.find("] ");
      if (end != std::string::npos) what = what.substr(end + 2);
    }
    if (what.rfind("parse error", 0) == 0) {
      const auto colon = what.find(": ");
      if (colon != std::string::npos) what = what.substr(colon + 2);
    }
    if (ex.id == 406) what += " (the number is too large for a double)";
    // "last read: '...'" quotes the input, which may be anything (binary, Latin-1).
    error_.message = EscapeInvalidUtf8(what);
    return false;
  }

 private:
  struct Frame {
    Json* container;
    bool is_array;
    std::string key;            // objects: the key whose value comes next
    std::set<std::string> keys; // objects: keys seen so far
  };

  bool Add(Json&& v) {
    Insert(std::move(v));
    return true;
  }

  // Puts v where the next value goes and returns it. Pointers to open containers stay valid:
  // only the innermost open container grows.
  Json* Insert(Json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.is_array) {
      f.container->push_back(std::move(v));
      return &f.container->back();
    }
    Json& slot = (*f.container)[f.key];
    slot = std::move(v);
    return &slot;
  }

  // The key path of key `k` in the innermost open object.
  std::string PathTo(const std::string& k) const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.is_array) {
        path += "[" + std::to_string(f.container->size() - 1) + "]";
      } else {
        path += (path.empty() ? "" : ".") + f.key;
      }
    }
    return path + (path.empty() ? "" : ".") + k;
  }

  Json root_;
  std::vector<Frame> frames_;
  Error error_;
};

std::string TypeMismatch(const std::string& expected, const Json& found) {
  return "expected " + expected + ", found " + DescribeJson(found);
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw InputError(path, "", "no such file");
  }
  if (fs::is_directory(status)) {
    throw InputError(path, "", "is a directory; expected a JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, "", "cannot be opened for reading (permissions?)");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) {
    throw InputError(path, "", "read failed");
  }
  return bytes.str();
}

TextPosition PositionOfOffset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  TextPosition pos;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      line_start = i + 1;
    }
  }
  pos.column = offset - line_start + 1;
  return pos;
}

Json ParseJsonText(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "", "the file is empty; expected a JSON object");
  }
  CheckingSax sax;
  const bool ok = Json::sax_parse(text, &sax, nlohmann::json::input_format_t::json,
                                  /*strict=*/true, /*ignore_comments=*/false);
  const CheckingSax::Error& err = sax.error();
  if (ok && !err.set) return std::move(sax.root());
  if (err.duplicate_key) {
    throw InputError(file, err.key_path, err.message);
  }
  const TextPosition pos = PositionOfOffset(text, err.offset);
  const std::string where =
      "line " + std::to_string(pos.line) + ", column " + std::to_string(pos.column);
  const bool at_end = text.find_first_not_of(" \t\r\n", err.offset) == std::string::npos;
  const std::string kind = at_end ? "truncated JSON (unexpected end of file): "
                                  : "not valid JSON: ";
  throw InputError(file, where, kind + (err.message.empty() ? "parse error" : err.message));
}

std::string JsonTypeName(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "a binary value";
  }
}

std::string DescribeJson(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_array() || value.is_object() || value.is_binary()) return JsonTypeName(value);
  std::string text;
  if (value.is_number_float()) {
    text = FormatNumber(value.get<double>());
  } else {
    text = value.dump();
  }
  if (text.size() > 40) text = Utf8Prefix(text, 37) + "...";
  return JsonTypeName(value) + " " + text;
}

bool NumberRange::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string NumberRange::Describe() const {
  return std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
         (hi_open ? ")" : "]");
}

std::string FormatNumber(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(15) << v;
  return os.str();
}

JsonReader::JsonReader(const Json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

void JsonReader::Fail(const std::string& message) const {
  throw InputError(file_, path_, message);
}

void JsonReader::ExpectObject(const std::vector<std::string>& allowed_keys) const {
  if (!value_->is_object()) Fail(TypeMismatch("an object", *value_));
  for (const auto& item : value_->items()) {
    const std::string& key = item.key();
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key) != allowed_keys.end()) {
      continue;
    }
    const std::string where = path_.empty() ? "the top level" : "`" + path_ + "`";
    const std::string hint = DidYouMean(key, allowed_keys);
    throw InputError(file_, ChildPath(key),
                     "unknown key `" + key + "` " + (path_.empty() ? "at " : "in ") + where + ";" + hint +
                         (hint.empty() ? " " : " (") + "valid keys: " +
                         JoinQuoted(allowed_keys) + (hint.empty() ? "" : ")"));
  }
}

std::string JsonReader::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonReader::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::At(const std::string& key) const {
  if (!value_->is_object()) Fail(TypeMismatch("an object", *value_));
  const auto it = value_->find(key);
  if (it == value_->end()) {
    const std::string where = path_.empty() ? "at the top level" : "in `" + path_ + "`";
    throw InputError(file_, ChildPath(key), "missing required key `" + key + "` " + where);
  }
  return JsonReader(*it, file_, ChildPath(key));
}

std::optional<JsonReader> JsonReader::Find(const std::string& key) const {
  if (!value_->is_object()) Fail(TypeMismatch("an object", *value_));
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonReader(*it, file_, ChildPath(key));
}

std::vector<std::string> JsonReader::Keys() const {
  if (!value_->is_object()) Fail(TypeMismatch("an object", *value_));
  std::vector<std::string> keys;
  for (const auto& item : value_->items()) keys.push_back(item.key());
  return keys;
}

std::vector<JsonReader> JsonReader::Elements(std::size_t min_size, std::size_t max_size) const {
  if (!value_->is_array()) Fail(TypeMismatch("an array", *value_));
  const std::size_t n = value_->size();
  if (n < min_size || n > max_size) {
    std::string expected;
    if (min_size == max_size) {
      expected = "exactly " + std::to_string(min_size);
    } else if (n < min_size) {
      expected = "at least " + std::to_string(min_size);
    } else {
      expected = "at most " + std::to_string(max_size);
    }
    Fail("found " + std::to_string(n) + (n == 1 ? " entry" : " entries") + "; expected " +
         expected + (min_size == max_size && min_size == 1 ? " entry" : " entries"));
  }
  std::vector<JsonReader> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.emplace_back((*value_)[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<double> JsonReader::Numbers(std::size_t n, const NumberRange& range) const {
  std::vector<double> out;
  for (const JsonReader& e : Elements(n, n)) out.push_back(e.Number(range));
  return out;
}

bool JsonReader::Bool() const {
  if (!value_->is_boolean()) Fail(TypeMismatch("a boolean (true or false)", *value_));
  return value_->get<bool>();
}

std::string JsonReader::String() const {
  if (!value_->is_string()) Fail(TypeMismatch("a string", *value_));
  return value_->get<std::string>();
}

std::string JsonReader::NonEmptyString() const {
  std::string s = String();
  if (s.empty()) Fail("found an empty string; expected a non-empty string");
  return s;
}

std::string JsonReader::Identifier() const {
  std::string s = String();
  const bool ok = !s.empty() && s.size() <= 64 &&
                  std::all_of(s.begin(), s.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '_' || c == '-';
                  });
  if (!ok) {
    Fail("found " + DescribeJson(*value_) +
         "; expected a name of 1 to 64 letters, digits, `_` or `-`");
  }
  return s;
}

double JsonReader::Number() const {
  if (!value_->is_number()) Fail(TypeMismatch("a number", *value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) Fail("found a number out of the range of a double; expected a finite number");
  return v;
}

double JsonReader::Number(const NumberRange& range) const {
  const double v = Number();
  if (!range.Contains(v)) {
    Fail("found " + FormatNumber(v) + "; expected a number in " + range.Describe());
  }
  return v;
}

std::int64_t JsonReader::Integer(std::int64_t lo, std::int64_t hi,
                                 const std::string& range_text) const {
  if (!value_->is_number()) Fail(TypeMismatch("an integer", *value_));
  const std::string expected =
      range_text.empty()
          ? "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"
          : range_text;
  if (value_->is_number_unsigned()) {
    const std::uint64_t v = value_->get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ||
        static_cast<std::int64_t>(v) > hi || static_cast<std::int64_t>(v) < lo) {
      Fail("found " + std::to_string(v) + "; expected " + expected);
    }
    return static_cast<std::int64_t>(v);
  }
  if (value_->is_number_integer()) {
    const std::int64_t v = value_->get<std::int64_t>();
    if (v < lo || v > hi) Fail("found " + std::to_string(v) + "; expected " + expected);
    return v;
  }
  const double d = value_->get<double>();
  if (!std::isfinite(d) || std::floor(d) != d) {
    Fail("found " + FormatNumber(d) + "; expected " + expected);
  }
  // 2^63 as a double; every int64 range check below is exact for integral doubles < 2^63.
  constexpr double kTwo63 = 9223372036854775808.0;
  if (d >= kTwo63 || d < -kTwo63 || static_cast<std::int64_t>(d) < lo ||
      static_cast<std::int64_t>(d) > hi) {
    Fail("found " + FormatNumber(d) + "; expected " + expected);
  }
  return static_cast<std::int64_t>(d);
}

void JsonReader::ExpectVersionedRoot(const std::string& what, std::int64_t version) const {
  if (!json().is_object()) {
    Fail("the top level is " + JsonTypeName(json()) + "; expected a JSON object (" + what + ")");
  }
  const JsonReader v_reader = At("schema_version");
  const std::int64_t v = v_reader.Integer(std::numeric_limits<std::int64_t>::min(),
                                          std::numeric_limits<std::int64_t>::max());
  if (v != version) {
    v_reader.Fail("unsupported schema_version " + std::to_string(v) + "; this irlbench reads " +
                  std::to_string(version));
  }
}

}  // namespace irl::runner
