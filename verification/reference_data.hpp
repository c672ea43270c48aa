// Reference values quoted from outside the code (a boundary-element computation, LIGGGHTS runs), read from
// data/reference/NAME.json so that each number is written once, beside its source. The format (README of
// data/reference, checked by verification/project/reference_data_test.cpp):
//   {"description": "...", "source": "...", "values": {"key": {"value": 1.5e-6 or [..], "unit": "m"}, ...}}
// A test asks for a key with the unit it expects, so a value cannot be read in the wrong unit.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace demsph::verification {

/// data/reference/`name`.json, parsed (an exception names the file if it is missing or not JSON).
inline nlohmann::json referenceFile(const std::string& name) {
  const std::filesystem::path file =
      std::filesystem::path(DEMSPH_SOURCE_DIR) / "data/reference" / (name + ".json");
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  return nlohmann::json::parse(in);
}

/// The entry `key` of data/reference/`name`.json, after checking that its unit is `unit`.
inline nlohmann::json referenceEntry(const std::string& name, const std::string& key,
                                     const std::string& unit) {
  const nlohmann::json doc = referenceFile(name);
  const auto& values = doc.at("values");
  if (!values.contains(key))
    throw std::runtime_error("data/reference/" + name + ".json: no value \"" + key + "\"");
  const auto& entry = values.at(key);
  if (entry.at("unit").get<std::string>() != unit)
    throw std::runtime_error("data/reference/" + name + ".json: /values/" + key + " is in " +
                             entry.at("unit").get<std::string>() + ", the test expects " + unit);
  return entry.at("value");
}

inline double referenceValue(const std::string& name, const std::string& key, const std::string& unit) {
  return referenceEntry(name, key, unit).get<double>();
}

inline std::vector<double> referenceArray(const std::string& name, const std::string& key,
                                          const std::string& unit) {
  return referenceEntry(name, key, unit).get<std::vector<double>>();
}

}  // namespace demsph::verification
