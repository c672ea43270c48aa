// Helpers shared by the run tests: case documents built in code, fresh output folders, file contents.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cases/case_reader.hpp"

namespace demsph::verification {

inline std::filesystem::path sourcePath(const std::string& relative) {
  return std::filesystem::path(DEMSPH_SOURCE_DIR) / relative;
}

inline bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Whether `text` holds "nan", "inf" or "infinity" (any case) as a word: how a non-finite number is written.
inline bool hasNonFiniteToken(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  auto letter = [&](std::size_t i) {
    return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]));
  };
  for (const std::string token : {"nan", "inf", "infinity"}) {
    for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) {
      if ((at == 0 || !letter(at - 1)) && !letter(at + token.size())) return true;
    }
  }
  return false;
}

/// No file of the output folder `dir` holds a non-finite number.
inline void expectNoNonFiniteOutput(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_FALSE(hasNonFiniteToken(readText(e.path()))) << e.path();
}

/// series.csv as columns by name.
inline std::map<std::string, std::vector<double>> readSeries(const std::filesystem::path& file) {
  std::istringstream in(readText(file));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream header(line); std::getline(header, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (std::size_t i = 0; std::getline(row, cell, ','); ++i)
      columns[names.at(i)].push_back(std::stod(cell));
  }
  return columns;
}

/// An empty folder for this test (named after the running test and the process, so parallel tests do not
/// share one).
inline std::filesystem::path freshDir(const std::string& tag = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("demsph_") + info->test_suite_name() + "_" + info->name() + tag + "_" +
                     std::to_string(::getpid());
  for (char& c : name)
    if (c == '/') c = '_';
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A periodic box of n_x × n_y × n_z spacings (l = 1 µm) filled with the PEG300-like fluid of method.md §5
/// (ρ0 1130 kg/m³, η 0.09 Pa s, B 1e7 Pa, χ 1), at rest, run for `end` seconds with one output at the end.
inline nlohmann::json periodicFluidCase(int nx, int ny, int nz, double end) {
  const double l = 1e-6;
  const nlohmann::json box = {{0.0, 0.0, 0.0}, {nx * l, ny * l, nz * l}};
  return {{"name", "test_fluid"},
          {"fluid",
           {{"density", 1130.0},
            {"viscosity", 0.09},
            {"eos", {{"B", 1e7}}},
            {"spacing", l},
            {"region", {{"box", box}}}}},
          {"domain", {{"box", box}, {"periodic", {"x", "y", "z"}}}},
          {"time", {{"end", end}}},
          {"output", {{"interval", end}}}};
}

inline cases::CaseDef parseInline(const nlohmann::json& doc) {
  return cases::parseCase(doc, "inline.json", ".");
}

/// The CaseError message parsing `doc` gives ("" and a test failure if it parses).
inline std::string caseErrorOf(const nlohmann::json& doc) {
  try {
    parseInline(doc);
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError for " << doc.dump();
  return "";
}

}  // namespace demsph::verification
