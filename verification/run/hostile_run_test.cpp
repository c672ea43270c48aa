// Hostile cases through `demsph run` (issue 16): what a case asks that cannot be run is refused before the
// first step, naming the file and the JSON path; a refused run leaves no summary saying "ok".
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "run_test_support.hpp"

#ifndef DEMSPH_EXE
#error "DEMSPH_EXE must name the demsph executable"
#endif

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;

/// `demsph run <case> --out <dir> --quiet`, its stderr into `err`; its exit status.
int runCli(const fs::path& caseFile, const fs::path& dir, std::string& err) {
  const fs::path errFile = dir.string() + ".err";
  const std::string command = std::string("\"") + DEMSPH_EXE + "\" run \"" + caseFile.string() + "\" --out \"" +
                              dir.string() + "\" --quiet 2> \"" + errFile.string() + "\"";
  const int status = std::system(command.c_str());
  std::ifstream in(errFile);
  std::ostringstream text;
  text << in.rdbuf();
  err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(HostileRun, ARefusedRunLeavesNoSummarySayingOk) {
  // A run of the shipped DEM case writes summary.json "ok"; a second run into the same folder with a case the
  // reader refuses (data/cases/dem/bad/missing_material.json) must not leave it there.
  const fs::path dir = freshDir();
  std::string err;
  ASSERT_EQ(runCli(sourcePath("data/cases/dem/cube_on_incline.json"), dir, err), 0) << err;
  ASSERT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_EQ(runCli(sourcePath("data/cases/dem/bad/missing_material.json"), dir, err), 1);
  EXPECT_NE(err.find("missing_material.json: /bodies/1/material: missing"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
}

}  // namespace
}  // namespace demsph::verification
