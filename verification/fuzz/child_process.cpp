#include "fuzz/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace demsph::verification::fuzz {

namespace {

std::string readHead(const std::filesystem::path& file, std::size_t limit, std::size_t& size) {
  std::error_code ec;
  size = std::filesystem::exists(file, ec) ? std::filesystem::file_size(file, ec) : 0;
  std::ifstream in(file, std::ios::binary);
  std::string text(std::min(size, limit), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace

ChildResult runChild(const std::vector<std::string>& argv, const std::filesystem::path& workDir,
                     const std::filesystem::path& logStem, const ChildLimits& limits) {
  const std::string outFile = logStem.string() + ".out", errFile = logStem.string() + ".err";
  // Everything the child needs is prepared before fork(): after it, only async-signal-safe calls.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> envStore;
  for (char** e = environ; *e; ++e) envStore.emplace_back(*e);
  for (const std::string& e : limits.environment) envStore.push_back(e);
  std::vector<char*> env;
  for (const std::string& e : envStore) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  const std::string dir = workDir.string();

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int out = open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0 || chdir(dir.c_str()) != 0) _exit(125);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    rlimit fsize{limits.fileSizeBytes, limits.fileSizeBytes};
    setrlimit(RLIMIT_FSIZE, &fsize);
    if (limits.addressSpaceBytes > 0) {
      rlimit as{limits.addressSpaceBytes, limits.addressSpaceBytes};
      setrlimit(RLIMIT_AS, &as);
    }
    execve(args[0], args.data(), env.data());
    _exit(126);
  }

  ChildResult r;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > limits.seconds && !r.timedOut) {
      r.timedOut = true;
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  std::size_t outBytes = 0;
  r.out = readHead(outFile, 1 << 20, outBytes);
  r.err = readHead(errFile, 1 << 20, r.errBytes);
  return r;
}

}  // namespace demsph::verification::fuzz
