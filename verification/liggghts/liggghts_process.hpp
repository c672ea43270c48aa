// Running LIGGGHTS from the tests: find it on PATH, export a case into a fresh folder and run it there, read
// its output files (the rows that are not comments, split on blanks).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cases/liggghts_export.hpp"

namespace demsph {

namespace fs = std::filesystem;

/// The first executable `liggghts` along PATH, or empty.
inline fs::path findLiggghts() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "liggghts";
    std::error_code ec;
    const auto perms = fs::status(candidate, ec).permissions();
    if (!ec && fs::is_regular_file(candidate, ec) && (perms & fs::perms::owner_exec) != fs::perms::none)
      return candidate;
  }
  return {};
}

inline std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Exports `def` into a fresh folder, runs liggghts there; returns the folder (log in log.liggghts).
inline fs::path exportAndRun(const fs::path& liggghts, const cases::CaseDef& def, const std::string& tag,
                             cases::LiggghtsDeck& deck) {
  deck = cases::exportLiggghts(def);
  const fs::path dir = fs::temp_directory_path() / ("demsph_liggghts_run_" + tag);
  fs::remove_all(dir);
  cases::writeLiggghtsDeck(deck, dir);
  const std::string command = "cd '" + dir.string() + "' && '" + liggghts.string() +
                              "' -in in.liggghts -log log.liggghts -screen none -nocite > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command << "\nlog:\n" << readFile(dir / "log.liggghts");
  return dir;
}

/// "N atoms in group NAME" from the log, for every group of the deck; and the "Created N atoms" lines in
/// order (one per create_atoms, fluid first).
inline void expectAtomsPerGroup(const cases::LiggghtsDeck& deck, const std::string& log) {
  std::vector<std::size_t> created;
  const std::regex createdLine(R"(Created (\d+) atoms)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), createdLine); it != std::sregex_iterator();
       ++it)
    created.push_back(std::stoul((*it)[1]));
  ASSERT_EQ(created.size(), deck.groups.size()) << log;
  for (std::size_t g = 0; g < deck.groups.size(); ++g) {
    EXPECT_EQ(created[g], deck.groups[g].atoms()) << deck.groups[g].name;
    std::smatch m;
    const std::regex groupLine("(\\d+) atoms in group " + deck.groups[g].name + "\\b");
    ASSERT_TRUE(std::regex_search(log, m, groupLine)) << deck.groups[g].name;
    EXPECT_EQ(std::stoul(m[1]), deck.groups[g].atoms()) << deck.groups[g].name;
  }
}

/// The data rows (not '#') of a LIGGGHTS output file, split on blanks.
inline std::vector<std::vector<std::string>> rows(const fs::path& file) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(readFile(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<std::string> r;
    for (std::string w; words >> w;) r.push_back(w);
    if (!r.empty()) out.push_back(r);
  }
  return out;
}

}  // namespace demsph
