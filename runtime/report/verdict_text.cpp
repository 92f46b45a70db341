#include "runtime/report/verdict_text.h"

namespace crazysim::rt::report {

// One spelling of the verdicts: the run result's own.
const char* verdict_text(Verdict v) { return verdict_name(v); }

std::optional<Verdict> parse_verdict(const std::string& text) {
  for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::XFail, Verdict::Error, Verdict::Empty})
    if (text == verdict_text(v)) return v;
  return std::nullopt;
}

}  // namespace crazysim::rt::report
