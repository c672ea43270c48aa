// Progress of a run on the log stream (stderr): nothing for the first `after` seconds of wall time (a short
// run stays silent), then at most one line a second with the step, the simulated time, steps per second and
// the estimated time left. --quiet silences it (and the closing line).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>

namespace demsph::run {

/// A time for a diagnostic, 6 significant digits [s].
inline std::string formatSeconds(double t) {
  std::ostringstream out;
  out.precision(6);
  out << t;
  return out.str();
}

/// The watchdog's diagnostic of step `step` ending at `t` [s] with step `dt` [s]: "step N (t = T s, dt = D
/// s): what", the one form the fluid, DEM and coupled loops report a stopped run in.
inline std::string stepDiagnostic(std::size_t step, double t, double dt, const std::string& what) {
  return "step " + std::to_string(step) + " (t = " + formatSeconds(t) + " s, dt = " + formatSeconds(dt) +
         " s): " + what;
}

class Progress {
 public:
  Progress(std::ostream& log, bool quiet, double after, double endTime);

  /// The step loop starts at simulated time t0 [s]: rates and the ETA are measured from here (not from the
  /// set-up and the first output).
  void begin(double t0) {
    loopStart_ = Clock::now();
    t0_ = t0;
  }
  /// After step `step`, at simulated time t [s].
  void update(std::uint64_t step, double t) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (now < next_) return;
    report(step, t, now);
  }
  /// Wall seconds since construction [s].
  double elapsed() const;
  /// The closing line (unless quiet).
  void finish(std::uint64_t steps, double t, const std::string& where);

 private:
  using Clock = std::chrono::steady_clock;
  void report(std::uint64_t step, double t, Clock::time_point now);

  std::ostream& log_;
  bool quiet_;
  double end_;
  Clock::time_point start_;
  Clock::time_point loopStart_;
  double t0_ = 0.0;
  Clock::time_point next_;
};

}  // namespace demsph::run
