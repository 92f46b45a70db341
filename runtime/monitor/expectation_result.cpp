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

}  // namespace crazysim::rt
