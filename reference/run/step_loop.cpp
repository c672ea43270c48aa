#include "run/step_loop.hpp"

#include <sstream>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"

namespace demsph::run {

void checkStepMargin(const cases::TimeDef& time, const std::string& caseFile, double limit,
                     std::string_view limitName, const std::string& limitDetail, std::ostream& log) {
  const bool fixed = time.dt.has_value();
  const double dt = fixed ? *time.dt : time.safetyFactor * limit;
  const double ratio = dt / limit;
  if (!(ratio > kStepMargin)) return;
  std::ostringstream what;
  what.precision(4);
  if (fixed) {
    what << "dt = " << dt << " s is ";
  } else {
    what << "the automatic step safety_factor × limit = " << dt << " s is ";
  }
  what << ratio << " × the " << limitName << " " << limit << " s at t = 0 (" << limitDetail
       << "), above the allowed margin of " << kStepMargin << " ×";
  const std::string where = caseFile + (fixed ? ": /time/dt: " : ": /time/safety_factor: ");
  if (!time.allowUnstableDt) {
    throw cases::CaseError(where + what.str() + "; lower it" +
                           (fixed ? ", remove it for the automatic step," : "") +
                           " or set \"allow_unstable_dt\": true to run anyway");
  }
  log << "demsph: warning: " << where << what.str() << "; running anyway (allow_unstable_dt)\n" << std::flush;
}

std::size_t monitorColumnCount(const std::vector<cases::MonitorDef>& monitors) {
  std::size_t columns = 0;
  for (const cases::MonitorDef& m : monitors) columns += cases::monitorColumns(m).size();
  return columns;
}

}  // namespace demsph::run
