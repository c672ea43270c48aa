// A strict reader over nlohmann::json for case and shape files: every value is seen through a JsonView that
// knows its file name and its JSON pointer path (RFC 6901, e.g. /bodies/1/shape/size), so every problem is
// reported where it is, as a CaseError reading
//   <file>: <JSON path>: expected <what was expected>, found <what was there>
// e.g. "case.json: /bodies/0/orientation: expected a unit quaternion [w,x,y,z] (|q| = 1 within 1e-6), found
// [1,0,0,1] (|q| = 1.41421)". The root value's path is written "(root)".
//
// Nothing is silently changed: non-finite numbers, wrong types, wrong array lengths, out-of-range values,
// unknown keys (checked against a whitelist per object) and repeated keys are all errors. The one
// normalisation is of a quaternion accepted as unit (||q| − 1| <= 1e-6), which is scaled to |q| = 1 exactly
// so that decimal round-off in a file does not scale the body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/types.hpp"

namespace demsph::cases {

/// Any problem in a case or shape file; the message names the file and the JSON path.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A quaternion is accepted as unit when ||q| − 1| <= this [-].
inline constexpr double kUnitQuaternionTol = 1e-6;

/// A case, study or shape file larger than this is refused before it is read [B].
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t(64) << 20;
/// A JSON file nested deeper than this (arrays and objects) is refused before it is parsed [-]. A case nests
/// 6 deep, a study 9; the limit keeps every recursive walk of a document (nlohmann's copy and dump) far from
/// the end of the stack, which 100 000 levels overflow.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parse a JSON file. Throws CaseError "<file>: cannot open: ..." for a missing or unreadable file, one that
/// is not a regular file (a FIFO, a device) and one of more than kMaxJsonFileBytes; "<file>: line L,
/// column C: invalid JSON: ..." for a syntax error, a number beyond a double (1e999), a NUL byte (nlohmann's
/// parser would take it for the end and ignore what follows) or arrays and objects nested deeper than
/// kMaxJsonDepth; "<file>: <path>: duplicate key ..." for an object that repeats a key (nlohmann would
/// silently keep the last one) and "<file>: <path>: the number ... underflows a double" for a non-zero number
/// that would read as 0 (1e-400).
nlohmann::json loadJsonFile(const std::filesystem::path& file);

/// `key` escaped for a JSON pointer ('~' → "~0", '/' → "~1"), cut to a length fit for a message (the paths
/// built from it name places in messages only).
std::string escapePointerToken(std::string_view key);

/// `text` if it has at most `max` characters, else its first `max` followed by "...(N characters)": what a
/// message echoes of a key, a name or a value.
std::string shortenForMessage(std::string_view text, std::size_t max = 80);

/// Compact, bounded text of a JSON value for messages (non-finite numbers shown as nan/inf, long values cut).
std::string describeJson(const nlohmann::json& value);

/// A read-only view of one JSON value with its file name and JSON pointer path. It refers to the value: the
/// nlohmann::json it was made from must outlive it.
class JsonView {
 public:
  JsonView(const nlohmann::json& value, std::string file, std::string path = {});

  const nlohmann::json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  /// JSON pointer of this value; empty for the document root.
  const std::string& path() const { return path_; }
  /// "<file>: <path>" (the path "(root)" for the root): the prefix of every message about this value.
  std::string where() const;

  /// Throw CaseError "<where>: <message>".
  [[noreturn]] void fail(std::string_view message) const;
  /// Throw CaseError "<where>: expected <what>, found <value>" (the value as JSON text, cut if long).
  [[noreturn]] void expected(std::string_view what) const;

  // ---- objects --------------------------------------------------------------------------------------------
  /// Require an object whose keys are all in `allowedKeys`; an unknown key fails at its own path, listing the
  /// allowed keys.
  void checkObject(std::initializer_list<std::string_view> allowedKeys) const;
  void checkObject(std::span<const std::string_view> allowedKeys) const;
  bool has(std::string_view key) const;
  /// The member `key`; fails "<where>/<key>: missing (required key)" if absent.
  JsonView at(std::string_view key) const;
  /// The member `key`, or nullopt if absent.
  std::optional<JsonView> find(std::string_view key) const;

  // ---- arrays ---------------------------------------------------------------------------------------------
  /// Require an array of at least `minSize` elements; its elements.
  std::vector<JsonView> items(std::size_t minSize = 0) const;

  // ---- this value as ... (each fails with what was expected) ----------------------------------------------
  double asDouble() const;            ///< a finite number
  double asPositive() const;          ///< a finite number > 0
  int asInt(int min, int max) const;  ///< an integer in [min, max] (2.0 is not an integer)
  std::uint64_t asUInt64() const;     ///< a non-negative integer < 2^64
  bool asBool() const;
  std::string asString() const;
  std::string asNonEmptyString() const;
  std::vector<double> asNumbers(std::size_t count,
                                std::string_view layout) const;  ///< exactly `count` finite
  geometry::Vec3 asVec3() const;                                 ///< [x,y,z], finite
  geometry::Vec3 asPositiveVec3() const;                         ///< [x,y,z], each finite and > 0
  geometry::Quat asUnitQuaternion() const;  ///< [w,x,y,z], ||q| − 1| <= kUnitQuaternionTol, then normalised

  // ---- members of this object: require (missing = error) or optional (missing = fallback) ---------------
  double requireDouble(std::string_view key) const { return at(key).asDouble(); }
  double optionalDouble(std::string_view key, double fallback) const;
  double requirePositive(std::string_view key) const { return at(key).asPositive(); }
  double optionalPositive(std::string_view key, double fallback) const;
  int requireInt(std::string_view key, int min, int max) const { return at(key).asInt(min, max); }
  int optionalInt(std::string_view key, int fallback, int min, int max) const;
  std::uint64_t requireUInt64(std::string_view key) const { return at(key).asUInt64(); }
  bool optionalBool(std::string_view key, bool fallback) const;
  std::string optionalString(std::string_view key, std::string fallback) const;
  geometry::Vec3 requireVec3(std::string_view key) const { return at(key).asVec3(); }
  geometry::Vec3 optionalVec3(std::string_view key, const geometry::Vec3& fallback) const;
  geometry::Quat optionalUnitQuaternion(std::string_view key, const geometry::Quat& fallback) const;
  std::vector<JsonView> requireArray(std::string_view key, std::size_t minSize = 0) const {
    return at(key).items(minSize);
  }

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace demsph::cases
