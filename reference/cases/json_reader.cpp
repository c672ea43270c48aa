#include "cases/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <system_error>

namespace demsph::cases {

namespace {

constexpr std::size_t kMaxDescribedChars = 80;

/// Where the parser is while it reads a file, to name the path of a repeated key.
struct ParseFrame {
  bool isArray = false;
  std::string key;  // current member (objects)
  long index = -1;  // current element (arrays)
  std::set<std::string> keys;
};

std::string framePath(const std::vector<ParseFrame>& frames, std::size_t count) {
  std::string path;
  for (std::size_t i = 0; i < count; ++i) {
    path += '/';
    path += frames[i].isArray ? std::to_string(frames[i].index) : escapePointerToken(frames[i].key);
  }
  return path;
}

std::string formatNumber(double x) {
  std::ostringstream out;
  out << x;  // 6 significant digits: enough to show what is wrong
  std::string text = out.str();
  for (const char* sign : {"e-0", "e+0"}) {  // 1e-06 → 1e-6
    if (const auto at = text.find(sign); at != std::string::npos) text.erase(at + 2, 1);
  }
  return text;
}

std::string describeImpl(const nlohmann::json& value, std::size_t budget) {
  if (value.is_number_float()) {
    const double x = value.get<double>();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return value.dump();
  }
  if (value.is_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) text += ',';
      text += describeImpl(value[i], budget);
      if (text.size() > budget) return text.substr(0, budget) + "...";
    }
    return text + "]";
  }
  std::string text = value.dump();
  if (text.size() > budget) text = text.substr(0, budget) + "...";
  return text;
}

std::string joinQuoted(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += '"';
    text += name;
    text += '"';
  }
  return text;
}

}  // namespace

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
  return out;
}

std::string describeJson(const nlohmann::json& value) {
  return describeImpl(value, kMaxDescribedChars);
}

nlohmann::json loadJsonFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw CaseError(name + ": cannot open: no such file");
  if (std::filesystem::is_directory(status)) throw CaseError(name + ": cannot open: is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(name + ": cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw CaseError(name + ": read error");
  const std::string text = buffer.str();

  std::vector<ParseFrame> frames;
  auto callback = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    const bool elementStarts =
        event == Event::object_start || event == Event::array_start || event == Event::value;
    if (elementStarts && !frames.empty() && frames.back().isArray) ++frames.back().index;
    switch (event) {
      case Event::object_start:
        frames.push_back(ParseFrame{false, {}, -1, {}});
        break;
      case Event::array_start:
        frames.push_back(ParseFrame{true, {}, -1, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        frames.pop_back();
        break;
      case Event::key: {
        ParseFrame& top = frames.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          throw CaseError(name + ": " + framePath(frames, frames.size()) +
                          ": duplicate key (an object must not repeat a key)");
        }
        break;
      }
      case Event::value:
        break;
    }
    return true;
  };

  try {
    return nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while ..."
    static const std::regex kWhere(R"(at line (\d+), column (\d+): (.*))");
    std::smatch m;
    const std::string what = e.what();
    if (std::regex_search(what, m, kWhere)) {
      throw CaseError(name + ": line " + m[1].str() + ", column " + m[2].str() +
                      ": invalid JSON: " + m[3].str());
    }
    throw CaseError(name + ": invalid JSON: " + what);
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e999'": no position is given by the parser.
    std::string what = e.what();
    if (const auto close = what.find("] ");
        what.starts_with("[json.exception") && close != std::string::npos) {
      what = what.substr(close + 2);
    }
    throw CaseError(name + ": invalid JSON: " + what);
  }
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
      "a unit quaternion [w,x,y,z] (|q| = 1 within " + formatNumber(kUnitQuaternionTol) + ")";
  const std::vector<double> q = asNumbers(4, "[w,x,y,z]");
  const geometry::Quat quat(q[0], q[1], q[2], q[3]);
  const double norm = quat.norm();
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTol)) {
    fail("expected " + what + ", found " + describeJson(*value_) + " (|q| = " + formatNumber(norm) + ")");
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
