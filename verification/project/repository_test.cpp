// The repository stands alone and its reference data say where they come from:
//  - no file of the source tree names a path outside it (an absolute path into the folders work, home, root
//    or tmp at the top of the file system, or a folder "shared" beside the repository), so a clean clone is
//    all a reader or CI needs;
//  - every file of data/reference/ has a description and a non-empty source, and every value a unit.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = DEMSPH_SOURCE_DIR;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// The top-level entries that are not part of the repository: git's own folder and what .gitignore leaves
/// out (build folders, run outputs).
bool isOutsideTheRepository(const fs::path& topLevel) {
  const std::string name = topLevel.filename().string();
  return name == ".git" || name.rfind("build", 0) == 0 || name == "out" || name == "runs";
}

/// The places in `text` where a path leaves the repository: one of those folders between slashes, not
/// preceded by a letter, digit, '_' or '.' (inside a relative path such a folder is not one), and the sibling
/// "shared".
std::vector<std::string> foreignPaths(const std::string& text) {
  std::vector<std::string> found;
  for (const std::string folder : {"work", "home", "root", "tmp"}) {
    const std::string needle = "/" + folder + "/";
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
      const char before = at == 0 ? ' ' : text[at - 1];
      if (std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == '.') continue;
      found.push_back(text.substr(at, 40));
    }
  }
  const std::string sibling = std::string("..") + "/shared";
  for (std::size_t at = text.find(sibling); at != std::string::npos; at = text.find(sibling, at + 1))
    found.push_back(text.substr(at, 40));
  return found;
}

TEST(Repository, ForeignPathsAreFoundWhereTheyAre) {
  // The detector itself, on the cases it must tell apart (the strings are built so that this file does not
  // contain what it looks for).
  const std::string tmp = std::string(1, '/') + "tmp" + "/x";
  EXPECT_EQ(foreignPaths("see " + tmp).size(), 1u);
  EXPECT_EQ(foreignPaths(tmp).size(), 1u);
  EXPECT_EQ(foreignPaths("`" + tmp + "`").size(), 1u);
  EXPECT_TRUE(foreignPaths("data" + tmp).empty());
  EXPECT_TRUE(foreignPaths("runs/validation, build/bin/demsph").empty());
  EXPECT_EQ(foreignPaths(std::string("..") + "/shared/method.md").size(), 1u);
}

TEST(Repository, NoFileNamesAPathOutsideTheRepository) {
  int files = 0;
  for (const fs::directory_entry& top : fs::directory_iterator(kSource)) {
    if (isOutsideTheRepository(top.path())) continue;
    std::vector<fs::path> paths;
    if (top.is_directory()) {
      for (const fs::directory_entry& e : fs::recursive_directory_iterator(top.path()))
        if (e.is_regular_file()) paths.push_back(e.path());
    } else if (top.is_regular_file()) {
      paths.push_back(top.path());
    }
    for (const fs::path& p : paths) {
      if (p.extension() == ".png") continue;  // images: binary
      ++files;
      for (const std::string& hit : foreignPaths(readText(p)))
        ADD_FAILURE() << fs::relative(p, kSource).string() << " names a path outside the repository: " << hit;
    }
  }
  EXPECT_GT(files, 100) << "the source tree was not found at " << kSource;  // it holds about 350 text files
}

TEST(ReferenceData, EveryFileNamesItsSourceAndEveryValueItsUnit) {
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(kSource / "data/reference")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    const std::string name = e.path().filename().string();
    const nlohmann::json doc = nlohmann::json::parse(readText(e.path()));
    ASSERT_TRUE(doc.is_object()) << name;
    EXPECT_TRUE(doc.contains("description") && doc["description"].is_string() &&
                !doc["description"].get<std::string>().empty())
        << name << ": no description";
    EXPECT_TRUE(doc.contains("source") && doc["source"].is_string() &&
                !doc["source"].get<std::string>().empty())
        << name << ": no source";
    ASSERT_TRUE(doc.contains("values") && doc["values"].is_object() && !doc["values"].empty())
        << name << ": no values";
    for (const auto& [key, entry] : doc["values"].items()) {
      EXPECT_TRUE(entry.is_object() && entry.contains("unit") && entry["unit"].is_string())
          << name << ": /values/" << key << " has no unit";
      const bool number = entry.contains("value") && entry["value"].is_number();
      bool numbers = entry.contains("value") && entry["value"].is_array() && !entry["value"].empty();
      if (numbers)
        for (const auto& x : entry["value"]) numbers = numbers && x.is_number();
      EXPECT_TRUE(number || numbers) << name << ": /values/" << key
                                     << "/value is not a number or an array of them";
    }
  }
  EXPECT_GE(files, 1) << "data/reference/ holds no reference file";
}

}  // namespace
