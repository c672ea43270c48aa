// The README's set-up commands and .ci/run stay in step: CI must run exactly what a user is told to run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The first line of the fenced code block that follows `marker` in README.md.
std::string commandAfter(const std::vector<std::string>& readme, const std::string& marker) {
  for (std::size_t i = 0; i < readme.size(); ++i) {
    if (readme[i] != marker) continue;
    for (std::size_t j = i + 1; j + 1 < readme.size(); ++j)
      if (readme[j].rfind("```", 0) == 0) return readme[j + 1];
  }
  return {};
}

/// The index of the line of `lines` equal to `wanted`, or lines.size() if there is none.
std::size_t lineIndex(const std::vector<std::string>& lines, const std::string& wanted) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i] == wanted) return i;
  return lines.size();
}

const std::string kSource = DEMSPH_SOURCE_DIR;

}  // namespace

// .ci/run runs command 2 (the Release build and the whole suite) and, after it, the sanitizer command, each
// verbatim on a line of its own.
TEST(ReadmeCommands, CiRunsCommandTwoThenTheSanitizerCommand) {
  const auto readme = readLines(kSource + "/README.md");
  const auto ci = readLines(kSource + "/.ci/run");
  const std::string command2 = commandAfter(readme, "<!-- command-2 -->");
  const std::string sanitize = commandAfter(readme, "<!-- command-sanitize -->");
  ASSERT_FALSE(command2.empty()) << "README.md has no code block after <!-- command-2 -->";
  ASSERT_FALSE(sanitize.empty()) << "README.md has no code block after <!-- command-sanitize -->";
  EXPECT_NE(command2.find("ctest"), std::string::npos) << "command 2 must run the suite through ctest";
  EXPECT_NE(sanitize.find("-DDEMSPH_SANITIZE=ON"), std::string::npos)
      << "the sanitizer command must enable DEMSPH_SANITIZE";
  EXPECT_NE(sanitize.find("ctest"), std::string::npos)
      << "the sanitizer command must run the suite through ctest";
  const std::size_t at2 = lineIndex(ci, command2), atSanitize = lineIndex(ci, sanitize);
  EXPECT_LT(at2, ci.size()) << ".ci/run does not contain README command 2 verbatim:\n" << command2;
  EXPECT_LT(atSanitize, ci.size()) << ".ci/run does not contain the README's sanitizer command verbatim:\n"
                                   << sanitize;
  EXPECT_LT(at2, atSanitize) << ".ci/run must run command 2 first, then the sanitizer command";
}

TEST(ReadmeCommands, CommandOneInstallsBuildsAndRunsTheHeadline) {
  const auto readme = readLines(kSource + "/README.md");
  const std::string command1 = commandAfter(readme, "<!-- command-1 -->");
  ASSERT_FALSE(command1.empty()) << "README.md has no code block after <!-- command-1 -->";
  // Every Debian package the build's find_package calls need (CMakeLists.txt) is installed by command 1, and
  // LIGGGHTS, which the `liggghts` cross-check tests run (docs/liggghts.md), and clang-format, which
  // format_check runs.
  for (const char* pkg : {"g++", "cmake", "libeigen3-dev", "libboost-dev", "nlohmann-json3-dev",
                          "libgtest-dev", "libbenchmark-dev", "liggghts", "clang-format"})
    EXPECT_NE(command1.find(std::string(" ") + pkg), std::string::npos)
        << "command 1 does not install " << pkg;
  // It builds the CLI only (the tests are command 2's), then runs the headline: the paper's Couette flow,
  // whose plate force the run prints beside η A V / s.
  EXPECT_NE(command1.find("cmake --build build -j2 --target demsph && "), std::string::npos)
      << "command 1 must build only the demsph target";
  EXPECT_NE(command1.find("demsph run data/cases/paper/couette_s10_l1.json --out "), std::string::npos);
}
