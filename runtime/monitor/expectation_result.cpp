#include "runtime/monitor/expectation_result.h"

namespace crazysim::rt {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "pass";
    case Verdict::Fail:
      return "fail";
    case Verdict::XFail:
      return "xfail";
    case Verdict::Error:
      return "error";
    case Verdict::Empty:
      return "empty";
  }
  return "error";
}

void withdraw_verdict(ExpectationResult& e, const std::string& reason) {
  if (e.verdict == Verdict::Error) return;  // already not judged, with its own reason
  e.verdict = Verdict::Error;
  e.margin.reset();
  e.robustness = 0;
  e.zero_holds = false;
  e.no_value = false;
  e.vacuous = false;
  e.worst_time_s.reset();
  e.worst_drones.clear();
  e.margin_trace.clear();
  e.note = reason;
}

}  // namespace crazysim::rt
