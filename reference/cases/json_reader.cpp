#include "cases/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <system_error>

#include "io/number_format.hpp"

namespace demsph::cases {

namespace {

constexpr std::size_t kMaxDescribedChars = 80;
/// Deeper than this, describeJson writes "..." instead of descending (no recursion without bound) [-].
constexpr int kMaxDescribedDepth = 16;

/// A number in a quaternion message: 6 significant digits, the exponent without its leading zero.
std::string quaternionNumber(double x) {
  std::string text = io::formatNumber(x, 6);
  for (const char* sign : {"e-0", "e+0"}) {  // 1e-06 → 1e-6
    if (const auto at = text.find(sign); at != std::string::npos) text.erase(at + 2, 1);
  }
  return text;
}

/// `s` as a JSON string (an invalid UTF-8 sequence shown as U+FFFD rather than thrown about).
std::string quoted(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// Append the text of `value` to `text` until it is longer than `budget`.
void describeImpl(const nlohmann::json& value, std::size_t budget, int depth, std::string& text) {
  if (text.size() > budget) return;
  if (value.is_number_float()) {
    const double x = value.get<double>();
    text += std::isnan(x)   ? std::string("nan")
            : std::isinf(x) ? std::string(x > 0 ? "inf" : "-inf")
                            : value.dump();
  } else if (value.is_array() || value.is_object()) {
    if (depth >= kMaxDescribedDepth) {
      text += "...";
      return;
    }
    const bool object = value.is_object();
    text += object ? '{' : '[';
    bool first = true;
    for (const auto& [key, member] : value.items()) {
      if (text.size() > budget) return;
      if (!first) text += ',';
      first = false;
      if (object) text += quoted(shortenForMessage(key)) + ':';
      describeImpl(member, budget, depth + 1, text);
    }
    text += object ? '}' : ']';
  } else if (value.is_string()) {
    text += quoted(shortenForMessage(value.get_ref<const std::string&>()));
  } else {
    text += value.dump();
  }
}

std::string joinQuoted(std::span<const std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += '"';
    text += name;
    text += '"';
  }
  return text;
}

/// "line L, column C" of byte `offset` of `text` (counted as nlohmann's parser counts them: lines from 1,
/// the column the number of bytes read on the line).
std::string lineAndColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart);
}

/// What the parser cannot see before it recurses or stops early: a NUL byte (nlohmann's lexer takes it for
/// the end of the input, so anything after it would be ignored) and brackets nested deeper than
/// kMaxJsonDepth. One pass over the text, strings skipped.
void preScan(const std::string& text, const std::string& name) {
  std::size_t depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0') {
      throw CaseError(name + ": " + lineAndColumn(text, i + 1) +
                      ": invalid JSON: a NUL byte (JSON text cannot hold one; is this a JSON file?)");
    }
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw CaseError(name + ": " + lineAndColumn(text, i + 1) + ": invalid JSON: nested deeper than " +
                        std::to_string(kMaxJsonDepth) +
                        " levels of arrays and objects (a case needs fewer than 10)");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

/// nlohmann's SAX interface building the document, with the checks its own DOM parser does not make: a
/// repeated key (nlohmann would keep the last one) and a number that underflows to zero (1e-400 would read
/// as 0) are errors at their JSON path; a parse error, an overflowing number (1e999) included, names its line
/// and column. Linear in the text (nlohmann's callback parser rescans an array at every object's end).
class StrictDomBuilder {
 public:
  using Json = nlohmann::json;

  StrictDomBuilder(Json& root, const std::string& text, const std::string& name)
      : root_(root), text_(text), name_(name) {}

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool b) { return add(Json(b)); }
  bool number_integer(Json::number_integer_t x) { return add(Json(x)); }
  bool number_unsigned(Json::number_unsigned_t x) { return add(Json(x)); }
  bool number_float(Json::number_float_t x, const Json::string_t& literal) {
    if (x == 0.0 &&
        literal.substr(0, literal.find_first_of("eE")).find_first_of("123456789") != std::string::npos) {
      throw CaseError(name_ + ": " + childPath() + ": the number " + shortenForMessage(literal) +
                      " underflows a double (it would read as 0; the smallest is 4.9e-324)");
    }
    return add(Json(x));
  }
  bool string(Json::string_t& s) { return add(Json(std::move(s))); }
  bool binary(Json::binary_t& b) { return add(Json(std::move(b))); }
  bool start_object(std::size_t) {
    stack_.push_back(place(Json(Json::value_t::object)));
    keys_.emplace_back();
    return true;
  }
  bool key(Json::string_t& k) {
    Json& object = *stack_.back();
    keys_.back() = k;
    if (object.contains(k)) {
      throw CaseError(name_ + ": " + childPath() + ": duplicate key (an object must not repeat a key)");
    }
    member_ = &object[k];
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    stack_.push_back(place(Json(Json::value_t::array)));
    keys_.emplace_back();
    return true;
  }
  bool end_array() { return end_object(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    std::string what = e.what();
    if (const auto close = what.find("] "); what.starts_with("[json.exception") && close != std::string::npos)
      what = what.substr(close + 2);
    // nlohmann: "parse error at line 3, column 5: syntax error while ..."; an overflow ("number overflow
    // parsing '1e999'") comes without a place: `position` counts the bytes read, the number's included.
    static const std::regex kWhere(R"(at line (\d+), column (\d+): (.*))");
    std::smatch m;
    if (std::regex_search(what, m, kWhere)) {
      throw CaseError(name_ + ": line " + m[1].str() + ", column " + m[2].str() +
                      ": invalid JSON: " + shortenForMessage(m[3].str(), 300));
    }
    const std::size_t first =
        position >= token.size() ? position - token.size() + 1 : position;  // its first byte
    throw CaseError(name_ + ": " + lineAndColumn(text_, first) +
                    ": invalid JSON: " + shortenForMessage(what, 300) +
                    (e.id == 406 ? " (beyond the largest double, 1.8e308)" : ""));
  }

 private:
  /// Put `value` where the parser is (the root, the next element of an array, the member of the last key).
  Json* place(Json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(value));
      return &top.back();
    }
    *member_ = std::move(value);
    return member_;
  }
  bool add(Json&& value) {
    place(std::move(value));
    return true;
  }
  /// The JSON pointer of the value being read (for an array: its next element; for an object: the member of
  /// the last key).
  std::string childPath() const {
    std::string path;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const bool last = i + 1 == stack_.size();
      path += '/';
      if (stack_[i]->is_array())
        path += std::to_string(stack_[i]->size() - (last ? 0 : 1));
      else
        path += escapePointerToken(keys_[i]);
    }
    return path.empty() ? std::string("(root)") : path;
  }

  Json& root_;
  const std::string& text_;
  const std::string& name_;
  std::vector<Json*> stack_;       ///< the open arrays and objects
  std::vector<std::string> keys_;  ///< the last key of each open object ("" for arrays)
  Json* member_ = nullptr;         ///< the member of the last key
};

}  // namespace

std::string shortenForMessage(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
    --cut;  // not inside a UTF-8 character
  return std::string(text.substr(0, cut)) + "...(" + std::to_string(text.size()) + " characters)";
}

std::string escapePointerToken(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return shortenForMessage(out);
}

std::string describeJson(const nlohmann::json& value) {
  std::string text;
  describeImpl(value, kMaxDescribedChars, 0, text);
  return text.size() > kMaxDescribedChars ? text.substr(0, kMaxDescribedChars) + "..." : text;
}

nlohmann::json loadJsonFile(const std::filesystem::path& file) {
  const std::string name = shortenForMessage(file.string(), 1000);
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw CaseError(name + ": cannot open: " + ec.message());  // a name too long, a folder not allowed, ...
  if (!std::filesystem::exists(status)) throw CaseError(name + ": cannot open: no such file");
  if (std::filesystem::is_directory(status)) throw CaseError(name + ": cannot open: is a directory");
  if (!std::filesystem::is_regular_file(status)) {
    // A FIFO would block the reader and a device (/dev/zero) never end.
    throw CaseError(name + ": cannot open: not a regular file (" +
                    (std::filesystem::is_fifo(status)             ? std::string("a FIFO")
                     : std::filesystem::is_character_file(status) ? std::string("a character device")
                     : std::filesystem::is_block_file(status)     ? std::string("a block device")
                     : std::filesystem::is_socket(status)         ? std::string("a socket")
                                                                  : std::string("not a file")) +
                    ")");
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxJsonFileBytes) {
    throw CaseError(name + ": cannot open: the file holds " + std::to_string(size) +
                    " bytes, more than the " + std::to_string(kMaxJsonFileBytes >> 20) +
                    " MiB a case, study or shape file may hold");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(name + ": cannot open for reading");
  // One byte beyond the size is read: a file that grew since its size was taken is refused if it passed the
  // limit, and read to its end otherwise.
  std::string text(std::min<std::size_t>(ec ? kMaxJsonFileBytes : size, kMaxJsonFileBytes) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw CaseError(name + ": read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size && !ec && size < kMaxJsonFileBytes) {  // it grew: read the rest, up to the limit
    std::string rest(kMaxJsonFileBytes + 1 - text.size(), '\0');
    in.read(rest.data(), static_cast<std::streamsize>(rest.size()));
    text.append(rest, 0, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > kMaxJsonFileBytes) {
    throw CaseError(name + ": cannot open: the file holds more than the " +
                    std::to_string(kMaxJsonFileBytes >> 20) + " MiB a case, study or shape file may hold");
  }

  preScan(text, name);
  nlohmann::json document;
  StrictDomBuilder builder(document, text, name);
  nlohmann::json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, true);
  return document;
}

JsonView::JsonView(const nlohmann::json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

std::string JsonView::where() const {
  return file_ + ": " + (path_.empty() ? std::string("(root)") : path_);
}

void JsonView::fail(std::string_view message) const {
  throw CaseError(where() + ": " + std::string(message));
}

void JsonView::expected(std::string_view what) const {
  fail("expected " + std::string(what) + ", found " + describeJson(*value_));
}

void JsonView::checkObject(std::initializer_list<std::string_view> allowedKeys) const {
  checkObject(std::span<const std::string_view>(allowedKeys.begin(), allowedKeys.size()));
}

void JsonView::checkObject(std::span<const std::string_view> allowedKeys) const {
  if (!value_->is_object()) expected("an object");
  for (const auto& [key, member] : value_->items()) {
    bool known = false;
    for (std::string_view allowed : allowedKeys) known = known || key == allowed;
    if (!known) {
      JsonView(member, file_, path_ + "/" + escapePointerToken(key))
          .fail("unknown key; allowed keys here are " + joinQuoted(allowedKeys));
    }
  }
}

bool JsonView::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonView JsonView::at(std::string_view key) const {
  if (!value_->is_object()) expected("an object");
  const auto it = value_->find(key);
  if (it == value_->end()) {
    throw CaseError(file_ + ": " + path_ + "/" + escapePointerToken(key) + ": missing (required key)");
  }
  return JsonView(*it, file_, path_ + "/" + escapePointerToken(key));
}

std::optional<JsonView> JsonView::find(std::string_view key) const {
  if (!value_->is_object()) expected("an object");
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonView(*it, file_, path_ + "/" + escapePointerToken(key));
}

std::vector<JsonView> JsonView::items(std::size_t minSize) const {
  if (!value_->is_array()) expected(minSize > 0 ? "a non-empty array" : "an array");
  if (value_->size() < minSize) {
    fail("expected an array of at least " + std::to_string(minSize) + " element" + (minSize == 1 ? "" : "s") +
         ", found " + std::to_string(value_->size()));
  }
  std::vector<JsonView> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], file_, path_ + "/" + std::to_string(i));
  return out;
}

double JsonView::asDouble() const {
  if (!value_->is_number()) expected("a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) expected("a finite number");
  return x;
}

double JsonView::asPositive() const {
  if (!value_->is_number()) expected("a positive number");
  const double x = value_->get<double>();
  if (!std::isfinite(x) || !(x > 0.0)) expected("a positive finite number");
  return x;
}

int JsonView::asInt(int min, int max) const {
  const std::string range = "an integer in " + std::to_string(min) + " .. " + std::to_string(max);
  if (!value_->is_number_integer()) expected(range);  // number_integer covers number_unsigned
  if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
    expected(range);  // beyond int64 too
  }
  const std::int64_t x = value_->get<std::int64_t>();
  if (x < min || x > max) expected(range);
  return static_cast<int>(x);
}

std::uint64_t JsonView::asUInt64() const {
  if (!value_->is_number_integer()) expected("a non-negative integer");
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  const std::int64_t x = value_->get<std::int64_t>();
  if (x < 0) expected("a non-negative integer");
  return static_cast<std::uint64_t>(x);
}

bool JsonView::asBool() const {
  if (!value_->is_boolean()) expected("true or false");
  return value_->get<bool>();
}

std::string JsonView::asString() const {
  if (!value_->is_string()) expected("a string");
  return value_->get<std::string>();
}

std::string JsonView::asNonEmptyString() const {
  if (!value_->is_string() || value_->get_ref<const std::string&>().empty()) expected("a non-empty string");
  return value_->get<std::string>();
}

std::vector<double> JsonView::asNumbers(std::size_t count, std::string_view layout) const {
  const std::string what = "an array of " + std::to_string(count) + " finite numbers " + std::string(layout);
  if (!value_->is_array() || value_->size() != count) expected(what);
  std::vector<double> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const nlohmann::json& x = (*value_)[i];
    if (!x.is_number() || !std::isfinite(x.get<double>())) expected(what);
    out[i] = x.get<double>();
  }
  return out;
}

geometry::Vec3 JsonView::asVec3() const {
  const std::vector<double> v = asNumbers(3, "[x,y,z]");
  return geometry::Vec3(v[0], v[1], v[2]);
}

geometry::Vec3 JsonView::asPositiveVec3() const {
  const std::string what = "an array of 3 positive finite numbers";
  if (!value_->is_array() || value_->size() != 3) expected(what);
  geometry::Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& x = (*value_)[static_cast<std::size_t>(i)];
    if (!x.is_number() || !std::isfinite(x.get<double>()) || !(x.get<double>() > 0.0)) expected(what);
    out[i] = x.get<double>();
  }
  return out;
}

geometry::Quat JsonView::asUnitQuaternion() const {
  const std::string what =
      "a unit quaternion [w,x,y,z] (|q| = 1 within " + quaternionNumber(kUnitQuaternionTol) + ")";
  const std::vector<double> q = asNumbers(4, "[w,x,y,z]");
  const geometry::Quat quat(q[0], q[1], q[2], q[3]);
  const double norm = quat.norm();
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTol)) {
    fail("expected " + what + ", found " + describeJson(*value_) + " (|q| = " + quaternionNumber(norm) + ")");
  }
  return quat.normalized();
}

double JsonView::optionalDouble(std::string_view key, double fallback) const {
  const auto v = find(key);
  return v ? v->asDouble() : fallback;
}

double JsonView::optionalPositive(std::string_view key, double fallback) const {
  const auto v = find(key);
  return v ? v->asPositive() : fallback;
}

int JsonView::optionalInt(std::string_view key, int fallback, int min, int max) const {
  const auto v = find(key);
  return v ? v->asInt(min, max) : fallback;
}

bool JsonView::optionalBool(std::string_view key, bool fallback) const {
  const auto v = find(key);
  return v ? v->asBool() : fallback;
}

std::string JsonView::optionalString(std::string_view key, std::string fallback) const {
  const auto v = find(key);
  return v ? v->asString() : std::move(fallback);
}

geometry::Vec3 JsonView::optionalVec3(std::string_view key, const geometry::Vec3& fallback) const {
  const auto v = find(key);
  return v ? v->asVec3() : fallback;
}

geometry::Quat JsonView::optionalUnitQuaternion(std::string_view key, const geometry::Quat& fallback) const {
  const auto v = find(key);
  return v ? v->asUnitQuaternion() : fallback;
}

}  // namespace demsph::cases
