// One run of a command line as a child process, for the fuzzer: stdout and stderr to files, a wall-time limit
// (SIGKILL when it passes), an optional address-space limit (RLIMIT_AS; off under AddressSanitizer, which
// reserves terabytes of shadow), no core dumps, and a cap on the size of any file it writes (RLIMIT_FSIZE).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace demsph::verification::fuzz {

struct ChildLimits {
  double seconds = 10.0;                   ///< wall time before SIGKILL [s]
  std::size_t addressSpaceBytes = 0;       ///< RLIMIT_AS [B]; 0: none
  std::size_t fileSizeBytes = 1ull << 30;  ///< RLIMIT_FSIZE [B]
  std::vector<std::string> environment;    ///< extra NAME=VALUE entries
};

struct ChildResult {
  int exitCode = -1;         ///< the exit status when it exited, else -1
  int signal = 0;            ///< the signal that ended it (0: it exited); SIGKILL after a timeout
  bool timedOut = false;     ///< killed at the wall-time limit
  double seconds = 0.0;      ///< wall time [s]
  std::string out, err;      ///< stdout and stderr (each read back up to 1 MiB)
  std::size_t errBytes = 0;  ///< the full size of stderr [B]
};

/// Run `argv` (argv[0] the program's path) in `workDir`, stdout and stderr into `logStem`.out / .err.
ChildResult runChild(const std::vector<std::string>& argv, const std::filesystem::path& workDir,
                     const std::filesystem::path& logStem, const ChildLimits& limits);

}  // namespace demsph::verification::fuzz
