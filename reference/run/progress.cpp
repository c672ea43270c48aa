#include "run/progress.hpp"

#include <cmath>
#include <sstream>

namespace demsph::run {

Progress::Progress(std::ostream& log, bool quiet, double after, double endTime)
    : log_(log), quiet_(quiet), end_(endTime), start_(Clock::now()), loopStart_(start_) {
  next_ = start_ +
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, after)));
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void Progress::report(std::uint64_t step, double t, Clock::time_point now) {
  const double wall = std::chrono::duration<double>(now - loopStart_).count();
  std::ostringstream line;
  line.precision(3);
  line << "demsph: step " << step << ", t = " << t << " s of " << end_ << " s ("
       << std::lround(100.0 * t / end_) << " %), " << (wall > 0 ? double(step) / wall : 0.0) << " steps/s";
  if (t > t0_) line << ", ETA " << wall * (end_ - t) / (t - t0_) << " s";
  log_ << line.str() << '\n' << std::flush;
  next_ = now + std::chrono::seconds(1);
}

void Progress::finish(std::uint64_t steps, double t, const std::string& where) {
  if (quiet_) return;
  const double wall = elapsed();
  std::ostringstream line;
  line.precision(3);
  line << "demsph: done: " << steps << " steps to t = " << t << " s in " << wall << " s ("
       << (wall > 0 ? double(steps) / wall : 0.0) << " steps/s); output in " << where;
  log_ << line.str() << '\n' << std::flush;
}

}  // namespace demsph::run
